#include "rtplan/fallback.hpp"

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
                            double settle_time, double d_target, ArcLengthLateral& lat) {
  const std::size_t n = lon.points;
  double span = lon.s[p][n - 1] - lon.s[p][0];
  const double settle_distance = settle_time * (start.s_dot > 0.0 ? start.s_dot : 0.0);
  if (settle_distance < span) span = settle_distance;
  if (span > 0.5) {
    lat.build(start, lon, p, start.d, span, d_target);
  } else {
    lat.hold(start, lon, p, d_target);
  }
}

}  // namespace rtplan
