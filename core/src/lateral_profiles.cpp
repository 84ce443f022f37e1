#include "rtplan/lateral_profiles.hpp"

#include <cmath>

#include "rtplan/cost.hpp"
#include "rtplan/polynomial.hpp"

namespace rtplan {

void LateralProfiles::build(const FrenetState& start, const SampleSet& samples, std::size_t n,
                            double dt) {
  points = n;
  for (std::size_t i = 0; i < n; ++i) time[i] = static_cast<double>(i) * dt;
  count = samples.t.size() * samples.d.size();
  std::size_t q = 0;
  for (std::size_t it = 0; it < samples.t.size(); ++it)
    for (std::size_t id = 0; id < samples.d.size(); ++id, ++q)
      build_one(q, start, samples.d[id], samples.t[it], dt);
  for (std::size_t i = 0; i < n; ++i) {
    double m = 0.0, m_dot = 0.0;
    for (std::size_t k = 0; k < count; ++k) {
      m = std::fabs(d[k][i]) > m ? std::fabs(d[k][i]) : m;
      m_dot = std::fabs(d_dot[k][i]) > m_dot ? std::fabs(d_dot[k][i]) : m_dot;
    }
    d_abs_max[i] = m;
    d_dot_abs_max[i] = m_dot;
  }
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
}

}  // namespace rtplan
