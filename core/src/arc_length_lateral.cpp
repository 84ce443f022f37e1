#include "rtplan/arc_length_lateral.hpp"

#include <cmath>

#include "rtplan/cost.hpp"
#include "rtplan/polynomial.hpp"

namespace rtplan {
namespace {

double reference_cost(const double* d, std::size_t n, double d_target) {
  double e[kMaxPoints];
  for (std::size_t i = 0; i < n; ++i) e[i] = d[i] - d_target;
  return sum_squares(e, n);
}

}  // namespace

double rate_limited_span(double delta_d, double v, double kappa_dot_max) {
  const double k = 60.0 * std::fabs(delta_d) * std::fmax(v, 0.0) / (kLowSpeedRateShare * kappa_dot_max);
  if (!(k > 0.0)) return 0.0;
  // The cube root by Newton's method from above (IEEE operations only: bit-identical on
  // every target, where a libm cbrt need not be).
  double x = std::fmax(1.0, k);
  for (int i = 0; i < 64; ++i) {
    const double next = (2.0 * x + k / (x * x)) / 3.0;
    if (!(next < x)) break;
    x = next;
  }
  return x;
}

void ArcLengthLateral::build(const FrenetState& start, const LongitudinalProfiles& lon, std::size_t p, double d_end,
                             double span, double d_target) {
  points = lon.points;
  const double s0 = lon.s[p][0];
  const QuinticPolynomial poly = QuinticPolynomial::to_rest(start.d, start.d_prime, start.d_pprime, d_end, span);
  jerk_cost = 0.0;
  double sigma_prev = 0.0, j_prev = 0.0;
  for (std::size_t i = 0; i < points; ++i) {
    const double sigma = lon.s[p][i] - s0;  // >= 0: longitudinal profiles never reverse
    const Motion1d m = poly.at(sigma);      // m.v = d', m.a = d'', m.j = d'''
    d[i] = m.p;
    d_prime[i] = m.v;
    d_pprime[i] = m.a;
    // Trapezoid of d'''^2 over the distance driven (beyond span, d''' = 0).
    if (i > 0) jerk_cost += 0.5 * (m.j * m.j + j_prev * j_prev) * (sigma - sigma_prev);
    sigma_prev = sigma;
    j_prev = m.j;
  }
  ref_cost = reference_cost(d, points, d_target);
}

void ArcLengthLateral::hold(const FrenetState& start, const LongitudinalProfiles& lon, std::size_t p, double d_target) {
  points = lon.points;
  const double s0 = lon.s[p][0];
  for (std::size_t i = 0; i < points; ++i) {
    const double sigma = lon.s[p][i] - s0;
    d[i] = start.d + sigma * (start.d_prime + 0.5 * start.d_pprime * sigma);
    d_prime[i] = start.d_prime + start.d_pprime * sigma;
    d_pprime[i] = start.d_pprime;
  }
  jerk_cost = 0.0;
  ref_cost = reference_cost(d, points, d_target);
}

}  // namespace rtplan
