#pragma once
/// The optional goal region of a planning cycle: where, when, how fast and in which
/// heading the ego should be (a CommonRoad goal state), in the reference path's frame.
/// With it every candidate gets J_goal, the squared miss of the goal at its best step
/// in the time window, 0 for a candidate that meets every condition at one step.
#include <cstddef>
#include <span>

namespace rtplan {

/// The lateral extent of the goal's position at one arc length [m].
struct GoalSlice {
  double d_lo = 0.0;  ///< rightmost offset inside the goal [m]
  double d_hi = 0.0;  ///< leftmost offset inside the goal [m]
};

/// An interval of headings [rad]: theta_lo <= theta <= theta_hi modulo 2 pi.
struct HeadingInterval {
  double lo = 0.0;  ///< [rad]
  double hi = 0.0;  ///< [rad], lo <= hi <= lo + 2 pi
};

/// The goal as the planner checks it. Position: slice k covers arc length s0 + k ds (to
/// within ds / 2) and the offsets [d_lo, d_hi]; give the slices already shrunk by the
/// margin the caller wants kept from the goal's edge. Inactive without slices.
struct GoalRegion {
  std::span<const GoalSlice> slices{};  ///< at most kMaxGoalSlices; empty: no goal region
  double s0 = 0.0;      ///< arc length of slice 0 [m]
  double ds = 1.0;      ///< slice spacing [m], > 0
  bool has_time = true;  ///< whether the goal has a time window; without, any step counts
  double t_lo = 0.0;    ///< earliest time in the goal, from now [s] (when has_time)
  double t_hi = 0.0;    ///< latest time in the goal, from now [s] (when has_time)
  double v_lo = 0.0;    ///< lowest speed in the goal [m/s]
  double v_hi = 1e9;    ///< highest speed in the goal [m/s]
  bool has_heading = false;  ///< whether `heading` applies
  HeadingInterval heading{};  ///< headings in the goal (when has_heading)
};

/// Positions within this many slice spacings of the border between two slices are on the
/// border, in both [-]: an arc length that lands there (a stop target at a goal's slice
/// border) is on one side or the other by rounding alone, and a map 5 km away had changed
/// which slice's offsets the goal cost used.
inline constexpr double kSliceBorder = 1e-6;

/// The slices nearest slice position u = (s - s0) / ds among n slices: `lo` and `hi` equal
/// but on a border, where they are its two sides (beyond either end: the end slice).
struct SliceIndex {
  std::size_t lo = 0, hi = 0;
};
inline SliceIndex nearest_slices(double u, std::size_t n) {
  const double last = static_cast<double>(n - 1);
  if (!(u > 0.0)) return {0, 0};
  if (u >= last) return {n - 1, n - 1};
  const std::size_t k = static_cast<std::size_t>(u + 0.5);
  const double past = u + 0.5 - static_cast<double>(k);  // in [0, 1): how far past border k - 1/2
  if (k > 0 && past < kSliceBorder) return {k - 1, k};
  if (k + 1 < n && past > 1.0 - kSliceBorder) return {k, k + 1};
  return {k, k};
}

}  // namespace rtplan
