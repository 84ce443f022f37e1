#include "rtplan/goal_pursuit.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>

#include "rtplan/default_scene.hpp"
#include "rtplan/planner.hpp"

namespace rtplan {
namespace {

/// A goal 9 slices long at s = 56..64 m (middle 60 m), offsets [1, 2] m beside the path.
struct GoalPursuitTest : ::testing::Test {
  std::array<GoalSlice, 9> slices{};
  GoalRegion goal{};
  PursuitConfig config{};
  PursuitContext x{};
  void SetUp() override {
    slices.fill({1.0, 2.0});
    goal.slices = slices;
    goal.s0 = 56.0;
    goal.ds = 1.0;
    goal.has_time = false;
    x.s = 10.0;
    x.v = 8.0;
    x.cruise = 8.0;
    x.v_cap = 20.0;
    x.v_max = 50.8;
    x.horizon = 3.0;
    x.dt = 0.1;
    x.path_length = 200.0;
    x.projection_width = 5.0;
  }
  /// A stop goal (speeds 0..0.1 m/s) whose window opened long ago and ends in `t_hi` [s].
  void stop_goal_open_for(double t_hi) {
    goal.v_lo = 0.0;
    goal.v_hi = 0.1;
    goal.has_time = true;
    goal.t_lo = -10.0;
    goal.t_hi = t_hi;
  }
};

TEST_F(GoalPursuitTest, AGoalThatAsksToBeStoppedIsApproachedAtCruiseThenBrakedForToStopAtItsMiddle) {
  goal.v_lo = 0.0;
  goal.v_hi = 0.1;
  EXPECT_EQ(pursue(goal, config, x).desired_speed, 8.0);  // 50 m before: cruise
  x.s = 45.0;  // 15 m before: the speed that stops in 15 m at stop_decel, sqrt(2 * 1.5 * 15) = 6.7
  EXPECT_NEAR(pursue(goal, config, x).desired_speed, std::sqrt(2.0 * config.stop_decel * 15.0), 1e-12);
  x.s = 61.0;  // past the middle: the interval's bottom, not its top
  EXPECT_EQ(pursue(goal, config, x).desired_speed, 0.0);
}

TEST_F(GoalPursuitTest, AnOrdinarySpeedIntervalSetsTheCruiseToItsMiddleAndBoundsTheSpeedNearTheGoal) {
  goal.v_lo = 4.0;
  goal.v_hi = 6.0;
  EXPECT_EQ(goal_cruise_speed(goal, config, 8.0, x.v_max), 5.0);
  EXPECT_EQ(pursue(goal, config, x).desired_speed, 5.0);
  // An interval that bounds nothing below the top speed, or a stop goal, keeps the cruise.
  goal.v_hi = 60.0;
  EXPECT_EQ(goal_cruise_speed(goal, config, 8.0, x.v_max), 8.0);
  goal.v_hi = 0.5;
  EXPECT_EQ(goal_cruise_speed(goal, config, 8.0, x.v_max), 8.0);
}

TEST_F(GoalPursuitTest, ATimeWindowAheadSetsASpeedThatIsInTheGoalsMiddleAtTheWindowsMiddleAndLateMeansFaster) {
  // The goal spans 55.5..64.5 m; arrival_band 0.3 leaves 60 +- 1.35 m at the window's middle.
  goal.has_time = true;
  const double half = 0.5 * config.arrival_band * 9.0;
  goal.t_lo = 8.0;
  goal.t_hi = 12.0;  // middle in 10 s, 50 m ahead: cruising at 8 m/s would pass it, so the fastest on time
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).desired_speed, (50.0 + half) / 10.0);
  goal.t_lo = 3.0;
  goal.t_hi = 7.0;  // middle in 5 s: the cruise is too slow, so the slowest on time
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).desired_speed, (50.0 - half) / 5.0);
  goal.t_lo = 5.0;
  goal.t_hi = 7.5;  // middle in 6.25 s: 8 m/s arrives at 60 m, inside the band: the cruise
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).desired_speed, 8.0);
  config.arrival_band = 0.0;  // exactly at the middle
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).desired_speed, 8.0);
  goal.t_lo = goal.t_hi = 100.0;
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).desired_speed, 0.5);  // 50 m in 100 s
  // A window open for long: the middle of what is left of it (15 s), not of the whole
  // (arrival_band still 0: exactly at the goal's middle).
  goal.t_lo = -30.0;
  goal.t_hi = 30.0;
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).desired_speed, 50.0 / 15.0);
}

TEST_F(GoalPursuitTest, ALowerLimitOnTheWayIsCountedByTheArrivalLaw) {
  // Middle in 10 s, 50 m ahead, arrival band 0: 5 m/s. A 2.778 m/s limit over the last 10 m
  // before the middle takes 10 / 2.678 s of it, so the 40 m before go faster.
  goal.has_time = true;
  goal.t_lo = 8.0;
  goal.t_hi = 12.0;
  config.arrival_band = 0.0;
  x.cruise = 13.0;
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).desired_speed, 5.0);
  const SpeedLimit zone[] = {{50.0, 80.0, 2.778}};
  x.road.limits = zone;
  x.road.margin = 0.1;
  x.road.decel = 1e12;  // braking into the zone taking no time
  EXPECT_NEAR(pursue(goal, config, x).desired_speed, 40.0 / (10.0 - 10.0 / 2.678), 1e-9);
  x.road.decel = 1.5;  // braking into it takes time too: faster still
  EXPECT_GT(pursue(goal, config, x).desired_speed, 40.0 / (10.0 - 10.0 / 2.678) + 0.1);
  // In a band beside the car it does not count.
  const SpeedLimit beside[] = {{50.0, 80.0, 2.778, 2.5, 6.0}};
  x.road.limits = beside;
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).desired_speed, 5.0);
}

TEST_F(GoalPursuitTest, LateForAnOpenWindowTheCarReachesTheGoalsStartInTimeAndKeepsItsOwnSpeedWhereThatDoes) {
  // The window open, 0.8 s of it left: its middle (0.4 s) is within timing_horizon, so the
  // goal's start (55.5 m) is aimed at by max(middle, timing_horizon) = 0.5 s.
  goal.has_time = true;
  goal.t_lo = -4.0;
  goal.t_hi = 0.8;
  x.s = 52.0;  // 3.5 m before the start: 7 m/s is on time
  x.v = 5.0;   // too slow: faster
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).desired_speed, 3.5 / 0.5);
  x.v = 7.5;  // on time: its own speed, not the faster cruise that rushes it through the goal
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).desired_speed, 7.5);
  x.v = 12.0;  // faster than the cruise: the cruise
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).desired_speed, 8.0);
  x.s = 10.0;  // 45.5 m in 0.5 s: capped at v_cap
  EXPECT_EQ(pursue(goal, config, x).desired_speed, 20.0);
}

TEST_F(GoalPursuitTest, ACarInsideAStopGoalAimsWhereItsBrakingTakesItNotAheadOfThat) {
  stop_goal_open_for(2.5);
  x.s = 40.0;  // before the goal (55.5..64.5 m): its middle
  EXPECT_EQ(pursue(goal, config, x).target->s, 60.0);
  x.s = 58.0;  // inside at 1.5 m/s: stands 1.5^2 / (2 stop_decel) = 0.75 m on, not at 61.25 m
  x.v = 1.5;
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).target->s, 58.0 + 2.25 / (2.0 * config.stop_decel));
  x.v = 0.0;  // standing: where it stands
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).target->s, 58.0);
  x.v = 12.0;  // too fast to stand inside: the goal's end
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).target->s, 64.5);
}

TEST_F(GoalPursuitTest, ACarInsideAStopGoalWhoseWindowClosesStandsByAFractionOfTheTimeLeft) {
  stop_goal_open_for(2.5);
  x.s = 58.0;
  // At 4 m/s, stop_decel (1.5 m/s^2) would stand it after 2.67 s, past the window's end:
  // it stands by stop_time_fraction x 2.5 s = 1.25 s, after 4 x 1.25 / 2 = 2.5 m.
  x.v = 4.0;
  ASSERT_GT(x.v / config.stop_decel, goal.t_hi);
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).target->s, 58.0 + 0.5 * 4.0 * config.stop_time_fraction * 2.5);
  // With time enough (1.25 s to stand from 1.5 m/s at stop_decel is 1 s), stop_decel.
  x.v = 1.5;
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).target->s, 58.0 + 2.25 / (2.0 * config.stop_decel));
  config.stop_time_fraction = 1.0;  // the whole time left
  x.v = 4.0;
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).target->s, 58.0 + 0.5 * 4.0 * 2.5);
}

TEST_F(GoalPursuitTest, InsideALongGoalTheCruiseThatStaysInsideIsKeptAndTheSpeedKeepsInsideItsInterval) {
  std::array<GoalSlice, 200> long_slices{};
  long_slices.fill({-1.0, 1.0});
  goal.slices = long_slices;  // 55.5..255.5 m, middle 155.5 m
  goal.v_lo = 4.0;
  goal.v_hi = 6.0;  // cruise: the interval's middle, 5 m/s
  goal.has_time = true;
  x.s = 60.0;  // inside, 95 m before the middle, far beyond approach_distance
  goal.t_lo = 3.0;
  goal.t_hi = 5.0;  // the cruise is at 80 m at the window's middle, still inside: no hurry
  EXPECT_EQ(pursue(goal, config, x).desired_speed, 5.0);
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).target->s, 60.0 + 0.5 * config.arrival_band * (255.5 - 60.0));
  // The window open and its middle in 50 s: the cruise would leave the goal, the on-time
  // law asks (255.5 - 60) / 50 = 3.9 m/s, and inside the goal the interval's bottom holds.
  goal.t_lo = -1.0;
  goal.t_hi = 101.0;
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).desired_speed, 4.0 + config.speed_margin);
}

TEST_F(GoalPursuitTest, ACarInsideAGoalAimsAtTheMiddleOfWhatLiesAhead) {
  goal.s0 = 0.5;  // 0..9 m, cut at the path's start
  goal.has_time = true;
  goal.t_lo = -1.0;
  goal.t_hi = 1.0;
  x.s = 5.0;
  x.cruise = 4.0;  // at the window's middle (0.5 s) the cruise is 2 m on: the aim stays
  EXPECT_EQ(pursue(goal, config, x).target->s, 7.0);  // the middle of 5..9 m, not 4.5 m behind the car
  goal.s0 = 20.5;  // not cut, the car before it: the goal's own middle
  EXPECT_EQ(pursue(goal, config, x).target->s, 24.5);
  x.s = 25.0;  // inside it (20..29 m): the middle of its part ahead, not 0.5 m behind the car
  EXPECT_EQ(pursue(goal, config, x).target->s, 27.0);
}

TEST_F(GoalPursuitTest, NearTheGoalTheSpeedKeepsInsideItsSpeedIntervalByTheMargin) {
  goal.v_lo = 4.0;
  goal.v_hi = 6.0;
  x.s = 50.0;
  x.cruise = 20.0;  // an interval that bounds nothing below the top speed would keep it
  goal.v_hi = 8.6;
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).desired_speed, 6.3);  // the middle, 6.3
  goal.v_lo = 0.0;
  goal.v_hi = 60.0;  // bounds nothing: cruise 20, then the top less the margin near the goal
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).desired_speed, 20.0);
  goal.v_lo = 7.0;
  goal.v_hi = 8.6;
  goal.has_time = true;
  goal.t_lo = 0.5;
  goal.t_hi = 1.5;  // on time would need 10 m/s: capped at 8.6 - 0.2
  EXPECT_DOUBLE_EQ(pursue(goal, config, x).desired_speed, 8.4);
}

TEST_F(GoalPursuitTest, TheLateralTargetIsTheGoalsOffsetOnlyNearItAndStaysInsideTheTube) {
  x.lateral_target = -0.5;
  x.s = -30.0;  // 90 m before: the caller's target
  EXPECT_EQ(pursue(goal, config, x).lateral_target, -0.5);
  x.s = 0.0;  // 60 m before: the middle of the goal's middle slice
  EXPECT_EQ(pursue(goal, config, x).lateral_target, 1.5);
  slices[4] = {4.5, 5.5};  // beyond 0.8 x projection_width = 4 m
  EXPECT_EQ(pursue(goal, config, x).lateral_target, 4.0);
}

TEST_F(GoalPursuitTest, TheArrivalTargetIsTheMiddleInsideTheWindowOnceTheWindowIsWithinTheHorizon) {
  goal.v_lo = 4.0;
  goal.v_hi = 6.0;
  EXPECT_FALSE(pursue(goal, config, x).target.has_value());  // no time window: no arrival target
  goal.has_time = true;
  goal.t_lo = 4.0;
  goal.t_hi = 6.0;  // opens after the 3 s horizon
  EXPECT_FALSE(pursue(goal, config, x).target.has_value());
  goal.t_lo = -1.0;  // already open: from now to 6 s
  const std::optional<LongitudinalTarget> target = pursue(goal, config, x).target;
  ASSERT_TRUE(target.has_value());
  const LongitudinalTarget t = *target;
  EXPECT_EQ(t.s, 60.0);
  EXPECT_EQ(t.t_lo, 0.0);
  EXPECT_EQ(t.t_hi, 6.0);
  EXPECT_GE(t.v, 4.0);
  EXPECT_LE(t.v, 6.0);
  x.path_length = 59.0;  // a middle beyond the path's end cannot be a target
  EXPECT_FALSE(pursue(goal, config, x).target.has_value());
}

TEST_F(GoalPursuitTest, AGoalWithoutAPositionOnThePathOnlySetsTheCruise) {
  goal.slices = {};
  goal.v_lo = 2.0;
  goal.v_hi = 4.0;
  x.lateral_target = 0.7;
  const Pursuit p = pursue(goal, config, x);
  EXPECT_EQ(p.desired_speed, 3.0);
  EXPECT_EQ(p.lateral_target, 0.7);
  EXPECT_FALSE(p.target.has_value());
}

TEST_F(GoalPursuitTest, AGoalsHeadingIntervalNarrowsTheAimToWhereThePathMeetsIt) {
  goal.has_time = true;
  goal.t_lo = 0.5;
  goal.t_hi = 1.5;  // the window's middle in 1 s
  x.heading_stretch = true;  // the path's heading fits the goal's interval on 56..58 m only
  x.heading_s_lo = 56.0;
  x.heading_s_hi = 58.0;
  x.s = 50.0;
  const Pursuit p = pursue(goal, config, x);
  ASSERT_TRUE(p.target.has_value());
  EXPECT_DOUBLE_EQ(p.target->s, 57.0);  // the middle of 55.5..58.5 m, not the goal's 60 m
  const double half = 0.5 * config.arrival_band * 3.0;
  EXPECT_DOUBLE_EQ(p.desired_speed, (57.0 + half - 50.0) / 1.0);  // cruise 8 m/s is early: the fastest on time
}

/// Through `plan`: what the planner drives with, with pursuit on and off.
TEST(PlannerPursuit, PlanDrivesWithTheGoalsSpeedAndOffsetUnlessPursuitIsOffOrTheCallerGivesATarget) {
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  PlannerConfig config{};
  ASSERT_EQ(planner->init(config, default_reference_path()), PlanStatus::Ok);
  PlannerInput in = default_planner_input();
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  const double s = out->start.s;
  std::array<GoalSlice, 5> slices{};
  slices.fill({0.5, 1.5});
  in.goal.slices = slices;
  in.goal.s0 = s + 20.0;
  in.goal.ds = 1.0;
  in.goal.has_time = false;
  in.goal.v_lo = 0.0;
  in.goal.v_hi = 0.1;  // stop 22 m ahead
  in.desired_speed = 10.0;
  ASSERT_TRUE(is_outcome(planner->plan(in, *out)));
  EXPECT_NEAR(out->pursuit.desired_speed, std::sqrt(2.0 * config.pursuit.stop_decel * 22.0), 1e-6);
  EXPECT_EQ(out->pursuit.lateral_target, 1.0);
  // The caller's own arrival target is kept.
  in.target = LongitudinalTarget{s + 10.0, 1.0, 2.0, 3.0};
  ASSERT_TRUE(is_outcome(planner->plan(in, *out)));
  ASSERT_TRUE(out->pursuit.target.has_value());
  EXPECT_EQ(out->pursuit.target->s, s + 10.0);
  // Off: the input as given.
  config.pursuit.enabled = false;
  ASSERT_EQ(planner->init(config, default_reference_path()), PlanStatus::Ok);
  ASSERT_TRUE(is_outcome(planner->plan(in, *out)));
  EXPECT_EQ(out->pursuit.desired_speed, 10.0);
  EXPECT_EQ(out->pursuit.lateral_target, 0.0);
}

}  // namespace
}  // namespace rtplan

namespace rtplan {
namespace {

TEST(PlannerPursuit, TheArrivalLawCountsTheCurveOnTheWay) {
  // The default road's 60 m radius curve lies between the car (30 m) and a goal at 150 m
  // whose window's middle is 12 s ahead. At a_lat_max 11.5 m/s^2 the curve allows 26 m/s,
  // above sampling.v_max: nothing binds. At 2 m/s^2 it allows 11 m/s, which the law's own
  // 10 m/s does not reach either; at 1 m/s^2 7.7 m/s: the curve takes longer, so the law
  // asks for more speed on the straights.
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  PlannerInput in = default_planner_input();
  std::array<GoalSlice, 11> slices{};
  slices.fill({-1.0, 1.0});
  in.goal.slices = slices;
  in.goal.s0 = 145.0;
  in.goal.ds = 1.0;
  in.goal.t_lo = 11.0;
  in.goal.t_hi = 13.0;
  in.desired_speed = 19.0;
  double v[3] = {0.0, 0.0, 0.0};
  const double a_lat[3] = {11.5, 2.0, 1.0};
  for (int k = 0; k < 3; ++k) {
    PlannerConfig config{};
    config.pursuit.arrival_band = 0.0;
    config.vehicle.a_lat_max = a_lat[k];
    ASSERT_EQ(planner->init(config, default_reference_path()), PlanStatus::Ok);
    ASSERT_TRUE(is_outcome(planner->plan(in, *out)));
    v[k] = out->pursuit.desired_speed;
  }
  EXPECT_NEAR(v[0], (150.0 - out->start.s) / 12.0, 1e-9);
  EXPECT_EQ(v[1], v[0]);
  EXPECT_GT(v[2], v[0] + 0.5);
}

}  // namespace
}  // namespace rtplan
