// The road model's limits where the boundaries are not smooth lines beside the path: a
// corner between two samples, and a path beyond its own boundary.
#include "rtplan/road.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace rtplan {
namespace {

std::unique_ptr<ReferencePath> straight(double length) {
  auto path = std::make_unique<ReferencePath>();
  ErrorDetail e;
  EXPECT_EQ(path->init(std::vector<Point2>{{0, 0}, {length, 0}}, ReferenceConfig{}, e), PlanStatus::Ok);
  return path;
}

TEST(RoadLimits, ACornerBetweenTwoSamplesIsNotCut) {
  // Samples every 0.5 m; the right boundary's spike (tip at x = 25.25, y = -0.6) lies
  // between the samples at 25.0 and 25.5, whose normals meet its flanks near y = -2.3.
  const auto path = straight(50.0);
  ASSERT_DOUBLE_EQ(path->ds(), 0.5);
  const std::vector<Point2> left{{0, 3}, {50, 3}};
  const std::vector<Point2> right{{0, -3}, {24.9, -3}, {25.25, -0.6}, {25.6, -3}, {50, -3}};
  auto road = std::make_unique<Road>();
  ErrorDetail e;
  ASSERT_EQ(road->init(*path, left, right, e), PlanStatus::Ok);
  double l = 0, r = 0;
  road->limits(25.25, l, r);
  EXPECT_GE(r, -0.6 - 1e-9);  // the limit reaches the tip: a footprint there is off the road
  road->limits(10.0, l, r);   // elsewhere unchanged
  EXPECT_NEAR(r, -3.0, 1e-9);
  EXPECT_NEAR(l, 3.0, 1e-9);
}

TEST(RoadLimits, APathBeyondItsBoundaryGetsTheLimitOnItsFarSide) {
  // The smoothed reference of a tight turn can cut inside the road: here the right
  // boundary runs 0.3 m left of the path. The right limit is +0.3 m there, not unlimited.
  const auto path = straight(50.0);
  const std::vector<Point2> left{{0, 3.5}, {50, 3.5}};
  const std::vector<Point2> right{{0, -1}, {20, -1}, {22, 0.3}, {28, 0.3}, {30, -1}, {50, -1}};
  auto road = std::make_unique<Road>();
  ErrorDetail e;
  ASSERT_EQ(road->init(*path, left, right, e), PlanStatus::Ok);
  double l = 0, r = 0;
  road->limits(25.0, l, r);
  EXPECT_NEAR(r, 0.3, 1e-9);
  EXPECT_NEAR(l, 3.5, 1e-9);
  const Point2 on_path[4] = {{27.25, 0.8}, {22.75, 0.8}, {22.75, -0.8}, {27.25, -0.8}};
  EXPECT_FALSE(road->contains(*path, on_path, 4, 25.0, 0.1));
  const Point2 left_of_it[4] = {{27.25, 2.2}, {22.75, 2.2}, {22.75, 0.6}, {27.25, 0.6}};
  EXPECT_TRUE(road->contains(*path, left_of_it, 4, 25.0, 0.0));
}

}  // namespace
}  // namespace rtplan
