#pragma once
/// The speed that arrives on time through stretches with lower speed limits: the goal
/// pursuit's arrival law (speed = distance / time) for a road whose limits slow the car on
/// part of the way.

#include <span>

#include "rtplan/traffic_rules.hpp"

namespace rtplan {

/// The cruise speed [m/s] that covers `distance` [m] from arc length `s0` [m] in `time`
/// [s], driving min(v, limit - margin) on each stretch where a limit of the band at offset
/// `d` [m] holds and v elsewhere, braking down to a lower limit ahead at `decel` [m/s^2]
/// (> 0) before it. distance / time exactly when no limit on the way is below that; +inf
/// when the limits alone take `time` or longer (no speed is on time); 0 for distance <= 0.
/// Speeding up after a stretch is not counted.
double arrival_speed(std::span<const SpeedLimit> limits, double s0, double d, double distance, double time,
                     double margin, double decel);

}  // namespace rtplan
