#include "rtplan/polynomial.hpp"

#include <gtest/gtest.h>

namespace rtplan {

TEST(QuarticPolynomial, MeetsBoundaryConditions) {
  for (double tau : {0.5, 2.0, 3.7, 8.0}) {
    const auto q = QuarticPolynomial::velocity_keeping(5.0, 12.0, -1.5, 7.0, tau);
    const Motion1d m0 = q.at(0.0);
    EXPECT_NEAR(m0.p, 5.0, 1e-9);
    EXPECT_NEAR(m0.v, 12.0, 1e-9);
    EXPECT_NEAR(m0.a, -1.5, 1e-9);
    const Motion1d m1 = q.at(tau);
    EXPECT_NEAR(m1.v, 7.0, 1e-9) << "tau " << tau;
    EXPECT_NEAR(m1.a, 0.0, 1e-9) << "tau " << tau;
  }
}

TEST(QuarticPolynomial, ContinuesAtConstantVelocityAfterTau) {
  const auto q = QuarticPolynomial::velocity_keeping(0.0, 10.0, 1.0, 15.0, 2.0);
  const Motion1d end = q.at(2.0);
  const Motion1d later = q.at(3.0);
  EXPECT_NEAR(later.p, end.p + 15.0, 1e-9);
  EXPECT_NEAR(later.v, 15.0, 1e-9);
  EXPECT_EQ(later.a, 0.0);
  EXPECT_EQ(later.j, 0.0);
}

TEST(QuarticPolynomial, DerivativesMatchFiniteDifferences) {
  const auto q = QuarticPolynomial::velocity_keeping(1.0, 3.0, 0.7, 9.0, 4.0);
  const double h = 1e-5;
  for (double t : {0.3, 1.1, 2.9}) {
    EXPECT_NEAR((q.at(t + h).p - q.at(t - h).p) / (2 * h), q.at(t).v, 1e-6);
    EXPECT_NEAR((q.at(t + h).v - q.at(t - h).v) / (2 * h), q.at(t).a, 1e-6);
    EXPECT_NEAR((q.at(t + h).a - q.at(t - h).a) / (2 * h), q.at(t).j, 1e-6);
  }
}

TEST(QuinticPolynomial, MeetsBoundaryConditions) {
  for (double tau : {0.5, 2.0, 3.7, 8.0}) {
    const auto q = QuinticPolynomial::to_rest(0.4, -0.3, 0.2, -2.5, tau);
    const Motion1d m0 = q.at(0.0);
    EXPECT_NEAR(m0.p, 0.4, 1e-9);
    EXPECT_NEAR(m0.v, -0.3, 1e-9);
    EXPECT_NEAR(m0.a, 0.2, 1e-9);
    // Just before tau, on the polynomial branch.
    const double t = tau * (1.0 - 1e-12);
    const Motion1d m1 = q.at(t);
    EXPECT_NEAR(m1.p, -2.5, 1e-9) << "tau " << tau;
    EXPECT_NEAR(m1.v, 0.0, 1e-9) << "tau " << tau;
    EXPECT_NEAR(m1.a, 0.0, 1e-9) << "tau " << tau;
  }
}

TEST(QuinticPolynomial, StaysAtRestAfterTau) {
  const auto q = QuinticPolynomial::to_rest(1.0, 0.5, 0.0, 3.0, 2.0);
  const Motion1d m = q.at(2.5);
  EXPECT_NEAR(m.p, 3.0, 1e-9);
  EXPECT_EQ(m.v, 0.0);
  EXPECT_EQ(m.a, 0.0);
}

TEST(QuinticPolynomial, DerivativesMatchFiniteDifferences) {
  const auto q = QuinticPolynomial::to_rest(0.0, 1.0, -0.5, 3.0, 3.0);
  const double h = 1e-5;
  for (double t : {0.2, 1.5, 2.8}) {
    EXPECT_NEAR((q.at(t + h).p - q.at(t - h).p) / (2 * h), q.at(t).v, 1e-6);
    EXPECT_NEAR((q.at(t + h).v - q.at(t - h).v) / (2 * h), q.at(t).a, 1e-6);
    EXPECT_NEAR((q.at(t + h).a - q.at(t - h).a) / (2 * h), q.at(t).j, 1e-6);
  }
}

TEST(QuinticPolynomial, ToStateMeetsPositionAndVelocityAndContinues) {
  for (double tau : {0.8, 2.0, 3.0}) {
    const auto q = QuinticPolynomial::to_state(10.0, 12.0, 0.5, 40.0, 8.0, tau);
    const Motion1d m0 = q.at(0.0), m1 = q.at(tau);
    EXPECT_NEAR(m0.p, 10.0, 1e-9);
    EXPECT_NEAR(m0.v, 12.0, 1e-9);
    EXPECT_NEAR(m0.a, 0.5, 1e-9);
    EXPECT_NEAR(m1.p, 40.0, 1e-9) << "tau " << tau;
    EXPECT_NEAR(m1.v, 8.0, 1e-9) << "tau " << tau;
    EXPECT_NEAR(m1.a, 0.0, 1e-9) << "tau " << tau;
    const Motion1d later = q.at(tau + 1.5);  // constant velocity beyond tau
    EXPECT_NEAR(later.p, 40.0 + 8.0 * 1.5, 1e-9);
    EXPECT_EQ(later.v, 8.0);
    EXPECT_EQ(later.a, 0.0);
    double t[4] = {0.0, 0.5 * tau, tau, tau + 1.5}, p[4], v[4], a[4], j[4];
    q.sample(t, 4, p, v, a, j);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(p[i], q.at(t[i]).p, 1e-9);
      EXPECT_NEAR(v[i], q.at(t[i]).v, 1e-9);
    }
  }
}

TEST(QuinticPolynomial, ToRestIsToStateWithZeroVelocity) {
  const auto a = QuinticPolynomial::to_rest(0.3, -0.2, 0.1, 2.0, 2.5);
  const auto b = QuinticPolynomial::to_state(0.3, -0.2, 0.1, 2.0, 0.0, 2.5);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(a.c[i], b.c[i]);
  EXPECT_EQ(a.at(4.0).p, a.at(2.5).p);  // rests at p_end
}

}  // namespace rtplan
