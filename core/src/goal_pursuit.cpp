#include "rtplan/goal_pursuit.hpp"

#include <cmath>

namespace rtplan {
namespace {

double clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }
double max(double a, double b) { return a > b ? a : b; }
double min(double a, double b) { return a < b ? a : b; }

/// A goal whose speed interval ends below stop_speed asks the car to stand in it.
bool is_stop_goal(const GoalRegion& g, const PursuitConfig& c) { return g.v_hi < c.stop_speed; }

/// How far a car at `v` [m/s] rolls until it stands in a stop goal [m]: braking at
/// stop_decel, or, the window closing sooner, harder, to stand by stop_time_fraction of the
/// time left (braked for at stop_decel, a car that entered late stood one step too late).
double stopping_distance(const GoalRegion& g, const PursuitConfig& c, double v) {
  const double t_stop = c.stop_time_fraction * g.t_hi;
  if (g.has_time && t_stop > 0.0 && v > c.stop_decel * t_stop) return 0.5 * v * t_stop;
  return v * v / (2.0 * c.stop_decel);
}

/// The middle of what is left of the goal's time window, from now [s]: a window that
/// opened long ago has its middle ahead, not behind the car.
double window_middle(const GoalRegion& g) { return 0.5 * (max(g.t_lo, 0.0) + g.t_hi); }

/// Where along the path the car steers to: the goal's middle, and the stretch around the
/// aim point it may arrive in at the window's middle [m].
struct Aim {
  double first = 0.0, last = 0.0;  ///< the goal's stretch along the path [m]
  double middle = 0.0;  ///< middle of the goal's slices [m]
  double s = 0.0;       ///< aim point [m]
  double lo = 0.0, hi = 0.0;  ///< arrival stretch around it [m]
};

Aim aim_of(const GoalRegion& g, const PursuitConfig& c, const PursuitContext& x, double cruise) {
  const double n = static_cast<double>(g.slices.size());
  double first = g.s0 - 0.5 * g.ds, last = g.s0 + (n - 0.5) * g.ds;
  // Where the goal's heading can be met on the path: aim there, not at a middle the car
  // passes with the wrong heading (a lanelet goal whose interval holds at its start).
  if (x.heading_stretch) {
    first = max(first, x.heading_s_lo - 0.5 * g.ds);
    last = min(last, x.heading_s_hi + 0.5 * g.ds);
  }
  const double s_ego = x.s;
  Aim a;
  a.first = first;
  a.last = last;
  a.middle = 0.5 * (first + last);
  // A car inside the goal aims at the middle of its part ahead (a goal that reaches back
  // to the path's start has no known middle; a long goal lanelet the car is on is reached
  // where the car is, not at a middle far ahead).
  const double from = max(first, min(s_ego, last));
  a.s = 0.5 * (from + last);
  const double half = 0.5 * c.arrival_band * (last - from);
  const double t_mid = window_middle(g);
  if (is_stop_goal(g, c)) {
    // A stop goal is braked for to stand at its middle; a car inside it stands where its
    // braking takes it (an aim ahead of that would keep it rolling to get there).
    if (s_ego > first) a.s = clamp(s_ego + stopping_distance(g, c, x.v), from, last);
  } else if (g.has_time && s_ego > first && t_mid > 0.0) {
    // Inside it with a time window ahead: where the cruise takes the car by the window's
    // middle, if that is still inside (a long goal lanelet asks for no hurry).
    a.s = clamp(s_ego + cruise * t_mid, min(a.s, from + half), max(a.s, last - half));
  }
  a.lo = a.s - half;
  a.hi = a.s + half;
  return a;
}

/// The goal's speed interval shrunk by speed_margin on each side (the tracking of a
/// speed asked for at an edge overshoots it); its middle if that leaves nothing [m/s].
void inner_speeds(const GoalRegion& g, const PursuitConfig& c, double& lo, double& hi) {
  const double m = min(c.speed_margin, 0.25 * (g.v_hi - g.v_lo));
  lo = g.v_lo + m;
  hi = g.v_hi - m;
}

/// The speed that covers `distance` [m] in `time` [s] where the limits on the way slow the
/// car on part of it (distance / time where none does) [m/s].
double on_time(const PursuitContext& x, double distance, double time) {
  return arrival_speed(x.road, x.s, x.road_d, distance, time);
}

/// The speed asked for with the car at `s_ego` and the goal at `a` [m/s].
double goal_speed(const GoalRegion& g, const PursuitConfig& c, const PursuitContext& x, double cruise, const Aim& a) {
  double v = cruise;
  // On time: a speed that puts the car in the arrival stretch at the window's middle.
  // Re-evaluated every cycle, so this is a feedback law: late means faster, early slower.
  const double t_mid = window_middle(g);
  const bool open = !g.has_time || (g.t_lo <= c.timing_horizon && g.t_hi >= 0.0);
  const bool in_stretch = x.s >= a.first && x.s <= a.last;
  if (g.has_time && t_mid > c.timing_horizon) {
    v = clamp(cruise, on_time(x, a.lo - x.s, t_mid), on_time(x, a.hi - x.s, t_mid));
  } else if (g.has_time && open && x.s < a.first) {
    // Late, the window still open: the goal's start by the middle of what is left of the
    // window is what is left to aim at (the middle of the goal would divide by almost
    // nothing). The speed the car has where that is on time: the cruise would rush it
    // through a short goal and past the goal's heading.
    v = max(min(cruise, x.v), on_time(x, a.first - x.s, max(t_mid, c.timing_horizon)));
  }
  const double remaining = a.middle - x.s;
  if (is_stop_goal(g, c)) {
    // Braked for, to stand at the middle: a speed asked for only once near the goal comes
    // too late to stop in it, and one that approaches the interval's top from above
    // reaches it only asymptotically, cycle after cycle.
    v = min(v, max(g.v_lo, std::sqrt(2.0 * c.stop_decel * max(0.0, remaining))));
  } else if (remaining < max(c.approach_distance, c.approach_time * x.v) || (open && in_stretch)) {
    // Near the goal, or in its stretch with the window open: every condition at one step.
    double lo = 0.0, hi = 0.0;
    inner_speeds(g, c, lo, hi);
    v = max(lo, min(v, min(hi, x.v_cap)));
  }
  return clamp(v, 0.0, x.v_cap);
}

}  // namespace

double goal_cruise_speed(const GoalRegion& g, const PursuitConfig& c, double cruise, double v_max) {
  if (is_stop_goal(g, c) || g.v_hi > v_max) return cruise;
  return clamp(0.5 * (g.v_lo + g.v_hi), c.min_cruise, v_max);
}

Pursuit pursue(const GoalRegion& g, const PursuitConfig& c, const PursuitContext& x) {
  const double cruise = goal_cruise_speed(g, c, x.cruise, x.v_max);
  Pursuit p{cruise, x.lateral_target, {}};
  if (g.slices.empty()) return p;
  // 1. Where to: the goal's middle (or the middle of its part ahead).
  const Aim a = aim_of(g, c, x, cruise);
  // 2. The speed: on time for the window, inside the speed interval near the goal.
  p.desired_speed = goal_speed(g, c, x, cruise, a);
  // 3. Near a goal beside the path, aim at the offset of the slice at its middle.
  // (The middle of an even number of slices is on the border of two: the second of them.)
  const GoalSlice& mid = g.slices[nearest_slices((a.middle - g.s0) / g.ds, g.slices.size()).hi];
  const double d_limit = c.lateral_fraction * x.projection_width;
  if (a.middle - x.s < c.lateral_distance) p.lateral_target = clamp(0.5 * (mid.d_lo + mid.d_hi), -d_limit, d_limit);
  // 4. Arrive at the aim point inside the window once the window is within the horizon.
  if (g.has_time && g.t_hi >= x.dt && g.t_lo <= x.horizon && a.s <= x.path_length && a.s >= 0.0) {
    double lo = 0.0, hi = 0.0;
    inner_speeds(g, c, lo, hi);
    p.target = LongitudinalTarget{a.s, max(0.0, g.t_lo), g.t_hi, min(x.v_max, max(lo, min(p.desired_speed, hi)))};
  }
  return p;
}

}  // namespace rtplan
