#include "rtplan/feasibility.hpp"

#include <cmath>

#include "rtplan/portable_math.hpp"
#include "rtplan/dispatch.hpp"
#include "rtplan/vector_count.hpp"

namespace rtplan {
namespace {

/// Heading change from point i-1 to i: the reference turns by dtheta_r, and the angle of
/// (q, d') relative to it turns by atan2(cross, dot) of the two (q, d') vectors.
double yaw_step(const CandidateKinematics& k, double dtheta_r, std::size_t i) {
  const double cross = k.q[i - 1] * k.dp[i] - k.dp[i - 1] * k.q[i];
  const double dot = k.q[i - 1] * k.q[i] + k.dp[i - 1] * k.dp[i];
  return dtheta_r + pm::atan2(cross, dot);
}

RejectReason check_point(const CandidateKinematics& k, const double* dtheta_r, std::size_t i,
                         const FeasibilityLimits& lim) {
  const double v = k.v[i];
  const double a = k.a[i];
  if (!(k.q[i] > lim.q_min)) return RejectReason::OutsidePath;
  if (!(v <= lim.v_max)) return RejectReason::Velocity;
  if (!(a >= lim.a_min && a <= lim.a_max && (v <= lim.v_switch || a * v <= lim.power_limit)))
    return RejectReason::Acceleration;
  const double a_lat = k.kappa[i] * v * v;
  if (!(std::fabs(k.kappa[i]) <= lim.kappa_max && std::fabs(a_lat) <= lim.a_lat_max &&
        a * a + a_lat * a_lat <= lim.friction_sq))
    return RejectReason::Curvature;
  if (!(std::fabs(k.kappa[i] - k.kappa[i - 1]) <= lim.kappa_step_max)) return RejectReason::CurvatureRate;
  const double v_step = v > k.v[i - 1] ? v : k.v[i - 1];
  if (!(std::fabs(yaw_step(k, dtheta_r[i], i)) <= lim.yaw_step_gain * v_step)) return RejectReason::YawRate;
  return RejectReason::None;
}

/// Branch-free pass over all points (it vectorises: the flags are stored as doubles, not
/// reduced, the form GCC 12 vectorises on SSE2). flag[i] is 0 where point i surely
/// passes. Conservative: the yaw part uses |dtheta_r| + tan|phi| >= |dtheta_r + phi|, so a
/// flagged point is settled by the exact check.
RTPLAN_KERNEL void flag_points(const CandidateKinematics& k, const double* __restrict dth, std::size_t n,
                 const FeasibilityLimits& lim, double* __restrict flag) {
  const double* __restrict v = k.v;
  const double* __restrict a = k.a;
  const double* __restrict kappa = k.kappa;
  const double* __restrict q = k.q;
  const double* __restrict dp = k.dp;
  for (std::size_t i = 1; i < n; ++i) {
    const double v_step = v[i] > v[i - 1] ? v[i] : v[i - 1];
    const double cross = std::fabs(q[i - 1] * dp[i] - dp[i - 1] * q[i]);
    const double dot = q[i - 1] * q[i] + dp[i - 1] * dp[i];
    const double a_lat = kappa[i] * v[i] * v[i];
    const bool ok = (q[i] > lim.q_min) & (v[i] <= lim.v_max) & (a[i] >= lim.a_min) & (a[i] <= lim.a_max) &
                    ((v[i] <= lim.v_switch) | (a[i] * v[i] <= lim.power_limit)) &
                    (std::fabs(kappa[i]) <= lim.kappa_max) & (std::fabs(a_lat) <= lim.a_lat_max) &
                    (a[i] * a[i] + a_lat * a_lat <= lim.friction_sq) &
                    (std::fabs(kappa[i] - kappa[i - 1]) <= lim.kappa_step_max) & (dot > 0.0) &
                    (std::fabs(dth[i]) * dot + cross <= lim.yaw_step_gain * v_step * dot);
    flag[i] = ok ? 0.0 : 1.0;
  }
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
  l.a_lat_max = vp.a_lat_max;
  l.friction_max = vp.friction_max;
  l.friction_sq = vp.friction_max * vp.friction_max;
  l.kappa_step_max = vp.kappa_dot_max * dt;
  l.yaw_step_gain = l.kappa_max * dt;
  l.q_min = 1e-3;
  return l;
}

Feasibility check_feasibility(const CandidateKinematics& k, const double* dtheta_r, std::size_t n,
                              const FeasibilityLimits& lim) {
  double flag[kMaxPoints + 3];
  flag_points(k, dtheta_r, vector_count(n, 1), lim, flag);  // at most n + 3: the tail is reset below
  flag[0] = 0.0;
  for (std::size_t i = n; i < n + 3; ++i) flag[i] = 0.0;
  // Four flags at a time (a sum of zeros and ones is exact): most blocks pass unflagged.
  for (std::size_t b = 0; b < n; b += 4) {
    if (flag[b] + flag[b + 1] + flag[b + 2] + flag[b + 3] == 0.0) continue;
    for (std::size_t i = b == 0 ? 1 : b; i < b + 4 && i < n; ++i) {
      if (flag[i] == 0.0) continue;
      const RejectReason r = check_point(k, dtheta_r, i, lim);
      if (r != RejectReason::None) return {r, static_cast<std::uint8_t>(i)};
    }
  }
  return {};
}

}  // namespace rtplan
