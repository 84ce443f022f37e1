#pragma once
/// Exact state transforms between the Cartesian and the curvilinear (Frenet) frame of
/// Werling et al. 2010, using kappa_r and kappa_r'. No small-angle approximation; the
/// Frenet-to-Cartesian direction is trigonometry-free (heading as a unit vector).
#include <cmath>

#include "rtplan/plan_status.hpp"
#include "rtplan/reference_path.hpp"

namespace rtplan {

/// State in the curvilinear frame.
struct FrenetState {
  double s = 0.0;       ///< arc length [m]
  double s_dot = 0.0;   ///< [m/s]
  double s_ddot = 0.0;  ///< [m/s^2]
  double d = 0.0;       ///< lateral offset, positive left [m]
  double d_dot = 0.0;   ///< [m/s]
  double d_ddot = 0.0;  ///< [m/s^2]
  double d_prime = 0.0;   ///< d' = dd/ds = q tan(theta - theta_r), defined at any speed [-]
  double d_pprime = 0.0;  ///< d'' = d(d')/ds [1/m]
};

/// Cartesian vehicle state (the planner's reference point, see docs/architecture.md).
struct CartesianState {
  double x = 0.0;      ///< [m]
  double y = 0.0;      ///< [m]
  double theta = 0.0;  ///< heading [rad]
  double v = 0.0;      ///< speed [m/s], >= 0
  double a = 0.0;      ///< tangential acceleration [m/s^2]
  double kappa = 0.0;  ///< path curvature [1/m]
};

/// Cartesian kinematics of a Frenet point, the per-point kernel of the planner. The
/// heading relative to the path is the angle of the vector (q, d').
struct FrenetKinematics {
  double q = 1.0;      ///< 1 - kappa_r d [-]; the transform needs q > 0
  double dp = 0.0;     ///< d' = dd/ds [-]
  double v = 0.0;      ///< speed [m/s]
  double a = 0.0;      ///< tangential acceleration [m/s^2]
  double kappa = 0.0;  ///< curvature [1/m]
};

/// The exact Frenet -> Cartesian kinematics at one point from the arc-length derivatives
/// d' and d'', defined at any s_dot >= 0 (Werling's low-speed mode: a car at rest keeps
/// its heading). With h = sqrt(q^2 + d'^2): v = s_dot h,
/// kappa = (kappa_r + (q d'' + g d') / h^2) / h with g = kappa_r' d + kappa_r d',
/// a = dv/dt = s_ddot h + s_dot^2 (d' d'' - g q) / h.
inline FrenetKinematics frenet_kinematics_s(const RefPoint& r, double s_dot, double s_ddot, double d, double dp,
                                            double dpp) {
  FrenetKinematics k;
  k.q = 1.0 - r.kappa * d;
  k.dp = dp;
  const double g = r.dkappa * d + r.kappa * dp;
  const double h = std::sqrt(k.q * k.q + dp * dp);
  const double ih = 1.0 / h;
  k.v = s_dot * h;
  k.kappa = (r.kappa + (k.q * dpp + g * dp) * ih * ih) * ih;
  k.a = s_ddot * h + s_dot * s_dot * (dp * dpp - g * k.q) * ih;
  return k;
}

/// The same from the time derivatives, given 1/s_dot (s_dot > 0): d' = d_dot / s_dot,
/// d'' = (d_ddot - d' s_ddot) / s_dot^2.
inline FrenetKinematics frenet_kinematics(const RefPoint& r, double s_dot, double s_ddot,
                                          double inv_s_dot, double d, double d_dot,
                                          double d_ddot) {
  const double dp = d_dot * inv_s_dot;
  const double dpp = (d_ddot - dp * s_ddot) * inv_s_dot * inv_s_dot;
  return frenet_kinematics_s(r, s_dot, s_ddot, d, dp, dpp);
}

/// Cartesian heading theta_r + atan2(d', q), wrapped to (-pi, pi] [rad].
double frenet_heading(const RefPoint& r, const FrenetKinematics& k);

/// Smallest s_dot used as divisor: below it lateral motion counts as infeasible [m/s].
inline constexpr double kMinSDot = 1e-3;

/// Frenet -> Cartesian at the path point `r` (evaluated at f.s).
CartesianState to_cartesian(const RefPoint& r, const FrenetState& f);

/// Cartesian -> Frenet for a state whose projection is `p`. OutsideProjectionDomain when
/// the heading is 90 deg or more off the path tangent (the frame is singular there).
PlanStatus to_frenet(const Projection& p, const CartesianState& c, FrenetState& out);

}  // namespace rtplan
