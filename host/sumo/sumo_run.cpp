#include "sumo/sumo_run.hpp"

#include <algorithm>
#include <limits>
#include <chrono>
#include <map>
#include <string>

#include "sim/polygon_judge.hpp"
#include "sim/quantile.hpp"
#include "sim/vehicle_run.hpp"
#include "sumo/sumo_traffic.hpp"

namespace rtplan::sumo {
namespace {

using commonroad::Obstacle;
using commonroad::Scenario;

/// The first CommonRoad id above every id of the file (lanelets, signs, lights, obstacles,
/// problems): the SUMO vehicles' ids start there.
int first_free_id(const Scenario& sc) {
  int id = 0;
  for (const auto& [k, l] : sc.lanelets)  // (those beyond an obstacle's 32 bits cannot be one's id)
    if (k <= std::numeric_limits<int>::max()) id = std::max(id, static_cast<int>(k));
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

/// The run among SUMO's vehicles: start(), drive(), result().
class SumoLoop {
public:
  SumoLoop(const InteractiveScenario& isc, Scenario& scene, const commonroad::PlanningProblem& pp, std::string dir,
           const sim::SimOptions& opt)
      : isc_(isc), pp_(pp), opt_(opt), report_(report_of(isc)), live_(scene, report_), traffic_(isc),
        run_(scene, pp_, std::move(dir), opt_) {}

  /// The vehicles of the first step (SUMO's presimulated ones, but those it put where the
  /// ego starts; a converted file's inserted where they were) and the ego among them; false:
  /// the run ended at its start.
  bool start() {
    if (!isc_.insertions.empty()) {
      insert_due(pp_.initial.step);
      traffic_.step();
    }
    const auto ego = sim::footprint_corners(pp_.initial.x, pp_.initial.y, pp_.initial.theta, opt_.config.vehicle.length,
                                            opt_.config.vehicle.width);
    for (const SumoVehicle& v : traffic_.vehicles())
      if (sim::polygon_distance(ego, sim::footprint_corners(v.x, v.y, v.theta, v.length, v.width)) < isc_.protection_margin) {
        traffic_.remove(v.id);
        report_.removed_at_start.push_back(v.id);
      }
    live_.observe(traffic_.vehicles(), pp_.initial.step, {});
    run_.scene_changed();
    if (!run_.start()) return false;
    traffic_.add_ego(pose_of(run_.state()), run_.config().vehicle.length, run_.config().vehicle.width);
    return true;
  }

  /// The steps: plan on what is there now, move, let SUMO react, judge where all are.
  void drive() {
    for (int step = pp_.initial.step; run_.prepare(step); ++step) {
      const auto t0 = std::chrono::steady_clock::now();
      if (!run_.plan(step)) break;
      run_.advance(step);
      const auto t1 = std::chrono::steady_clock::now();
      traffic_.move_ego(pose_of(run_.state()));
      insert_due(step + 1);
      const StepEvents events = traffic_.step();
      live_.observe(traffic_.vehicles(), step + 1, events);
      const auto t2 = std::chrono::steady_clock::now();
      run_.scene_changed();
      plan_ms_.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      traffic_ms_.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
      if (!run_.judge(step)) break;
    }
  }

  /// The ego's result with the traffic's report; once.
  sim::SimResult result() {
    report_.ego_insertions = traffic_.ego_insertions();
    report_.traffic_ms_median = sim::quantile(traffic_ms_, 0.5);
    report_.traffic_ms_max = sim::quantile(traffic_ms_, 1.0);
    report_.plan_ms_median = sim::quantile(plan_ms_, 0.5);
    report_.plan_ms_max = sim::quantile(plan_ms_, 1.0);
    sim::SimResult r = run_.result();
    r.traffic = report_;
    return r;
  }

private:
  static sim::TrafficReport report_of(const InteractiveScenario& isc) {
    sim::TrafficReport r;
    r.seed = isc.seed;
    r.recorded = isc.recorded.size();
    return r;
  }
  /// Inserts the vehicles whose first step is `step` or earlier and not yet inserted.
  void insert_due(int step) {
    for (; inserted_ < isc_.insertions.size() && isc_.insertions[inserted_].step <= step; ++inserted_)
      traffic_.insert(isc_.insertions[inserted_]);
  }

  const InteractiveScenario& isc_;
  const commonroad::PlanningProblem pp_;
  const sim::SimOptions& opt_;
  sim::TrafficReport report_;
  LiveScene live_;
  SumoTraffic traffic_;
  sim::VehicleRun run_;
  std::size_t inserted_ = 0;  ///< isc_.insertions before this one are in SUMO
  std::vector<double> traffic_ms_, plan_ms_;
};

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
  // 1. The scene: the map and the static obstacles; the file's dynamic ones are SUMO's now
  //    (but those that stay recorded).
  std::erase_if(m.scene.obstacles, [&](const Obstacle& o) {
    return o.dynamic && std::find(isc.recorded.begin(), isc.recorded.end(), o.id) == isc.recorded.end();
  });
  m.scene.dt = isc.dt;
  sim::SimOptions opt = options;
  opt.prediction = sim::PredictionSource::Model;  // nobody hands a car the future
  SumoLoop loop(isc, m.scene, sc.problems.at(index), sim::run_dir(sc, index), opt);
  // 2. SUMO presimulated, the first step's vehicles; 3. the steps.
  if (loop.start()) loop.drive();
  // 4. The result and what SUMO did.
  m.ego = loop.result();
  return m;
}

}  // namespace rtplan::sumo
