// The ego's swept boxes in closed form: each encloses both footprints of its step (and
// no more than the box around their corners does, but for the bulge and the sagitta).
#include "rtplan/swept_footprints.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rtplan/geometry.hpp"

namespace rtplan {
namespace {

/// A random smooth drive: heading changes up to 0.3 rad per step, speed 0 to 15 m/s.
CandidateGeometry random_drive(std::mt19937& rng, std::size_t n, double dt) {
  std::uniform_real_distribution<double> turn(-0.3, 0.3), speed(0.0, 15.0), start(-50.0, 50.0);
  CandidateGeometry g;
  g.points = n;
  double x = start(rng), y = start(rng), th = turn(rng) * 10.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dth = turn(rng), v = speed(rng);
    g.x[i] = x;
    g.y[i] = y;
    g.hx[i] = std::cos(th);
    g.hy[i] = std::sin(th);
    g.kappa[i] = v > 0.1 ? dth / (v * dt) : 0.0;
    g.kappa[i] = g.kappa[i] > 0.2 ? 0.2 : (g.kappa[i] < -0.2 ? -0.2 : g.kappa[i]);
    x += v * dt * std::cos(th + 0.5 * dth);
    y += v * dt * std::sin(th + 0.5 * dth);
    th += dth;
  }
  return g;
}

TEST(SweptFootprints, EachBoxIsTheBoxAroundBothFootprintsGrownByBulgeAndSagitta) {
  // Seeded property over 500 drives of 31 steps, in chunks as the collision check makes
  // them: every corner of the footprints at t_{i-1} and t_i lies inside box i, and box i is
  // the box along the heading at t_i around those 8 corners (enclosing_box), grown by
  // radius (1 - cos(dtheta / 2)) + kappa ds^2 / 8 on each side.
  std::mt19937 rng(5);
  const FootprintSpec spec{4.508 / 2, 1.610 / 2, 0.04, 0.1};
  const double radius = std::sqrt(spec.half_length * spec.half_length + spec.half_width * spec.half_width);
  for (int run = 0; run < 500; ++run) {
    const CandidateGeometry g = random_drive(rng, 31, 0.1);
    for (std::size_t first = 0; first < g.points; first += kBroadChunk) {
      const std::size_t last = first + kBroadChunk < g.points ? first + kBroadChunk : g.points;
      SweptFootprints sw;
      sweep_footprints(g, spec, first, last, sw);
      ASSERT_EQ(sw.first, first);
      ASSERT_EQ(sw.count, last - first);
      for (std::size_t i = first; i < last; ++i) {
        const OrientedBox b = sw.box(g, i - first);
        Point2 pts[8];
        footprint_corners(g, i, spec, pts);
        footprint_corners(g, i == 0 ? 0 : i - 1, spec, pts + 4);
        Point2 hull[4];
        box_corners(b, hull);
        for (const Point2& p : pts) EXPECT_NEAR(point_polygon_distance(p, hull, 4), 0.0, 1e-9) << "step " << i;
        const OrientedBox tight = enclosing_box(pts, 8, g.hx[i], g.hy[i]);
        double grow = 0.0;
        if (i > 0) {
          const double c = g.hx[i - 1] * g.hx[i] + g.hy[i - 1] * g.hy[i];
          const double dx = g.x[i] - g.x[i - 1], dy = g.y[i] - g.y[i - 1];
          const double kappa = std::fmax(std::fabs(g.kappa[i - 1]), std::fabs(g.kappa[i])) + spec.kappa_step;
          grow = radius * (1.0 - std::sqrt(std::fmax(0.0, 0.5 * (1.0 + c)))) + kappa * (dx * dx + dy * dy) * 0.125;
        }
        EXPECT_NEAR(b.cx, tight.cx, 1e-9) << "step " << i;
        EXPECT_NEAR(b.cy, tight.cy, 1e-9) << "step " << i;
        EXPECT_NEAR(b.half_length, tight.half_length + grow, 1e-9) << "step " << i;
        EXPECT_NEAR(b.half_width, tight.half_width + grow, 1e-9) << "step " << i;
        EXPECT_NEAR(sw.radius[i - first], std::hypot(b.half_length, b.half_width), 1e-12) << "step " << i;
      }
    }
  }
}

}  // namespace
}  // namespace rtplan
