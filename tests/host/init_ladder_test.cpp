// sim::init_with_ladder: a reference without planner settings (a CommonRoad route, an
// Autoware Path) gets the preparation its centre line needs, one relaxation at a time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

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
