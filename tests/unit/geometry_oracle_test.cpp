// Randomised test of the convex intersection against Boost.Geometry as the oracle (tests
// only; the core never uses Boost).
#include <gtest/gtest.h>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <cmath>
#include <random>

#include "rtplan/geometry.hpp"

namespace rtplan {
namespace {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint>;

BPolygon to_boost(const Point2* p, std::size_t n) {
  BPolygon poly;
  for (std::size_t i = 0; i < n; ++i) bg::append(poly.outer(), BPoint(p[i].x, p[i].y));
  bg::append(poly.outer(), BPoint(p[0].x, p[0].y));
  bg::correct(poly);
  return poly;
}

/// A random convex polygon: a random box or a regular-ish polygon with jittered angles.
std::size_t random_convex(std::mt19937_64& rng, Point2* out) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double cx = -3 + 6 * u(rng), cy = -3 + 6 * u(rng), r = 0.3 + 2 * u(rng), rot = 6.283 * u(rng);
  const std::size_t n = 3 + static_cast<std::size_t>(u(rng) * 6);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = rot + 6.283185307179586 * (static_cast<double>(i) + 0.4 * u(rng)) / static_cast<double>(n);
    out[i] = {cx + r * std::cos(a), cy + r * 0.6 * std::sin(a)};
  }
  return n;
}

TEST(GeometryOracle, ConvexIntersectionAgreesWithBoostGeometry) {
  std::mt19937_64 rng(11);
  int hits = 0, agree = 0;
  const int cases = 20000;
  for (int c = 0; c < cases; ++c) {
    Point2 a[16], b[16];
    const std::size_t n = random_convex(rng, a), m = random_convex(rng, b);
    const bool ours = polygons_intersect(a, n, b, m);
    const bool oracle = bg::intersects(to_boost(a, n), to_boost(b, m));
    if (ours == oracle) {
      ++agree;
    } else {
      // Disagreement is acceptable only at touching distance (floating-point boundary).
      const double gap = bg::distance(to_boost(a, n), to_boost(b, m));
      EXPECT_LT(gap, 1e-9) << "case " << c << ": ours " << ours << " oracle " << oracle;
    }
    hits += oracle ? 1 : 0;
  }
  std::printf("oracle: %d of %d cases intersect, %d agree\n", hits, cases, agree);
  EXPECT_GT(hits, cases / 10);
  EXPECT_LT(hits, cases * 9 / 10);
}

TEST(GeometryOracle, CircleDistanceAgreesWithBoostGeometry) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int c = 0; c < 5000; ++c) {
    Point2 a[16];
    const std::size_t n = random_convex(rng, a);
    const Point2 p{u(rng), u(rng)};
    const double oracle = bg::within(BPoint(p.x, p.y), to_boost(a, n)) ? 0.0 : bg::distance(BPoint(p.x, p.y), to_boost(a, n));
    EXPECT_NEAR(point_polygon_distance(p, a, n), oracle, 1e-9) << "case " << c;
  }
}

}  // namespace
}  // namespace rtplan
