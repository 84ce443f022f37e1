// A route the planner cannot take a reference from ends in an error that says where on the
// map, and why (VehicleRun::reference_message).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "commonroad/scenario.hpp"
#include "lane_along.hpp"
#include "sim/closed_loop.hpp"

namespace rtplan::sim {
namespace {

using commonroad::Lanelet;
using commonroad::Scenario;

using test::lane_along;

TEST(ReferenceMessage, ATurnTighterThanAnyReferenceIsNamedWithItsRadiusPlaceAndLanelet) {
  // East to x = 60, a hairpin of 1.5 m radius to the left in lanelet 2 (a lane 2 m wide),
  // and west again 3 m north of the way in, to a goal at x = 30 on the way back.
  Scenario s;
  s.dt = 0.1;
  std::vector<Point2> in, turn, back;
  for (int i = 0; i <= 30; ++i) in.push_back({2.0 * i, 0.0});
  for (int i = 0; i <= 24; ++i) turn.push_back({60.0 + 1.5 * std::sin(M_PI * i / 24.0), 1.5 - 1.5 * std::cos(M_PI * i / 24.0)});
  for (int i = 0; i <= 30; ++i) back.push_back({60.0 - 2.0 * i, 3.0});
  Lanelet a = lane_along(1, in, 2.0), b = lane_along(2, turn, 2.0), c = lane_along(3, back, 2.0);
  a.successors = {2};
  b.successors = {3};
  s.lanelets = {{1, a}, {2, b}, {3, c}};
  commonroad::PlanningProblem pp;
  pp.initial = {0, 10.0, 0.0, 0.0, 5.0, 0.0, std::nullopt};
  commonroad::GoalState g;
  commonroad::Shape box;
  box.length = 6.0;
  box.width = 2.0;
  box.center = {30.0, 3.0};
  g.shapes = {box};
  g.time = commonroad::Interval{0, 300};
  pp.goals = {g};
  s.problems = {pp};
  const SimResult res = run_closed_loop(s, 0, {});
  ASSERT_EQ(res.outcome, RunOutcome::Error) << res.message;
  EXPECT_NE(res.message.find("PathCurvatureTooHigh"), std::string::npos) << res.message;
  EXPECT_NE(res.message.find("turns with a 1.5 m radius at (61."), std::string::npos) << res.message;
  EXPECT_NE(res.message.find("in lanelet 2,"), std::string::npos) << res.message;
  EXPECT_NE(res.message.find("at most 0.40 1/m (a 2.5 m radius)"), std::string::npos) << res.message;
}

}  // namespace
}  // namespace rtplan::sim
