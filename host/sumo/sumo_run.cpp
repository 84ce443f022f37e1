#include "sumo/sumo_run.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <string>

#include "sim/polygon_judge.hpp"
#include "sim/vehicle_run.hpp"
#include "sumo/sumo_traffic.hpp"

namespace rtplan::sumo {
namespace {

using commonroad::Obstacle;
using commonroad::Scenario;

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

/// The first CommonRoad id above every id of the file (lanelets, signs, lights, obstacles,
/// problems): the SUMO vehicles' ids start there.
int first_free_id(const Scenario& sc) {
  int id = 0;
  for (const auto& [k, l] : sc.lanelets) id = std::max(id, k);
  for (const auto& [k, s] : sc.signs) id = std::max(id, k);
  for (const auto& [k, l] : sc.lights) id = std::max(id, k);
  for (const Obstacle& o : sc.obstacles) id = std::max(id, o.id);
  for (const auto& p : sc.problems) id = std::max(id, p.id);
  return id + 1;
}

/// The live scene: the SUMO vehicles as obstacles, each step's states appended.
class LiveScene {
public:
  LiveScene(Scenario& scene, sim::TrafficReport& report) : scene_(scene), report_(report), next_id_(first_free_id(scene)) {}

  /// The vehicles SUMO has at `step`; teleported ones come back as new obstacles.
  void observe(const std::vector<SumoVehicle>& vehicles, int step, const StepEvents& events) {
    for (const std::string& id : events.teleported) {
      report_.teleported.push_back(id + "@" + std::to_string(step));
      rows_.erase(id);
    }
    report_.arrived += events.arrived.size();
    report_.most_vehicles = std::max(report_.most_vehicles, vehicles.size());
    for (const SumoVehicle& v : vehicles) {
      const commonroad::State st{step, v.x, v.y, v.theta, v.v, v.a, std::nullopt};
      const auto it = rows_.find(v.id);
      // Seen in the step before: the same obstacle; else (new, or back after a gap) a new one.
      if (it != rows_.end() && last_step(scene_.obstacles[it->second]) == step - 1) {
        scene_.obstacles[it->second].trajectory.push_back(st);
        continue;
      }
      Obstacle o;
      o.id = next_id_++;
      o.dynamic = true;
      o.type = obstacle_type(v.vehicle_class);
      o.shapes = {commonroad::Shape{}};
      o.shapes[0].length = v.length;
      o.shapes[0].width = v.width;
      o.initial = st;
      rows_[v.id] = scene_.obstacles.size();
      scene_.obstacles.push_back(std::move(o));
      ++report_.vehicles;
    }
  }

private:
  static int last_step(const Obstacle& o) { return o.trajectory.empty() ? o.initial.step : o.trajectory.back().step; }

  Scenario& scene_;
  sim::TrafficReport& report_;
  int next_id_;
  std::map<std::string, std::size_t> rows_;  ///< SUMO id -> its current obstacle
};

EgoPose pose_of(const sim::EgoSample& e) { return {e.x, e.y, e.theta, e.v}; }

}  // namespace

const char* obstacle_type(const std::string& c) {
  static const std::map<std::string, const char*> types{
      {"passenger", "car"},       {"private", "car"},       {"taxi", "taxi"},         {"evehicle", "car"},
      {"hov", "car"},             {"delivery", "truck"},    {"truck", "truck"},       {"trailer", "truck"},
      {"bus", "bus"},             {"coach", "bus"},         {"motorcycle", "motorcycle"}, {"moped", "motorcycle"},
      {"bicycle", "bicycle"},     {"pedestrian", "pedestrian"}, {"emergency", "priorityVehicle"},
      {"authority", "priorityVehicle"}, {"tram", "train"},  {"rail_urban", "train"},  {"rail", "train"}};
  const auto it = types.find(c);
  return it == types.end() ? "unknown" : it->second;
}

sim::MultiAgentRun run_among_sumo(const InteractiveScenario& isc, const Scenario& sc, std::size_t index,
                                  const sim::SimOptions& options) {
  sim::MultiAgentRun m{{}, sc};
  // 1. The scene: the map and the static obstacles; the file's dynamic ones are SUMO's now.
  std::erase_if(m.scene.obstacles, [&](const Obstacle& o) {
    return o.dynamic && std::find(isc.recorded.begin(), isc.recorded.end(), o.id) == isc.recorded.end();
  });
  m.scene.dt = isc.dt;
  const commonroad::PlanningProblem pp = sc.problems.at(index);
  sim::SimOptions opt = options;
  opt.prediction = sim::PredictionSource::Model;  // nobody hands a car the future
  sim::TrafficReport report;
  report.seed = isc.seed;
  report.recorded = isc.recorded.size();
  LiveScene live(m.scene, report);
  std::size_t inserted = 0;  // isc.insertions before this one are in SUMO
  auto insert_due = [&](int step, SumoTraffic& t) {
    for (; inserted < isc.insertions.size() && isc.insertions[inserted].step <= step; ++inserted) t.insert(isc.insertions[inserted]);
  };
  // 2. SUMO, presimulated, without the vehicles it put where the ego starts; the ego's run
  //    on the vehicles SUMO has at its first step.
  SumoTraffic traffic(isc);
  if (!isc.insertions.empty()) {  // the vehicles of the first step, placed where they were
    insert_due(pp.initial.step, traffic);
    traffic.step();
  }
  const auto ego_box = sim::footprint_corners(pp.initial.x, pp.initial.y, pp.initial.theta, opt.config.vehicle.length, opt.config.vehicle.width);
  for (const SumoVehicle& v : traffic.vehicles())
    if (sim::polygon_distance(ego_box, sim::footprint_corners(v.x, v.y, v.theta, v.length, v.width)) < isc.protection_margin) {
      traffic.remove(v.id);
      report.removed_at_start.push_back(v.id);
    }
  live.observe(traffic.vehicles(), pp.initial.step, {});
  sim::VehicleRun run(m.scene, pp, sim::run_dir(sc, index), opt);
  run.scene_changed();
  std::vector<double> traffic_ms, plan_ms;
  if (run.start()) {
    traffic.add_ego(pose_of(run.state()), run.config().vehicle.length, run.config().vehicle.width);
    // 3. The steps: plan on what is there now, move, let SUMO react, judge where all are.
    for (int step = pp.initial.step; run.prepare(step); ++step) {
      const auto t0 = std::chrono::steady_clock::now();
      if (!run.plan(step)) break;
      run.advance(step);
      const auto t1 = std::chrono::steady_clock::now();
      traffic.move_ego(pose_of(run.state()));
      insert_due(step + 1, traffic);
      const StepEvents events = traffic.step();
      live.observe(traffic.vehicles(), step + 1, events);
      const auto t2 = std::chrono::steady_clock::now();
      run.scene_changed();
      plan_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      traffic_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
      if (!run.judge(step)) break;
    }
  }
  // 4. The result and what SUMO did.
  report.ego_insertions = traffic.ego_insertions();
  report.traffic_ms_median = quantile(traffic_ms, 0.5);
  report.traffic_ms_max = quantile(traffic_ms, 1.0);
  report.plan_ms_median = quantile(plan_ms, 0.5);
  report.plan_ms_max = quantile(plan_ms, 1.0);
  m.ego = run.result();
  m.ego.traffic = report;
  return m;
}

}  // namespace rtplan::sumo
