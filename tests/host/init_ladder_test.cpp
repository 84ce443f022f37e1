// sim::init_with_ladder: a reference without planner settings (a CommonRoad route, an
// Autoware Path) gets the preparation its centre line needs, one relaxation at a time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <vector>

#include "commonroad/loader.hpp"
#include "lane_along.hpp"
#include "sim/closed_loop.hpp"
#include "sim/init_ladder.hpp"

namespace rtplan::sim {
namespace {

/// 30 m straight, a left turn of `radius` [m] through `angle` [rad], 30 m straight; 0.5 m apart.
std::vector<Point2> turn(double radius, double angle) {
  std::vector<Point2> p;
  for (double x = 0.0; x < 30.0; x += 0.5) p.push_back({x, 0.0});
  for (double a = 0.0; a < angle; a += 0.5 / radius) p.push_back({30.0 + radius * std::sin(a), radius * (1.0 - std::cos(a))});
  const Point2 end{30.0 + radius * std::sin(angle), radius * (1.0 - std::cos(angle))};
  for (double d = 0.0; d <= 30.0; d += 0.5) p.push_back({end.x + d * std::cos(angle), end.y + d * std::sin(angle)});
  return p;
}

TEST(InitLadder, AGentlePathKeepsTheConfiguration) {
  auto planner = std::make_unique<Planner>();
  PlannerConfig cfg;
  const std::vector<Point2> path = turn(60.0, std::numbers::pi / 2);
  ASSERT_EQ(init_with_ladder(*planner, cfg, path, {}, {}), PlanStatus::Ok);
  EXPECT_EQ(cfg.reference.kappa_max, PlannerConfig{}.reference.kappa_max);
  EXPECT_EQ(cfg.reference.smoothing_length, PlannerConfig{}.reference.smoothing_length);
}

TEST(InitLadder, ATightTurnIsSmoothedOrBoundedHigherNotCut) {
  auto planner = std::make_unique<Planner>();
  const std::vector<Point2> path = turn(6.0, std::numbers::pi / 2);
  ASSERT_EQ(planner->init(PlannerConfig{}, path), PlanStatus::PathCurvatureTooHigh);
  PlannerConfig cfg;
  ASSERT_EQ(init_with_ladder(*planner, cfg, path, {}, {}), PlanStatus::Ok);
  const PlannerConfig base;
  EXPECT_TRUE(cfg.reference.smoothing_length > base.reference.smoothing_length || cfg.reference.kappa_max > base.reference.kappa_max);
  EXPECT_EQ(cfg.reference.keep_curves, PlannerConfig{}.reference.keep_curves);  // the turn is followed, not cut
  EXPECT_TRUE(planner->initialized());
}

/// A quarter turn of 5 m radius (kappa 0.2) on a road `half_width` [m] each side of it,
/// prepared by the ladder: the configuration it settled on, and how far the turn's middle
/// lies from the reference [m].
struct QuarterTurn {
  PlannerConfig cfg;
  double miss_at_middle = 0.0;
};
QuarterTurn quarter_turn_on_road(double half_width) {
  const double radius = 5.0;
  const std::vector<Point2> path = turn(radius, std::numbers::pi / 2);
  const commonroad::Lanelet road = test::lane_along(1, path, 2.0 * half_width);
  auto planner = std::make_unique<Planner>();
  QuarterTurn out;
  EXPECT_EQ(init_with_ladder(*planner, out.cfg, path, road.left, road.right), PlanStatus::Ok);
  const double c = std::sqrt(0.5);
  Projection p;
  EXPECT_EQ(planner->reference_path().project(30.0 + radius * c, radius * (1.0 - c), p), PlanStatus::Ok);
  out.miss_at_middle = std::fabs(p.d);
  return out;
}

TEST(InitLadder, ATightTurnLaneIsFollowedUnderAHigherBoundNotSmoothedOff) {
  // In a lane 2.4 m wide: smoothed over 16 m until it meets the default bound, the reference
  // runs so far inside the turn that a car centred on it is off the lane; under the 0.3 1/m
  // rung it follows the turn.
  const QuarterTurn t = quarter_turn_on_road(1.2);
  EXPECT_TRUE(t.cfg.reference.keep_curves);
  EXPECT_GT(t.cfg.reference.kappa_max, PlannerConfig{}.reference.kappa_max);
  EXPECT_EQ(t.cfg.reference.smoothing_length, PlannerConfig{}.reference.smoothing_length);
  // The fit moves it out of the turn's middle only by what the car's corners need.
  EXPECT_LT(t.miss_at_middle, 0.3);
}

TEST(InitLadder, ATurnCutWhereTheRoadHasRoomKeepsItsSmoothing) {
  // On a road 12 m wide: the car centred on the smoothed reference stays on the road, and the
  // smoother, faster line is kept (and its 5 m tube).
  const QuarterTurn t = quarter_turn_on_road(6.0);
  EXPECT_GT(t.cfg.reference.smoothing_length, PlannerConfig{}.reference.smoothing_length);
  EXPECT_EQ(t.cfg.reference.projection_width, PlannerConfig{}.reference.projection_width);
  EXPECT_GT(t.miss_at_middle, 0.25);
}

TEST(InitLadder, TheTurnLanesOfARealJunctionAreDrivenOnAReferenceThatFollowsThem) {
  // CHN_Sha-4_7 (scenarios-large): a right turn of about 6 m radius in a lane 2.5 m wide.
  // Smoothed over 16 m the reference ran half a metre inside the turn, no candidate fit the
  // lane past its entry, and the car stood there until the goal's time ran out.
  const std::string file = std::string(RTPLAN_SHARED_LARGE_SCENARIOS) + "/CHN_Sha-4_7_T-1.xml";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no shared scenarios";
  const commonroad::Scenario s = commonroad::load_scenario(file);
  const SimResult res = run_closed_loop(s, 0, {});
  EXPECT_EQ(res.outcome, RunOutcome::GoalReached) << res.message;
  EXPECT_GT(res.config.reference.kappa_max, PlannerConfig{}.reference.kappa_max);
  EXPECT_LE(res.config.reference.smoothing_length, PlannerConfig{}.reference.smoothing_length);
}

TEST(InitLadder, AUTurnOfTwoAndAHalfMetresIsFollowedInANarrowTubeNotCut) {
  // A U-turn lanelet of 2.8 m radius (kappa 0.36, the legs 5.6 m apart): above the 0.3 1/m
  // rung, and plain averaging cuts it (CHN_Qingdao-11_3 with a recorded car as the ego was
  // an error, PathCurvatureTooHigh).
  const double radius = 2.8;
  const std::vector<Point2> path = turn(radius, std::numbers::pi);
  auto planner = std::make_unique<Planner>();
  PlannerConfig cfg;
  ASSERT_EQ(init_with_ladder(*planner, cfg, path, {}, {}), PlanStatus::Ok);
  EXPECT_TRUE(cfg.reference.keep_curves);
  EXPECT_EQ(cfg.reference.kappa_max, 0.4);
  EXPECT_LE(cfg.reference.projection_width, 2.0);
  // The turn's apex is where the centre line has it (plain averaging pulls it in by metres).
  const ReferencePath& ref = planner->reference_path();
  double apex = 0.0;
  for (double s = 0.0; s <= ref.length(); s += 0.25) apex = std::max(apex, ref.eval(s).x);
  EXPECT_NEAR(apex, 30.0 + radius, 0.15);
}

TEST(InitLadder, ATubeNarrowsForAPathBackBesideItselfNoFurtherThanAsked) {
  // 60 m east, round a loop of radius 12 m to the left, 60 m west 3 m beside the way out:
  // only a tube narrower than 1.5 m keeps the two legs apart.
  std::vector<Point2> path;
  for (double x = 0.0; x < 60.0; x += 0.5) path.push_back({x, 0.0});
  for (double a = 0.0; a < std::numbers::pi; a += 0.5 / 12.0)
    path.push_back({60.0 + 12.0 * std::sin(a), 12.0 - 12.0 * std::cos(a)});
  for (double x = 60.0; x > 0.0; x -= 0.5) path.push_back({x, 24.0 - 21.0 * std::min(1.0, (60.0 - x) / 20.0)});
  auto planner = std::make_unique<Planner>();
  PlannerConfig cfg;
  ASSERT_EQ(init_with_ladder(*planner, cfg, path, {}, {}), PlanStatus::Ok);
  EXPECT_LT(cfg.reference.projection_width, 1.5);
  cfg = PlannerConfig{};
  EXPECT_EQ(init_with_ladder(*planner, cfg, path, {}, {}, 3.0), PlanStatus::PathSelfIntersecting);
  EXPECT_EQ(cfg.reference.projection_width, 3.0);
}

TEST(InitLadder, WhatNoRelaxationFixesIsReturned) {
  auto planner = std::make_unique<Planner>();
  PlannerConfig cfg;
  const std::vector<Point2> one{{0.0, 0.0}};
  EXPECT_EQ(init_with_ladder(*planner, cfg, one, {}, {}), PlanStatus::PathTooShort);
  EXPECT_FALSE(planner->initialized());
}

}  // namespace
}  // namespace rtplan::sim
