// resample_primary: any length and spacing onto the check grid; what cannot be checked is
// rejected with the check and the received point's index.
#include <gtest/gtest.h>

#include <limits>
#include <cmath>
#include <random>
#include <vector>

#include "rtplan/primary_resample.hpp"

namespace rtplan {
namespace {

constexpr double kDt = 0.1;
constexpr std::size_t kSteps = 30;

/// A state of straight motion at 10 m/s with 1 m/s^2 along x, heading 0.3 rad, at time t.
TrajectoryPoint moving(double t) {
  TrajectoryPoint p;
  p.t = t;
  p.x = 10.0 * t + 0.5 * t * t;
  p.y = 2.0;
  p.theta = 0.3;
  p.v = 10.0 + t;
  p.a = 1.0;
  p.kappa = 0.01;
  return p;
}

/// n points over [0, span] at the times u^1.5 span (spacing grows along the trajectory).
std::vector<TrajectoryPoint> varying(std::size_t n, double span) {
  std::vector<TrajectoryPoint> pts;
  for (std::size_t j = 0; j < n; ++j) {
    const double u = static_cast<double>(j) / static_cast<double>(n - 1);
    pts.push_back(moving(span * u * std::sqrt(u)));
  }
  return pts;
}

TEST(PrimaryResample, TwoHundredPointsAtVaryingSpacingGiveTheGrid) {
  const std::vector<TrajectoryPoint> pts = varying(200, 5.0);
  Trajectory out;
  const VerifyResult r = resample_primary(pts, 0.0, kDt, kSteps, 0.05, out);
  ASSERT_TRUE(r.ok()) << to_string(r.failed) << " at " << r.index;
  ASSERT_EQ(out.size(), kSteps + 1);
  for (std::size_t k = 0; k < out.size(); ++k) {
    const TrajectoryPoint want = moving(static_cast<double>(k) * kDt);
    EXPECT_DOUBLE_EQ(out[k].t, static_cast<double>(k) * kDt);
    EXPECT_NEAR(out[k].x, want.x, 2e-3) << k;  // linear between points of a parabola
    EXPECT_NEAR(out[k].v, want.v, 1e-9) << k;  // linear in t: exact but for rounding
    EXPECT_DOUBLE_EQ(out[k].y, 2.0);
    EXPECT_DOUBLE_EQ(out[k].theta, 0.3);
  }
}

TEST(PrimaryResample, TheAgeIsCutOffAndTimesStartAtZero) {
  const std::vector<TrajectoryPoint> pts = varying(120, 6.0);
  Trajectory out;
  ASSERT_TRUE(resample_primary(pts, 0.25, kDt, kSteps, 0.05, out).ok());
  ASSERT_EQ(out.size(), kSteps + 1);
  EXPECT_EQ(out[0].t, 0.0);
  EXPECT_NEAR(out[0].v, moving(0.25).v, 1e-9);
  EXPECT_NEAR(out[10].v, moving(1.25).v, 1e-9);
}

TEST(PrimaryResample, AShortPrimaryEndsWhereItEnds) {
  const std::vector<TrajectoryPoint> pts = varying(40, 1.05);
  Trajectory out;
  ASSERT_TRUE(resample_primary(pts, 0.0, kDt, kSteps, 0.05, out).ok());
  EXPECT_EQ(out.size(), 11u);  // 0.0 .. 1.0 s
}

TEST(PrimaryResample, HeadingsInterpolateAcrossPi) {
  std::vector<TrajectoryPoint> pts = {moving(0.0), moving(0.2)};
  pts[0].theta = 3.1;
  pts[1].theta = -3.1;  // 0.083 rad further on, across the wrap
  Trajectory out;
  ASSERT_TRUE(resample_primary(pts, 0.0, kDt, kSteps, 0.05, out).ok());
  ASSERT_EQ(out.size(), 3u);
  EXPECT_GT(std::fabs(out[1].theta), 3.1);  // near pi, not near 0
}

TEST(PrimaryResample, WhatCannotBeCheckedIsRejectedWithItsIndex) {
  Trajectory out;
  std::vector<TrajectoryPoint> pts = varying(50, 3.0);
  EXPECT_EQ(resample_primary({pts.data(), 1}, 0.0, kDt, kSteps, 0.05, out).failed, VerifyCheck::Shape);
  std::vector<TrajectoryPoint> nan = pts;
  nan[17].kappa = std::numeric_limits<double>::quiet_NaN();
  const VerifyResult r = resample_primary(nan, 0.0, kDt, kSteps, 0.05, out);
  EXPECT_EQ(r.failed, VerifyCheck::NotFinite);
  EXPECT_EQ(r.index, 17);
  EXPECT_TRUE(out.empty());
  std::vector<TrajectoryPoint> back = pts;
  back[9].t = back[8].t;
  EXPECT_EQ(resample_primary(back, 0.0, kDt, kSteps, 0.05, out).index, 9);
  std::vector<TrajectoryPoint> late = pts;
  for (TrajectoryPoint& p : late) p.t += 0.5;  // starts half a second from now
  EXPECT_EQ(resample_primary(late, 0.0, kDt, kSteps, 0.05, out).failed, VerifyCheck::Time);
  EXPECT_EQ(resample_primary(pts, 2.95, kDt, kSteps, 0.05, out).failed, VerifyCheck::Shape);  // no step left
  std::vector<TrajectoryPoint> many(kMaxPrimaryPoints + 1, moving(0.0));
  for (std::size_t i = 0; i < many.size(); ++i) many[i].t = 0.001 * static_cast<double>(i);
  EXPECT_EQ(resample_primary(many, 0.0, kDt, kSteps, 0.05, out).failed, VerifyCheck::Shape);
}

TEST(PrimaryResample, ThePlannersOwnGridComesBackUnchangedProperty) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int c = 0; c < 200; ++c) {
    std::vector<TrajectoryPoint> pts;
    for (std::size_t k = 0; k <= kSteps; ++k) {
      TrajectoryPoint p = moving(static_cast<double>(k) * kDt);
      p.x += u(rng);
      p.v += u(rng);
      pts.push_back(p);
    }
    Trajectory out;
    ASSERT_TRUE(resample_primary(pts, 0.0, kDt, kSteps, 0.05, out).ok());
    ASSERT_EQ(out.size(), pts.size());
    for (std::size_t k = 0; k < out.size(); ++k) {
      EXPECT_NEAR(out[k].x, pts[k].x, 1e-9);
      EXPECT_NEAR(out[k].v, pts[k].v, 1e-9);
    }
  }
}

}  // namespace
}  // namespace rtplan
