#pragma once
/// The steered stop: a braking manoeuvre drivable by construction, the fallback's last
/// level when no sampled braking profile is. The car's own kinematics are integrated step
/// by step from the measured state: the curvature follows a path-tracking law (back to a
/// held lateral offset, heading along the path) but changes by at most kappa_dot_max dt a
/// step, stays within the steering limit and within what the friction circle leaves at the
/// speed; the deceleration takes what the friction circle leaves beside the lateral
/// acceleration, up to the level's. So every step, as a judge measures it between two
/// states (speed change and heading change over dt), lies inside the limits.
#include <cstddef>

#include "rtplan/collision_checker.hpp"
#include "rtplan/feasibility.hpp"
#include "rtplan/frenet.hpp"
#include "rtplan/reference_path.hpp"
#include "rtplan/trajectory.hpp"

namespace rtplan {

/// What the steered stop is asked for.
struct SteeredStopSpec {
  double decel = 0.0;        ///< the deceleration wanted [m/s^2], > 0
  double hold_d = 0.0;       ///< the lateral offset it steers back to [m]
  double settle_time = 0.0;  ///< the tracking law's settling time at the current speed [s]
  double min_preview = 0.0;  ///< shortest preview distance of the tracking law [m]
  double dt = 0.0;           ///< step [s]
  std::size_t points = 0;    ///< states, the measured one included [-]
  double s_start = 0.0;      ///< the start's arc length on the path (its projection) [m]
};

/// Writes the steered stop from `ego` into `out` (kinematic states) and `g` (the geometry
/// the collision and road checks take); d_abs[i] = |d| at step i [m], for the road's
/// look-ups.
void build_steered_stop(const CartesianState& ego, const ReferencePath& path, const FeasibilityLimits& lim,
                        const SteeredStopSpec& spec, Trajectory& out, CandidateGeometry& g, double* d_abs);

}  // namespace rtplan
