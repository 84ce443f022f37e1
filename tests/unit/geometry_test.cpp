#include "rtplan/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace rtplan {
namespace {

OrientedBox box(double cx, double cy, double angle, double hl, double hw) {
  return {cx, cy, std::cos(angle), std::sin(angle), hl, hw};
}

TEST(Geometry, TouchingBoxesIntersect) {
  EXPECT_TRUE(boxes_intersect(box(0, 0, 0, 1, 1), box(2, 0, 0, 1, 1)));   // edges touch at x = 1
  EXPECT_TRUE(boxes_intersect(box(0, 0, 0, 1, 1), box(2, 2, 0, 1, 1)));   // corners touch at (1, 1)
}

TEST(Geometry, SeparatedByTinyGapDoNotIntersect) {
  EXPECT_FALSE(boxes_intersect(box(0, 0, 0, 1, 1), box(2.0 + 1e-9, 0, 0, 1, 1)));
  EXPECT_FALSE(boxes_intersect(box(0, 0, 0, 1, 1), box(0, 2.0 + 1e-9, 0, 1, 1)));
}

TEST(Geometry, OneInsideTheOther) {
  EXPECT_TRUE(boxes_intersect(box(0, 0, 0.3, 5, 5), box(0.5, 0.2, 1.0, 0.5, 0.2)));
  EXPECT_TRUE(boxes_intersect(box(0.5, 0.2, 1.0, 0.5, 0.2), box(0, 0, 0.3, 5, 5)));
}

TEST(Geometry, RotatedBoxesNeedTheirOwnAxes) {
  // A 45 deg box whose corner points at a square: the axis-aligned bounds overlap, but the
  // square's edge axes do not separate them; the rotated box's axes do.
  const double s = std::sqrt(0.5);
  EXPECT_FALSE(boxes_intersect(box(0, 0, 0, 1, 1), box(2.0 + s + 0.01, 2.0 + s + 0.01, M_PI / 4, 1, 1)));
  EXPECT_TRUE(boxes_intersect(box(0, 0, 0, 1, 1), box(1.0 + s - 0.01, 0.0, M_PI / 4, 1, 1)));
}

TEST(Geometry, CircleAgainstBox) {
  Point2 c[4];
  box_corners(box(0, 0, 0, 2, 1), c);
  EXPECT_TRUE(capsule_intersects_polygon({3.0, 0.0}, {3.0, 0.0}, 1.0, c, 4));          // touches the edge x = 2
  EXPECT_FALSE(capsule_intersects_polygon({3.0 + 1e-9, 0.0}, {3.0 + 1e-9, 0.0}, 1.0, c, 4));
  // Near a corner the distance is Euclidean, not per axis.
  EXPECT_FALSE(capsule_intersects_polygon({2.8, 1.8}, {2.8, 1.8}, 1.0, c, 4));  // corner distance 1.13
  EXPECT_TRUE(capsule_intersects_polygon({2.6, 1.6}, {2.6, 1.6}, 1.0, c, 4));   // 0.85
  EXPECT_TRUE(capsule_intersects_polygon({0.1, 0.1}, {0.1, 0.1}, 0.01, c, 4));  // centre inside
}

TEST(Geometry, CapsuleCrossingABoxIsDetected) {
  Point2 c[4];
  box_corners(box(0, 0, 0, 0.1, 0.1), c);
  // A thin capsule crossing the box entirely, endpoints far outside.
  EXPECT_TRUE(capsule_intersects_polygon({-10, 0.05}, {10, 0.05}, 0.01, c, 4));
  EXPECT_FALSE(capsule_intersects_polygon({-10, 0.2}, {10, 0.2}, 0.05, c, 4));
}

TEST(Geometry, EnclosingBoxContainsAllPoints) {
  const Point2 pts[5] = {{0, 0}, {3, 1}, {-1, 2}, {2, -2}, {0.5, 0.5}};
  const double a = 0.4;
  const OrientedBox b = enclosing_box(pts, 5, std::cos(a), std::sin(a));
  Point2 c[4];
  box_corners(b, c);
  for (const Point2& p : pts) EXPECT_NEAR(point_polygon_distance(p, c, 4), 0.0, 1e-12);
}

TEST(Geometry, BoxesIntersectAsTheirCornerPolygonsDo) {
  // Seeded property: the closed-form box test (four axes) against the polygon test on the
  // boxes' corners, for boxes of random size, heading and place; they may differ only
  // where the boxes are within rounding of touching (moving one by 1e-9 m along the line
  // of centres, either way, changes the polygons' answer).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-6.0, 6.0), ang(-M_PI, M_PI), half(0.05, 3.0);
  int hits = 0, misses = 0;
  for (int k = 0; k < 50000; ++k) {
    const OrientedBox a = box(pos(rng), pos(rng), ang(rng), half(rng), half(rng));
    const OrientedBox b = box(pos(rng), pos(rng), ang(rng), half(rng), half(rng));
    Point2 ca[4], cb[4];
    box_corners(a, ca);
    box_corners(b, cb);
    const bool polygons = polygons_intersect(ca, 4, cb, 4);
    const bool closed = boxes_intersect(a, b);
    if (closed != polygons) {
      const double dx = b.cx - a.cx, dy = b.cy - a.cy, len = std::sqrt(dx * dx + dy * dy);
      OrientedBox nearer = b, farther = b;
      nearer.cx -= 1e-9 * dx / len;
      nearer.cy -= 1e-9 * dy / len;
      farther.cx += 1e-9 * dx / len;
      farther.cy += 1e-9 * dy / len;
      Point2 cn[4], cf[4];
      box_corners(nearer, cn);
      box_corners(farther, cf);
      EXPECT_TRUE(polygons_intersect(ca, 4, cn, 4) && !polygons_intersect(ca, 4, cf, 4)) << "pair " << k;
    }
    (closed ? hits : misses) += 1;
  }
  EXPECT_GT(hits, 5000);  // both outcomes are well represented
  EXPECT_GT(misses, 5000);
}

}  // namespace
}  // namespace rtplan
