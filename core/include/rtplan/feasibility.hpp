#pragma once
/// Kinematic feasibility of a candidate (the paper's constraints) over the whole horizon.
/// Step 0 is the measured state and is not judged; the rates are judged between steps.
#include <cstddef>
#include <cstdint>

#include "rtplan/capacity.hpp"
#include "rtplan/planner_config.hpp"
#include "rtplan/reject_reason.hpp"

namespace rtplan {

/// Cartesian kinematics of one candidate, structure of arrays over its points. The
/// heading is the reference heading plus the angle of (q, dp).
struct CandidateKinematics {
  double v[kMaxPoints] = {};      ///< speed [m/s]
  double a[kMaxPoints] = {};      ///< tangential acceleration [m/s^2]
  double kappa[kMaxPoints] = {};  ///< curvature [1/m]
  double q[kMaxPoints] = {};      ///< 1 - kappa_r d [-]
  double dp[kMaxPoints] = {};     ///< d' = dd/ds [-]
};

/// The limits, derived once from the vehicle parameters in `init`.
struct FeasibilityLimits {
  double a_min = 0.0;          ///< [m/s^2]
  double a_max = 0.0;          ///< [m/s^2]
  double power_limit = 0.0;    ///< a_max * v_switch: above v_switch, a * v <= this [m^2/s^3]
  double v_switch = 0.0;       ///< [m/s]
  double v_max = 0.0;          ///< [m/s]
  double kappa_max = 0.0;      ///< tan(delta_max) / wheelbase [1/m]
  double a_lat_max = 0.0;      ///< |kappa| v^2 <= this [m/s^2]
  double friction_max = 0.0;   ///< sqrt(a^2 + (kappa v^2)^2) <= this: the friction circle [m/s^2]
  double friction_sq = 0.0;    ///< friction_max^2 [m^2/s^4]
  double kappa_step_max = 0.0; ///< kappa_dot_max * dt: largest curvature change per step [1/m]
  double yaw_step_gain = 0.0;  ///< kappa_max * dt: heading change per step is <= this * v [rad s/m]
  double q_min = 0.0;          ///< smallest 1 - kappa_r d accepted [-]

  /// Limits of `vehicle` on a grid of step dt [s].
  static FeasibilityLimits from(const VehicleParams& vehicle, double dt);
};

/// Result of a feasibility check: the first violated constraint and its step.
struct Feasibility {
  RejectReason reason = RejectReason::None;  ///< None when feasible
  std::uint8_t step = 0;                     ///< step of the first violation
};

/// Checks points 1..n-1 of `k`, whose reference heading grows by dtheta_r[i] from point
/// i-1 to i [rad]; returns the first violation in time, and at that step the first in the
/// order OutsidePath, Velocity, Acceleration, Curvature, CurvatureRate, YawRate.
Feasibility check_feasibility(const CandidateKinematics& k, const double* dtheta_r, std::size_t n,
                              const FeasibilityLimits& lim);

}  // namespace rtplan
