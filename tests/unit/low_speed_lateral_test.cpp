// The low-speed lateral motion (Werling's d(s)): the span a creeping car's motion back
// towards its lateral target is planned over (rtplan/arc_length_lateral.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "rtplan/arc_length_lateral.hpp"
#include "rtplan/planner.hpp"
#include "support/test_paths.hpp"

namespace rtplan {
namespace {

TEST(RateLimitedSpan, ItsQuinticPeaksAtTheShareOfTheCurvatureRateProperty) {
  std::mt19937 rng(20261225);
  std::uniform_real_distribution<double> dd(-4.0, 4.0), vv(0.05, 3.0), kk(0.1, 1.0);
  for (int i = 0; i < 500; ++i) {
    const double delta_d = dd(rng), v = vv(rng), kappa_dot = kk(rng);
    const double span = rate_limited_span(delta_d, v, kappa_dot);
    const double peak = 60.0 * std::fabs(delta_d) * v / (span * span * span);
    EXPECT_NEAR(peak, kLowSpeedRateShare * kappa_dot, 1e-9 * kappa_dot) << delta_d << " " << v;
    // Longer for a larger motion or a faster car.
    EXPECT_GT(rate_limited_span(2.0 * delta_d, v, kappa_dot), span);
    EXPECT_GT(rate_limited_span(delta_d, 2.0 * v, kappa_dot), span);
  }
  EXPECT_EQ(rate_limited_span(0.0, 1.5, 0.4), 0.0);
  EXPECT_EQ(rate_limited_span(1.0, 0.0, 0.4), 0.0);
}

/// One cycle on a straight road, the car creeping at `v` [m/s] 1.15 m right of its lateral
/// target; the plan's offset at its end [m] and the planner's own verdict on it.
double plan_back_to_target(double v, double lateral_target, VerifyResult& check) {
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  EXPECT_EQ(planner->init(PlannerConfig{}, test::straight_path(300.0)), PlanStatus::Ok);
  PlannerInput in;
  in.ego = {50.0, -1.889, 0.0, v, 0.0, 0.0};
  in.desired_speed = v;
  in.lateral_target = lateral_target;
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  check = planner->verify(out->trajectory, in, 0.0);
  return out->trajectory[out->trajectory.size() - 1].y;
}

TEST(PlannerLowSpeed, ACreepingCarReturnsTowardsItsLateralTargetOverTheMetresItNeeds) {
  // At 1.5 m/s the horizon drives 4.5 m: a quintic back over 1.15 m within it would turn
  // at 0.76 1/(m s), beyond the 0.4 allowed, so the car held its offset and never came back
  // (USA_US101-4_1's end, 0.3 m beside its goal). Over a longer span it moves now.
  VerifyResult check;
  const double d_end = plan_back_to_target(1.5, -0.744, check);
  EXPECT_TRUE(check.ok()) << to_string(check.failed) << " at " << check.index;
  EXPECT_GT(d_end, -1.889 + 0.1);
  EXPECT_LT(d_end, -0.744);  // on its way, not there within the horizon
  // With the target where the car is it stays there.
  EXPECT_NEAR(plan_back_to_target(1.5, -1.889, check), -1.889, 1e-6);
  EXPECT_TRUE(check.ok());
}

}  // namespace
}  // namespace rtplan
