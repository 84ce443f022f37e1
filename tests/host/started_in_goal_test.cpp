// A start that already meets its goal ends there, route or not (issue 39: CommonRoad's own
// test files without lanelets were an error).
#include <gtest/gtest.h>

#include <string>

#include "commonroad/loader.hpp"
#include "sim/closed_loop.hpp"

namespace rtplan::sim {
namespace {

/// A scenario without lanelets: the start at the origin at 0.1 m/s, a goal rectangle around
/// `goal_x` (4 x 4 m) at steps 0 to 1 and 0 to 1 m/s, and `extra` (obstacles).
commonroad::Scenario no_lanelets(double goal_x, const std::string& extra = "") {
  const std::string x = std::to_string(goal_x);
  return commonroad::parse_scenario(
      "<commonRoad benchmarkID=\"ZAM_Start-1_1_T-1\" commonRoadVersion=\"2020a\" timeStepSize=\"0.1\">" + extra +
          "<planningProblem id=\"1\"><initialState><position><point><x>0</x><y>0</y></point></position>"
          "<orientation><exact>0</exact></orientation><time><exact>0</exact></time><velocity><exact>0.1</exact>"
          "</velocity></initialState><goalState><position><rectangle><length>4</length><width>4</width>"
          "<orientation>0</orientation><center><x>" + x + "</x><y>0</y></center></rectangle></position>"
          "<time><intervalStart>0</intervalStart><intervalEnd>1</intervalEnd></time><velocity><intervalStart>0"
          "</intervalStart><intervalEnd>1</intervalEnd></velocity></goalState></planningProblem></commonRoad>",
      "start.xml");
}

TEST(StartedInGoal, AStartInsideTheGoalIsReachedAtStepZeroWithoutARoute) {
  const SimResult r = run_closed_loop(no_lanelets(1.0), 0, {});
  EXPECT_EQ(r.outcome, RunOutcome::GoalReached);
  EXPECT_EQ(r.steps, 0);
  ASSERT_EQ(r.ego.size(), 1u);
  EXPECT_EQ(r.ego[0].v, 0.1);
  ASSERT_TRUE(r.time_to_goal_s.has_value());
  EXPECT_EQ(*r.time_to_goal_s, 0.0);
  EXPECT_NE(r.message.find("not driven (route: the scenario has no lanelets)"), std::string::npos) << r.message;
}

TEST(StartedInGoal, AStartOutsideItStaysAnErrorThatSaysWhy) {
  const SimResult r = run_closed_loop(no_lanelets(30.0), 0, {});
  EXPECT_EQ(r.outcome, RunOutcome::Error);
  EXPECT_EQ(r.message, "route: the scenario has no lanelets");
}

TEST(StartedInGoal, AStartInsideAnObstacleIsACollisionThoughInTheGoal) {
  const std::string obstacle = "<staticObstacle id=\"7\"><type>unknown</type><shape><circle><radius>1</radius></circle>"
                               "</shape><initialState><position><point><x>1</x><y>0</y></point></position><orientation>"
                               "<exact>0</exact></orientation><time><exact>0</exact></time></initialState></staticObstacle>";
  const SimResult r = run_closed_loop(no_lanelets(1.0, obstacle), 0, {});
  EXPECT_EQ(r.outcome, RunOutcome::Collision);
  EXPECT_EQ(r.steps, 0);
}

}  // namespace
}  // namespace rtplan::sim
