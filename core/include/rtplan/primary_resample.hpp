#pragma once
/// A primary planner's trajectory onto the supervisor's check grid. Real primaries send
/// their own length and spacing (Autoware: 100 to 200 points, spaced by distance); the
/// verification checks the planner's grid t_k = k dt, k = 0..steps, from the moment of the
/// check: the received points are interpolated there (linear in position, speed,
/// acceleration and curvature; heading along the shorter arc). Only what cannot be checked is
/// rejected, with the check and the received point's index.
#include <cstddef>
#include <span>

#include "rtplan/trajectory.hpp"
#include "rtplan/trajectory_verifier.hpp"

namespace rtplan {

/// The state at time `t` [s] on the segment from `a` to `b` (a.t <= t <= b.t, a.t < b.t):
/// linear in position, speed, acceleration, curvature, s and d; heading along the shorter
/// arc. The interpolation of the resampling, for hosts that build primaries too.
TrajectoryPoint interpolate(const TrajectoryPoint& a, const TrajectoryPoint& b, double t);

/// Resamples `points` (times from the primary's stamp [s]) from `age` [s] on at `dt` [s]
/// for at most `steps` steps into `out`, with times from 0. Rejected: fewer than 2 points or
/// more than kMaxPrimaryPoints (Shape), a field not finite (NotFinite, its index), times not
/// increasing (Time, its index), a first point later than `age` + `time_start` [s] (Time,
/// index 0: it starts in the future), and less than one step left after `age` (Shape: nothing
/// to check). A primary shorter than the grid gives a shorter `out` (its own end).
VerifyResult resample_primary(std::span<const TrajectoryPoint> points, double age, double dt, std::size_t steps,
                              double time_start, Trajectory& out);

}  // namespace rtplan
