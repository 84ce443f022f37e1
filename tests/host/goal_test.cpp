// sim/goal: a planning problem's goal as CommonRoad judges it, every condition at one step.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/goal.hpp"

namespace rtplan::sim {
namespace {

using commonroad::GoalState;
using commonroad::Interval;
using commonroad::Shape;

/// A goal: a 10 m x 4 m rectangle centred at (50, 0), steps 20..40, 5..10 m/s, heading
/// -0.2..0.2 rad.
struct GoalTest : ::testing::Test {
  void SetUp() override {
    GoalState g;
    Shape box;
    box.length = 10.0;
    box.width = 4.0;
    box.center = {50.0, 0.0};
    g.shapes.push_back(box);
    g.time = Interval{20.0, 40.0};
    g.velocity = Interval{5.0, 10.0};
    g.orientation = Interval{-0.2, 0.2};
    problem.goals.push_back(g);
  }
  EgoSample at(double x, double y, double v = 7.0, double theta = 0.0) const { return {0.0, x, y, theta, v, 0.0, 0.0}; }
  commonroad::Scenario scenario;
  commonroad::PlanningProblem problem;
};

TEST_F(GoalTest, EveryConditionAtOneStep) {
  EXPECT_TRUE(goal_reached(scenario, problem, 30, at(52.0, 1.0)));
  EXPECT_EQ(goal_failures(scenario, problem, 30, at(52.0, 1.0)), "");
}

TEST_F(GoalTest, EachMissedConditionIsNamed) {
  EXPECT_FALSE(goal_reached(scenario, problem, 10, at(52.0, 1.0)));
  EXPECT_EQ(goal_failures(scenario, problem, 10, at(52.0, 1.0)), " time");
  EXPECT_EQ(goal_failures(scenario, problem, 30, at(52.0, 1.0, 12.0)), " velocity(12.000000)");
  EXPECT_EQ(goal_failures(scenario, problem, 30, at(52.0, 1.0, 7.0, 0.5)), " orientation(0.500000)");
  EXPECT_EQ(goal_failures(scenario, problem, 30, at(60.0, 0.0)), " position");
  EXPECT_EQ(goal_failures(scenario, problem, 50, at(60.0, 0.0, 1.0)), " time velocity(1.000000) position");
}

TEST_F(GoalTest, OrientationsAreNotNormalised) {
  // 2 pi + 0.1 is the same heading as 0.1, inside -0.2..0.2.
  EXPECT_TRUE(goal_reached(scenario, problem, 30, at(50.0, 0.0, 7.0, 2.0 * std::numbers::pi + 0.1)));
  EXPECT_TRUE(goal_reached(scenario, problem, 30, at(50.0, 0.0, 7.0, -2.0 * std::numbers::pi - 0.1)));
}

TEST_F(GoalTest, AnOrientationIntervalAnyNumberOfTurnsAwayIsTheSame) {
  // Issue 42: an interval given 5 x 2 pi away was unmet at heading 0 (3 x 2 pi passed).
  const double turn = 2.0 * std::numbers::pi;
  for (const int k : {-7, -5, -1, 1, 3, 5, 7, 40}) {
    problem.goals[0].orientation = Interval{-0.2 + k * turn, 0.2 + k * turn};
    EXPECT_TRUE(goal_reached(scenario, problem, 30, at(50.0, 0.0))) << k;
    EXPECT_FALSE(goal_reached(scenario, problem, 30, at(50.0, 0.0, 7.0, 0.5))) << k;
    const Interval n = commonroad::normalised_orientation(*problem.goals[0].orientation);
    EXPECT_NEAR(n.lo, -0.2, 1e-9) << k;
    EXPECT_NEAR(n.hi, 0.2, 1e-9) << k;
  }
  // Wider than a turn: every heading.
  problem.goals[0].orientation = Interval{-4.0, 4.0};
  EXPECT_TRUE(goal_reached(scenario, problem, 30, at(50.0, 0.0, 7.0, 3.1)));
  EXPECT_NEAR(commonroad::normalised_orientation(Interval{-4.0, 4.0}).hi - commonroad::normalised_orientation(Interval{-4.0, 4.0}).lo, turn, 1e-12);
}

TEST_F(GoalTest, AnyGoalStateCountsAndTheFailuresOfEachAreListed) {
  GoalState later = problem.goals[0];
  later.time = Interval{60.0, 80.0};
  later.velocity.reset();
  problem.goals.push_back(later);
  EXPECT_TRUE(goal_reached(scenario, problem, 70, at(52.0, 1.0, 20.0)));  // the second: no speed bound
  EXPECT_EQ(goal_failures(scenario, problem, 10, at(52.0, 1.0)), " time; time");
}

TEST_F(GoalTest, DistanceToTheGoalArea) {
  EXPECT_EQ(goal_distance(scenario, problem, at(50.0, 1.0)), 0.0);
  EXPECT_NEAR(goal_distance(scenario, problem, at(40.0, 0.0)), 5.0, 1e-12);  // to the edge at x = 45
  EXPECT_NEAR(goal_distance(scenario, problem, at(50.0, 5.0)), 3.0, 1e-12);  // to the edge at y = 2
  problem.goals[0].shapes.clear();  // no position: anywhere
  EXPECT_EQ(goal_distance(scenario, problem, at(500.0, 0.0)), 0.0);
  EXPECT_TRUE(goal_reached(scenario, problem, 30, at(500.0, 0.0)));
}

}  // namespace
}  // namespace rtplan::sim
