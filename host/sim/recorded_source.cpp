#include "sim/recorded_source.hpp"

#include <stdexcept>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "config/config_loader.hpp"
#include "rtplan/nearest_obstacles.hpp"

namespace rtplan::sim {
namespace {

/// A double as an exact C++ literal (hex float; NaN as __builtin_nan).
std::string lit(double v) {
  if (std::isnan(v)) return "__builtin_nan(\"\")";
  if (std::isinf(v)) return v > 0 ? "__builtin_inf()" : "-__builtin_inf()";
  char b[40];
  std::snprintf(b, sizeof b, "%a", v);
  return b;
}

std::string points(const std::string& name, const std::vector<Point2>& pts) {
  if (pts.empty()) return "const Point2* const " + name + " = nullptr;\n";
  std::string s = "const Point2 " + name + "[] = {\n";
  for (const Point2& p : pts) s += "    {" + lit(p.x) + ", " + lit(p.y) + "},\n";
  return s + "};\n";
}

std::string obstacle(const rtplan::Obstacle& o, const std::string& pred) {
  std::string s = "    {" + std::to_string(o.id) + ", " + std::to_string(static_cast<int>(o.shape.type)) + ", " +
                  lit(o.shape.length) + ", " + lit(o.shape.width) + ", " + lit(o.shape.radius) + ", " +
                  std::to_string(o.shape.vertices.size()) + ", {";
  for (std::size_t i = 0; i < o.shape.vertices.size(); ++i)
    s += lit(o.shape.vertices[i].x) + ", " + lit(o.shape.vertices[i].y) + ", ";
  s += "}, " + std::to_string(o.prediction.size()) + ", " + (o.prediction.empty() ? "nullptr" : pred) + ", {" +
       lit(o.current.x) + ", " + lit(o.current.y) + ", " + lit(o.current.theta) + "}, " + lit(o.speed) + ", " +
       std::to_string(o.first_step) + ", " + std::to_string(o.last_step) + "},\n";
  return s;
}

/// The max_obstacles obstacles nearest to the ego (their order kept): the core's policy.
std::vector<rtplan::Obstacle> nearest(const SimResult::RecordedInput& c, std::size_t max_obstacles) {
  NearestObstacles near({c.input.ego.x, c.input.ego.y}, max_obstacles);
  for (std::size_t i = 0; i < c.obstacles.size(); ++i) {
    const rtplan::Obstacle& o = c.obstacles[i];
    const Pose p = o.prediction.empty() ? o.current : o.prediction[0];
    near.offer(i, {p.x, p.y});
  }
  std::vector<rtplan::Obstacle> out;
  for (const std::size_t i : near.kept()) out.push_back(c.obstacles[i]);
  return out;
}

/// What the embedded profile cannot hold is refused rather than written cut (the target
/// would plan differently).
void check_capacity(const SimResult& r, const RecordCapacity& cap) {
  for (std::size_t k = 0; k < r.recorded.size(); ++k) {
    const SimResult::RecordedInput& in = r.recorded[k];
    if (in.limits.size() > cap.speed_limits || in.lines.size() > cap.stop_lines || in.goal_slices.size() > cap.goal_slices)
      throw std::runtime_error("recorded cycle " + std::to_string(k) + " has " + std::to_string(in.limits.size()) +
                               " speed limits, " + std::to_string(in.lines.size()) + " stop lines and " +
                               std::to_string(in.goal_slices.size()) + " goal slices, more than the embedded profile holds (" +
                               std::to_string(cap.speed_limits) + ", " + std::to_string(cap.stop_lines) + ", " +
                               std::to_string(cap.goal_slices) + "); record fewer cycles");
  }
}

/// `const double name[] = {a, b, ...};` of the given values (already literals).
std::string array(const std::string& name, const std::vector<std::string>& values) {
  std::string s = "const double " + name + "[] = {";
  for (const std::string& x : values) s += x + ", ";
  return s + "};\n";
}

/// Cycle k's data arrays into `s` (its obstacles, their predictions, its rules and goal
/// slices, named k<tag>...), and its RecordedCycle initializer as the result.
std::string cycle_source(const SimResult::RecordedInput& in, std::size_t k, std::size_t max_obstacles, std::string& s) {
  const std::vector<rtplan::Obstacle> obs = nearest(in, max_obstacles);
  std::string tag = "kc";  // appended, not "c" + ...: GCC 12 warns (-Wrestrict) on that falsely
  tag += std::to_string(k);
  std::string list = "const RecordedObstacle " + tag + "[] = {\n";
  for (std::size_t j = 0; j < obs.size(); ++j) {
    const std::string pred = tag + "p" + std::to_string(j);
    std::vector<std::string> poses;
    for (const Pose& p : obs[j].prediction) poses.push_back(lit(p.x) + ", " + lit(p.y) + ", " + lit(p.theta));
    if (!poses.empty()) s += array(pred, poses);
    list += obstacle(obs[j], pred);
  }
  s += obs.empty() ? "" : list + "};\n";
  // The rules: s_lo, s_hi, v, d_lo, d_hi per limit; s, t_lo, t_hi per stop line; d_lo, d_hi
  // per goal slice.
  std::vector<std::string> limits, lines, slices;
  for (const SpeedLimit& l : in.limits)
    limits.push_back(lit(l.s_lo) + ", " + lit(l.s_hi) + ", " + lit(l.v) + ", " + lit(l.d_lo) + ", " + lit(l.d_hi));
  for (const StopLine& l : in.lines) lines.push_back(lit(l.s) + ", " + lit(l.t_lo) + ", " + lit(l.t_hi));
  for (const GoalSlice& g : in.goal_slices) slices.push_back(lit(g.d_lo) + ", " + lit(g.d_hi));
  const auto named = [&](const std::vector<std::string>& v, const std::string& suffix) {
    if (!v.empty()) s += array(tag + suffix, v);
    return std::to_string(v.size()) + ", " + (v.empty() ? std::string("nullptr") : tag + suffix);
  };
  const std::string rules = named(limits, "l") + ", " + named(lines, "s");
  const GoalRegion& g = in.input.goal;
  const auto bit = [](bool b) { return std::string(b ? "1.0" : "0.0"); };
  const std::string goal = in.goal_in_horizon ? "true, {" + lit(g.s0) + ", " + lit(g.ds) + ", " + bit(g.has_time) + ", " + lit(g.t_lo) +
                                                    ", " + lit(g.t_hi) + ", " + lit(g.v_lo) + ", " + lit(g.v_hi) + ", " +
                                                    bit(g.has_heading) + ", " + lit(g.heading.lo) + ", " + lit(g.heading.hi) +
                                                    "}, " + named(slices, "g")
                                              : "false, {}, 0, nullptr";
  const EgoState& e = in.input.ego;
  const LongitudinalTarget t = in.input.target.value_or(LongitudinalTarget{});
  const auto flag = [](bool b) { return std::string(b ? "true" : "false"); };
  return "    {{" + lit(e.x) + ", " + lit(e.y) + ", " + lit(e.theta) + ", " + lit(e.v) + ", " + lit(e.a) + ", " + lit(e.kappa) +
         "}, " + flag(in.input.desired_speed.has_value()) + ", " + lit(in.input.desired_speed.value_or(0.0)) + ", " +
         lit(in.input.lateral_target) + ", " + flag(in.input.target.has_value()) + ", {" + lit(t.s) + ", " + lit(t.t_lo) +
         ", " + lit(t.t_hi) + ", " + lit(t.v) + "}, " + std::to_string(obs.size()) + ", " + (obs.empty() ? "nullptr" : tag) +
         ", " + rules + ", " + goal + "},\n";
}

}  // namespace

std::string recorded_scene_source(const SimResult& r, const std::string& function, RecordCapacity cap, int from_step) {
  check_capacity(r, cap);
  const std::string which = from_step > 0 ? std::to_string(r.recorded.size()) + " cycles from step " + std::to_string(from_step)
                                          : "first " + std::to_string(r.recorded.size()) + " cycles";
  std::string s = "// Generated by `rtplan sim --record-inputs`: " + r.scenario + ", planning problem " +
                  std::to_string(r.planning_problem) + ", " + which + ". Do not edit.\nnamespace rtplan::embedded {\nnamespace " + function + "_data {\nnamespace {\n\n";
  PlannerConfig c = r.config;
  s += "void configure(PlannerConfig& c) {\n";
  for (const host::ConfigField& f : host::config_fields(c))
    s += "  c." + f.key + " = " + (f.real ? lit(*f.real) : f.flag ? (*f.flag ? "true" : "false") : std::to_string(*f.count) + "u") + ";\n";
  s += "}\n\n" + points("kPath", r.reference) + points("kLeft", r.left) + points("kRight", r.right);
  std::string cycles = "const RecordedCycle kCycles[] = {\n";
  for (std::size_t k = 0; k < r.recorded.size(); ++k) cycles += cycle_source(r.recorded[k], k, cap.obstacles, s);
  s += "\n" + cycles + "};\n\n}  // namespace\n}  // namespace " + function + "_data\n\n";
  s += "const RecordedScene& " + function + "() {\n  using namespace " + function + "_data;\n  static const RecordedScene scene{\"" +
       r.scenario + "\", configure, kPath, " + std::to_string(r.reference.size()) + ", kLeft, " + std::to_string(r.left.size()) +
       ", kRight, " + std::to_string(r.right.size()) + ",\n      kCycles, " + std::to_string(r.recorded.size()) +
       "};\n  return scene;\n}\n\n"
       "}  // namespace rtplan::embedded\n";
  return s;
}

}  // namespace rtplan::sim
