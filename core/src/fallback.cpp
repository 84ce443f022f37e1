#include "rtplan/fallback.hpp"

#include "rtplan/cost.hpp"
#include "rtplan/polynomial.hpp"

namespace rtplan {

double fallback_decel(double comfort, double max, std::size_t level, std::size_t levels) {
  if (levels <= 1) return comfort;
  return comfort + (max - comfort) * static_cast<double>(level) / static_cast<double>(levels - 1);
}

void build_braking_profile(const FrenetState& start, double decel, const ReferencePath& path,
                           double dt, std::size_t p, LongitudinalProfiles& lon) {
  const double v0 = start.s_dot > 0.0 ? start.s_dot : 0.0;
  const double t_stop = v0 / decel;
  for (std::size_t i = 0; i < lon.points; ++i) {
    const double t = static_cast<double>(i) * dt;
    if (t < t_stop) {
      lon.s[p][i] = start.s + v0 * t - 0.5 * decel * t * t;
      lon.s_dot[p][i] = v0 - decel * t;
      lon.s_ddot[p][i] = -decel;
    } else {
      lon.s[p][i] = start.s + 0.5 * v0 * t_stop;
      lon.s_dot[p][i] = 0.0;
      lon.s_ddot[p][i] = 0.0;
    }
  }
  lon.s_ddot[p][0] = start.s_ddot;  // step 0 is the measured state
  lon.jerk_cost[p] = 0.0;
  lon.sample_path(p, path);
}

void build_settling_lateral(const FrenetState& start, const LongitudinalProfiles& lon, std::size_t p,
                            double settle_time, std::size_t q, LateralProfiles& lat) {
  const std::size_t n = lon.points;
  lat.points = n;
  const double s0 = lon.s[p][0];
  const double sd = start.s_dot;
  // The start state in the s domain: d' = d_dot / s_dot, d'' = (d_ddot - d' s_ddot) / s_dot^2.
  const double dp0 = sd > kMinSDot ? start.d_dot / sd : 0.0;
  const double dpp0 = sd > kMinSDot ? (start.d_ddot - dp0 * start.s_ddot) / (sd * sd) : 0.0;
  double span = lon.s[p][n - 1] - s0;
  const double settle_distance = settle_time * (sd > 0.0 ? sd : 0.0);
  if (settle_distance < span) span = settle_distance;
  const bool moving = span > 0.5;  // below half a metre the offset simply stays
  const QuinticPolynomial poly = QuinticPolynomial::to_rest(start.d, dp0, dpp0, start.d, moving ? span : 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!moving) {
      lat.d[q][i] = start.d;
      lat.d_dot[q][i] = lat.d_ddot[q][i] = 0.0;
      continue;
    }
    const Motion1d m = poly.at(lon.s[p][i] - s0);  // m.v = d', m.a = d''
    const double v = lon.s_dot[p][i];
    lat.d[q][i] = m.p;
    lat.d_dot[q][i] = m.v * v;
    lat.d_ddot[q][i] = m.a * v * v + m.v * lon.s_ddot[p][i];
  }
  lat.d_dot[q][0] = start.d_dot;  // step 0 is the measured state
  lat.d_ddot[q][0] = start.d_ddot;
  lat.jerk_cost[q] = 0.0;
  double e[kMaxPoints];
  for (std::size_t i = 0; i < n; ++i) e[i] = lat.d[q][i] - lat.d_target;
  lat.ref_cost[q] = sum_squares(e, n);
}

}  // namespace rtplan
