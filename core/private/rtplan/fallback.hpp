#pragma once
/// The braking fallback: constant deceleration to a standstill while the lateral offset
/// settles at its current value. Tried from the comfortable deceleration up to the
/// vehicle's limit; the first one that passes the checks is used. The lateral motion is a
/// quintic in arc length, d(s) (Werling's low-speed mode), over the distance covered in
/// the horizon or in settle_time at the current speed, whichever is shorter: it ends
/// before the car stops, so the heading stays defined down to a standstill.
#include <cstddef>

#include "rtplan/arc_length_lateral.hpp"
#include "rtplan/frenet.hpp"
#include "rtplan/longitudinal_profiles.hpp"
#include "rtplan/reference_path.hpp"

namespace rtplan {

/// Deceleration of level l of `levels`, from comfort to max (both positive) [m/s^2].
double fallback_decel(double comfort, double max, std::size_t level, std::size_t levels);

/// Writes the braking profile with deceleration `decel` [m/s^2] into profile slot p.
void build_braking_profile(const FrenetState& start, double decel, const ReferencePath& path,
                           double dt, std::size_t p, LongitudinalProfiles& lon);

/// The settling d(s) along longitudinal profile p: back to rest at the start offset over
/// the distance driven in the horizon or in settle_time [s], whichever is shorter; below
/// half a metre the start state is continued (heading and curvature held).
void build_settling_lateral(const FrenetState& start, const LongitudinalProfiles& lon, std::size_t p,
                            double settle_time, double d_target, ArcLengthLateral& lat);

}  // namespace rtplan
