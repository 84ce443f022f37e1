#pragma once
/// J_goal: how far a candidate misses the cycle's GoalRegion at its best step.
#include <cstddef>

#include "rtplan/goal_region.hpp"

namespace rtplan {

/// A GoalRegion prepared for one cycle: the window as step indices and the heading
/// interval as a unit vector and a cosine, so that no point needs trigonometry.
struct PreparedGoal {
  bool active = false;            ///< a region whose window meets the horizon
  /// A region whose time window opens beyond the horizon: goal_miss gives J_hold (the
  /// lateral miss at the last step in the goal's stretch) and nothing is a miss.
  bool hold = false;
  std::size_t step_lo = 0;        ///< first step inside the window
  std::size_t step_hi = 0;        ///< last step inside the window
  GoalRegion region{};            ///< the region as given
  double heading_cx = 1.0;        ///< unit vector of the heading interval's middle
  double heading_cy = 0.0;
  double heading_cos_half = -1.0;  ///< cosine of its half width (-1: every heading)
  double heading_chord_half = 2.0;  ///< 2 sin(half width / 2), the chord of the half width
  double heading_length = 0.0;    ///< a heading miss counts as this lever arm [m]
  double speed_time = 0.0;        ///< a speed miss counts as this time [s]
  double v_lo = 0.0;              ///< lowest speed a plan is judged to meet the goal at [m/s]
  double v_hi = 0.0;              ///< highest such speed [m/s]
  /// The car is in the region's stretch and inside its slice now, and standing meets the
  /// region's speed (mark_inside): a plan that leaves it sideways pays J_stay.
  bool inside = false;
};

/// What is wrong with `g` (not finite, unordered, beyond capacity), or nullptr if nothing.
const char* goal_error(const GoalRegion& g);

/// Prepares `g` for a horizon of `points` steps of `dt`; heading misses count with the
/// lever arm `heading_length` [m], speed misses over `speed_time` [s]. The heading interval
/// counts shrunk by `heading_margin` at each end (at most a quarter of its width) [rad], the
/// speed interval by `speed_margin` (likewise; not below a lower end of 0) [m/s].
PreparedGoal prepare_goal(const GoalRegion& g, std::size_t points, double dt, double heading_length,
                          double speed_time, double heading_margin = 0.0, double speed_margin = 0.0);

/// Squared miss [m^2] of the Frenet path (s_i, d_i) with speed v_i at its best step of the
/// window: position outside the slices, speed outside [v_lo, v_hi] times speed_time and
/// heading outside the interval times heading_length; 0 when one step meets all. The
/// heading is the reference's (ref_cos_i, ref_sin_i) turned by the Frenet direction
/// (q_i, dp_i) = (1 - kappa_r d, d'). Holding (PreparedGoal::hold), J_hold: the offset
/// outside the slices at the last step, squared, if that step lies in the goal's stretch
/// (half a spacing beyond either end counts), else 0.
/// Sets `goal.inside` for a car at (s, d) [m] now: in the goal's stretch, inside its
/// slice, and the goal's speed interval admits standing.
void mark_inside(PreparedGoal& goal, double s, double d);

/// J_stay: whether `goal.inside` and the Frenet path (s_i, d_i) ends, at the last step of
/// the window within the horizon (the last step while holding), in the goal's stretch but
/// beside its slice. A car already in a goal lane that only has to be there when
/// the window opens stays in it: a queue it would pass fills the lane it has to come back
/// to, and waiting in it costs nothing the goal asks for.
bool goal_left(const double* s, const double* d, const PreparedGoal& goal);

double goal_miss(const double* s, const double* d, const double* v, const double* ref_cos, const double* ref_sin,
                 const double* q, const double* dp, const PreparedGoal& goal);

}  // namespace rtplan
