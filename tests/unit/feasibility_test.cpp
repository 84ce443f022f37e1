#include "rtplan/feasibility.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <cmath>

namespace rtplan {
namespace {

/// A straight constant-speed candidate of n points that passes every check.
CandidateKinematics straight(std::size_t n, double v) {
  CandidateKinematics k{};
  for (std::size_t i = 0; i < n; ++i) {
    k.v[i] = v;
    k.a[i] = 0.0;
    k.kappa[i] = 0.0;
    k.q[i] = 1.0;
    k.dp[i] = 0.0;
  }
  return k;
}

struct FeasibilityTest : ::testing::Test {
  VehicleParams vehicle{};
  FeasibilityLimits lim = FeasibilityLimits::from(vehicle, 0.1);
  static constexpr std::size_t n = 31;
  double dtheta[kMaxPoints] = {};  // the reference heading change per step
  Feasibility check(const CandidateKinematics& k) const { return check_feasibility(k, dtheta, n, lim); }
  Feasibility check(const CandidateKinematics& k, const FeasibilityLimits& l) const {
    return check_feasibility(k, dtheta, n, l);
  }
};

TEST_F(FeasibilityTest, DerivedLimits) {
  EXPECT_NEAR(lim.kappa_max, std::tan(1.066) / 2.578913, 1e-12);
  EXPECT_NEAR(lim.kappa_step_max, 0.04, 1e-15);
  EXPECT_NEAR(lim.power_limit, 11.5 * 7.319, 1e-12);
}

TEST_F(FeasibilityTest, StraightCruiseIsFeasible) {
  const auto k = straight(n, 10.0);
  EXPECT_EQ(check(k).reason, RejectReason::None);
}

TEST_F(FeasibilityTest, StepZeroIsNotJudged) {
  auto k = straight(n, 10.0);
  k.a[0] = 50.0;  // the measured state may be outside the limits
  EXPECT_EQ(check(k).reason, RejectReason::None);
}

TEST_F(FeasibilityTest, AccelerationLimitsIncludingPowerLimit) {
  auto k = straight(n, 5.0);
  k.a[7] = 11.4;  // below v_switch the full a_max is usable
  EXPECT_EQ(check(k).reason, RejectReason::None);
  k.a[7] = 11.6;
  auto f = check(k);
  EXPECT_EQ(f.reason, RejectReason::Acceleration);
  EXPECT_EQ(f.step, 7);
  k = straight(n, 20.0);
  k.a[3] = 11.5 * 7.319 / 20.0 - 0.01;  // just within a_max v_switch / v
  EXPECT_EQ(check(k).reason, RejectReason::None);
  k.a[3] = 11.5 * 7.319 / 20.0 + 0.01;
  EXPECT_EQ(check(k).reason, RejectReason::Acceleration);
  k = straight(n, 20.0);
  k.a[3] = -11.6;
  EXPECT_EQ(check(k).reason, RejectReason::Acceleration);
}

TEST_F(FeasibilityTest, VelocityLimit) {
  auto k = straight(n, 50.0);
  k.v[12] = 50.9;
  const auto f = check(k);
  EXPECT_EQ(f.reason, RejectReason::Velocity);
  EXPECT_EQ(f.step, 12);
}

TEST_F(FeasibilityTest, CurvatureLimit) {
  auto k = straight(n, 1.0);
  for (std::size_t i = 0; i < n; ++i) k.kappa[i] = lim.kappa_max * 0.999;
  EXPECT_NE(check(k).reason, RejectReason::Curvature);
  for (std::size_t i = 0; i < n; ++i) k.kappa[i] = -lim.kappa_max * 1.001;
  EXPECT_EQ(check(k).reason, RejectReason::Curvature);
}

TEST_F(FeasibilityTest, LateralAccelerationIsLimitedByFriction) {
  // At 20 m/s the friction limit 11.5 m/s^2 allows |kappa| <= 0.02875 1/m, far below the
  // steering limit (0.71 1/m): a curve that the steering could take but the tyres could not.
  auto k = straight(n, 20.0);
  for (std::size_t i = 0; i < n; ++i) k.kappa[i] = 0.028;
  EXPECT_NE(check(k).reason, RejectReason::Curvature);
  for (std::size_t i = 0; i < n; ++i) k.kappa[i] = -0.029;
  EXPECT_EQ(check(k).reason, RejectReason::Curvature);
  VehicleParams grippy = vehicle;
  grippy.a_lat_max = 20.0;
  grippy.friction_max = 20.0;
  EXPECT_NE(check_feasibility(k, dtheta, n, FeasibilityLimits::from(grippy, 0.1)).reason, RejectReason::Curvature);
  // A higher lateral limit alone does not lend the tyres more grip.
  grippy.friction_max = vehicle.friction_max;
  EXPECT_EQ(check_feasibility(k, dtheta, n, FeasibilityLimits::from(grippy, 0.1)).reason, RejectReason::Curvature);
}

TEST_F(FeasibilityTest, BrakingAndTurningShareTheFrictionCircle) {
  // 8 m/s^2 of braking and 8 m/s^2 sideways: each within its own limit (11.5), together
  // 11.3 m/s^2 passes; 9 and 8 (12.0 m/s^2) do not.
  auto k = straight(n, 20.0);
  for (std::size_t i = 0; i < n; ++i) {
    k.kappa[i] = 8.0 / 400.0;
    k.a[i] = -8.0;
  }
  EXPECT_EQ(check(k).reason, RejectReason::None);
  for (std::size_t i = 0; i < n; ++i) k.a[i] = -9.0;
  const Feasibility f = check(k);
  EXPECT_EQ(f.reason, RejectReason::Curvature);
  EXPECT_EQ(f.step, 1);
  // Braking alone at the limit passes.
  for (std::size_t i = 0; i < n; ++i) k.kappa[i] = 0.0;
  for (std::size_t i = 0; i < n; ++i) k.a[i] = -11.5;
  EXPECT_EQ(check(k).reason, RejectReason::None);
}

TEST_F(FeasibilityTest, CurvatureRateUsesTheConfiguredLimit) {
  auto k = straight(n, 10.0);
  // A curvature jump of 0.039 1/m in 0.1 s, with the heading turning by kappa v dt per step.
  for (std::size_t i = 10; i < n; ++i) {
    k.kappa[i] = 0.039;
    dtheta[i] = 0.039 * 10.0 * 0.1;
  }
  EXPECT_EQ(check(k).reason, RejectReason::None);
  for (std::size_t i = 10; i < n; ++i) k.kappa[i] = 0.041;
  auto f = check(k);
  EXPECT_EQ(f.reason, RejectReason::CurvatureRate);
  EXPECT_EQ(f.step, 10);
  VehicleParams loose = vehicle;
  loose.kappa_dot_max = 1.0;
  EXPECT_EQ(check(k, FeasibilityLimits::from(loose, 0.1)).reason, RejectReason::None);
}

TEST_F(FeasibilityTest, YawRateCombinesReferenceTurnAndRelativeHeading) {
  // The reference turns by 0.5 rad per step while the vehicle's angle to it turns back by
  // 0.5 rad: the vehicle drives straight, so the yaw rate is zero.
  auto k = straight(n, 10.0);
  for (std::size_t i = 1; i < n; ++i) {
    dtheta[i] = 0.5;
    const double rel = -0.5 * static_cast<double>(i % 3);  // relative angle stays in (-pi/2, pi/2)
    k.q[i] = std::cos(rel);
    k.dp[i] = std::sin(rel);
    if (i % 3 == 0) dtheta[i] = -1.0;  // resets: reference +0.5 +0.5 -1.0, relative -0.5 -0.5 +1.0
  }
  EXPECT_EQ(check(k).reason, RejectReason::None);
  // A heading change of 0.2 rad in one step at 1 m/s exceeds kappa_max v dt = 0.07 rad.
  k = straight(n, 1.0);
  for (double& x : dtheta) x = 0.0;
  dtheta[5] = 0.2;
  const auto f = check(k);
  EXPECT_EQ(f.reason, RejectReason::YawRate);
  EXPECT_EQ(f.step, 5);
}

TEST_F(FeasibilityTest, YawRateExactNearTheLimit) {
  // The tan bound flags 0.999 of the limit; the exact atan2 check lets it pass; 1.001 fails.
  const double limit = lim.kappa_max * 1.0 * 0.1;
  for (double factor : {0.999, 1.001}) {
    auto k = straight(n, 1.0);
    for (std::size_t i = 5; i < n; ++i) {
      k.q[i] = std::cos(limit * factor);
      k.dp[i] = std::sin(limit * factor);
    }
    EXPECT_EQ(check(k).reason, factor < 1 ? RejectReason::None : RejectReason::YawRate);
  }
}

TEST_F(FeasibilityTest, SingularFrameIsOutsidePath) {
  auto k = straight(n, 10.0);
  k.q[20] = 0.0;
  EXPECT_EQ(check(k).reason, RejectReason::OutsidePath);
}

TEST_F(FeasibilityTest, NaNIsNeverFeasible) {
  auto k = straight(n, 10.0);
  k.a[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(check(k).reason, RejectReason::None);
  k = straight(n, 10.0);
  k.kappa[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(check(k).reason, RejectReason::None);
}

}  // namespace
}  // namespace rtplan
