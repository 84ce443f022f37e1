#include "rtplan/portable_math.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <cmath>
#include <random>

namespace rtplan {

TEST(PortableMath, SinCosMatchLibmWithinTwoUlp) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  for (int i = 0; i < 200000; ++i) {
    const double x = u(rng);
    EXPECT_NEAR(pm::sin(x), std::sin(x), 4.5e-16) << x;
    EXPECT_NEAR(pm::cos(x), std::cos(x), 4.5e-16) << x;
  }
}

TEST(PortableMath, Atan2MatchesLibmWithinTwoUlp) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int i = 0; i < 200000; ++i) {
    const double y = u(rng), x = u(rng);
    const double ref = std::atan2(y, x);
    EXPECT_NEAR(pm::atan2(y, x), ref, 2.0 * std::fabs(ref) * 2.3e-16 + 1e-300) << y << " " << x;
  }
}

TEST(PortableMath, Atan2SpecialCases) {
  EXPECT_EQ(pm::atan2(0.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(pm::atan2(0.0, -1.0), pm::kPi);
  EXPECT_DOUBLE_EQ(pm::atan2(1.0, 0.0), pm::kHalfPi);
  EXPECT_DOUBLE_EQ(pm::atan2(-1.0, 0.0), -pm::kHalfPi);
  EXPECT_TRUE(std::isnan(pm::atan2(std::numeric_limits<double>::quiet_NaN(), 1.0)));
  EXPECT_TRUE(std::isnan(pm::sin(std::numeric_limits<double>::infinity())));
}

TEST(PortableMath, WrapAngleIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(pm::wrap_angle(3.0 * pm::kPi), pm::kPi);
  EXPECT_NEAR(pm::wrap_angle(-3.0 * pm::kPi + 0.1), -pm::kPi + 0.1, 1e-12);
  EXPECT_NEAR(pm::wrap_angle(2.0 * pm::kPi + 0.5), 0.5, 1e-12);
  EXPECT_EQ(pm::wrap_angle(0.25), 0.25);
  for (double a = -50.0; a < 50.0; a += 0.37) {
    const double w = pm::wrap_angle(a);
    EXPECT_GT(w, -pm::kPi);
    EXPECT_LE(w, pm::kPi);
    EXPECT_NEAR(std::remainder(w - a, 2.0 * pm::kPi), 0.0, 1e-12);
  }
}

}  // namespace rtplan
