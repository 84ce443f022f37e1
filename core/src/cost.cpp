#include "rtplan/cost.hpp"

#include <cmath>

#include "rtplan/capacity.hpp"

namespace rtplan {

double trapezoid(const double* f, std::size_t n, double dt) {
  if (n < 2) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += f[i];
  return dt * (sum - 0.5 * (f[0] + f[n - 1]));
}

double sum_squares(const double* f, std::size_t n) {
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += f[i] * f[i];
  return sum;
}

double weighted_total(const CostTerms& t, const CostConfig& c) {
  return c.w_ref * t.ref + c.w_vel * t.vel + c.w_lat_acc * t.lat_acc + c.w_lon_acc * t.lon_acc +
         c.w_lon_jerk * t.lon_jerk + c.w_lat_jerk * t.lat_jerk;
}

double velocity_cost(const double* v, std::size_t n, double v_des, int p) {
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = std::fabs(v[i] - v_des);
    double term = e;
    for (int k = 1; k < p; ++k) term *= e;
    sum += term;
  }
  return sum;
}

void acceleration_costs(const double* v, const double* a, const double* kappa, std::size_t n,
                        double dt, CostTerms& terms) {
  double lat[kMaxPoints];
  double lon[kMaxPoints];
  for (std::size_t i = 0; i < n; ++i) {
    const double a_lat = kappa[i] * v[i] * v[i];
    lat[i] = a_lat * a_lat;
    lon[i] = a[i] * a[i];
  }
  terms.lat_acc = trapezoid(lat, n, dt);
  terms.lon_acc = trapezoid(lon, n, dt);
}

}  // namespace rtplan
