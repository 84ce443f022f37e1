#include "rtplan/lateral_profiles.hpp"

#include <cmath>

#include "rtplan/cost.hpp"
#include "rtplan/polynomial.hpp"

namespace rtplan {

namespace {

/// d_max[i] = max(d_max[i], |d[i]|), and the same for d_dot into d_dot_max.
void envelope(const double* __restrict d, const double* __restrict d_dot, std::size_t n, double* __restrict d_max,
              double* __restrict d_dot_max) {
  for (std::size_t i = 0; i < n; ++i) {
    const double a = std::fabs(d[i]), b = std::fabs(d_dot[i]);
    d_max[i] = a > d_max[i] ? a : d_max[i];
    d_dot_max[i] = b > d_dot_max[i] ? b : d_dot_max[i];
  }
}

}  // namespace

void LateralProfiles::build(const FrenetState& start, const SampleSet& samples, std::size_t n,
                            double dt) {
  points = n;
  for (std::size_t i = 0; i < n; ++i) time[i] = static_cast<double>(i) * dt;
  count = samples.t.size() * samples.d.size();
  std::size_t q = 0;
  for (std::size_t it = 0; it < samples.t.size(); ++it)
    for (std::size_t id = 0; id < samples.d.size(); ++id, ++q)
      build_one(q, start, samples.d[id], samples.t[it], dt);
  // Profile by profile, step by step (the inner loop vectorises; a maximum is exact in any order).
  for (std::size_t i = 0; i < n; ++i) d_abs_max[i] = d_dot_abs_max[i] = 0.0;
  for (std::size_t k = 0; k < count; ++k) envelope(d[k], d_dot[k], n, d_abs_max, d_dot_abs_max);
}

void LateralProfiles::build_one(std::size_t q, const FrenetState& start, double d_end, double tau,
                                double dt) {
  const QuinticPolynomial poly = QuinticPolynomial::to_rest(start.d, start.d_dot, start.d_ddot, d_end, tau);
  double jerk[kMaxPoints];
  poly.sample(time, points, d[q], d_dot[q], d_ddot[q], jerk);
  jerk_cost[q] = trapezoid(jerk, points, dt);
  double e[kMaxPoints];
  for (std::size_t i = 0; i < points; ++i) e[i] = d[q][i] - d_target;
  ref_cost[q] = sum_squares(e, points);
  double way = 0.0;
  for (std::size_t i = 1; i < points; ++i) way += std::fabs(d[q][i] - d[q][i - 1]);
  travel[q] = way;
}

}  // namespace rtplan
