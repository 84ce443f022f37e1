// Where the map ends just beyond the goal, the road goes on straight (as the road check and
// the checker extend an open lane end) as far as a candidate reaches over the horizon: a car
// that must pass the goal at speed is not made to brake for the end of its path.
#include <gtest/gtest.h>

#include <vector>

#include "commonroad/polyline.hpp"
#include "commonroad/route.hpp"
#include "commonroad/scenario.hpp"
#include "lane_along.hpp"
#include "sim/closed_loop.hpp"

namespace rtplan::commonroad {
namespace {

/// One lane east from x = 0 to x = 200 and a car at 25 m/s from x = 20 to a goal whose middle
/// is 4 m before the lane's end, to be passed at 15-35 m/s (a recorded car's last state at
/// the end of a highway recording, as CommonRoad's dataset converter makes the goal).
Scenario goal_at_the_map_end() {
  Scenario s;
  s.dt = 0.1;
  std::vector<Point2> c;
  for (int i = 0; i <= 100; ++i) c.push_back({2.0 * i, 0.0});
  s.lanelets[1] = test::lane_along(1, c);
  PlanningProblem pp;
  pp.initial = {0, 20.0, 0.0, 0.0, 25.0, 0.0, std::nullopt};
  GoalState g;
  Shape box;
  box.length = 7.0;
  box.width = 3.5;
  box.center = {196.0, 0.0};
  g.shapes = {box};
  g.time = Interval{0, 100};
  g.velocity = Interval{15.0, 35.0};
  g.orientation = Interval{-0.2, 0.2};
  pp.goals = {g};
  s.problems = {pp};
  return s;
}

TEST(RouteTail, AtTheMapsEndTheReferenceGoesOnStraightAsFarAsAsked) {
  const Scenario s = goal_at_the_map_end();
  // From 20 m behind the start (x = 0) to 90 m beyond the goal's middle (x = 286).
  const Route r = find_route(s, s.problems[0], 90.0);
  EXPECT_GE(polyline_length(r.reference), 286.0);
  EXPECT_NEAR(r.reference.back().y, 0.0, 1e-9);
  // The road beside the straight tail is the lane's width on.
  ASSERT_FALSE(r.left.empty());
  EXPECT_GT(r.left.back().x, 250.0);
  EXPECT_NEAR(r.left.back().y, 1.75, 0.05);
  ASSERT_FALSE(r.right.empty());
  EXPECT_NEAR(r.right.back().y, -1.75, 0.05);
}

TEST(RouteTail, AGoalJustBeforeTheMapsEndIsPassedAtTheSpeedItAsks) {
  // Before: the path ended 30 m beyond the lane, every candidate that got farther in 3 s was
  // OutsidePath, and the car braked to 4 m/s before the goal (timeout: unmet velocity).
  const Scenario s = goal_at_the_map_end();
  const sim::SimResult res = sim::run_closed_loop(s, 0, {});
  EXPECT_EQ(res.outcome, sim::RunOutcome::GoalReached) << res.message << " after " << res.steps << " steps";
  ASSERT_FALSE(res.ego.empty());
  EXPECT_GT(res.ego.back().v, 15.0);
}

}  // namespace
}  // namespace rtplan::commonroad
