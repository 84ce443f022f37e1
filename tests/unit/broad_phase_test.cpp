// The broad phase (chunk circles, then step circles) only skips work: check_collisions
// finds the same first hit as an exhaustive search that runs the exact shape test at every
// step against every obstacle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "rtplan/collision_checker.hpp"
#include "rtplan/geometry.hpp"
#include "rtplan/obstacle_set.hpp"
#include "rtplan/swept_footprints.hpp"
#include "support/test_paths.hpp"

namespace rtplan {
namespace {

/// The box and the swept shape share a point.
bool meets(const OrientedBox& box, const SweptShape& sh) {
  if (!sh.capsule) return boxes_intersect(box, sh.box);
  Point2 c[4];
  box_corners(box, c);
  return capsule_intersects_polygon({sh.box.cx, sh.box.cy}, {sh.box.ux, sh.box.uy}, sh.box.half_width, c, 4);
}

/// The first (step, obstacle) whose exact shapes meet, steps in order, obstacles by index.
CollisionResult exhaustive(const CandidateGeometry& g, ObstacleSet& set, const FootprintSpec& spec) {
  CollisionResult res;
  SweptFootprints ego;
  for (std::size_t first = 0; first < g.points; first += kBroadChunk) {
    const std::size_t last = first + kBroadChunk < g.points ? first + kBroadChunk : g.points;
    sweep_footprints(g, spec, first, last, ego);
    for (std::size_t i = first; i < last; ++i)
      for (std::size_t k = 0; k < set.count; ++k) {
        if (!set.relevant[k] || set.step_r[k][i] < 0.0) continue;  // absent at this step
        const OrientedBox box = ego.box(g, i - first);
        bool meet = meets(box, set.swept_shape(k, i));
        if (meet && i > 0) {
          // Both seen in the same step: the footprint at t_i grown by its turn and bend,
          // against the obstacle's motion relative to the ego's.
          const double dx = g.x[i] - g.x[i - 1], dy = g.y[i] - g.y[i - 1];
          const double r = std::hypot(spec.half_length, spec.half_width);
          const double cth = g.hx[i - 1] * g.hx[i] + g.hy[i - 1] * g.hy[i];
          const double kap = std::max(std::fabs(g.kappa[i - 1]), std::fabs(g.kappa[i])) + spec.kappa_step;
          const double grow = r * (1.0 - std::sqrt(std::fabs(0.5 * (1.0 + cth)))) + kap * (dx * dx + dy * dy) * 0.125;
          const OrientedBox now{g.x[i], g.y[i], g.hx[i], g.hy[i], spec.half_length + grow, spec.half_width + grow};
          meet = meets(now, set.relative_swept_shape(k, i, dx, dy));
        }
        if (meet) {
          res.reason = RejectReason::Collision;
          res.step = static_cast<std::uint8_t>(i);
          res.obstacle = static_cast<std::int32_t>(k);
          return res;
        }
      }
  }
  return res;
}

/// A drive on an arc of curvature kappa at speed v from (10, y0) heading th0.
CandidateGeometry arc_drive(double y0, double th0, double v, double kappa, std::size_t n, double dt) {
  CandidateGeometry g;
  g.points = n;
  double x = 10.0, y = y0, th = th0;
  for (std::size_t i = 0; i < n; ++i) {
    g.x[i] = x;
    g.y[i] = y;
    g.hx[i] = std::cos(th);
    g.hy[i] = std::sin(th);
    g.kappa[i] = kappa;
    g.s[i] = x;
    g.d[i] = y;
    g.rel_sin[i] = std::sin(th);
    g.rel_cos[i] = std::cos(th);
    x += v * dt * std::cos(th + 0.5 * kappa * v * dt);
    y += v * dt * std::sin(th + 0.5 * kappa * v * dt);
    th += kappa * v * dt;
  }
  return g;
}

TEST(BroadPhase, FindsTheFirstHitAnExhaustiveSearchFinds) {
  ReferencePath path;
  ErrorDetail e;
  ASSERT_EQ(path.init(test::straight_path(300.0), ReferenceConfig{}, e), PlanStatus::Ok);
  auto set = std::make_unique<ObstacleSet>();
  const std::size_t n = 31;
  const double dt = 0.1;
  const FootprintSpec spec{4.508 / 2, 1.610 / 2, 0.04, 0.1};
  Road no_road;
  RoadStretches stretches;  // unused without a road
  std::mt19937_64 rng(20);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int hits = 0, late_hits = 0, skipped = 0;
  for (int c = 0; c < 3000; ++c) {
    const CandidateGeometry g = arc_drive(-2.0 + 4.0 * u(rng), -0.3 + 0.6 * u(rng), 3.0 + 20.0 * u(rng),
                                          -0.08 + 0.16 * u(rng), n, dt);
    std::vector<Obstacle> obs(8);
    for (std::size_t k = 0; k < obs.size(); ++k) {
      Obstacle& o = obs[k];
      o.shape.type = k % 4 == 3 ? ShapeType::Circle : ShapeType::Rectangle;
      o.shape.length = 0.3 + 4.0 * u(rng);
      o.shape.width = 0.3 + 1.5 * u(rng);
      o.shape.radius = 0.2 + 1.0 * u(rng);
      // Mostly beside the drive and moving with or across it, so hits are near misses.
      double x = 15.0 + 50.0 * u(rng), y = -8.0 + 16.0 * u(rng), th = 6.2 * u(rng) - 3.1;
      const double v = 12.0 * u(rng), turn = -0.2 + 0.4 * u(rng);
      o.first_step = static_cast<std::uint32_t>(u(rng) < 0.2 ? 5 : 0);
      for (std::size_t i = 0; i < n; ++i) {
        o.prediction.push_back({x, y, th});
        x += v * dt * std::cos(th);
        y += v * dt * std::sin(th);
        th += turn;
      }
    }
    ASSERT_EQ(set->validate(obs, e), PlanStatus::Ok) << e.what;
    // Half the cases with every obstacle in reach, half with a reach that leaves some out
    // (the broad phase runs over the relevant ones only and must name the right index).
    const double reach = c % 2 == 0 ? 1e9 : 20.0 + 40.0 * u(rng);
    set->prepare(obs, n, dt, path, {10.0, 0.0}, reach);
    skipped += set->relevant_count < set->count ? 1 : 0;
    const CollisionResult want = exhaustive(g, *set, spec);
    const CollisionResult got = check_collisions(g, *set, no_road, path, spec, stretches);
    ASSERT_EQ(got.reason, want.reason) << "case " << c;
    ASSERT_EQ(got.step, want.step) << "case " << c;
    ASSERT_EQ(got.obstacle, want.obstacle) << "case " << c;
    hits += want.reason == RejectReason::Collision ? 1 : 0;
    late_hits += want.reason == RejectReason::Collision && want.step >= kBroadChunk ? 1 : 0;
  }
  // Both outcomes occur, and hits beyond the first chunk (where the chunk circles matter).
  EXPECT_GT(hits, 300);
  EXPECT_LT(hits, 2700);
  EXPECT_GT(late_hits, 100);
  EXPECT_GT(skipped, 500);  // cases with obstacles out of reach among those in reach
}

}  // namespace
}  // namespace rtplan
