#pragma once
/// The braking fallback: constant deceleration to a standstill while the lateral offset
/// settles at its current value. Tried from the comfortable deceleration up to the
/// vehicle's limit; the first one that passes the checks is used.
#include <cstddef>

#include "rtplan/frenet.hpp"
#include "rtplan/lateral_profiles.hpp"
#include "rtplan/longitudinal_profiles.hpp"
#include "rtplan/reference_path.hpp"

namespace rtplan {

/// Deceleration of level l of `levels`, from comfort to max (both positive) [m/s^2].
double fallback_decel(double comfort, double max, std::size_t level, std::size_t levels);

/// Writes the braking profile with deceleration `decel` [m/s^2] into profile slot p.
void build_braking_profile(const FrenetState& start, double decel, const ReferencePath& path,
                           double dt, std::size_t p, LongitudinalProfiles& lon);

}  // namespace rtplan
