#include "rtplan/feasibility.hpp"

#include <cmath>

#include "rtplan/portable_math.hpp"

namespace rtplan {
namespace {

/// |angle between unit vectors (ax, ay) and (bx, by)| <= limit, exactly, without
/// trigonometry in the common cases: tan(phi) <= limit implies phi <= limit and
/// sin(phi) > limit implies phi > limit; only the thin band between needs atan2.
bool heading_change_within(double ax, double ay, double bx, double by, double limit) {
  if (limit >= pm::kPi) return true;
  const double c = std::fabs(ax * by - ay * bx);
  const double dot = ax * bx + ay * by;
  if (dot > 0.0 && c <= limit * dot) return true;
  if (c > limit && limit < pm::kHalfPi) return false;
  return pm::atan2(c, dot) <= limit;
}

RejectReason check_point(const CandidateKinematics& k, std::size_t i, const FeasibilityLimits& lim) {
  const double v = k.v[i];
  const double a = k.a[i];
  if (!(k.q[i] > lim.q_min)) return RejectReason::OutsidePath;
  if (!(v <= lim.v_max)) return RejectReason::Velocity;
  if (!(a >= lim.a_min && a <= lim.a_max && (v <= lim.v_switch || a * v <= lim.power_limit)))
    return RejectReason::Acceleration;
  if (!(std::fabs(k.kappa[i]) <= lim.kappa_max)) return RejectReason::Curvature;
  if (!(std::fabs(k.kappa[i] - k.kappa[i - 1]) <= lim.kappa_step_max)) return RejectReason::CurvatureRate;
  const double v_step = v > k.v[i - 1] ? v : k.v[i - 1];
  if (!heading_change_within(k.ux[i - 1], k.uy[i - 1], k.ux[i], k.uy[i], lim.yaw_step_gain * v_step))
    return RejectReason::YawRate;
  return RejectReason::None;
}

}  // namespace

FeasibilityLimits FeasibilityLimits::from(const VehicleParams& vp, double dt) {
  FeasibilityLimits l;
  l.a_min = vp.a_min;
  l.a_max = vp.a_max;
  l.v_switch = vp.v_switch;
  l.power_limit = vp.a_max * vp.v_switch;
  l.v_max = vp.v_max;
  // tan via the portable sin/cos, so that host and target agree to the bit.
  l.kappa_max = pm::sin(vp.max_steering_angle) / pm::cos(vp.max_steering_angle) / vp.wheelbase;
  l.kappa_step_max = vp.kappa_dot_max * dt;
  l.yaw_step_gain = l.kappa_max * dt;
  l.q_min = 1e-3;
  return l;
}

Feasibility check_feasibility(const CandidateKinematics& k, std::size_t n, const FeasibilityLimits& lim) {
  for (std::size_t i = 1; i < n; ++i) {
    const RejectReason r = check_point(k, i, lim);
    if (r != RejectReason::None) return {r, static_cast<std::uint8_t>(i)};
  }
  return {};
}

}  // namespace rtplan
