#pragma once
/// Closed-form 1-D motion polynomials of the Frenet planner (Werling et al. 2010):
/// quartic longitudinal (velocity keeping) and quintic lateral (end at rest laterally).
/// Beyond the end time tau both continue at their end state: the quartic at constant
/// velocity (its end acceleration is zero), the quintic at constant offset.

#include <cstddef>

namespace rtplan {

/// Value and first three time derivatives of a 1-D motion at one instant.
struct Motion1d {
  double p = 0.0;  ///< position [m]
  double v = 0.0;  ///< velocity [m/s]
  double a = 0.0;  ///< acceleration [m/s^2]
  double j = 0.0;  ///< jerk [m/s^3]
};

/// s(t) = c0 + c1 t + ... + c4 t^4 with s(0), s'(0), s''(0) given, s'(tau) = v_end,
/// s''(tau) = 0.
struct QuarticPolynomial {
  double c[5] = {};   ///< coefficients c0..c4 [m, m/s, m/s^2, m/s^3, m/s^4]
  double tau = 1.0;   ///< end time [s]

  /// Coefficients from the start state (p0, v0, a0), end velocity v_end and end time tau.
  static QuarticPolynomial velocity_keeping(double p0, double v0, double a0, double v_end,
                                            double tau);
  /// State at time t [s]; for t > tau the constant-velocity continuation.
  [[nodiscard]] Motion1d at(double t) const;
  /// Position, velocity, acceleration and squared jerk at the n ascending times t[i] [s].
  void sample(const double* t, std::size_t n, double* p, double* v, double* a, double* jerk_sq) const;
};

/// x(t) = c0 + ... + c5 t^5 with x(0), x'(0), x''(0) given, x(tau) = p_end,
/// x'(tau) = v_end (zero for the lateral profiles), x''(tau) = 0.
struct QuinticPolynomial {
  double c[6] = {};    ///< coefficients c0..c5
  double tau = 1.0;    ///< end time [s]
  double v_end = 0.0;  ///< end velocity, held beyond tau [m/s]

  /// Coefficients from the start state (p0, v0, a0), end position p_end, end time tau.
  static QuinticPolynomial to_rest(double p0, double v0, double a0, double p_end, double tau);
  /// The same ending at velocity v_end (Werling's stopping / merging longitudinal mode).
  static QuinticPolynomial to_state(double p0, double v0, double a0, double p_end, double v_end, double tau);
  /// State at time t [s]; for t > tau the continuation at constant velocity v_end.
  [[nodiscard]] Motion1d at(double t) const;
  /// Position, velocity, acceleration and squared jerk at the n ascending times t[i] [s].
  void sample(const double* t, std::size_t n, double* p, double* v, double* a, double* jerk_sq) const;
};

}  // namespace rtplan
