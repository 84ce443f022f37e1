// The obstacles as the checks see them: the broad phase's step circles hold the swept
// shapes the narrow phase tests, however the obstacle turns between two steps.
#include "rtplan/obstacle_set.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "rtplan/geometry.hpp"
#include "support/test_paths.hpp"

namespace rtplan {
namespace {

TEST(ObstacleSet, EachStepCircleHoldsItsSweptShape) {
  // Seeded property: rectangles, convex polygons and circles with predictions that move up
  // to 4 m and turn up to 3 rad per step (headings also across +-pi): every corner of the
  // swept box (or every point of the capsule) lies within the step's circle.
  auto path = std::make_unique<ReferencePath>();
  ErrorDetail e;
  ASSERT_EQ(path->init(test::straight_path(200.0), ReferenceConfig{}, e), PlanStatus::Ok);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(0.0, 150.0), step(-4.0, 4.0), turn(-3.0, 3.0), size(0.2, 6.0),
      unit(-1.0, 1.0);
  const std::size_t n = 31;
  auto set = std::make_unique<ObstacleSet>();
  int tested = 0;
  for (int run = 0; run < 300; ++run) {
    std::vector<Obstacle> obs(3);
    obs[0].shape.type = ShapeType::Rectangle;
    obs[0].shape.length = size(rng);
    obs[0].shape.width = size(rng);
    obs[1].shape.type = ShapeType::Polygon;  // a triangle around the centre, off-centre
    for (const Point2 v : {Point2{2.0 + unit(rng), -0.5}, Point2{-1.0, 1.5 + unit(rng)}, Point2{-1.5, -1.0}})
      obs[1].shape.vertices.push_back(v);
    obs[2].shape.type = ShapeType::Circle;
    obs[2].shape.radius = 0.5 * size(rng);
    for (Obstacle& o : obs) {
      double x = pos(rng), y = unit(rng) * 5.0, th = 3.1 * unit(rng);
      for (std::size_t i = 0; i < n; ++i) {
        o.prediction.push_back({x, y, th});
        x += step(rng);
        y += step(rng);
        th += turn(rng);
        if (th > M_PI) th -= 2.0 * M_PI;
        if (th < -M_PI) th += 2.0 * M_PI;
      }
    }
    ASSERT_EQ(set->validate(obs, e), PlanStatus::Ok) << e.what;
    set->prepare(obs, n, 0.1, *path, {75.0, 0.0}, 1e9);
    for (std::size_t k = 0; k < obs.size(); ++k)
      for (std::size_t i = 0; i < n; ++i) {
        const SweptShape& sh = set->swept_shape(k, i);
        const double bx = set->step_x[k][i], by = set->step_y[k][i], br = set->step_r[k][i];
        ASSERT_GE(br, 0.0);
        if (sh.capsule) {  // both ends' discs
          for (const Point2 p : {Point2{sh.box.cx, sh.box.cy}, Point2{sh.box.ux, sh.box.uy}})
            EXPECT_LE(std::hypot(p.x - bx, p.y - by) + sh.box.half_width, br) << "obstacle " << k << " step " << i;
        } else {
          Point2 c[4];
          box_corners(sh.box, c);
          for (const Point2& p : c) EXPECT_LE(std::hypot(p.x - bx, p.y - by), br) << "obstacle " << k << " step " << i;
        }
        ++tested;
      }
  }
  EXPECT_EQ(tested, 300 * 3 * 31);
}

TEST(ObstacleSet, AStandingObstacleHasEachStepsOwnProjection) {
  // Standing obstacles keep their projection from step to step: the same s and d as a fresh
  // projection of each step's centre, on a curved path, for obstacles that stand throughout,
  // stop half way, leave the frame and come back, or exist for some steps only.
  auto path = std::make_unique<ReferencePath>();
  ErrorDetail e;
  ASSERT_EQ(path->init(test::sine_path(6.0, 60.0, 200.0), ReferenceConfig{}, e), PlanStatus::Ok);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> along(10.0, 180.0), across(-7.0, 7.0), unit(0.0, 1.0);
  const std::size_t n = 31;
  auto set = std::make_unique<ObstacleSet>();
  int standing = 0;
  for (int run = 0; run < 200; ++run) {
    std::vector<Obstacle> obs(4);
    for (std::size_t k = 0; k < obs.size(); ++k) {
      Obstacle& o = obs[k];
      double x = along(rng), y = across(rng);
      const std::size_t stop = k == 0 ? 0 : static_cast<std::size_t>(unit(rng) * n);
      for (std::size_t i = 0; i < n; ++i) {
        o.prediction.push_back({x, y, 0.3});
        if (i < stop) x += 1.0;
        if (k == 2 && i == 10) y += 9.0;  // out of the projection tube
        if (k == 2 && i == 20) y -= 9.0;  // and back
      }
      if (k == 3) {
        o.first_step = static_cast<std::uint8_t>(unit(rng) * 10);
        o.last_step = static_cast<std::uint8_t>(20 + unit(rng) * 10);
      }
    }
    ASSERT_EQ(set->validate(obs, e), PlanStatus::Ok) << e.what;
    set->prepare(obs, n, 0.1, *path, {100.0, 0.0}, 1e9);
    for (std::size_t k = 0; k < obs.size(); ++k)
      for (std::size_t i = obs[k].first_step; i < n && i <= obs[k].last_step; ++i) {
        Projection pr;
        const bool inside = path->project_chord(set->cx[k][i], set->cy[k][i], -1.0, pr) == PlanStatus::Ok;
        ASSERT_EQ(set->s[k][i] < kFarAway, inside) << "run " << run << " obstacle " << k << " step " << i;
        if (!inside) continue;
        EXPECT_EQ(set->s[k][i], pr.s) << "run " << run << " obstacle " << k << " step " << i;
        EXPECT_EQ(set->d[k][i], pr.d) << "run " << run << " obstacle " << k << " step " << i;
        standing += i > 0 && set->cx[k][i] == set->cx[k][i - 1] ? 1 : 0;
      }
  }
  EXPECT_GT(standing, 2000);
}

}  // namespace
}  // namespace rtplan
