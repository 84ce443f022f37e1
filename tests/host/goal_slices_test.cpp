// The goal state as slices along the reference path, and the closed loop that aims at it.
#include "sim/goal_slices.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "commonroad/loader.hpp"
#include "commonroad/route.hpp"
#include "sim/closed_loop.hpp"
#include "sim/goal.hpp"

namespace rtplan::sim {
namespace {

const std::string kLarge = std::string(RTPLAN_SHARED_SCENARIOS) + "/../scenarios-large";

std::unique_ptr<ReferencePath> straight_path() {
  std::vector<Point2> pts;
  for (int i = 0; i <= 100; ++i) pts.push_back({static_cast<double>(i), 0.0});
  auto path = std::make_unique<ReferencePath>();
  ErrorDetail err;
  EXPECT_EQ(path->init(pts, ReferenceConfig{}, err), PlanStatus::Ok);
  return path;
}

TEST(GoalRegion, ARectangleAcrossAStraightPathIsItsExtentLessTheMargin) {
  commonroad::Scenario sc;
  commonroad::GoalState g;
  commonroad::Shape rect;
  rect.length = 10.0;
  rect.width = 2.0;
  rect.center = {40.0, 1.0};  // s in [35, 45], d in [0, 2]
  g.shapes.push_back(rect);
  g.time = commonroad::Interval{50, 60};
  g.velocity = commonroad::Interval{3.0, 5.0};
  const auto path = straight_path();
  const GoalSlices s = goal_slices(sc, g, *path);
  ASSERT_FALSE(s.slices.empty());
  EXPECT_NEAR(s.s0 - 0.5 * s.ds, 35.0 + kGoalMargin, 0.5 + 1e-9);  // sampled every 0.5 m
  EXPECT_NEAR(s.s0 + (static_cast<double>(s.slices.size()) - 0.5) * s.ds, 45.0 - kGoalMargin, 0.5 + 1e-9);
  for (const GoalSlice& sl : s.slices) {
    EXPECT_NEAR(sl.d_lo, kGoalMargin, 1e-6);
    EXPECT_NEAR(sl.d_hi, 2.0 - kGoalMargin, 1e-6);
  }
  const GoalRegion r = goal_region(g, s, 40, 0.1);
  EXPECT_NEAR(r.t_lo, 1.0, 1e-12);
  EXPECT_NEAR(r.t_hi, 2.0, 1e-12);
  EXPECT_EQ(r.v_lo, 3.0);
  EXPECT_EQ(r.v_hi, 5.0);
  EXPECT_FALSE(r.has_heading);
  EXPECT_EQ(r.slices.size(), s.slices.size());
  // A goal beyond the projection tube has no slices.
  g.shapes[0].center = {40.0, 20.0};
  EXPECT_TRUE(goal_slices(sc, g, *path).slices.empty());
}

TEST(GoalRegion, AGoalWhoseEndsLieOnSamplesIsTheSameWhereverTheMapLies) {
  // A goal whose ends are whole metres along the route, exactly on the 0.5 m samples: the
  // samples there are in it or not by the rule, not by the rounding of coordinates (5 km
  // and 5,000 km away a goal lanelet's end sample had dropped out: one slice fewer).
  std::vector<GoalSlices> at;
  for (const double far : {0.0, 5e3, 1e5, 5e6}) {
    std::vector<Point2> pts;
    for (int i = 0; i <= 100; ++i) pts.push_back({far + 0.7 * i, far - 0.3 * i});
    ReferencePath path;
    ErrorDetail err;
    ASSERT_EQ(path.init(pts, ReferenceConfig{}, err), PlanStatus::Ok);
    const double c = 0.7 / std::hypot(0.7, 0.3), s = -0.3 / std::hypot(0.7, 0.3);
    auto along = [&](double a, double d) { return Point2{far + a * c - d * s, far + a * s + d * c}; };
    commonroad::Scenario sc;
    commonroad::Lanelet goal;
    goal.left = {along(35.0, 1.75), along(45.0, 1.75)};
    goal.right = {along(35.0, -1.75), along(45.0, -1.75)};
    sc.lanelets.emplace(7, goal);
    commonroad::GoalState g;
    g.lanelets = {7};
    at.push_back(goal_slices(sc, g, path));
    ASSERT_FALSE(at.back().slices.empty()) << far;
    EXPECT_EQ(at.back().slices.size(), at[0].slices.size()) << far;
    EXPECT_NEAR(at.back().s0, at[0].s0, 1e-6) << far;
    EXPECT_NEAR(at.back().ds, at[0].ds, 1e-6) << far;
  }
  // A sample on the goal's start is not in it, one on its end is (a vertex on a sample's
  // line counts as ahead of it): the stretch is the samples 35.5 to 45 m, less the margin.
  EXPECT_NEAR(at[0].s0 - 0.5 * at[0].ds, 35.5 + kGoalMargin, 1e-6);
  EXPECT_NEAR(at[0].s0 + (static_cast<double>(at[0].slices.size()) - 0.5) * at[0].ds, 45.0 - kGoalMargin, 1e-6);
}

TEST(GoalRegion, EverySliceOfAGoalLaneletBesideTheRouteLiesInsideIt) {
  // The goal lanelets lie right of the route until the route joins them late; the goal's
  // time is one step, at which the car must already be in one of them.
  const std::string file = kLarge + "/USA_Lanker-2_18_T-1.xml";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no shared scenarios-large";
  const commonroad::Scenario sc = commonroad::load_scenario(file);
  const commonroad::Route route = commonroad::find_route(sc, sc.problems[0]);
  auto planner = std::make_unique<Planner>();
  PlannerConfig cfg;
  ASSERT_EQ(init_planner(*planner, cfg, route), PlanStatus::Ok);
  const ReferencePath& path = planner->reference_path();
  const commonroad::GoalState& g = sc.problems[0].goals[0];
  const GoalSlices s = goal_slices(sc, g, path);
  ASSERT_GT(s.slices.size(), 10u);
  for (std::size_t k = 0; k < s.slices.size(); ++k) {
    const RefPoint r = path.eval(s.s0 + static_cast<double>(k) * s.ds);
    for (const double d : {s.slices[k].d_lo, s.slices[k].d_hi}) {
      const Point2 p{r.x - d * r.sin_theta, r.y + d * r.cos_theta};
      bool inside = false;
      for (int id : g.lanelets) inside |= commonroad::point_in_polygon(p, sc.lanelets.at(id).polygon());
      EXPECT_TRUE(inside) << "slice " << k << " offset " << d;
    }
  }
  // Before: the goal's middle did not project onto the path, so the car cruised and was
  // 1.3 m beside the goal at its one step.
  EXPECT_EQ(run_closed_loop(sc, 0, {}).outcome, sim::RunOutcome::GoalReached);
}

}  // namespace
}  // namespace rtplan::sim
