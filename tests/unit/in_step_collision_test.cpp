// The collision check sees ego and obstacle in the same step: a car closely behind or
// ahead in the same lane is not a collision, and every contact that the exact shapes make
// at some instant between two samples is still found (seeded property test against a
// fine sub-sampling in time).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "rtplan/collision_checker.hpp"
#include "rtplan/geometry.hpp"
#include "rtplan/obstacle_set.hpp"
#include "rtplan/road_stretches.hpp"
#include "support/test_paths.hpp"

namespace rtplan {
namespace {

constexpr double kDt = 0.1;
constexpr std::size_t kN = 31;
const FootprintSpec kSpec{4.508 / 2, 1.610 / 2, 0.04, 0.1};

struct Pose2 {
  double x, y, th;
};

/// The ego on an arc of curvature kappa at speed v from (x0, y0, th0), at time t.
Pose2 ego_at(double x0, double y0, double th0, double v, double kappa, double t) {
  if (std::fabs(kappa) < 1e-12) return {x0 + v * t * std::cos(th0), y0 + v * t * std::sin(th0), th0};
  const double th = th0 + kappa * v * t;
  return {x0 + (std::sin(th) - std::sin(th0)) / kappa, y0 - (std::cos(th) - std::cos(th0)) / kappa, th};
}

CandidateGeometry geometry_of(double x0, double y0, double th0, double v, double kappa) {
  CandidateGeometry g;
  g.points = kN;
  for (std::size_t i = 0; i < kN; ++i) {
    const Pose2 p = ego_at(x0, y0, th0, v, kappa, kDt * static_cast<double>(i));
    g.x[i] = p.x;
    g.y[i] = p.y;
    g.hx[i] = std::cos(p.th);
    g.hy[i] = std::sin(p.th);
    g.kappa[i] = kappa;
    g.s[i] = p.x;
    g.d[i] = p.y;
    g.rel_sin[i] = std::sin(p.th);
    g.rel_cos[i] = std::cos(p.th);
  }
  return g;
}

OrientedBox box_at(double x, double y, double th, double hl, double hw) {
  return {x, y, std::cos(th), std::sin(th), hl, hw};
}

struct InStepCollision : ::testing::Test {
  ReferencePath path;
  std::unique_ptr<ObstacleSet> set = std::make_unique<ObstacleSet>();
  Road no_road;
  RoadStretches stretches;
  void SetUp() override {
    ErrorDetail e;
    ASSERT_EQ(path.init(test::straight_path(1000.0), ReferenceConfig{}, e), PlanStatus::Ok);
  }
  CollisionResult check(const CandidateGeometry& g, const std::vector<Obstacle>& obs) {
    ErrorDetail e;
    EXPECT_EQ(set->validate(obs, e), PlanStatus::Ok);
    set->prepare(obs, kN, kDt, path, {g.x[0], g.y[0]}, 1e9);
    return check_collisions(g, *set, no_road, path, kSpec, stretches);
  }
};

Obstacle car_on_line(double x, double y, double v, double length = 5.0, double width = 2.0) {
  Obstacle o;
  o.shape.length = length;
  o.shape.width = width;
  for (std::size_t i = 0; i < kN; ++i) o.prediction.push_back({x + v * kDt * static_cast<double>(i), y, 0.0});
  return o;
}

TEST_F(InStepCollision, ACarCloselyBehindOrAheadAtTheSameSpeedIsNoCollision) {
  // 30 m/s, bumpers 1.0 m apart behind and 1.0 m apart ahead: each car moves 3 m a step,
  // so each one's swept shape reaches over the other's; they never touch.
  const CandidateGeometry g = geometry_of(100.0, 0.0, 0.0, 30.0, 0.0);
  const double gap = 1.0, reach = kSpec.half_length + 2.5 + gap;
  EXPECT_EQ(check(g, {car_on_line(100.0 - reach, 0.0, 30.0)}).reason, RejectReason::None);
  EXPECT_EQ(check(g, {car_on_line(100.0 + reach, 0.0, 30.0)}).reason, RejectReason::None);
  // Closing at 2 m/s from 1 m behind, it touches after 0.5 s: found at step 5 or 6.
  const CollisionResult r = check(g, {car_on_line(100.0 - reach, 0.0, 32.0)});
  EXPECT_EQ(r.reason, RejectReason::Collision);
  EXPECT_GE(r.step, 5);
  EXPECT_LE(r.step, 6);
}

TEST_F(InStepCollision, EveryContactBetweenTheSamplesIsFound) {
  std::mt19937_64 rng(45);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int contacts = 0;
  for (int c = 0; c < 1500; ++c) {
    const double v = 2.0 + 30.0 * u(rng), kappa = -0.05 + 0.1 * u(rng), th0 = -0.2 + 0.4 * u(rng);
    const CandidateGeometry g = geometry_of(100.0, 0.0, th0, v, kappa);
    // A rectangle near the drive, moving with it, against it or across it, turning a little.
    Obstacle o;
    o.shape.length = 1.0 + 5.0 * u(rng);
    o.shape.width = 0.5 + 2.0 * u(rng);
    double x = 100.0 - 20.0 + 80.0 * u(rng), y = -6.0 + 12.0 * u(rng), th = 6.2 * u(rng) - 3.1;
    const double vo = 35.0 * u(rng), turn = -0.05 + 0.1 * u(rng);
    for (std::size_t i = 0; i < kN; ++i) {
      o.prediction.push_back({x, y, th});
      x += vo * kDt * std::cos(th);
      y += vo * kDt * std::sin(th);
      th += turn;
    }
    // The first step at which the exact shapes touch at some instant of its interval
    // (ego on its arc, obstacle linear between its poses), sampled finely.
    int first = -1;
    for (std::size_t i = 0; i < kN && first < 0; ++i)
      for (int j = (i == 0 ? 40 : 1); j <= 40 && first < 0; ++j) {
        const double tau = j / 40.0, t = kDt * (static_cast<double>(i) - 1.0 + tau);
        const Pose2 e = ego_at(100.0, 0.0, th0, v, kappa, i == 0 ? 0.0 : t);
        const Pose& a = o.prediction[i == 0 ? 0 : i - 1];
        const Pose& b = o.prediction[i];
        const double f = i == 0 ? 1.0 : tau;
        const OrientedBox ob = box_at(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.theta + f * (b.theta - a.theta),
                                      0.5 * o.shape.length, 0.5 * o.shape.width);
        if (boxes_intersect(box_at(e.x, e.y, e.th, kSpec.half_length, kSpec.half_width), ob)) first = static_cast<int>(i);
      }
    const CollisionResult r = check(g, {o});
    if (first >= 0) {
      ++contacts;
      ASSERT_EQ(r.reason, RejectReason::Collision) << "case " << c << ": contact at step " << first << " missed";
      ASSERT_LE(r.step, first) << "case " << c;
    }
  }
  EXPECT_GT(contacts, 100);
}

}  // namespace
}  // namespace rtplan
