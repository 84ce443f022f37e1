// A lane change of the route takes as long at the car's initial speed as a driver takes
// (2.5 s, at least 20 m) where the lanes have the room: a 20 m change at highway speed put a
// reference in front of the car that no candidate could follow within the friction limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "commonroad/route.hpp"
#include "commonroad/scenario.hpp"
#include "lane_along.hpp"
#include "sim/closed_loop.hpp"

namespace rtplan::commonroad {
namespace {

/// Two lanes east, 400 m long, side by side (the right one at y = 0, the left at y = 3.5),
/// and a car in the right one at x = 20 with `v0` [m/s], to a goal box in the left one whose
/// middle is at `goal_x` (time window `steps`, speed 13-33 m/s).
Scenario two_lanes(double v0, double goal_x, double steps) {
  Scenario s;
  s.dt = 0.1;
  std::vector<Point2> right, left;
  for (int i = 0; i <= 200; ++i) {
    right.push_back({2.0 * i, 0.0});
    left.push_back({2.0 * i, 3.5});
  }
  s.lanelets[1] = test::lane_along(1, right);
  s.lanelets[2] = test::lane_along(2, left);
  PlanningProblem pp;
  pp.initial = {0, 20.0, 0.0, 0.0, v0, 0.0, std::nullopt};
  GoalState g;
  Shape box;
  box.length = 7.0;
  box.width = 3.5;
  box.center = {goal_x, 3.5};
  g.shapes = {box};
  g.time = Interval{0, steps};
  g.velocity = Interval{13.0, 33.0};
  pp.goals = {g};
  s.problems = {pp};
  return s;
}

/// The steepest sideways slope |dy/dx| of the reference between consecutive points.
double steepest_slope(const std::vector<Point2>& ref) {
  double worst = 0.0;
  for (std::size_t i = 1; i < ref.size(); ++i)
    if (const double dx = ref[i].x - ref[i - 1].x; dx > 1e-9) worst = std::max(worst, std::abs(ref[i].y - ref[i - 1].y) / dx);
  return worst;
}

TEST(RouteLaneChange, AtHighwaySpeedTheChangeTakesTwoAndAHalfSecondsNotTwentyMetres) {
  // 3.5 m in a smoothstep over L metres is steepest at 1.5 * 3.5 / L: 0.26 over 20 m,
  // 0.084 over the 62.5 m that 2.5 s at 25 m/s take.
  const Scenario fast = two_lanes(25.0, 300.0, 150);
  const Route r = find_route(fast, fast.problems[0]);
  EXPECT_EQ(r.lanelets, (std::vector<LaneletId>{1, 2}));
  EXPECT_LT(steepest_slope(r.reference), 0.09);
  EXPECT_NEAR(r.reference.back().y, 3.5, 1e-6);
  // In town the change stays 20 m long (2.5 s at 8 m/s and less).
  const Scenario slow = two_lanes(6.0, 300.0, 600);
  EXPECT_GT(steepest_slope(find_route(slow, slow.problems[0]).reference), 0.2);
}

TEST(RouteLaneChange, AGoalInTheNextLaneAtHighwaySpeedIsReachedInTime) {
  // ZAM_Tutorial-1_1's recorded car as the ego: 23 m/s, the goal 92 m ahead in the next
  // lane, 4 s. Before, every candidate broke the curvature or acceleration limits at the
  // start, the car braked to 17.7 m/s and was 7 m short when the window closed.
  const Scenario s = two_lanes(23.0, 112.0, 40);
  const sim::SimResult res = sim::run_closed_loop(s, 0, {});
  EXPECT_EQ(res.outcome, sim::RunOutcome::GoalReached) << res.message << " after " << res.steps << " steps";
  ASSERT_FALSE(res.ego.empty());
  double slowest = res.ego.front().v;
  for (const sim::EgoSample& e : res.ego) slowest = std::min(slowest, e.v);
  EXPECT_GT(slowest, 20.0);  // no braking at the start
}

}  // namespace
}  // namespace rtplan::commonroad
