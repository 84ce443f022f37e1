#include "rtplan/goal_cost.hpp"

#include <cmath>

#include "rtplan/capacity.hpp"
#include "rtplan/portable_math.hpp"

namespace rtplan {
namespace {

double excess(double x, double lo, double hi) { return x < lo ? lo - x : (x > hi ? x - hi : 0.0); }

}  // namespace

const char* goal_error(const GoalRegion& g) {
  if (g.slices.empty()) return nullptr;  // no goal region
  if (g.slices.size() > kMaxGoalSlices) return "goal.slices exceeds kMaxGoalSlices";
  if (!std::isfinite(g.s0) || !std::isfinite(g.ds) || g.ds <= 0.0) return "goal.s0/ds is not finite or ds <= 0";
  if (g.has_time && (!std::isfinite(g.t_lo) || !std::isfinite(g.t_hi) || g.t_hi < g.t_lo))
    return "goal.t_lo/t_hi is not a finite window";
  if (std::isnan(g.v_lo) || std::isnan(g.v_hi) || g.v_hi < g.v_lo) return "goal.v_lo/v_hi is not an interval";
  if (g.has_heading && (!std::isfinite(g.heading.lo) || !std::isfinite(g.heading.hi) || g.heading.hi < g.heading.lo))
    return "goal.heading is not a finite interval";
  for (const GoalSlice& sl : g.slices)
    if (!std::isfinite(sl.d_lo) || !std::isfinite(sl.d_hi) || sl.d_hi < sl.d_lo) return "goal.slices: d_lo/d_hi is not an interval";
  return nullptr;
}

PreparedGoal prepare_goal(const GoalRegion& g, std::size_t points, double dt, double heading_length,
                          double speed_time, double heading_margin, double speed_margin) {
  PreparedGoal p;
  if (g.slices.empty() || points == 0) return p;
  const double horizon = dt * static_cast<double>(points - 1);
  // Without a time window every step of the horizon counts.
  const double t_lo = g.has_time ? g.t_lo : 0.0, t_hi = g.has_time ? g.t_hi : horizon;
  if (t_hi < 0.0) return p;
  p.region = g;
  if (t_lo > horizon) {  // J_hold only, at the last step
    p.step_lo = p.step_hi = points - 1;
    p.hold = true;
    return p;
  }
  p.step_lo = t_lo <= 0.0 ? 0 : static_cast<std::size_t>(std::ceil(t_lo / dt - 1e-9));
  p.step_hi = std::fmin(t_hi, horizon) >= horizon ? points - 1 : static_cast<std::size_t>(std::floor(t_hi / dt + 1e-9));
  if (p.step_lo > p.step_hi) return p;
  if (g.has_heading && g.heading.hi - g.heading.lo < 2.0 * pm::kPi) {
    const double mid = 0.5 * (g.heading.lo + g.heading.hi);
    p.heading_cx = pm::cos(mid);
    p.heading_cy = pm::sin(mid);
    // A heading at the interval's very edge is met by the plan and missed by the drive
    // (the tracking turns a little more or less): aim inside it.
    const double width = g.heading.hi - g.heading.lo;
    p.heading_cos_half = pm::cos(0.5 * width - std::fmin(heading_margin, 0.25 * width));
    p.heading_chord_half = std::sqrt(2.0 - 2.0 * p.heading_cos_half);
  }
  p.heading_length = heading_length;
  p.speed_time = speed_time;
  // A speed at the interval's edge is met by the plan and missed by the drive (the next
  // cycle's plan starts a little off it): judged inside it, as the pursuit aims (a car can
  // stand at a lower end of 0 exactly).
  const double m = std::fmin(speed_margin, 0.25 * (g.v_hi - g.v_lo));
  p.v_lo = g.v_lo > 0.0 ? g.v_lo + m : g.v_lo;
  p.v_hi = g.v_hi - m;
  p.active = true;
  return p;
}

namespace {

/// The offset [m] of d beyond the goal's slices nearest s; -1 outside the goal's stretch
/// (half a spacing beyond either end still counts).
double lateral_excess(double s, double d, const GoalRegion& g) {
  const std::size_t n = g.slices.size();
  const double s_end = g.s0 + static_cast<double>(n - 1) * g.ds;
  if (excess(s, g.s0 - 0.5 * g.ds, s_end + 0.5 * g.ds) > 0.0) return -1.0;
  const SliceIndex k = nearest_slices((s - g.s0) / g.ds, n);
  return std::fmin(excess(d, g.slices[k.hi].d_lo, g.slices[k.hi].d_hi), excess(d, g.slices[k.lo].d_lo, g.slices[k.lo].d_hi));
}

}  // namespace

void mark_inside(PreparedGoal& goal, double s, double d) {
  goal.inside = (goal.active || goal.hold) && goal.region.v_lo <= 0.0 && lateral_excess(s, d, goal.region) == 0.0;
}

bool goal_left(const double* s, const double* d, const PreparedGoal& goal) {
  return goal.inside && lateral_excess(s[goal.step_hi], d[goal.step_hi], goal.region) > 0.0;
}

double goal_miss(const double* s, const double* d, const double* v, const double* ref_cos, const double* ref_sin,
                 const double* q, const double* dp, const PreparedGoal& goal) {
  if (!goal.active && !goal.hold) return 0.0;
  const GoalRegion& g = goal.region;
  const std::size_t n = g.slices.size();
  const double s_end = g.s0 + static_cast<double>(n - 1) * g.ds;
  if (goal.hold) {
    const double md = std::fmax(0.0, lateral_excess(s[goal.step_hi], d[goal.step_hi], g));
    return md * md;
  }
  double best = kInfinity;
  for (std::size_t i = goal.step_lo; i <= goal.step_hi; ++i) {
    // Position: the slice nearest s_i (half a spacing beyond either end still counts; on
    // the border of two, the nearer of them).
    const SliceIndex k = nearest_slices((s[i] - g.s0) / g.ds, n);
    const double ms = excess(s[i], g.s0 - 0.5 * g.ds, s_end + 0.5 * g.ds);
    double md = excess(d[i], g.slices[k.hi].d_lo, g.slices[k.hi].d_hi);
    if (k.lo != k.hi) md = std::fmin(md, excess(d[i], g.slices[k.lo].d_lo, g.slices[k.lo].d_hi));
    const double mv = excess(v[i], goal.v_lo, goal.v_hi) * goal.speed_time;
    // Heading: the chord between unit vectors, 2 sin(angle / 2), beyond the half width's
    // chord; about the angle past the interval's edge, without an arc cosine per point.
    double mh = 0.0;
    if (goal.heading_cos_half > -1.0) {
      const double hx = ref_cos[i] * q[i] - ref_sin[i] * dp[i], hy = ref_sin[i] * q[i] + ref_cos[i] * dp[i];
      const double norm = std::sqrt(hx * hx + hy * hy);
      const double c = norm > 0.0 ? (hx * goal.heading_cx + hy * goal.heading_cy) / norm : -1.0;
      if (c < goal.heading_cos_half) mh = (std::sqrt(2.0 - 2.0 * c) - goal.heading_chord_half) * goal.heading_length;
    }
    const double miss = ms * ms + md * md + mv * mv + mh * mh;
    if (miss < best) best = miss;
    if (best == 0.0) break;
  }
  return best;
}

}  // namespace rtplan
