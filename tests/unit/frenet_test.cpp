#include "rtplan/frenet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "rtplan/portable_math.hpp"
#include "support/test_paths.hpp"

namespace rtplan {
namespace {

std::unique_ptr<ReferencePath> make_path(const std::vector<Point2>& pts) {
  auto path = std::make_unique<ReferencePath>();
  ErrorDetail detail;
  ReferenceConfig config;
  EXPECT_EQ(path->init(pts, config, detail), PlanStatus::Ok) << detail.what;
  return path;
}

TEST(Frenet, RoundTripOnCurvedPathsWithinMicrometre) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const auto& pts : {test::circle_path(30.0, 2.0), test::sine_path(4.0, 70.0, 150.0)}) {
    auto path = make_path(pts);
    for (int i = 0; i < 2000; ++i) {
      FrenetState f;
      f.s = 5.0 + u(rng) * (path->length() - 10.0);
      f.d = -3.0 + 6.0 * u(rng);
      f.s_dot = 1.0 + 25.0 * u(rng);
      f.s_ddot = -3.0 + 6.0 * u(rng);
      f.d_dot = -1.5 + 3.0 * u(rng);
      f.d_ddot = -1.0 + 2.0 * u(rng);
      const RefPoint r = path->eval(f.s);
      const CartesianState c = to_cartesian(r, f);
      Projection p;
      ASSERT_EQ(path->project(c.x, c.y, p), PlanStatus::Ok);
      FrenetState g;
      ASSERT_EQ(to_frenet(p, c, g), PlanStatus::Ok);
      EXPECT_NEAR(g.s, f.s, 1e-6);
      EXPECT_NEAR(g.d, f.d, 1e-6);
      EXPECT_NEAR(g.s_dot, f.s_dot, 1e-6);
      EXPECT_NEAR(g.d_dot, f.d_dot, 1e-6);
      EXPECT_NEAR(g.s_ddot, f.s_ddot, 1e-6);
      EXPECT_NEAR(g.d_ddot, f.d_ddot, 1e-6);
    }
  }
}

/// A smooth Frenet motion and its exact Cartesian image at time t.
CartesianState motion(const ReferencePath& path, double t, FrenetState* out = nullptr) {
  FrenetState f;
  f.s = 10.0 + 8.0 * t + 0.3 * t * t;
  f.s_dot = 8.0 + 0.6 * t;
  f.s_ddot = 0.6;
  f.d = 1.5 * std::sin(0.7 * t);
  f.d_dot = 1.05 * std::cos(0.7 * t);
  f.d_ddot = -0.735 * std::sin(0.7 * t);
  if (out != nullptr) *out = f;
  return to_cartesian(path.eval(f.s), f);
}

/// Curvature, speed, acceleration and heading of the Cartesian path by central
/// differences of positions, against the exact formulas.
/// kappa_r' (so the acceleration) jumps at the spline's samples; stencils that straddle
/// a sample are skipped, everywhere else the formulas are exact.
void expect_formulas_match_finite_differences(const ReferencePath& path, double kappa_tol) {
  const double h = 1e-3;
  int checked = 0;
  for (double t = 0.2; t < 5.0; t += 0.0173) {
    FrenetState fa, fc;
    motion(path, t - h, &fa);
    motion(path, t + h, &fc);
    if (std::floor(fa.s / path.ds()) != std::floor(fc.s / path.ds())) continue;
    ++checked;
    const CartesianState a = motion(path, t - h), b = motion(path, t), c = motion(path, t + h);
    const double vx = (c.x - a.x) / (2 * h), vy = (c.y - a.y) / (2 * h);
    const double ax = (c.x - 2 * b.x + a.x) / (h * h), ay = (c.y - 2 * b.y + a.y) / (h * h);
    const double speed = std::hypot(vx, vy);
    EXPECT_NEAR(speed, b.v, 1e-5) << "t " << t;
    EXPECT_NEAR((vx * ax + vy * ay) / speed, b.a, 1e-4) << "t " << t;
    EXPECT_NEAR((vx * ay - vy * ax) / (speed * speed * speed), b.kappa, kappa_tol) << "t " << t;
    EXPECT_NEAR(pm::wrap_angle(std::atan2(vy, vx) - b.theta), 0.0, 1e-6) << "t " << t;
  }
  EXPECT_GT(checked, 200);
}

TEST(Frenet, ExactFormulasMatchFiniteDifferencesOnCircle) {
  auto path = make_path(test::circle_path(25.0, 2.5));
  expect_formulas_match_finite_differences(*path, 1e-5);
}

TEST(Frenet, ExactFormulasMatchFiniteDifferencesOnSine) {
  auto path = make_path(test::sine_path(4.0, 80.0, 160.0));
  expect_formulas_match_finite_differences(*path, 1e-5);
}

TEST(Frenet, StraightPathIsIdentityLike) {
  auto path = make_path(test::straight_path(100.0));
  FrenetState f{20.0, 10.0, 1.0, 1.0, 0.0, 0.0};
  const CartesianState c = to_cartesian(path->eval(f.s), f);
  EXPECT_NEAR(c.x, 20.0, 1e-12);
  EXPECT_NEAR(c.y, 1.0, 1e-12);
  EXPECT_NEAR(c.v, 10.0, 1e-12);
  EXPECT_NEAR(c.a, 1.0, 1e-12);
  EXPECT_NEAR(c.theta, 0.0, 1e-12);
}

TEST(Frenet, RejectsBackwardHeading) {
  auto path = make_path(test::straight_path(100.0));
  Projection p;
  ASSERT_EQ(path->project(20.0, 0.0, p), PlanStatus::Ok);
  FrenetState f;
  EXPECT_EQ(to_frenet(p, {20.0, 0.0, 2.0, 5.0, 0.0, 0.0}, f), PlanStatus::OutsideProjectionDomain);
  EXPECT_EQ(to_frenet(p, {20.0, 0.0, 1.0, 5.0, 0.0, 0.0}, f), PlanStatus::Ok);
}

}  // namespace
}  // namespace rtplan
