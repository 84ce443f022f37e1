#include "sim/results.hpp"

#include <limits>
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <type_traits>
#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "sim/agent_results.hpp"
#include "sim/traffic_results.hpp"
#include "sim/replay_run.hpp"
#include "io/output_text.hpp"
#include "viz/replay_html.hpp"
#include "viz/svg_plot.hpp"
#include "viz/view_box.hpp"

namespace rtplan::sim {
namespace {

const char* kColumns[] = {"scenario", "planning_problem", "outcome", "message", "steps", "time_to_goal_s",
                          "min_obstacle_distance_m", "max_abs_lat_accel", "max_abs_jerk", "cycle_time_us_median",
                          "cycle_time_us_max", "deadline_misses", "rule_violations"};

nlohmann::json row(const SimResult& r) {
  auto num = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  nlohmann::json j = {{"scenario", r.scenario},
          {"file", r.file},
          {"inputs", r.inputs},
          {"benchmark_id", r.benchmark_id},
          {"planning_problem", r.planning_problem},
          {"run_dir", r.run_dir},
          {"outcome", outcome_name(r.outcome)},
          {"message", r.message},
          {"steps", r.steps},
          {"time_to_goal_s", num(r.time_to_goal_s)},
          {"min_obstacle_distance_m", num(r.min_obstacle_distance_m)},
          {"max_abs_lat_accel", r.max_abs_lat_accel},
          {"max_abs_jerk", r.max_abs_jerk},
          {"cycle_time_us_median", r.cycle_time_us_median},
          {"cycle_time_us_max", r.cycle_time_us_max},
          {"deadline_misses", r.deadline_misses},
          {"rule_violations", r.rules.total()},
          {"rules", {{"speed_steps", r.rules.speed_steps}, {"start_over", r.rules.start_over},
                     {"red_crossings", r.rules.red_crossings}, {"stop_sign_misses", r.rules.stop_sign_misses}}}};
  if (r.campaign_config) {
    nlohmann::json values = nlohmann::json::object();
    for (const auto& [key, literal] : r.campaign_config->values) values[key] = nlohmann::json::parse(literal);
    j["config"] = {{"id", r.campaign_config->id}, {"values", values}};
  }
  add_agents_json(r, j);
  add_traffic_json(r, j);
  return j;
}

/// A row's "config" object ({"id": ..., "values": {key: literal}}), if it has one.
std::optional<RunConfig> config_from_json(const nlohmann::json& j, const std::string& scenario) {
  if (!j.contains("config") || j["config"].is_null()) return std::nullopt;
  const nlohmann::json& c = j["config"];
  if (!c.is_object() || !c.contains("id") || !c["id"].is_string() || (c.contains("values") && !c["values"].is_object()))
    throw std::runtime_error("a summary row of " + scenario + " whose config is not {\"id\": text, \"values\": {...}}");
  RunConfig rc{c["id"].get<std::string>(), {}};
  if (c.contains("values"))
    for (const auto& [key, value] : c["values"].items()) rc.values.emplace_back(key, value.dump());
  return rc;
}

std::string csv_field(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return host::csv_quoted(v.get<std::string>());
  return v.dump();
}

}  // namespace

std::string summary_json(const std::vector<SimResult>& results) {
  nlohmann::json a = nlohmann::json::array();
  for (const SimResult& r : results) a.push_back(row(r));
  return a.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

namespace {

/// Reads the fields of summary row `index` (of `scenario`): each of the type it has in our
/// rows, its default where the row leaves it out or gives null; another type is an error
/// that names the row and the field.
struct RowReader {
  const nlohmann::json& j;
  std::size_t index;
  std::string scenario;

  [[noreturn]] void wrong(const char* key, const char* kind) const {
    throw std::runtime_error("summary row " + std::to_string(index + 1) + " (" + scenario + "): field '" + key +
                             "' must be " + kind + ", not " + j[key].dump());
  }
  [[nodiscard]] bool absent(const char* key) const { return !j.contains(key) || j[key].is_null(); }
  [[nodiscard]] std::string text(const char* key) const {
    if (absent(key)) return "";
    if (!j[key].is_string()) wrong(key, "a string");
    return j[key].get<std::string>();
  }
  [[nodiscard]] int integer(const char* key) const {
    if (absent(key)) return 0;
    const nlohmann::json& v = j[key];
    if (!v.is_number_integer() || v.get<long long>() < INT_MIN || v.get<long long>() > INT_MAX) wrong(key, "an integer");
    return v.get<int>();
  }
  [[nodiscard]] std::optional<double> number(const char* key) const {
    if (absent(key)) return std::nullopt;
    if (!j[key].is_number()) wrong(key, "a number or null");
    return j[key].get<double>();
  }
};

}  // namespace

std::vector<SimResult> summary_from_json(const std::string& text) {
  const nlohmann::json a = nlohmann::json::parse(text, nullptr, false);
  if (!a.is_array()) throw std::runtime_error("not a JSON array of summary rows");
  std::vector<SimResult> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const nlohmann::json& j = a[i];
    if (!j.is_object() || !j.contains("scenario") || !j["scenario"].is_string() || !j.contains("outcome") ||
        !j["outcome"].is_string())
      throw std::runtime_error("summary row " + std::to_string(i + 1) + ": without a scenario and an outcome");
    SimResult r;
    r.scenario = j["scenario"].get<std::string>();
    const RowReader f{j, i, r.scenario};
    r.benchmark_id = f.text("benchmark_id");
    r.file = f.text("file");
    if (j.contains("inputs") && j["inputs"].is_string()) r.inputs = j["inputs"].get<std::string>();
    r.planning_problem = f.integer("planning_problem");
    r.run_dir = f.text("run_dir");
    const std::string outcome = j["outcome"].get<std::string>();
    const std::optional<RunOutcome> o = parse_outcome(outcome);
    if (!o) throw std::runtime_error("a summary row of " + r.scenario + " with an unknown outcome '" + outcome + "'");
    r.outcome = *o;
    r.message = f.text("message");
    r.steps = f.integer("steps");
    r.time_to_goal_s = f.number("time_to_goal_s");
    r.min_obstacle_distance_m = f.number("min_obstacle_distance_m");
    // The figures every row of ours has; one a row leaves out reads as 0.
    r.max_abs_lat_accel = f.number("max_abs_lat_accel").value_or(0.0);
    r.max_abs_jerk = f.number("max_abs_jerk").value_or(0.0);
    r.cycle_time_us_median = f.number("cycle_time_us_median").value_or(0.0);
    r.cycle_time_us_max = f.number("cycle_time_us_max").value_or(0.0);
    r.deadline_misses = f.integer("deadline_misses");
    if (j.contains("rules") && j["rules"].is_object()) {
      const RowReader g{j["rules"], i, r.scenario};
      r.rules.speed_steps = g.integer("speed_steps");
      r.rules.red_crossings = g.integer("red_crossings");
      r.rules.stop_sign_misses = g.integer("stop_sign_misses");
      r.rules.start_over = j["rules"].value("start_over", false);
    }
    r.campaign_config = config_from_json(j, r.scenario);
    agents_from_json(j, r);
    try {
      traffic_from_json(j, r);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("row " + std::to_string(i) + " (" + r.scenario + "): " + e.what());
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::string summary_csv(const std::vector<SimResult>& results) {
  // A campaign's rows also name their configuration (its id; the values are in summary.json).
  const bool configs = std::any_of(results.begin(), results.end(), [](const SimResult& r) { return r.campaign_config.has_value(); });
  std::string out;
  for (const char* c : kColumns) out += std::string(out.empty() ? "" : ",") + c;
  out += configs ? ",config\n" : "\n";
  for (const SimResult& r : results) {
    const nlohmann::json j = row(r);
    std::string line;
    for (const char* c : kColumns) line += std::string(line.empty() ? "" : ",") + csv_field(j[c]);
    if (configs) line += ',';
    if (r.campaign_config) line += csv_field(r.campaign_config->id);
    out += line + "\n";
  }
  return out;
}

std::string ego_csv(const SimResult& r) {
  std::string out = "t,x,y,theta,v,a\n";
  char line[256];
  for (const EgoSample& e : r.ego) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", e.t, e.x, e.y, e.theta, e.v, e.a);
    out += line;
  }
  return out;
}

std::string trace_csv(const SimResult& r) {
  std::string out = "step,status,s,d,kappa_r,dkappa_r,v_des,d_target,target_s,target_t_lo,target_t_hi,target_v,selected,tau,d_end,v_end,"
                    "cost,cost_ref,cost_vel,cost_prox,cost_target,cost_goal,candidates,feasible";
  for (std::size_t i = 1; i < kRejectReasonCount; ++i) {
    out += ",rejected_";
    out += to_string(static_cast<RejectReason>(i));
  }
  out += ",blocking_obstacle,speed_limit,closed_lines,rules_broken,lines_passed\n";
  char line[512];
  for (const CycleTrace& t : r.trace) {
    std::snprintf(line, sizeof line, "%d,%s,%.3f,%.3f,%.5f,%.5f,%.3f,%.3f,", t.step, to_string(static_cast<PlanStatus>(t.status)), t.s,
                  t.d, t.kappa_r, t.dkappa_r, t.v_des, t.d_target);
    out += line;
    // No arrival target: four empty cells (a CSV reader's missing value), not a number.
    if (t.target)
      std::snprintf(line, sizeof line, "%.3f,%.2f,%.2f,%.3f,", t.target->s, t.target->t_lo, t.target->t_hi, t.target->v);
    else
      std::snprintf(line, sizeof line, ",,,,");
    out += line;
    std::snprintf(line, sizeof line, "%d,%.2f,%.3f,%.3f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%u,%u", t.selected, t.tau, t.d_end, t.v_end,
                  t.cost.total, t.cost.ref, t.cost.vel, t.cost.prox, t.cost.target, t.cost.goal, t.candidates, t.feasible);
    out += line;
    // snprintf per number: string concatenation here trips GCC 12's -Wrestrict false positive.
    for (std::size_t i = 1; i < kRejectReasonCount; ++i) {
      std::snprintf(line, sizeof line, ",%u", t.rejections[i]);
      out += line;
    }
    std::snprintf(line, sizeof line, ",%d,", t.blocking_obstacle);
    out += line;
    if (t.speed_limit) {
      std::snprintf(line, sizeof line, "%.3f", *t.speed_limit);
      out += line;
    }
    std::snprintf(line, sizeof line, ",%d,%d,%d\n", t.closed_lines, t.rules_broken ? 1 : 0, t.lines_passed);
    out += line;
  }
  return out;
}

std::string solution_xml(const SimResult& r, const std::string& benchmark_id, int initial_step, const std::string& version) {
  // The file's own CommonRoad version (2018b or 2020a), as CommonRoad's tools read the id.
  const std::string v = version == "2018b" || version == "2020a" ? version : "2020a";
  std::string o = "<?xml version='1.0' encoding='UTF-8'?>\n<CommonRoadSolution benchmark_id=\"KS2:SM1:" + host::xml_escape(benchmark_id) +
                  ":" + v + "\">\n  <ksTrajectory planningProblem=\"" + std::to_string(r.planning_problem) + "\">\n";
  char buf[512];
  for (std::size_t i = 0; i < r.ego.size(); ++i) {
    const EgoSample& e = r.ego[i];
    // KS state: position, steering angle from the curvature, velocity, orientation, time.
    const double steering = std::atan(e.kappa * 2.578913);
    std::snprintf(buf, sizeof buf,
                  "    <ksState>\n      <x>%.9g</x>\n      <y>%.9g</y>\n      <steeringAngle>%.9g</steeringAngle>\n"
                  "      <velocity>%.9g</velocity>\n      <orientation>%.9g</orientation>\n      <time>%d</time>\n    </ksState>\n",
                  e.x, e.y, steering, e.v, e.theta, initial_step + static_cast<int>(i));
    o += buf;
  }
  return o + "  </ksTrajectory>\n</CommonRoadSolution>\n";
}

void keep_summary_only(SimResult& r) {
  // Swapped with empty ones: the memory goes (clear() would keep the capacity).
  auto release = [](auto& v) { std::remove_reference_t<decltype(v)>().swap(v); };
  release(r.ego);
  release(r.statuses);
  release(r.trace);
  release(r.candidates);
  release(r.candidate_costs);
  release(r.plans);
  release(r.cycle_candidates);
  release(r.cycle_costs);
  release(r.cycle_reasons);
  for (AgentResult& a : r.agents) {  // the table stays, the states and plans go
    release(a.states);
    release(a.plans);
  }
  // The recorded inputs stay whole (--record-inputs writes them with the path they ran on).
  if (r.recorded.empty()) {
    release(r.reference);
    release(r.left);
    release(r.right);
  }
}

std::string snapshot_svg(const SimResult& r, const commonroad::Scenario& sc, int step, const PlannerConfig& cfg) {
  host::SvgPlot plot(sc.name + " (step " + std::to_string(step) + "): outcome " + outcome_name(r.outcome), "x [m]", "y [m]", true);
  for (const auto& [id, l] : sc.lanelets) {
    std::vector<double> x, y;
    for (const Point2& p : l.polygon()) {
      x.push_back(p.x);
      y.push_back(p.y);
    }
    plot.add_polygon(x, y, "#eeeeee", "#bbbbbb");
  }
  std::vector<Point2> path;
  for (const EgoSample& e : r.ego) path.push_back({e.x, e.y});
  const host::ViewBox view = host::scene_view(sc, path);
  for (const commonroad::Obstacle& o : sc.obstacles) {
    const auto st = o.at(step);
    if (!st) continue;
    for (const auto& poly : commonroad::place_shapes(o.shapes, st->x, st->y, st->theta)) {
      if (!view.sees(poly)) continue;
      std::vector<double> x, y;
      for (const Point2& p : poly) {
        x.push_back(p.x);
        y.push_back(p.y);
      }
      plot.add_polygon(x, y, "#6a7fa8", "#203050");
    }
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  for (double c : r.candidate_costs)
    if (std::isfinite(c)) lo = std::min(lo, std::log1p(c)), hi = std::max(hi, std::log1p(c));
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < r.candidates.size(); ++i) {
      const bool feasible = std::isfinite(r.candidate_costs[i]);
      if (feasible != (pass == 1)) continue;
      host::SvgLine l;
      for (const TrajectoryPoint& p : r.candidates[i]) {
        l.x.push_back(p.x);
        l.y.push_back(p.y);
      }
      l.color = feasible ? host::green_to_red(hi > lo ? (std::log1p(r.candidate_costs[i]) - lo) / (hi - lo) : 0.0) : "#b0b0b0";
      plot.add_line(l);
    }
  if (!r.plans.empty()) {
    host::SvgLine best;
    for (const TrajectoryPoint& p : r.plans[0][0]) {
      best.x.push_back(p.x);
      best.y.push_back(p.y);
    }
    best.width = 3.0;
    plot.add_line(best);
  }
  host::SvgLine driven;
  for (const EgoSample& e : r.ego) {
    driven.x.push_back(e.x);
    driven.y.push_back(e.y);
  }
  driven.color = "#d04090";
  driven.dashed = true;
  plot.add_line(driven);
  if (!r.ego.empty()) {
    const EgoSample& e = r.ego[0];
    const double c = std::cos(e.theta), s = std::sin(e.theta), l = cfg.vehicle.length / 2, w = cfg.vehicle.width / 2;
    std::vector<double> x, y;
    for (auto [a, b] : {std::pair{l, w}, std::pair{-l, w}, std::pair{-l, -w}, std::pair{l, -w}}) {
      x.push_back(e.x + c * a - s * b);
      y.push_back(e.y + s * a + c * b);
    }
    plot.add_polygon(x, y, "#f0a030", "#804000");
  }
  plot.add_legend("lanelets", "#bbbbbb", 1);
  plot.add_legend("obstacles", "#6a7fa8", 4);
  plot.add_legend("ego footprint", "#f0a030", 4);
  plot.add_legend("infeasible", "#b0b0b0", 1);
  plot.add_legend("feasible (by cost)", host::green_to_red(0), 1);
  plot.add_legend("optimum", "#000", 3);
  plot.add_legend("driven path", "#d04090", 1);
  return plot.render();
}

void write_run_files(const std::string& dir, const SimResult& r, const commonroad::Scenario& sc, std::size_t index,
                     const PlannerConfig& cfg, bool plots) {
  const std::string base = dir + "/" + (r.run_dir.empty() ? sc.name : r.run_dir) + "/";
  const int step = index < sc.problems.size() ? sc.problems[index].initial.step : 0;
  host::write_file_atomic(base + "ego.csv", ego_csv(r));
  host::write_file_atomic(base + "trace.csv", trace_csv(r));
  host::write_file_atomic(base + "solution.xml", solution_xml(r, sc.benchmark_id, step, sc.version));
  if (plots) host::write_file_atomic(base + "snapshot.svg", snapshot_svg(r, sc, step, cfg));
  if (r.throughput) {
    host::write_file_atomic(base + "agents.csv", agents_csv(r));
    host::write_file_atomic(base + "agent_states.csv", agent_states_csv(r));
  }
  if (plots) host::write_file_atomic(base + "replay.html", host::replay_html(replay_run(r, sc, step, cfg), sc));
  if (!r.cycle_record.empty()) host::write_file_atomic(base + "cycles.bin", r.cycle_record);
}

}  // namespace rtplan::sim
