// Fitting the reference path to the road: where a car centred on the path would reach
// over the road's edge, `init` shifts the path sideways, gently, by what the footprint
// needs; elsewhere it leaves the path alone.
#include "rtplan/road_fit.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <cmath>
#include <memory>
#include <vector>

#include "rtplan/planner.hpp"

namespace rtplan {
namespace {

const std::vector<Point2> kStraight{{0, 0}, {100, 0}};
const std::vector<Point2> kRight{{0, -3}, {100, -3}};

/// A left boundary 3 m off the path except for a narrowing to `inner` [m] over x in [45, 55].
std::vector<Point2> narrowed_left(double inner) {
  return {{0, 3}, {40, 3}, {45, inner}, {55, inner}, {60, 3}, {100, 3}};
}

/// The lateral position of the prepared path at x [m] (a path along +x).
double path_y_at(const ReferencePath& p, double x) {
  Projection pr;
  EXPECT_EQ(p.project(x, 0.0, pr), PlanStatus::Ok);
  return pr.ref.y;
}

/// How far the footprint centred on the path at arc length s reaches beyond the road [m].
double centred_excess(const Planner& planner, double s) {
  const RefPoint r = planner.reference_path().eval(s);
  const double hl = 0.5 * planner.config().vehicle.length, hw = 0.5 * planner.config().vehicle.width;
  const double c = r.cos_theta, sn = r.sin_theta;
  const Point2 fp[4] = {{r.x + hl * c + hw * sn, r.y + hl * sn - hw * c}, {r.x + hl * c - hw * sn, r.y + hl * sn + hw * c},
                        {r.x - hl * c - hw * sn, r.y - hl * sn + hw * c}, {r.x - hl * c + hw * sn, r.y - hl * sn - hw * c}};
  return planner.road().excess(planner.reference_path(), fp, 4, s);
}

double worst_centred_excess(const Planner& planner) {
  double worst = -1e9;
  for (double s = 5.0; s < planner.reference_path().length() - 5.0; s += 0.25)
    worst = std::fmax(worst, centred_excess(planner, s));
  return worst;
}

TEST(RoadFit, AWideRoadLeavesThePathAlone) {
  auto planner = std::make_unique<Planner>();
  const std::vector<Point2> left{{0, 3}, {100, 3}};
  ASSERT_EQ(planner->init(PlannerConfig{}, kStraight, left, kRight), PlanStatus::Ok);
  EXPECT_EQ(planner->road_fit_passes(), 0);
  EXPECT_NEAR(path_y_at(planner->reference_path(), 50.0), 0.0, 1e-12);
}

TEST(RoadFit, ANarrowingOnTheLeftShiftsThePathRightByWhatTheFootprintNeeds) {
  // Left edge 0.6 m off the path: a footprint 0.805 m wide on each side needs the path
  // 0.805 + 0.2 (margin) - 0.6 = 0.405 m further right; the right edge is far.
  PlannerConfig off;
  off.reference.fit_road = false;
  auto planner = std::make_unique<Planner>();
  ASSERT_EQ(planner->init(off, kStraight, narrowed_left(0.6), kRight), PlanStatus::Ok);
  EXPECT_GT(centred_excess(*planner, 50.0), 0.15);  // the caller's path: off the road

  ASSERT_EQ(planner->init(PlannerConfig{}, kStraight, narrowed_left(0.6), kRight), PlanStatus::Ok);
  EXPECT_GE(planner->road_fit_passes(), 1);
  const double margin = PlannerConfig{}.reference.fit_margin;
  EXPECT_NEAR(path_y_at(planner->reference_path(), 50.0), -(0.805 + margin - 0.6), 0.05);
  EXPECT_LE(worst_centred_excess(*planner), -0.5 * margin);
  // The shift grows and fades at fit_slope (0.05 m/m): 20 m before the narrowing it is
  // still small, 40 m before it none; it does not overshoot to the left.
  EXPECT_NEAR(path_y_at(planner->reference_path(), 10.0), 0.0, 1e-3);
  EXPECT_LT(std::fabs(path_y_at(planner->reference_path(), 30.0)), 0.2);
  for (double x = 1.0; x < 99.0; x += 1.0) EXPECT_LE(path_y_at(planner->reference_path(), x), 1e-3) << x;
}

TEST(RoadFit, TheShiftGrowsNoFasterThanTheSlope) {
  auto planner = std::make_unique<Planner>();
  PlannerConfig cfg;
  cfg.reference.fit_slope = 0.1;
  ASSERT_EQ(planner->init(cfg, kStraight, narrowed_left(0.4), kRight), PlanStatus::Ok);
  const ReferencePath& p = planner->reference_path();
  for (double x = 1.0; x < 98.0; x += 0.5) {
    const double dy = path_y_at(p, x + 0.5) - path_y_at(p, x);
    EXPECT_LE(std::fabs(dy), 0.5 * cfg.reference.fit_slope + 1e-3) << x;
  }
}

TEST(RoadFit, ARoadTooNarrowForTheMarginGetsTheFootprintInItsMiddle) {
  // 1.9 m between the edges at the narrowing (0.2 m left of the path up to -1.7 m): no
  // margin of 0.2 m fits a car 1.61 m wide, so the path runs down the middle, y = -0.75.
  const std::vector<Point2> right{{0, -3}, {40, -3}, {45, -1.7}, {55, -1.7}, {60, -3}, {100, -3}};
  auto planner = std::make_unique<Planner>();
  ASSERT_EQ(planner->init(PlannerConfig{}, kStraight, narrowed_left(0.2), right), PlanStatus::Ok);
  EXPECT_NEAR(path_y_at(planner->reference_path(), 50.0), -0.75, 0.05);
}

TEST(RoadFit, TheShiftIsBoundedByHalfTheProjectionTube) {
  // A projection tube of 0.4 m: the shift is bounded by half of it, 0.2 m, so the path
  // stays inside the old one's tube, also where the road would need more.
  PlannerConfig cfg;
  cfg.reference.projection_width = 0.4;
  auto planner = std::make_unique<Planner>();
  ASSERT_EQ(planner->init(cfg, kStraight, narrowed_left(0.3), kRight), PlanStatus::Ok);
  EXPECT_GE(path_y_at(planner->reference_path(), 50.0), -0.2 - 1e-3);
}

TEST(RoadFit, BadFitSettingsAreInvalidConfig) {
  auto planner = std::make_unique<Planner>();
  PlannerConfig cfg;
  cfg.reference.fit_slope = 0.0;
  EXPECT_EQ(planner->init(cfg, kStraight, narrowed_left(0.6), kRight), PlanStatus::InvalidConfig);
  EXPECT_STREQ(planner->last_error().what, "reference.fit_slope must be in (0, 1] m/m");
  cfg = {};
  cfg.reference.fit_margin = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(planner->init(cfg, kStraight, narrowed_left(0.6), kRight), PlanStatus::InvalidConfig);
}

}  // namespace
}  // namespace rtplan
