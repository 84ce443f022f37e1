#include "rtplan/cost_bound.hpp"

#include <cmath>

#include "rtplan/dispatch.hpp"
#include "rtplan/power_abs.hpp"
#include "rtplan/vector_count.hpp"

namespace rtplan {

namespace {

/// The bound's speed error at one point: >= 0, <= |v_i - v_des| (see speed_cost_bound).
/// `lo` = v_des + slack and `hi` = v_des - slack: the slack is taken off both sides.
[[gnu::always_inline]] inline double speed_error_bound(double s_dot, double kappa_r, double d, double d_dot,
                                                       double lo, double hi) {
  const double spread = s_dot * std::fabs(kappa_r) * std::fabs(d);
  const double below = (s_dot - spread) - lo;                   // v >= s_dot - spread
  const double above = hi - ((s_dot + spread) + std::fabs(d_dot));  // v <= s_dot + spread + |d_dot|
  const double e = below > above ? below : above;
  return e > 0.0 ? e : 0.0;
}

}  // namespace

RTPLAN_KERNEL double speed_cost_bound(const double* s_dot, const double* kappa_r, const double* d, const double* d_dot,
                                      std::size_t n, double v_des, double slack, int p) {
  const double lo = v_des + slack, hi = v_des - slack;
  if (p != 2) {  // rare: a general integer power
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += power_abs(speed_error_bound(s_dot[i], kappa_r[i], d[i], d_dot[i], lo, hi), p);
    return sum;
  }
  // Four interleaved partial sums in a fixed order: one vector register, the same bits on
  // every target.
  double sum[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4)
    for (std::size_t l = 0; l < 4; ++l) {
      const double e = speed_error_bound(s_dot[i + l], kappa_r[i + l], d[i + l], d_dot[i + l], lo, hi);
      sum[l] += e * e;
    }
  if (i < n && vector_count(n) >= i + 4) {
    // The last points as one whole vector where the profiles' arrays have room (the
    // entries beyond n are read and dropped).
    for (std::size_t l = 0; l < 4; ++l) {
      const double e = speed_error_bound(s_dot[i + l], kappa_r[i + l], d[i + l], d_dot[i + l], lo, hi);
      sum[l] += i + l < n ? e * e : 0.0;
    }
    i = n;
  }
  for (std::size_t l = 0; i < n; ++i, ++l) {
    const double e = speed_error_bound(s_dot[i], kappa_r[i], d[i], d_dot[i], lo, hi);
    sum[l] += e * e;
  }
  return (sum[0] + sum[1]) + (sum[2] + sum[3]);
}

double pair_speed_bound(const LongitudinalProfiles& lon, std::size_t p, const LateralProfiles& lat, std::size_t q,
                        const CostBoundContext& ctx) {
  return speed_cost_bound(lon.s_dot[p], lon.ref_kappa[p], lat.d[q], lat.d_dot[q], lon.points, ctx.v_des,
                          ctx.speed_slack, ctx.exponent);
}

double envelope_speed_bound(const LongitudinalProfiles& lon, std::size_t p, const LateralProfiles& lat,
                            const CostBoundContext& ctx) {
  return speed_cost_bound(lon.s_dot[p], lon.ref_kappa[p], lat.d_abs_max, lat.d_dot_abs_max, lon.points, ctx.v_des,
                          ctx.speed_slack, ctx.exponent);
}

double cost_lower_bound(const LongitudinalProfiles& lon, std::size_t p, const LateralProfiles& lat, std::size_t q,
                        double speed_bound, const CostConfig& w) {
  const double fixed = w.w_ref * lat.ref_cost[q] + w.w_lon_jerk * lon.jerk_cost[p] + w.w_lat_jerk * lat.jerk_cost[q] +
                       w.w_target * lon.target_cost[p];
  return (fixed + w.w_vel * speed_bound) * (1.0 - kCostBoundShrink);
}

double cost_lower_bound(const LongitudinalProfiles& lon, std::size_t p, const CostConfig& w) {
  return (w.w_lon_jerk * lon.jerk_cost[p] + w.w_target * lon.target_cost[p]) * (1.0 - kCostBoundShrink);
}

}  // namespace rtplan
