// The goal pursuit of a cycle: what `plan` drives with when the input has a goal region
// (rtplan/goal_pursuit.hpp), from the planner's reference path and configuration.
#include <cmath>

#include "rtplan/capacity.hpp"
#include "rtplan/planner.hpp"
#include "rtplan/portable_math.hpp"

namespace rtplan {
namespace {

/// Cells the curves are looked at in, from the car to the goal's far end (at least
/// kCurveCellLength each): bounded work per cycle.
constexpr std::size_t kCurveCells = 96;
/// The shortest cell [m]: the reference's samples are 0.5 m apart (reference.ds).
constexpr double kCurveCellLength = 2.0;
/// Neighbouring cells whose speeds are within this factor of each other are one stretch
/// (at the lower speed); a stretch per cell would fill the stretches on the first curve.
constexpr double kCurveMerge = 1.2;
/// Most curve stretches a cycle counts (the arrival law's work grows with them).
constexpr std::size_t kMaxCurveStretches = 16;

}  // namespace

std::size_t Planner::curve_stretches(double s_end, std::span<SpeedLimit> out) const {
  const double length = s_end - start_.s;
  if (!(length > 0.0) || out.empty()) return 0;
  const double a = std::fmin(config_.vehicle.a_lat_max, config_.vehicle.friction_max);
  const double ds = std::fmax(kCurveCellLength, length / static_cast<double>(kCurveCells));
  std::size_t n = 0;
  bool open = false;
  for (std::size_t i = 0; i < kCurveCells; ++i) {
    const double s = start_.s + static_cast<double>(i) * ds;
    if (s >= s_end) break;
    // The sharpest of the cell's ends and middle (kappa_r is piecewise linear).
    double k = 0.0;
    for (const double at : {s, s + 0.5 * ds, s + ds}) k = std::fmax(k, std::fabs(path_.eval(at).kappa));
    const double v = k > 0.0 ? std::sqrt(a / k) : kInfinity;
    if (v >= config_.sampling.v_max) {
      open = false;
      continue;
    }
    if (open && v <= kCurveMerge * out[n - 1].v && out[n - 1].v <= kCurveMerge * v) {
      out[n - 1].s_hi = s + ds;
      out[n - 1].v = std::fmin(out[n - 1].v, v);
      continue;
    }
    if (n == out.size()) break;
    out[n++] = {s, s + ds, v};
    open = true;
  }
  return n;
}

void Planner::heading_stretch(const GoalRegion& g, PursuitContext& x) const {
  if (!g.has_heading || g.slices.empty() || g.heading.hi - g.heading.lo >= 2.0 * pm::kPi) return;
  const double mid = 0.5 * (g.heading.lo + g.heading.hi);
  const double cx = pm::cos(mid), cy = pm::sin(mid), cos_half = pm::cos(0.5 * (g.heading.hi - g.heading.lo));
  for (std::size_t k = 0; k < g.slices.size(); ++k) {
    const double s = g.s0 + static_cast<double>(k) * g.ds;
    if (s < 0.0 || s > path_.length()) continue;
    const RefPoint r = path_.eval_frame(s);
    if (r.cos_theta * cx + r.sin_theta * cy < cos_half) continue;
    if (!x.heading_stretch) x.heading_s_lo = s;
    x.heading_stretch = true;
    x.heading_s_hi = s;
  }
}

double Planner::limit_margin(const PlannerInput& input) const {
  const double margin = config_.rules.speed_margin;
  const GoalRegion& g = input.goal;
  if (g.slices.empty() || !(g.v_lo > 0.0)) return margin;
  const std::size_t mid = g.slices.size() / 2;
  const double limit = limit_at(input.rules, g.s0 + static_cast<double>(mid) * g.ds,
                                0.5 * (g.slices[mid].d_lo + g.slices[mid].d_hi));
  // No limit there, a goal above it (its message names the rule), or room below the margin.
  if (limit < g.v_lo || limit - margin >= g.v_lo) return margin;
  return 0.5 * (limit - g.v_lo);
}

Pursuit Planner::steer(const PlannerInput& input) const {
  RulesConfig rules = config_.rules;
  rules.speed_margin = limit_margin(input);
  Pursuit p = steer_to_goal(input, rules.speed_margin);
  // The rules bound what any goal asks for (a goal that needs one broken is not met): the
  // limits of the band the car is in and of the one it is steered to (a lower limit in the
  // lane it changes into is met before it gets there). A limit bounds the car's own speed,
  // pursuit asks for a path speed: the limit in force, where it bounds, becomes the path
  // speed that drives at it at the car's offset (where it is steered to it is not yet); the
  // braking for a limit ahead or a line is a path speed already.
  RulesContext r{start_.s, input.ego.v, footprint_.half_length, config_.pursuit.stop_decel, lines_passed_, start_.d};
  for (const double d : {start_.d, p.lateral_target}) {
    r.d = d;
    const double bound = rules_speed(input.rules, rules, r, p.desired_speed);
    const double here = limit_at(input.rules, start_.s, d);
    const bool in_force = here >= 0.0 && bound >= here - rules.speed_margin;
    if (bound < p.desired_speed)
      p.desired_speed = in_force ? std::fmin(p.desired_speed, path_speed(bound)) : bound;
  }
  if (p.target) {
    const double limit = limit_at(input.rules, p.target->s, p.lateral_target);
    if (limit >= 0.0) p.target->v = std::fmin(p.target->v, std::fmax(0.0, limit - rules.speed_margin));
  }
  return p;
}

Pursuit Planner::steer_to_goal(const PlannerInput& input, double limit_margin) const {
  const double v_des = input.desired_speed.value_or(config_.cost.desired_speed);
  if (!config_.pursuit.enabled) return {v_des, input.lateral_target, input.target};
  PursuitContext x{.s = start_.s,
                   .v = input.ego.v,
                   .cruise = v_des,
                   .lateral_target = input.lateral_target,
                   .v_cap = config_.sampling.v_max,
                   .v_max = limits_.v_max,
                   .horizon = config_.horizon.dt * static_cast<double>(config_.horizon.steps),
                   .dt = config_.horizon.dt,
                   .path_length = path_.length(),
                   .projection_width = path_.projection_width()};
  heading_stretch(input.goal, x);
  x.road.limits = input.rules.speed_limits;
  SpeedLimit curves[kMaxCurveStretches];
  const GoalRegion& g = input.goal;
  if (!g.slices.empty())
    x.road.curves = std::span<const SpeedLimit>(
        curves, curve_stretches(std::fmin(path_.length(), g.s0 + (static_cast<double>(g.slices.size()) - 0.5) * g.ds), curves));
  x.road_d = start_.d;
  x.road.margin = limit_margin;
  x.road.decel = config_.rules.limit_decel;
  Pursuit p = pursue(input.goal, config_.pursuit, x);
  if (input.target) p.target = input.target;  // the caller's own arrival target wins
  else if (!room_for_target()) p.target.reset();  // a grid that leaves no room keeps J_goal only
  return p;
}

bool Planner::room_for_target() const {
  const SamplingConfig& s = config_.sampling;
  const std::size_t lat = std::size_t{s.t_count} * s.d_count;
  return std::size_t{s.t_count} * s.v_count + kMaxTargetProfiles <= kMaxLonProfiles &&
         (std::size_t{s.v_count} + kMaxTargetProfiles) * lat <= kMaxCandidates;
}

}  // namespace rtplan
