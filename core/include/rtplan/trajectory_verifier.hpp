#pragma once
/// Online verification of an external trajectory (a primary planner's) with rtplan's own
/// checks, for a supervisor on the safety island: freestanding, no heap. The checks run in
/// this order, and the first failure is reported with its point index: well-formed (size,
/// finite, time from 0 and increasing), fresh, starts at the ego state, kinematically
/// feasible (the planner's limits), collision-free (predicted obstacles), on the road,
/// within the traffic rules of the cycle (posted limits, closed stop lines), moving as its
/// speeds say (no jumps).
#include <cstdint>

#include "rtplan/trajectory.hpp"

namespace rtplan {

/// The check an external trajectory failed (None: it passed all).
enum class VerifyCheck : std::uint8_t {
  None = 0,
  Shape,          ///< fewer than 2 or more than kMaxPoints points
  NotFinite,      ///< a field is NaN or infinite
  Time,           ///< t[0] is not 0 (within tolerance) or t does not increase
  Stale,          ///< older than VerifyTolerances::max_age
  Start,          ///< point 0 is too far from the ego state (position, heading or speed)
  Velocity,       ///< v < 0 or v > v_max
  Acceleration,   ///< a < a_min, a > a_max, or a v above the power limit
  Curvature,      ///< |kappa| > tan(delta_max) / L, or |kappa| v^2 > a_lat_max
  CurvatureRate,  ///< |kappa_i - kappa_i-1| > kappa_dot_max (t_i - t_i-1)
  YawRate,        ///< |theta_i - theta_i-1| > kappa_max v (t_i - t_i-1)
  Collision,      ///< the ego footprint meets a predicted obstacle at t_i
  OffRoad,        ///< a footprint corner leaves the road
  /// The distance between points i-1 and i differs from what their speeds drive in the
  /// time between (trapezoidal) by more than VerifyTolerances::motion: a jump.
  Motion,
  /// sqrt(a^2 + (kappa v^2)^2) > friction_max at a point, or the step from point i-1 to i
  /// needs more (step_acceleration) than friction_max (1 + VerifyTolerances::friction).
  Friction,
  /// Above the cycle's posted limit at a point (PlannerInput::rules), beyond what a start
  /// above it may keep while coming down at RulesConfig::limit_decel.
  SpeedLimit,
  /// The front passes a stop line while it is closed, or the last point cannot stop before
  /// one closed then (lines the start cannot stop before are waived, as in plan()).
  StopLine,
  Count
};

/// Stable name of a check, e.g. "CurvatureRate".
const char* to_string(VerifyCheck c);

/// Tolerances of the verification.
struct VerifyTolerances {
  double position = 1.0;   ///< |point 0 - ego position| [m]
  double heading = 0.3;    ///< |theta_0 - ego theta| [rad]
  double speed = 1.5;      ///< |v_0 - ego v| [m/s]
  double time_start = 0.05;  ///< |t_0| [s]
  double max_age = 0.3;    ///< age of the trajectory when checked [s]
  double margin = 1e-3;    ///< relative slack on the kinematic limits (float32 on the wire) [-]
  /// |distance between consecutive points - mean speed x time between| [m], plus `margin`
  /// of that distance: smooth motion sampled at 0.1 s errs by millimetres.
  double motion = 0.05;
  /// Relative slack on the friction circle for the step between two states (a smooth motion
  /// sampled at 0.1 s measures a little above its points' own accelerations) [-].
  double friction = 0.05;
};

/// How much farther or shorter than their speeds drive in the time between (trapezoidal)
/// states `a` and `b` lie apart, beyond tol.motion plus tol.margin of that travel [m]; > 0
/// is a jump (VerifyCheck::Motion). The simulation judges its steps with it too.
double motion_excess(const TrajectoryPoint& a, const TrajectoryPoint& b, const VerifyTolerances& tol = {});

/// The acceleration the step from `a` to `b` needs, as a judge measures it between two
/// states: the speed change over the time between and the mean speed times the heading's
/// rate, combined, sqrt(a_lon^2 + a_lat^2) [m/s^2] (0 when b is not later than a). The
/// simulation judges its steps with it too.
double step_acceleration(const TrajectoryPoint& a, const TrajectoryPoint& b);

/// Verdict: the first failed check, the point index and (Collision) the obstacle index.
struct VerifyResult {
  VerifyCheck failed = VerifyCheck::None;
  std::int32_t index = -1;     ///< point of the failure, -1 for whole-trajectory checks
  std::int32_t obstacle = -1;  ///< obstacle index for Collision
  [[nodiscard]] bool ok() const { return failed == VerifyCheck::None; }
};

}  // namespace rtplan
