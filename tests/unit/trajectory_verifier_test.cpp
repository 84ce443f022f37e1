// Planner::verify on hand-built good and bad trajectories: one test per check.
#include <gtest/gtest.h>

#include <limits>
#include <cmath>
#include <memory>

#include "rtplan/default_scene.hpp"
#include "rtplan/planner.hpp"

namespace rtplan {
namespace {

struct VerifyTest : ::testing::Test {
  void SetUp() override {
    ASSERT_EQ(planner->init(PlannerConfig{}, default_reference_path(), default_left_boundary(), default_right_boundary()),
              PlanStatus::Ok);
    now = default_planner_input();
    ASSERT_EQ(planner->plan(now, *out), PlanStatus::Ok);
    good = out->trajectory;
  }
  VerifyResult verify(const Trajectory& t, double age = 0.0) const { return planner->verify(t, now, age); }
  std::unique_ptr<Planner> planner = std::make_unique<Planner>();
  std::unique_ptr<PlannerOutput> out = std::make_unique<PlannerOutput>();
  PlannerInput now;
  Trajectory good;
};

TEST_F(VerifyTest, ThePlannersOwnTrajectoryPasses) {
  const VerifyResult r = verify(good);
  EXPECT_TRUE(r.ok()) << to_string(r.failed) << " at " << r.index;
  now.obstacles = {};
  EXPECT_TRUE(verify(good).ok());
}

TEST_F(VerifyTest, Shape) {
  Trajectory t;
  t.push_back(good[0]);
  EXPECT_EQ(verify(t).failed, VerifyCheck::Shape);
}

TEST_F(VerifyTest, NotFinite) {
  good[3].y = std::numeric_limits<double>::quiet_NaN();
  const VerifyResult r = verify(good);
  EXPECT_EQ(r.failed, VerifyCheck::NotFinite);
  EXPECT_EQ(r.index, 3);
}

TEST_F(VerifyTest, TimeMustStartAtZeroAndIncrease) {
  Trajectory t = good;
  t[2].t = t[1].t;
  EXPECT_EQ(verify(t).failed, VerifyCheck::Time);
  EXPECT_EQ(verify(t).index, 2);
  t = good;
  for (auto& p : t) p.t += 1.0;
  EXPECT_EQ(verify(t).failed, VerifyCheck::Time);
  EXPECT_EQ(verify(t).index, 0);
}

TEST_F(VerifyTest, Stale) { EXPECT_EQ(verify(good, 0.5).failed, VerifyCheck::Stale); }

TEST_F(VerifyTest, StartFarFromTheEgo) {
  Trajectory t = good;
  for (auto& p : t) p.x += 3.0;
  EXPECT_EQ(verify(t).failed, VerifyCheck::Start);
  t = good;
  t[0].v += 5.0;
  EXPECT_EQ(verify(t).failed, VerifyCheck::Start);
}

TEST_F(VerifyTest, Velocity) {
  good[5].v = PlannerConfig{}.vehicle.v_max + 1.0;
  EXPECT_EQ(verify(good).failed, VerifyCheck::Velocity);
  EXPECT_EQ(verify(good).index, 5);
}

TEST_F(VerifyTest, Acceleration) {
  good[5].a = 2.0 * PlannerConfig{}.vehicle.a_max;
  EXPECT_EQ(verify(good).failed, VerifyCheck::Acceleration);
}

TEST_F(VerifyTest, Curvature) {
  good[5].kappa = 2.0;
  EXPECT_EQ(verify(good).failed, VerifyCheck::Curvature);
}

TEST_F(VerifyTest, CurvatureRate) {
  good[5].kappa += 0.05;  // 0.5 1/m per s at 0.1 s steps, the limit is 0.4
  EXPECT_EQ(verify(good).failed, VerifyCheck::CurvatureRate);
  EXPECT_EQ(verify(good).index, 5);
}

TEST_F(VerifyTest, LateralAccelerationAboveTheFrictionLimitIsCurvature) {
  for (std::size_t i = 5; i < good.size(); ++i) good[i].kappa = 1.01 * 11.5 / (good[i].v * good[i].v);
  EXPECT_LT(good[5].kappa, planner->limits().kappa_max);  // the steering could
  EXPECT_EQ(verify(good).failed, VerifyCheck::Curvature);
  EXPECT_EQ(verify(good).index, 5);
}

TEST_F(VerifyTest, BrakingWhileTurningBeyondTheFrictionCircleIsFriction) {
  // Each within its own limit (9 m/s^2 braking, 9 m/s^2 sideways), together 12.7 m/s^2:
  // more than the tyres carry (11.5).
  for (std::size_t i = 5; i < good.size(); ++i) {
    good[i].a = -9.0;
    good[i].kappa = 9.0 / (good[i].v * good[i].v);
  }
  EXPECT_EQ(verify(good).failed, VerifyCheck::Friction);
  EXPECT_EQ(verify(good).index, 5);
}

TEST_F(VerifyTest, AStepThatNeedsMoreThanTheFrictionCircleIsFriction) {
  // The points' own accelerations are fine, but from point 5 on the speed drops by 1.3 m/s
  // a step (13 m/s^2 between the states; positions follow the speeds, no jump).
  const double dv = 1.3;
  for (std::size_t i = 5; i < good.size(); ++i) {
    const double v = std::max(0.0, good[4].v - dv * static_cast<double>(i - 4));
    const TrajectoryPoint& q = good[i - 1];
    const double step = 0.5 * (q.v + v) * (good[i].t - q.t);
    good[i] = q;
    good[i].t = good[i - 1].t + 0.1;
    good[i].x = q.x + step * std::cos(q.theta);
    good[i].y = q.y + step * std::sin(q.theta);
    good[i].v = v;
    good[i].a = 0.0;
    good[i].kappa = 0.0;
  }
  good[5].kappa = good[4].kappa;  // no curvature step either
  const VerifyResult r = verify(good);
  EXPECT_EQ(r.failed, VerifyCheck::Friction) << to_string(r.failed);
  EXPECT_EQ(r.index, 5);
}

TEST_F(VerifyTest, YawRate) {
  for (std::size_t i = 5; i < good.size(); ++i) good[i].theta += 2.0;  // the limit is kappa_max v dt, about 1 rad here
  EXPECT_EQ(verify(good).failed, VerifyCheck::YawRate);
  EXPECT_EQ(verify(good).index, 5);
}

TEST_F(VerifyTest, MotionThatTheSpeedsDoNotExplainIsAJump) {
  // Every point feasible on its own, but from point 5 on the car is 2 m farther along.
  const double c = std::cos(good[5].theta), sn = std::sin(good[5].theta);
  for (std::size_t i = 5; i < good.size(); ++i) {
    good[i].x += 2.0 * c;
    good[i].y += 2.0 * sn;
  }
  EXPECT_EQ(verify(good).failed, VerifyCheck::Motion);
  EXPECT_EQ(verify(good).index, 5);
  // A standing car that moves is a jump too; one that stands is not.
  Trajectory t;
  for (std::size_t i = 0; i < 4; ++i) {
    TrajectoryPoint p = good[0];
    p.t = 0.1 * static_cast<double>(i);
    p.v = p.a = p.kappa = 0.0;
    t.push_back(p);
  }
  now.ego.v = 0.0;
  now.ego.a = 0.0;
  EXPECT_NE(verify(t).failed, VerifyCheck::Motion);
  t[2].x += 0.06;
  t[3].x += 0.06;
  EXPECT_EQ(verify(t).failed, VerifyCheck::Motion);
  EXPECT_EQ(verify(t).index, 2);
}

TEST_F(VerifyTest, SpeedAboveThePostedLimit) {
  ASSERT_GT(good.back().v, 5.0);
  // A limit above every speed of the trajectory passes; one it keeps driving into fails at
  // the first point beyond the limit's start; a limit beyond the last point is not reached.
  const double s_mid = good[good.size() / 2].s, s_end = good.back().s;
  const SpeedLimit high[] = {{0.0, 1e4, 1.5 * good.back().v + 1.0}};
  now.rules.speed_limits = high;
  EXPECT_TRUE(verify(good).ok());
  const SpeedLimit drop[] = {{0.0, s_mid, 1.5 * good.back().v + 1.0}, {s_mid, 1e4, 2.0}};
  now.rules.speed_limits = drop;
  const VerifyResult r = verify(good);
  EXPECT_EQ(r.failed, VerifyCheck::SpeedLimit) << to_string(r.failed);
  EXPECT_GT(good[static_cast<std::size_t>(r.index)].s, s_mid - 0.5);
  const SpeedLimit beyond[] = {{s_end + 20.0, 1e4, 2.0}};
  now.rules.speed_limits = beyond;
  EXPECT_TRUE(verify(good).ok());
}

TEST_F(VerifyTest, PassingAClosedStopLine) {
  const double half_length = 0.5 * PlannerConfig{}.vehicle.length;
  const double s_front_end = good.back().s + half_length;
  // A line the trajectory's front passes, closed all the time: StopLine at the crossing.
  const StopLine red[] = {{s_front_end - 1.0, 0.0, 30.0}};
  now.rules.stop_lines = red;
  const VerifyResult r = verify(good);
  EXPECT_EQ(r.failed, VerifyCheck::StopLine) << to_string(r.failed);
  EXPECT_GE(r.index, 1);
  // Closed only after the trajectory has passed it: fine; one the start cannot stop
  // before (just ahead of the front, at speed) is waived, as in plan().
  const StopLine later[] = {{good[1].s + half_length + 0.01, good.back().t + 5.0, good.back().t + 30.0}};
  now.rules.stop_lines = later;
  EXPECT_TRUE(verify(good).ok()) << to_string(verify(good).failed);
  const StopLine unstoppable[] = {{good[0].s + half_length + 0.5, 0.0, 30.0}};
  now.rules.stop_lines = unstoppable;
  EXPECT_TRUE(verify(good).ok()) << to_string(verify(good).failed);
}

TEST_F(VerifyTest, ASupervisorsRulesHoldThePlannersOwnPlan) {
  // The planner plans for the rules it is given; its plan passes them.
  const SpeedLimit limit[] = {{0.0, 1e4, 0.8 * now.ego.v}};
  now.rules.speed_limits = limit;
  ASSERT_GE(static_cast<int>(planner->plan(now, *out)), 0);
  EXPECT_EQ(out->rules_broken, false);
  const VerifyResult r = verify(out->trajectory);
  EXPECT_TRUE(r.ok()) << to_string(r.failed) << " at " << r.index;
}

TEST(MotionExcess, IsTheMissOfTheTrapezoidalTravelBeyondTheTolerance) {
  TrajectoryPoint a{}, b{};
  a.v = 10.0;
  b.v = 12.0;
  b.t = 0.1;
  b.x = 1.1;  // exactly what 11 m/s drives in 0.1 s
  const VerifyTolerances tol{};
  EXPECT_NEAR(motion_excess(a, b, tol), -(tol.motion + tol.margin * 1.1), 1e-12);
  b.x = 1.1 + tol.motion + tol.margin * 1.1 + 0.01;  // 1 cm beyond: a jump, ahead or back
  EXPECT_NEAR(motion_excess(a, b, tol), 0.01, 1e-12);
  b.x = 1.1 - (tol.motion + tol.margin * 1.1 + 0.01);
  EXPECT_NEAR(motion_excess(a, b, tol), 0.01, 1e-12);
  b.x = 0.0;  // and sideways counts by distance
  b.y = 1.1;
  EXPECT_LT(motion_excess(a, b, tol), 0.0);
}

TEST_F(VerifyTest, CollisionWithAPredictedObstacle) {
  Obstacle wall;
  wall.id = 9;
  wall.current = {good[12].x, good[12].y, 0.0};
  wall.first_step = 10;  // appears at step 10: the check respects existence windows
  const Obstacle walls[] = {wall};
  now.obstacles = walls;
  const VerifyResult r = verify(good);
  EXPECT_EQ(r.failed, VerifyCheck::Collision);
  EXPECT_GE(r.index, 10);
  EXPECT_EQ(r.obstacle, 0);
  const Obstacle gone[] = {[&] { Obstacle o = wall; o.first_step = 0; o.last_step = 2; return o; }()};
  now.obstacles = gone;
  EXPECT_TRUE(verify(good).ok());
}

TEST_F(VerifyTest, OffRoad) {
  now.obstacles = {};
  for (std::size_t i = 10; i < good.size(); ++i) good[i].y += 12.0;
  const VerifyResult r = verify(good);
  EXPECT_EQ(r.failed, VerifyCheck::OffRoad);
  EXPECT_EQ(r.index, 10);
}

}  // namespace
}  // namespace rtplan
