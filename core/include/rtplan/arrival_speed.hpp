#pragma once
/// The speed that arrives on time through stretches the car drives slower: the goal
/// pursuit's arrival law (speed = distance / time) for a road whose speed limits and curves
/// slow the car on part of the way.

#include <span>

namespace rtplan {

struct SpeedLimit;  // rtplan/traffic_rules.hpp (which includes goal_pursuit.hpp, which includes this)

/// What slows the car on the way.
struct ArrivalRoad {
  /// The posted limits (sorted by s_lo, as TrafficRules has them), driven at v - `margin`
  /// in the band the car is in.
  std::span<const SpeedLimit> limits{};
  /// The curves: stretches (sorted, not overlapping, across the whole width) whose speed
  /// is what their curvature allows.
  std::span<const SpeedLimit> curves{};
  double margin = 0.0;  ///< [m/s]
  double decel = 1.5;   ///< a slower stretch ahead is braked for at this [m/s^2], > 0
};

/// The cruise speed [m/s] that covers `distance` [m] from arc length `s0` [m] in `time`
/// [s], driving min(v, what slows it) on each stretch of `road` (limits in the band at
/// offset `d` [m]) and v elsewhere, braking down to each slower stretch ahead before it.
/// distance / time exactly when nothing on the way is below that; +inf when the slow
/// stretches alone take `time` or longer (no speed is on time); 0 for distance <= 0.
/// Speeding up after a stretch is not counted.
double arrival_speed(const ArrivalRoad& road, double s0, double d, double distance, double time);

}  // namespace rtplan
