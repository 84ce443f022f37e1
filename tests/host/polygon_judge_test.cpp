#include "sim/polygon_judge.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <cmath>
#include <random>
#include <vector>

namespace rtplan::sim {
namespace {

using Poly = std::vector<Point2>;

Poly square(double x, double y, double half) { return {{x - half, y - half}, {x + half, y - half}, {x + half, y + half}, {x - half, y + half}}; }

TEST(PolygonJudge, FootprintCornersAreTheBoxTurnedByTheHeading) {
  const auto c = footprint_corners(1.0, 2.0, M_PI / 2, 4.0, 2.0);  // pointing +y: 4 m along y, 2 m across
  EXPECT_NEAR(c[0].x, 0.0, 1e-12);  // front left
  EXPECT_NEAR(c[0].y, 4.0, 1e-12);
  EXPECT_NEAR(c[2].x, 2.0, 1e-12);  // rear right
  EXPECT_NEAR(c[2].y, 0.0, 1e-12);
}

TEST(PolygonJudge, TouchingMeetsAndAnyGapDoesNot) {
  EXPECT_TRUE(polygons_meet(square(0, 0, 1), square(2, 0, 1)));       // a shared edge
  EXPECT_TRUE(polygons_meet(square(0, 0, 1), square(2, 2, 1)));       // a shared corner
  EXPECT_FALSE(polygons_meet(square(0, 0, 1), square(2.001, 0, 1)));  // 1 mm apart
  EXPECT_NEAR(polygon_distance(square(0, 0, 1), square(2.001, 0, 1)), 0.001, 1e-12);
  EXPECT_TRUE(polygons_meet(square(0, 0, 1), square(0, 0, 0.1)));     // one inside the other, no edge crossing
  EXPECT_EQ(polygon_distance(square(0, 0, 0.1), square(0, 0, 1)), 0.0);
}

TEST(PolygonJudge, ANonConvexObstacleIsJudgedByItsShapeNotItsHull) {
  // An L: the car stands in the notch, 2 m from both of its arms. A convex test (the
  // planner's separating axes) would see it inside the hull.
  const Poly l{{0, 0}, {10, 0}, {10, 2}, {2, 2}, {2, 10}, {0, 10}};
  const Poly car = square(5, 5, 1);
  EXPECT_FALSE(polygons_meet(l, car));
  EXPECT_NEAR(polygon_distance(l, car), 2.0, 1e-12);  // its lower edge y = 4 to the arm's top y = 2
  EXPECT_TRUE(polygons_meet(l, square(1, 5, 0.5)));  // inside the upright arm
}

TEST(PolygonJudge, DistanceAgreesWithSampledBoundariesOnRandomBoxes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-6.0, 6.0), ang(-M_PI, M_PI), len(0.5, 5.0);
  for (int k = 0; k < 300; ++k) {
    const auto a = footprint_corners(0.0, 0.0, ang(rng), len(rng), len(rng));
    const auto b = footprint_corners(pos(rng), pos(rng), ang(rng), len(rng), len(rng));
    const double d = polygon_distance(a, b);
    // The distance between boundary samples bounds it from above and meets it within the spacing.
    double sampled = std::numeric_limits<double>::infinity();
    const auto walk = [](const std::array<Point2, 4>& p, int i) {
      const int e = i / 200, j = (e + 1) % 4;
      const double u = (i % 200) / 200.0;
      return Point2{p[e].x + u * (p[j].x - p[e].x), p[e].y + u * (p[j].y - p[e].y)};
    };
    for (int i = 0; i < 800; i += 4)
      for (int j = 0; j < 800; j += 4) {
        const Point2 p = walk(a, i), q = walk(b, j);
        sampled = std::fmin(sampled, std::hypot(p.x - q.x, p.y - q.y));
      }
    if (d > 0.0) {
      EXPECT_LE(d, sampled + 1e-9) << k;
      EXPECT_GE(d, sampled - 0.2) << k;  // the samples are at most 0.1 m apart
    }
    EXPECT_EQ(d == 0.0, polygons_meet(a, b)) << k;
  }
}

}  // namespace
}  // namespace rtplan::sim
