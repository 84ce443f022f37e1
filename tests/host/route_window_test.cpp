// A route that passes the same place twice, or is longer than the planner holds, is driven
// on a window that moves along it (sim/route_window.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "commonroad/route.hpp"
#include "commonroad/scenario.hpp"
#include "lane_along.hpp"
#include "rtplan/planner.hpp"
#include "sim/closed_loop.hpp"
#include "sim/route_window.hpp"

namespace rtplan::sim {
namespace {

using commonroad::Lanelet;
using commonroad::Scenario;

using test::lane_along;

/// From (20, 0) heading east at v [m/s] to a box `length` long around (x, 0), by step t_hi.
commonroad::PlanningProblem problem_to_box(double v, double x, double length, int t_hi) {
  commonroad::PlanningProblem pp;
  pp.initial = {0, 20.0, 0.0, 0.0, v, 0.0, std::nullopt};
  commonroad::GoalState g;
  commonroad::Shape box;
  box.length = length;
  box.width = 3.5;
  box.center = {x, 0.0};
  g.shapes = {box};
  g.time = commonroad::Interval{0, static_cast<double>(t_hi)};
  pp.goals = {g};
  return pp;
}

/// East from x = 0 to 60, once round a circle of radius 12 m to the left back to (60, 0),
/// and on east to x = 160: the route crosses itself where the loop starts and ends.
Scenario loop_scenario() {
  Scenario s;
  s.dt = 0.1;
  std::vector<Point2> a, c, b;
  for (int i = 0; i <= 30; ++i) a.push_back({2.0 * i, 0.0});
  for (int i = 0; i <= 72; ++i) {
    const double phi = -M_PI / 2 + 2.0 * M_PI * i / 72.0;
    c.push_back({60.0 + 12.0 * std::cos(phi), 12.0 + 12.0 * std::sin(phi)});
  }
  c.back() = {60.0, 0.0};
  for (int i = 0; i <= 50; ++i) b.push_back({60.0 + 2.0 * i, 0.0});
  Lanelet la = lane_along(1, a), lc = lane_along(2, c), lb = lane_along(3, b);
  la.successors = {2};
  lc.successors = {3};
  s.lanelets[1] = la;
  s.lanelets[2] = lc;
  s.lanelets[3] = lb;
  s.problems = {problem_to_box(8.0, 140.0, 10.0, 400)};
  return s;
}

TEST(RouteWindow, ARouteThatCrossesItselfIsDrivenOnAWindowThatMovesAlongIt) {
  const Scenario s = loop_scenario();
  // No tube fits the whole route: it passes (60, 0) twice.
  const commonroad::Route route = commonroad::find_route(s, s.problems[0]);
  Planner planner;
  PlannerConfig cfg;
  EXPECT_EQ(init_planner(planner, cfg, route), PlanStatus::PathSelfIntersecting);
  // A window from 10 m behind the car reaches into the loop, not round it.
  RouteWindow window(s, route);
  commonroad::Route part;
  ASSERT_TRUE(window.place({20.0, 0.0}, PlannerConfig{}, planner, cfg, part));
  EXPECT_FALSE(window.at_end());
  EXPECT_GE(cfg.reference.projection_width, kWindowTube);
  EXPECT_NEAR(part.reference.front().x, 10.0, 2.0);
  EXPECT_GT(planner.reference_path().length(), 40.0 + kWindowMinAhead);
  EXPECT_LT(planner.reference_path().length(), commonroad::polyline_length(route.reference));
  // The run moves the window on and reaches the goal beyond the loop.
  const SimResult res = run_closed_loop(s, 0, {});
  EXPECT_EQ(res.outcome, RunOutcome::GoalReached) << res.message << " after " << res.steps << " steps";
}

TEST(RouteWindow, ARouteLongerThanThePlannerHoldsIsDrivenOnAWindowInTimeForItsGoal) {
  // 4.4 km straight to a goal 4.1 km on within 190 s: beyond what the planner's reference
  // holds (PathCapacity at the coarsest step the ladder tries), so the goal lies beyond the
  // first window, and the car's 20 m/s cruise would take 206 s; the run asks for the speed
  // that covers the route in 90 % of the time left.
  Scenario s;
  s.dt = 0.1;
  std::vector<Point2> c;
  for (int i = 0; i <= 440; ++i) c.push_back({10.0 * i, 0.0});
  s.lanelets[1] = lane_along(1, c);
  s.problems = {problem_to_box(20.0, 4150.0, 40.0, 1900)};
  Planner planner;
  PlannerConfig cfg;
  EXPECT_EQ(init_planner(planner, cfg, commonroad::find_route(s, s.problems[0])), PlanStatus::PathCapacity);
  const SimResult res = run_closed_loop(s, 0, {});
  EXPECT_EQ(res.outcome, RunOutcome::GoalReached) << res.message << " after " << res.steps << " steps";
}

}  // namespace
}  // namespace rtplan::sim
