#include "rtplan/reference_path.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "support/test_paths.hpp"
#include "rtplan/vector_count.hpp"

namespace rtplan {
namespace {

struct PathFixture : ::testing::Test {
  std::unique_ptr<ReferencePath> path = std::make_unique<ReferencePath>();
  ReferenceConfig config{};
  ErrorDetail detail{};
  PlanStatus init(const std::vector<Point2>& pts) { return path->init(pts, config, detail); }
};

TEST_F(PathFixture, ResamplesUniformlyAndKeepsLength) {
  ASSERT_EQ(init(test::straight_path(100.0, 3.0)), PlanStatus::Ok);
  EXPECT_NEAR(path->length(), 99.0, 1e-9);
  EXPECT_NEAR(path->ds(), 0.5, 1e-9);
  EXPECT_EQ(path->size(), 199u);
  for (std::size_t k = 0; k < path->size(); ++k) {
    EXPECT_NEAR(path->sample(k).x, 0.5 * static_cast<double>(k), 1e-9);
    EXPECT_NEAR(path->sample(k).y, 0.0, 1e-12);
  }
}

TEST_F(PathFixture, CircleHasCurvatureOneOverRadius) {
  ASSERT_EQ(init(test::circle_path(40.0, 1.5)), PlanStatus::Ok);
  for (double s = 10.0; s < path->length() - 10.0; s += 1.3) {
    const RefPoint r = path->eval(s);
    EXPECT_NEAR(r.kappa, 1.0 / 40.0, 2e-4) << "s " << s;
    EXPECT_NEAR(std::hypot(r.x, r.y - 40.0), 40.0, 5e-3) << "s " << s;
    EXPECT_NEAR(r.cos_theta * r.cos_theta + r.sin_theta * r.sin_theta, 1.0, 1e-12);
  }
  EXPECT_LT(path->max_smoothing_deviation(), 0.02);
}

TEST_F(PathFixture, TangentIsTheDerivativeOfPosition) {
  ASSERT_EQ(init(test::sine_path(3.0, 60.0, 120.0)), PlanStatus::Ok);
  const double h = 1e-4;
  for (double s = 1.0; s < path->length() - 1.0; s += 0.77) {
    const RefPoint a = path->eval(s - h), b = path->eval(s + h), r = path->eval(s);
    EXPECT_NEAR((b.x - a.x) / (2 * h), r.cos_theta, 1e-7);
    EXPECT_NEAR((b.y - a.y) / (2 * h), r.sin_theta, 1e-7);
  }
}

TEST_F(PathFixture, CurvatureDerivativeMatchesFiniteDifferences) {
  ASSERT_EQ(init(test::sine_path(3.0, 60.0, 120.0)), PlanStatus::Ok);
  const double h = 1e-3;
  for (double s = 5.0; s < path->length() - 5.0; s += 0.9) {
    // Inside one segment kappa is linear, so the central difference is exact there.
    const double seg = std::floor(s / path->ds()) * path->ds();
    const double c = seg + 0.5 * path->ds();
    const double fd = (path->eval(c + h).kappa - path->eval(c - h).kappa) / (2 * h);
    EXPECT_NEAR(fd, path->eval(c).dkappa, 1e-6);
  }
}

TEST_F(PathFixture, DropsDuplicateAndTooClosePoints) {
  std::vector<Point2> pts = test::straight_path(20.0, 1.0);
  pts.insert(pts.begin() + 5, pts[5]);
  pts.insert(pts.begin() + 9, {pts[8].x + 1e-4, 0.0});
  ASSERT_EQ(init(pts), PlanStatus::Ok);
  EXPECT_NEAR(path->length(), 20.0, 1e-9);
}

TEST_F(PathFixture, RejectsTooFewPoints) {
  EXPECT_EQ(init({}), PlanStatus::PathTooShort);
  EXPECT_EQ(init({{1.0, 1.0}}), PlanStatus::PathTooShort);
  EXPECT_EQ(init({{1.0, 1.0}, {1.0, 1.0}, {1.0 + 1e-5, 1.0}}), PlanStatus::PathTooShort);
}

TEST_F(PathFixture, RejectsNonFinitePointAndNamesIt) {
  std::vector<Point2> pts = test::straight_path(10.0);
  pts[4].y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(init(pts), PlanStatus::PathNotFinite);
  EXPECT_EQ(detail.index, 4);
  pts[4].y = std::numeric_limits<double>::infinity();
  EXPECT_EQ(init(pts), PlanStatus::PathNotFinite);
}

TEST_F(PathFixture, RejectsSelfIntersection) {
  // A figure-eight-like polyline: the last segment crosses the first.
  const std::vector<Point2> pts = {{0, 0}, {20, 0}, {20, 20}, {10, 20}, {10, -10}};
  EXPECT_EQ(init(pts), PlanStatus::PathSelfIntersecting);
  EXPECT_EQ(detail.index, 0);
}

TEST_F(PathFixture, RejectsPathThatComesBackCloseToItself) {
  // Out along y = 0, a U-turn of radius 10, back at y = 20, then a gentle S down to
  // y = 4: no crossing and bounded curvature, but the legs end 4 m apart, closer than
  // 2 * projection_width, so a point between them has no unique projection.
  std::vector<Point2> pts = test::straight_path(50.0);
  for (int i = 1; i <= 40; ++i) {
    const double phi = -M_PI / 2 + M_PI * i / 40;
    pts.push_back({50.0 + 10.0 * std::cos(phi), 10.0 + 10.0 * std::sin(phi)});
  }
  for (double x = 49.0; x >= 40.0; x -= 1.0) pts.push_back({x, 20.0});
  for (double x = 39.0; x >= 10.0; x -= 1.0) pts.push_back({x, 4.0 + 8.0 * (1.0 + std::cos(M_PI * (40.0 - x) / 30.0))});
  for (double x = 9.0; x >= 0.0; x -= 1.0) pts.push_back({x, 4.0});
  config.projection_width = 3.0;
  EXPECT_EQ(init(pts), PlanStatus::PathSelfIntersecting) << detail.what;
  config.projection_width = 1.9;  // a 3.8 m tube fits between legs 4 m apart
  EXPECT_EQ(init(pts), PlanStatus::Ok) << detail.what;
}

TEST_F(PathFixture, RejectsCurvatureAboveBound) {
  EXPECT_EQ(init(test::circle_path(5.0, 1.0, 0.2)), PlanStatus::PathCurvatureTooHigh);
  config.kappa_max = 0.15;
  config.projection_width = 5.0;
  EXPECT_EQ(init(test::circle_path(10.0, 1.0, 0.2)), PlanStatus::Ok);
}

TEST_F(PathFixture, SmoothsCornersBelowTheBound) {
  // A polyline with a 30 deg corner is smoothed into a bounded-curvature curve.
  std::vector<Point2> pts = test::straight_path(30.0);
  for (int i = 1; i <= 30; ++i) pts.push_back({30.0 + i * std::cos(0.5236), i * std::sin(0.5236)});
  config.smoothing_length = 8.0;
  ASSERT_EQ(init(pts), PlanStatus::Ok) << detail.what;
  for (std::size_t k = 0; k < path->size(); ++k) EXPECT_LE(std::fabs(path->sample_kappa(k)), config.kappa_max);
}

TEST_F(PathFixture, RejectsTooManyPointsAndTooLongPaths) {
  std::vector<Point2> many(kMaxPathPoints + 1);
  for (std::size_t i = 0; i < many.size(); ++i) many[i] = {static_cast<double>(i), 0.0};
  EXPECT_EQ(init(many), PlanStatus::PathCapacity);
  EXPECT_EQ(init({{0, 0}, {1e6, 0}}), PlanStatus::PathCapacity);
}

TEST_F(PathFixture, ProjectionRecoversSAndD) {
  ASSERT_EQ(init(test::circle_path(40.0, 1.5)), PlanStatus::Ok);
  for (double s = 2.0; s < path->length() - 2.0; s += 3.1)
    for (double d : {-4.0, -1.0, 0.0, 2.5, 4.9}) {
      const RefPoint r = path->eval(s);
      Projection p;
      ASSERT_EQ(path->project(r.x - d * r.sin_theta, r.y + d * r.cos_theta, p), PlanStatus::Ok);
      EXPECT_NEAR(p.s, s, 1e-9);
      EXPECT_NEAR(p.d, d, 1e-9);
    }
}

TEST_F(PathFixture, ProjectionDomainIsBoundedAtEndsAndSides) {
  ASSERT_EQ(init(test::straight_path(50.0)), PlanStatus::Ok);
  Projection p;
  EXPECT_EQ(path->project(-1.0, 0.0, p), PlanStatus::OutsideProjectionDomain);
  EXPECT_EQ(path->project(51.0, 0.0, p), PlanStatus::OutsideProjectionDomain);
  EXPECT_EQ(path->project(20.0, 5.5, p), PlanStatus::OutsideProjectionDomain);
  EXPECT_EQ(path->project(20.0, 4.5, p), PlanStatus::Ok);
}

}  // namespace
TEST_F(PathFixture, SmoothedCornerLeavesTheStraightsOnTheirLines) {
  // A 90 deg corner smoothed over 16 m: the straights before and after it stay on their
  // lines (heading smoothing used to shift the outgoing one sideways by metres).
  std::vector<Point2> pts = test::straight_path(60.0);
  for (int i = 1; i <= 60; ++i) pts.push_back({59.0, static_cast<double>(i)});
  config.smoothing_length = 16.0;
  config.keep_curves = false;
  config.kappa_max = 0.19;
  ASSERT_EQ(init(pts), PlanStatus::Ok) << detail.what << " " << detail.index;
  // Within 5 cm: the clothoid fit integrates its heading through the bend (33 mm is what
  // remains of the drift; heading smoothing left 3 m).
  const RefPoint end = path->eval(path->length());
  EXPECT_NEAR(end.x, 59.0, 0.05);
  EXPECT_NEAR(end.y, 60.0, 0.5);  // the cut corner shortens the path, not the line
  for (double s = 0.0; s < 30.0; s += 1.0) EXPECT_NEAR(path->eval(s).y, 0.0, 1e-3) << s;
  for (double s = path->length() - 30.0; s <= path->length(); s += 1.0) EXPECT_NEAR(path->eval(s).x, 59.0, 0.05) << s;
  for (std::size_t k = 0; k < path->size(); ++k) EXPECT_LE(std::fabs(path->sample_kappa(k)), config.kappa_max);
}

TEST_F(PathFixture, KeepCurvesPreservesTheRadiusWherePlainAveragingShrinksIt) {
  config.smoothing_length = 8.0;
  ASSERT_EQ(init(test::circle_path(30.0, 1.5)), PlanStatus::Ok);
  const RefPoint kept = path->eval(0.5 * path->length());
  config.keep_curves = false;
  ASSERT_EQ(init(test::circle_path(30.0, 1.5)), PlanStatus::Ok);
  const RefPoint cut = path->eval(0.5 * path->length());
  EXPECT_NEAR(std::hypot(kept.x, kept.y - 30.0), 30.0, 5e-3);
  // Plain averaging moves it inwards by about sigma^2 / (2 R); sigma^2 = 2 (w^2 / 12) for
  // two box filters of width w = 8 m, so about 0.18 m.
  EXPECT_NEAR(30.0 - std::hypot(cut.x, cut.y - 30.0), 2.0 * 64.0 / 12.0 / 60.0, 0.03);
}

TEST_F(PathFixture, RejectsCoordinatesBeyondTheLargestMap) {
  // Found by the planner fuzzer: 1e200 m apart overflows the length to infinity.
  EXPECT_EQ(init({{0.0, 0.0}, {1e200, 0.0}}), PlanStatus::PathNotFinite);
  EXPECT_EQ(detail.index, 1);
  EXPECT_EQ(init({{0.0, 0.0}, {0.0, 2e7}}), PlanStatus::PathNotFinite);
  EXPECT_EQ(init({{9e6, 9e6}, {9e6 + 10.0, 9e6}}), PlanStatus::Ok);
}

TEST_F(PathFixture, FarPointsProjectNowhereAndQuickly) {
  // Found by the planner fuzzer: at 1e20 m the grid search's double loop counter could not
  // advance (fy + 1 == fy) and projection never returned.
  ASSERT_EQ(init(test::straight_path(50.0)), PlanStatus::Ok);
  Projection p;
  for (double far : {1e20, -1e20, 1e300})
    for (auto [x, y] : {std::pair{far, 0.0}, std::pair{0.0, far}, std::pair{far, far}})
      EXPECT_EQ(path->project(x, y, p), PlanStatus::OutsideProjectionDomain) << x << " " << y;
}

TEST_F(PathFixture, ManyPointsAtOnceAreEachPointBitForBit) {
  // The batch evaluations (a profile's points in vectorised loops) against eval_frame and
  // eval one point at a time, to the bit: inside, at and beyond both ends, NaN.
  ASSERT_EQ(init(test::circle_path(40.0, 1.5)), PlanStatus::Ok);
  std::vector<double> s;
  for (double v = -3.0; v < path->length() + 3.0; v += 0.377) s.push_back(v);
  for (const double v : {0.0, path->length(), std::nextafter(path->length(), 0.0), 1e-300, std::nan("")}) s.push_back(v);
  const std::size_t n = s.size();
  std::vector<double> theta(n), c(n), sn(n), k(n), dk(n), x(n), y(n);
  ProfileFrames frames{theta.data(), c.data(), sn.data(), k.data(), dk.data()};
  path->eval_frames(s.data(), n, frames);
  path->eval_positions(s.data(), n, x.data(), y.data());
  auto same = [](double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0; };
  for (std::size_t i = 0; i < n; ++i) {
    const RefPoint f = path->eval_frame(s[i]);
    const RefPoint p = path->eval(s[i]);
    EXPECT_TRUE(same(theta[i], f.theta) && same(c[i], f.cos_theta) && same(sn[i], f.sin_theta) &&
                same(k[i], f.kappa) && same(dk[i], f.dkappa))
        << "frame at s = " << s[i];
    EXPECT_TRUE(same(x[i], p.x) && same(y[i], p.y)) << "position at s = " << s[i];
  }
}

}  // namespace rtplan

namespace rtplan {

TEST_F(PathFixture, WithRoomTheBatchRunsToWholeVectorsAndNoFarther) {
  // Given room, the loops may run on to whole vectors of four: the first n values are the
  // same bits as without room, and nothing at or beyond the room is written.
  ASSERT_EQ(init(test::circle_path(40.0, 1.5)), PlanStatus::Ok);
  constexpr std::size_t n = 29, room = 32, size = 40;
  const double canary = -12345.0;
  double s[size];
  for (std::size_t i = 0; i < size; ++i) s[i] = 0.7 * static_cast<double>(i) + 0.1;
  std::vector<std::vector<double>> with(7, std::vector<double>(size, canary)), without = with;
  auto run = [&](std::vector<std::vector<double>>& o, std::size_t r) {
    ProfileFrames f{o[0].data(), o[1].data(), o[2].data(), o[3].data(), o[4].data()};
    path->eval_frames(s, n, f, r);
    path->eval_positions(s, n, o[5].data(), o[6].data(), r);
  };
  run(with, room);
  run(without, 0);
  for (std::size_t a = 0; a < 7; ++a) {
    EXPECT_EQ(std::memcmp(with[a].data(), without[a].data(), n * sizeof(double)), 0) << "array " << a;
    for (std::size_t i = n; i < size; ++i) EXPECT_EQ(without[a][i], canary) << "array " << a << " at " << i;
    for (std::size_t i = room; i < size; ++i) EXPECT_EQ(with[a][i], canary) << "array " << a << " at " << i;
    EXPECT_NE(with[a][n], canary) << "array " << a << ": the loop ran to the whole vector";
  }
  EXPECT_EQ(vector_count(31, 0, 32), 32u);
  EXPECT_EQ(vector_count(31, 1, 33), 33u);  // 32 points from index 1
  EXPECT_EQ(vector_count(31, 0, 31), 31u);  // no room: n itself
  EXPECT_EQ(vector_count(0), 0u);
  EXPECT_EQ(vector_count(1, 1), 1u);
}

}  // namespace rtplan
