// Planner::verify on hand-built good and bad trajectories: one test per check.
#include <gtest/gtest.h>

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
  good[3].y = NAN;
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

TEST_F(VerifyTest, YawRate) {
  for (std::size_t i = 5; i < good.size(); ++i) good[i].theta += 2.0;  // the limit is kappa_max v dt, about 1 rad here
  EXPECT_EQ(verify(good).failed, VerifyCheck::YawRate);
  EXPECT_EQ(verify(good).index, 5);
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
