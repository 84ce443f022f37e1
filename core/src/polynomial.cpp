#include "rtplan/polynomial.hpp"
#include "rtplan/dispatch.hpp"

namespace rtplan {

QuarticPolynomial QuarticPolynomial::velocity_keeping(double p0, double v0, double a0,
                                                      double v_end, double tau) {
  QuarticPolynomial q;
  q.tau = tau;
  const double dv = v_end - v0;
  const double t2 = tau * tau;
  q.c[0] = p0;
  q.c[1] = v0;
  q.c[2] = 0.5 * a0;
  q.c[3] = (3.0 * dv - 2.0 * a0 * tau) / (3.0 * t2);
  q.c[4] = (a0 * tau - 2.0 * dv) / (4.0 * t2 * tau);
  return q;
}

Motion1d QuarticPolynomial::at(double t) const {
  const double te = t < tau ? t : tau;
  Motion1d m;
  m.p = c[0] + te * (c[1] + te * (c[2] + te * (c[3] + te * c[4])));
  m.v = c[1] + te * (2.0 * c[2] + te * (3.0 * c[3] + te * 4.0 * c[4]));
  m.a = 2.0 * c[2] + te * (6.0 * c[3] + te * 12.0 * c[4]);
  m.j = 6.0 * c[3] + te * 24.0 * c[4];
  if (t > tau) {  // constant-velocity continuation; s''(tau) = 0 by construction
    m.p += m.v * (t - tau);
    m.a = 0.0;
    m.j = 0.0;
  }
  return m;
}

QuinticPolynomial QuinticPolynomial::to_rest(double p0, double v0, double a0, double p_end,
                                             double tau) {
  return to_state(p0, v0, a0, p_end, 0.0, tau);
}

QuinticPolynomial QuinticPolynomial::to_state(double p0, double v0, double a0, double p_end, double v_end,
                                              double tau) {
  QuinticPolynomial q;
  q.tau = tau;
  q.v_end = v_end;
  const double t2 = tau * tau;
  const double t3 = t2 * tau;
  // Residuals that the t^3..t^5 terms must produce at tau.
  const double h = p_end - p0 - v0 * tau - 0.5 * a0 * t2;
  const double dv = v_end - v0 - a0 * tau;
  const double da = -a0;
  q.c[0] = p0;
  q.c[1] = v0;
  q.c[2] = 0.5 * a0;
  q.c[3] = (10.0 * h - 4.0 * dv * tau + 0.5 * da * t2) / t3;
  q.c[4] = (-15.0 * h + 7.0 * dv * tau - da * t2) / (t3 * tau);
  q.c[5] = (6.0 * h - 3.0 * dv * tau + 0.5 * da * t2) / (t3 * t2);
  return q;
}

Motion1d QuinticPolynomial::at(double t) const {
  if (t >= tau) {
    const double p_end = c[0] + tau * (c[1] + tau * (c[2] + tau * (c[3] + tau * (c[4] + tau * c[5]))));
    return {v_end == 0.0 ? p_end : p_end + v_end * (t - tau), v_end, 0.0, 0.0};
  }
  Motion1d m;
  m.p = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
  m.v = c[1] + t * (2.0 * c[2] + t * (3.0 * c[3] + t * (4.0 * c[4] + t * 5.0 * c[5])));
  m.a = 2.0 * c[2] + t * (6.0 * c[3] + t * (12.0 * c[4] + t * 20.0 * c[5]));
  m.j = 6.0 * c[3] + t * (24.0 * c[4] + t * 60.0 * c[5]);
  return m;
}

namespace {

/// Number of the ascending times t[i] before tau (the polynomial branch).
std::size_t points_before(double tau, const double* t, std::size_t n) {
  std::size_t m = 0;
  while (m < n && t[m] < tau) ++m;
  return m;
}

}  // namespace

RTPLAN_KERNEL void QuarticPolynomial::sample(const double* time, std::size_t n, double* __restrict p, double* __restrict v,
                               double* __restrict a, double* __restrict jerk_sq) const {
  const std::size_t m = points_before(tau, time, n);
  const double c2 = 2.0 * c[2], c3 = 3.0 * c[3], c4 = 4.0 * c[4];
  const double d3 = 6.0 * c[3], d4 = 12.0 * c[4], j4 = 24.0 * c[4];
  for (std::size_t i = 0; i < m; ++i) {
    const double t = time[i];
    p[i] = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * c[4])));
    v[i] = c[1] + t * (c2 + t * (c3 + t * c4));
    a[i] = c2 + t * (d3 + t * d4);
    const double j = d3 + t * j4;
    jerk_sq[i] = j * j;
  }
  if (m == n) return;
  const Motion1d end = at(tau);
  for (std::size_t i = m; i < n; ++i) {
    p[i] = end.p + end.v * (time[i] - tau);
    v[i] = end.v;
    a[i] = 0.0;
    jerk_sq[i] = 0.0;
  }
}

RTPLAN_KERNEL void QuinticPolynomial::sample(const double* time, std::size_t n, double* __restrict p, double* __restrict v,
                               double* __restrict a, double* __restrict jerk_sq) const {
  const std::size_t m = points_before(tau, time, n);
  const double c2 = 2.0 * c[2], c3 = 3.0 * c[3], c4 = 4.0 * c[4], c5 = 5.0 * c[5];
  const double d3 = 6.0 * c[3], d4 = 12.0 * c[4], d5 = 20.0 * c[5];
  const double j4 = 24.0 * c[4], j5 = 60.0 * c[5];
  for (std::size_t i = 0; i < m; ++i) {
    const double t = time[i];
    p[i] = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
    v[i] = c[1] + t * (c2 + t * (c3 + t * (c4 + t * c5)));
    a[i] = c2 + t * (d3 + t * (d4 + t * d5));
    const double j = d3 + t * (j4 + t * j5);
    jerk_sq[i] = j * j;
  }
  const double p_end = at(tau).p;
  for (std::size_t i = m; i < n; ++i) {
    p[i] = v_end == 0.0 ? p_end : p_end + v_end * (time[i] - tau);
    v[i] = v_end;
    a[i] = 0.0;
    jerk_sq[i] = 0.0;
  }
}

}  // namespace rtplan
