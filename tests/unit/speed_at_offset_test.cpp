// What pursuit asks for under a limit: the path speed that drives at it where the car is
// beside the path, and a goal whose speed interval starts just below the limit.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "rtplan/planner.hpp"
#include "support/test_paths.hpp"

namespace rtplan {
namespace {

/// A closed loop with a perfect tracker on an arc of radius 40 m whose 2.78 m/s limit holds
/// everywhere, the car 2 m inside the curve; its speeds from the 20th cycle on [m/s].
std::vector<double> speeds_inside_the_curve() {
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  EXPECT_EQ(planner->init(PlannerConfig{}, test::circle_path(40.0, 2.5)), PlanStatus::Ok);
  const std::vector<SpeedLimit> limit{{0.0, 200.0, 2.78}};
  // 2 m inside: the centre is at (0, 40); the arc starts at the origin heading +x.
  EgoState ego{0.0, 2.0, 0.0, 2.6, 0.0, 1.0 / 38.0};
  std::vector<double> v;
  for (int k = 0; k < 60; ++k) {
    PlannerInput in;
    in.ego = ego;
    in.desired_speed = 10.0;
    in.lateral_target = 2.0;
    in.rules = {limit, {}};
    EXPECT_EQ(planner->plan(in, *out), PlanStatus::Ok) << k;
    const TrajectoryPoint& p = out->trajectory[1];
    ego = {p.x, p.y, p.theta, p.v, p.a, p.kappa};
    if (k >= 20) v.push_back(p.v);
  }
  return v;
}

TEST(SpeedAtOffset, InsideACurveTheCarDrivesAtTheLimitNotAtItsPathSpeed) {
  // The path speed at the limit less the margin, 2.68 m/s, is 2.54 m/s of the car's own
  // 2 m inside a 40 m curve (q = 0.95): 9 % below the limit, as DEU_Flensburg-30_1 drove.
  for (const double v : speeds_inside_the_curve()) {
    EXPECT_LE(v, 2.78 + 1e-9);
    EXPECT_GT(v, 2.78 - 0.1 - 0.03);
  }
}

/// One cycle on a straight road under a 3.58 m/s limit with a goal 40 m ahead that asks for
/// 3.55 m/s or more; the pursuit's desired speed [m/s].
double desired_speed_for_goal(double v_lo) {
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  EXPECT_EQ(planner->init(PlannerConfig{}, test::straight_path(300.0)), PlanStatus::Ok);
  const std::vector<SpeedLimit> limit{{0.0, 300.0, 3.58}};
  std::vector<GoalSlice> slices(8, GoalSlice{-1.0, 1.0});
  PlannerInput in;
  in.ego = {50.0, 0.0, 0.0, 3.5, 0.0, 0.0};
  in.rules = {limit, {}};
  in.goal.slices = slices;
  in.goal.s0 = 60.0;
  in.goal.ds = 0.5;
  in.goal.v_lo = v_lo;
  in.goal.v_hi = v_lo + 6.0;
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  return out->pursuit.desired_speed;
}

TEST(SpeedAtOffset, AGoalSpeedJustBelowTheLimitIsAskedForBetweenTheTwo) {
  // rules.speed_margin 0.1 would ask for 3.48 m/s, below the goal's 3.55: never met.
  const double v = desired_speed_for_goal(3.55);
  EXPECT_GE(v, 3.55);
  EXPECT_LE(v, 3.58);
  // A goal with room below the margin keeps it.
  EXPECT_NEAR(desired_speed_for_goal(2.0), 3.58 - PlannerConfig{}.rules.speed_margin, 1e-9);
}

}  // namespace
}  // namespace rtplan
