// The road model's limits where the boundaries are not smooth lines beside the path: a
// corner between two samples, and a path beyond its own boundary.
#include "rtplan/road.hpp"
#include "rtplan/road_stretches.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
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

/// An S-curve of radius 8 m (kappa 0.125, near reference.kappa_max), 100 m long, with a
/// road that narrows and widens: straight, left arc, right arc, straight.
struct SCurve {
  std::unique_ptr<ReferencePath> path;
  std::unique_ptr<Road> road;
};

SCurve s_curve_road(double projection_width = ReferenceConfig{}.projection_width) {
  SCurve out;
  std::vector<Point2> centre, left, right;
  const double kappa = 1.0 / 8.0, step = 0.25;
  double x = 0.0, y = 0.0, th = 0.0;
  for (int i = 0; i <= 400; ++i) {
    const double s = step * i;
    centre.push_back({x, y});
    const double w_left = 3.0 + 0.8 * std::sin(0.21 * s), w_right = 2.6 + 0.6 * std::cos(0.17 * s);
    left.push_back({x - std::sin(th) * w_left, y + std::cos(th) * w_left});
    right.push_back({x + std::sin(th) * w_right, y - std::cos(th) * w_right});
    const double k = s < 20.0 ? 0.0 : s < 30.0 ? kappa : s < 40.0 ? -kappa : 0.0;
    const double mid = th + 0.5 * k * step;
    x += step * std::cos(mid);
    y += step * std::sin(mid);
    th += k * step;
  }
  out.path = std::make_unique<ReferencePath>();
  ErrorDetail e;
  ReferenceConfig rc;
  rc.projection_width = projection_width;
  EXPECT_EQ(out.path->init(centre, rc, e), PlanStatus::Ok) << e.what;
  out.road = std::make_unique<Road>();
  EXPECT_EQ(out.road->init(*out.path, left, right, e), PlanStatus::Ok);
  return out;
}

/// The corners of a footprint of half extents hl, hw [m] centred at the path point (s, d),
/// its heading rel [rad] off the path's.
void footprint_corners_at(const ReferencePath& path, double s, double d, double rel, double hl, double hw,
                          Point2 out[4]) {
  const RefPoint r = path.eval(s);
  const double cx = r.x - d * r.sin_theta, cy = r.y + d * r.cos_theta;
  const double c = std::cos(r.theta + rel), sn = std::sin(r.theta + rel);
  out[0] = {cx + c * hl - sn * hw, cy + sn * hl + c * hw};
  out[1] = {cx - c * hl - sn * hw, cy - sn * hl + c * hw};
  out[2] = {cx - c * hl + sn * hw, cy - sn * hl - c * hw};
  out[3] = {cx + c * hl + sn * hw, cy + sn * hl - c * hw};
}

TEST(RoadQuickCheck, WhatItCallsSurelyInsideTheExactCheckAcceptsOnCurvesAndNarrowings) {
  // Seeded property: footprints at random (s, d, relative heading) on the S-curve. Every
  // one surely_contains accepts must pass `contains` (the exact corner projections); and it
  // must accept most of those, or it saves nothing.
  const SCurve sc = s_curve_road();
  ASSERT_TRUE(sc.path && sc.road);
  const ReferencePath* path = sc.path.get();
  const Road* road = sc.road.get();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> us(0.0, path->length()), ud(-3.0, 3.0), uh(-0.5, 0.5), ut(0.0, 0.3);
  const double hl = 2.4, hw = 0.9;
  int sure = 0, exact = 0;
  for (int k = 0; k < 20000; ++k) {
    const double s = us(rng), d = ud(rng), rel = uh(rng), tol = ut(rng);
    Point2 corners[4];
    footprint_corners_at(*path, s, d, rel, hl, hw, corners);
    const bool quick = road->surely_contains(s, d, {hl, hw, std::sin(rel), std::cos(rel)}, tol);
    const bool full = road->contains(*path, corners, 4, s, tol);
    if (quick) {
      EXPECT_TRUE(full) << "s " << s << " d " << d << " rel " << rel << " tol " << tol;
    }
    sure += quick ? 1 : 0;
    exact += full ? 1 : 0;
  }
  EXPECT_GT(exact, 2000);           // the sample has footprints on the road, not only beyond it
  EXPECT_GT(sure, exact / 2);  // and the quick check settles most of them (62 % here)
}

TEST(RoadQuickCheck, AStretchSettlesOnlyWhatTheQuickCheckAloneAccepts) {
  // Seeded property: a stretch made at s for offsets up to d_max (what the candidates of one
  // longitudinal profile share at a step) accepts a footprint at s only where
  // surely_contains accepts it, within d_max or beyond; RoadStretches::contain (a whole
  // candidate at once) says exactly what stretch_contains says; and the stretches settle
  // many footprints, or they save nothing.
  const SCurve sc = s_curve_road();
  ASSERT_TRUE(sc.path && sc.road);
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> us(-2.0, sc.path->length() + 2.0), ud(-3.5, 3.5), uh(-0.5, 0.5),
      ut(0.0, 0.3), um(0.0, 4.0), unit(-1.0, 1.0);
  const double hl = 2.4, hw = 0.9;
  int valid = 0, settled = 0, accepted = 0;
  for (int k = 0; k < 20000; ++k) {
    // Arrays of a whole profile's length: contain may run on to whole vectors.
    double s[kMaxPoints] = {us(rng)}, d_max[kMaxPoints] = {um(rng)};
    const double tol = ut(rng);
    const RoadStretch st = sc.road->stretch_at(s[0], d_max[0], hl, hw);
    auto stretches = std::make_unique<RoadStretches>();
    stretches->reset(d_max, 1);
    stretches->make(*sc.road, s, 1, hl, hw);
    valid += st.valid ? 1 : 0;
    for (int j = 0; j < 4; ++j) {
      const double rel = uh(rng);
      double d[kMaxPoints] = {j < 2 ? d_max[0] * unit(rng) : ud(rng)};
      double rs[kMaxPoints] = {std::sin(rel)}, rc[kMaxPoints] = {std::cos(rel)};
      const FootprintInFrame box{hl, hw, rs[0], rc[0]};
      const bool alone = sc.road->surely_contains(s[0], d[0], box, tol);
      const bool by_stretch = sc.road->stretch_contains(st, d[0], box, tol);
      double sure[kMaxPoints] = {-1.0};
      stretches->contain(1, d, rs, rc, hl, hw, tol, sure);
      EXPECT_EQ(sure[0], by_stretch ? 1.0 : 0.0) << "s " << s[0] << " d " << d[0];
      if (by_stretch) {
        EXPECT_TRUE(alone) << "s " << s[0] << " d " << d[0] << " d_max " << d_max[0] << " tol " << tol;
      }
      settled += by_stretch ? 1 : 0;
      accepted += alone ? 1 : 0;
    }
  }
  EXPECT_GT(valid, 10000);          // most stretches hold for some offsets (not off the path's ends)
  EXPECT_GT(settled, accepted / 2);  // and they settle most of what the quick check accepts
}

TEST(RoadQuickCheck, AStretchHoldsTheExtremeLimitsOfEverySampleItReaches) {
  // Seeded property: on a straight road with jagged edges (a new width every 0.3 m), the
  // stretch's left limit is the smallest and its right limit the largest of the limits at
  // every sample of its window, the samples around [s - reach, s + reach] with reach =
  // r / (1 - kappa (d_max + r)), for windows of one to some twenty samples (the runs of
  // extremes must cover each window exactly).
  auto path = straight(60.0);
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> uw(1.5, 4.0);
  std::vector<Point2> left, right;
  for (double x = -1.0; x <= 61.0; x += 0.3) {
    left.push_back({x, uw(rng)});
    right.push_back({x, -uw(rng)});
  }
  auto road = std::make_unique<Road>();
  ErrorDetail e;
  ASSERT_EQ(road->init(*path, left, right, e), PlanStatus::Ok) << e.what;
  const double ds = path->ds();
  std::uniform_real_distribution<double> us(0.0, 60.0), uh(0.05, 9.0), um(0.0, 1.0);
  int checked = 0, long_windows = 0;
  for (int k = 0; k < 5000; ++k) {
    const double s = us(rng), hl = uh(rng), hw = 0.5 * uh(rng), d_max = um(rng);
    const RoadStretch st = road->stretch_at(s, d_max, hl, hw);
    if (!st.valid) continue;
    const double r = Road::quick_radius(hl, hw);
    const double reach = r / (1.0 - st.kappa * (st.d_max + r));
    const auto lo = static_cast<std::size_t>((s - reach) / ds);
    const std::size_t hi = std::min(static_cast<std::size_t>((s + reach) / ds) + 1, path->size() - 1);
    double l = 1e9, rt = -1e9;
    for (std::size_t j = lo; j <= hi; ++j) {
      double dl = 0.0, dr = 0.0;
      road->limits(static_cast<double>(j) * ds, dl, dr);
      l = std::min(l, dl);
      rt = std::max(rt, dr);
    }
    ASSERT_EQ(st.left, l) << "s " << s << " window " << lo << ".." << hi;
    ASSERT_EQ(st.right, rt) << "s " << s << " window " << lo << ".." << hi;
    ++checked;
    long_windows += hi - lo + 1 > 16 ? 1 : 0;
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(long_windows, 100);  // windows of three runs and more, not only of one or two
}

TEST(RoadQuickCheck, AStretchBoundsTheCurvatureWithinItsWindow) {
  // The quick check's bounds hold only if its curvature is at least the path's largest
  // |kappa_r| within kRoadNearWindow of s (its reach): on the S-curve, at every s along
  // it, over the straight (0), the arcs (1 / 8 m) and the transitions between them.
  const SCurve sc = s_curve_road();
  ASSERT_TRUE(sc.path && sc.road);
  const ReferencePath& path = *sc.path;
  double kappa_max = 0.0;
  for (std::size_t j = 0; j < path.size(); ++j) kappa_max = std::max(kappa_max, std::fabs(path.sample_kappa(j)));
  int curved = 0, straight_ends = 0;
  for (double s = 0.0; s <= path.length(); s += 0.173) {
    const RoadStretch st = sc.road->stretch_at(s, 0.5, 2.4, 0.9);
    double want = 0.0;
    for (std::size_t j = 0; j < path.size(); ++j)
      if (std::fabs(static_cast<double>(j) * path.ds() - s) <= kRoadNearWindow)
        want = std::max(want, std::fabs(path.sample_kappa(j)));
    ASSERT_GE(st.kappa, want) << "s " << s;
    ASSERT_LE(st.kappa, kappa_max) << "s " << s;  // the path's own largest, not more
    curved += want > 0.1 ? 1 : 0;
    straight_ends += st.kappa < 1e-6 ? 1 : 0;
  }
  EXPECT_GT(curved, 100);
  EXPECT_GT(straight_ends, 50);  // far from the arcs the bound stays 0
}

void expect_point_by_point_is_exact(double projection_width) {
  const SCurve sc = s_curve_road(projection_width);
  ASSERT_TRUE(sc.path && sc.road);
  const ReferencePath* path = sc.path.get();
  const Road* road = sc.road.get();
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> us(-1.0, path->length() + 1.0), ud(-3.8, 3.8), uh(-0.6, 0.6), ut(0.0, 0.3);
  const double hl = 2.4, hw = 0.9;
  int inside = 0, outside = 0, unsure = 0;
  for (int k = 0; k < 40000; ++k) {
    const double s = us(rng), d = ud(rng), rel = uh(rng), tol = ut(rng);
    Point2 corners[4];
    footprint_corners_at(*path, s, d, rel, hl, hw, corners);
    const FootprintInFrame box{hl, hw, std::sin(rel), std::cos(rel)};
    const bool exact = road->contains(*path, corners, 4, s, tol);
    ASSERT_EQ(road->contains_near(*path, corners, 4, s, d, box, tol), exact)
        << "s " << s << " d " << d << " rel " << rel << " tol " << tol;
    for (const Point2& p : corners)
      ASSERT_EQ(road->contains_near(*path, &p, 1, s, d, box, tol), road->contains(*path, &p, 1, s, tol))
          << "corner of s " << s << " d " << d << " rel " << rel << " tol " << tol;
    inside += exact ? 1 : 0;
    outside += exact ? 0 : 1;
    unsure += exact && !road->surely_contains(s, d, box, tol) ? 1 : 0;
  }
  EXPECT_GT(inside, 5000);
  EXPECT_GT(outside, 5000);
  EXPECT_GT(unsure, 1000);  // footprints inside that the footprint-wide quick check cannot settle
}

TEST(RoadQuickCheck, PointByPointBoundsGiveTheExactAnswer) {
  // Seeded property: contains_near (each checked point first judged by the quick check's
  // bounds with its own offset) says exactly what contains (every point projected) says,
  // for footprints and for single points on the S-curve, inside, across and beyond its
  // narrowing limits.
  expect_point_by_point_is_exact(ReferenceConfig{}.projection_width);
}

TEST(RoadQuickCheck, PointByPointBoundsAreExactInANarrowTubeToo) {
  // A tube of 3 m (the init ladder narrows it for tight curves): most footprints reach out
  // of it, and each corner is settled by its own bounds where they stay inside the tube
  // (a DEU_Moabit-5_2 Emergency cycle: 179 M -> 35 M x86 instructions), with the same answer.
  expect_point_by_point_is_exact(3.0);
}

}  // namespace
}  // namespace rtplan
