// J_goal: the miss of a goal region at the best step of its window, and the planner
// steering into a goal region beside the path.
#include "rtplan/goal_cost.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <cmath>
#include <memory>

#include "rtplan/default_scene.hpp"
#include "rtplan/planner.hpp"

namespace rtplan {
namespace {

constexpr std::size_t kN = 31;

/// A straight Frenet path at offset d, speed v, heading `dtheta` off the reference (0).
struct Path {
  double s[kN], d[kN], v[kN], rc[kN], rs[kN], q[kN], dp[kN];
  Path(double v0, double d0, double dtheta) {
    for (std::size_t i = 0; i < kN; ++i) {
      s[i] = v0 * 0.1 * static_cast<double>(i);
      d[i] = d0;
      v[i] = v0;
      rc[i] = 1.0;
      rs[i] = 0.0;
      q[i] = std::cos(dtheta);
      dp[i] = std::sin(dtheta);
    }
  }
  double miss(const PreparedGoal& g) const { return goal_miss(s, d, v, rc, rs, q, dp, g); }
};

/// 20 slices from s = 20 m, 1 m apart, offsets [1, 2] m.
struct Region {
  GoalSlice slices[20];
  GoalRegion g;
  Region() {
    for (GoalSlice& s : slices) s = {1.0, 2.0};
    g.slices = slices;
    g.s0 = 20.0;
    g.ds = 1.0;
    g.t_lo = 2.0;
    g.t_hi = 2.5;
  }
};

TEST(GoalCost, AWindowOutsideTheHorizonIsInactive) {
  Region r;
  r.g.t_lo = 3.5;
  r.g.t_hi = 5.0;
  EXPECT_FALSE(prepare_goal(r.g, kN, 0.1, 4.5, 1.0).active);
  r.g.t_lo = -2.0;
  r.g.t_hi = -1.0;
  EXPECT_FALSE(prepare_goal(r.g, kN, 0.1, 4.5, 1.0).active);
  r.g.t_lo = 2.0;
  r.g.t_hi = 2.5;
  const PreparedGoal p = prepare_goal(r.g, kN, 0.1, 4.5, 1.0);
  EXPECT_TRUE(p.active);
  EXPECT_EQ(p.step_lo, 20u);
  EXPECT_EQ(p.step_hi, 25u);
  r.g.slices = {};
  EXPECT_FALSE(prepare_goal(r.g, kN, 0.1, 4.5, 1.0).active);
}

TEST(GoalCost, AWindowBeyondTheHorizonHoldsACandidateThatEndsInTheGoalsStretch) {
  // J_hold: the window opens at 3.5 s, beyond the 3 s horizon; the stretch is s 19.5..39.5.
  Region r;
  r.g.t_lo = 3.5;
  r.g.t_hi = 5.0;
  const PreparedGoal p = prepare_goal(r.g, kN, 0.1, 4.5, 1.0);
  EXPECT_FALSE(p.active);
  EXPECT_TRUE(p.hold);
  EXPECT_EQ(p.step_hi, kN - 1);
  EXPECT_NEAR(Path(10.0, 0.5, 0.0).miss(p), 0.25, 1e-12);  // ends at s = 30 m, 0.5 m right of it
  EXPECT_EQ(Path(10.0, 1.5, 0.0).miss(p), 0.0);            // inside
  EXPECT_EQ(Path(1.0, 0.5, 0.0).miss(p), 0.0);             // ends at 3 m, before the stretch
  EXPECT_EQ(Path(20.0, 0.5, 0.0).miss(p), 0.0);            // ends at 60 m, beyond it
  // A window within the horizon is J_goal, one gone by neither.
  r.g.t_lo = 2.0;
  EXPECT_FALSE(prepare_goal(r.g, kN, 0.1, 4.5, 1.0).hold);
  r.g.t_lo = -2.0;
  r.g.t_hi = -1.0;
  const PreparedGoal past = prepare_goal(r.g, kN, 0.1, 4.5, 1.0);
  EXPECT_FALSE(past.active || past.hold);
}

TEST(GoalCost, JHoldLeansThePlanIntoTheGoalBeforeItsWindow) {
  // A goal 0.7 to 1.3 m left of the path along 200 m (100 slices), its window at 8 to 9 s:
  // beyond the horizon. J_ref pulls the plan to the path; w_goal_hold leans it into the goal.
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  PlannerConfig config;
  config.pursuit.enabled = false;
  PlannerInput in = default_planner_input();
  GoalSlice slices[100];
  for (GoalSlice& s : slices) s = {0.7, 1.3};
  in.goal.slices = slices;
  in.goal.ds = 2.0;
  in.goal.t_lo = 8.0;
  in.goal.t_hi = 9.0;
  double hold[2] = {0.0, 0.0};
  config.cost.w_goal_stay = 0.0;  // the car starts inside the goal: J_stay alone would keep it there
  for (const int with : {0, 1}) {
    config.cost.w_goal_hold = with * 100.0;
    ASSERT_EQ(planner->init(config, default_reference_path()), PlanStatus::Ok);
    in.goal.s0 = -100.0;
    ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
    in.goal.s0 = out->start.s - 20.0;  // the car is in the goal's stretch, and stays in it
    ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
    EXPECT_EQ(out->cost.goal, 0.0);
    EXPECT_EQ(out->cost.goal_missed, 0);
    hold[with] = static_cast<double>(out->cost.goal_hold);
  }
  EXPECT_GT(hold[0], 0.0);  // on the path: 0.7 m beside the goal
  EXPECT_LT(hold[1], hold[0]);
}

TEST(GoalCost, JStayMarksAPlanThatLeavesSidewaysTheGoalTheCarIsIn) {
  // The stretch is s 19.5..39.5 at offsets [1, 2] m; the window opens beyond the horizon.
  Region r;
  r.g.t_lo = 3.5;
  r.g.t_hi = 5.0;
  PreparedGoal p = prepare_goal(r.g, kN, 0.1, 4.5, 1.0);
  mark_inside(p, 25.0, 1.5);
  EXPECT_TRUE(p.inside);
  const Path leaves(0.5, 0.5, 0.0), stays(0.5, 1.5, 0.0);  // end at s = 1.5 m after 25
  Path leaves_at(0.0, 0.5, 0.0), stays_at(0.0, 1.5, 0.0);
  for (std::size_t i = 0; i < kN; ++i) leaves_at.s[i] = stays_at.s[i] = 25.0 + leaves.s[i];
  EXPECT_TRUE(goal_left(leaves_at.s, leaves_at.d, p));
  EXPECT_FALSE(goal_left(stays_at.s, stays_at.d, p));
  Path ahead(0.0, 0.5, 0.0);  // ends beyond the stretch: not beside it
  for (std::size_t i = 0; i < kN; ++i) ahead.s[i] = 25.0 + 1.0 * static_cast<double>(i);
  EXPECT_FALSE(goal_left(ahead.s, ahead.d, p));
  // Not inside now: beside the slices, before the stretch, or a goal that asks for speed.
  mark_inside(p, 25.0, 0.5);
  EXPECT_FALSE(p.inside);
  EXPECT_FALSE(goal_left(leaves_at.s, leaves_at.d, p));
  mark_inside(p, 10.0, 1.5);
  EXPECT_FALSE(p.inside);
  r.g.v_lo = 2.0;
  p = prepare_goal(r.g, kN, 0.1, 4.5, 1.0);
  mark_inside(p, 25.0, 1.5);
  EXPECT_FALSE(p.inside);
  // A window within the horizon: the last step of the window counts (2.5 s, step 25).
  r.g.v_lo = 0.0;
  r.g.t_lo = 2.0;
  r.g.t_hi = 2.5;
  p = prepare_goal(r.g, kN, 0.1, 4.5, 1.0);
  mark_inside(p, 25.0, 1.5);
  ASSERT_TRUE(p.inside);
  Path late(0.0, 1.5, 0.0);
  for (std::size_t i = 0; i < kN; ++i) late.s[i] = 25.0;
  for (std::size_t i = 26; i < kN; ++i) late.d[i] = 0.5;  // leaves only after the window
  EXPECT_FALSE(goal_left(late.s, late.d, p));
  late.d[25] = 0.5;
  EXPECT_TRUE(goal_left(late.s, late.d, p));
}

TEST(GoalCost, JStayKeepsACarInTheGoalLaneBehindAQueueItWouldPass) {
  // A goal lane 1.75 m either side of the path along 200 m, its window at 8 to 9 s, and a
  // car crawling at 1 m/s 15 m ahead in it. The car would pass it (J_vel); J_stay keeps it.
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  PlannerConfig config;
  config.pursuit.enabled = false;
  PlannerInput in = default_planner_input();
  const Pose start = default_road_pose(20.0, 0.0);
  in.ego.x = start.x;
  in.ego.y = start.y;
  in.ego.theta = start.theta;
  in.ego.v = 8.0;
  in.desired_speed = 13.0;
  Obstacle slow;
  slow.current = default_road_pose(35.0, 0.0);
  slow.speed = 1.0;
  const Obstacle queue[] = {slow};
  in.obstacles = queue;
  GoalSlice slices[100];
  for (GoalSlice& s : slices) s = {-1.75, 1.75};
  in.goal.slices = slices;
  in.goal.ds = 2.0;
  in.goal.s0 = 0.0;
  in.goal.t_lo = 8.0;
  in.goal.t_hi = 9.0;
  double end_d[2] = {0.0, 0.0};
  for (const int with : {0, 1}) {
    config.cost.w_goal_stay = with * 100000.0;
    ASSERT_EQ(planner->init(config, default_reference_path()), PlanStatus::Ok);
    ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
    end_d[with] = out->trajectory[config.horizon.steps].d;
    EXPECT_EQ(out->cost.goal_left, with ? 0 : 1);
  }
  EXPECT_GT(std::fabs(end_d[0]), 1.75);  // without J_stay: beside the goal lane, passing
  EXPECT_LE(std::fabs(end_d[1]), 1.75);  // with it: behind the queue, in the goal lane
}

TEST(GoalCost, InsideAtOneStepOfTheWindowIsNoMiss) {
  Region r;
  const PreparedGoal p = prepare_goal(r.g, kN, 0.1, 4.5, 1.0);
  EXPECT_EQ(Path(10.0, 1.5, 0.0).miss(p), 0.0);  // s = 20..25 m in the window: inside
  EXPECT_NEAR(Path(10.0, 0.5, 0.0).miss(p), 0.25, 1e-12);  // 0.5 m right of the slices
  EXPECT_NEAR(Path(10.0, 3.0, 0.0).miss(p), 1.0, 1e-12);   // 1 m left of them
  // Too slow: at 2.5 s it is at s = 15 m, 4.5 m short of the first slice's reach.
  EXPECT_NEAR(Path(6.0, 1.5, 0.0).miss(p), 4.5 * 4.5, 1e-9);
}

TEST(GoalCost, OnTheBorderOfTwoSlicesTheNearerOfThemCounts) {
  // Slice 0 holds [1, 2], slice 1 [3, 4]; a car standing at their border s = 20.5 m, its
  // arc length rounded either way (a map 5 km away), 2.5 m beside the path: 0.5 m from both.
  Region r;
  r.slices[1] = {3.0, 4.0};
  const PreparedGoal p = prepare_goal(r.g, kN, 0.1, 4.5, 1.0);
  for (const double s : {20.5, std::nextafter(20.5, 0.0), std::nextafter(20.5, 30.0)}) {
    Path standing(0.0, 2.5, 0.0);
    for (double& si : standing.s) si = s;
    EXPECT_NEAR(standing.miss(p), 0.25, 1e-12) << s;
    Path on_slice_1(0.0, 3.5, 0.0);
    for (double& si : on_slice_1.s) si = s;
    EXPECT_EQ(on_slice_1.miss(p), 0.0) << s;  // inside slice 1, which the border belongs to
  }
  EXPECT_EQ(nearest_slices(0.5, 20).lo, 0u);
  EXPECT_EQ(nearest_slices(0.5, 20).hi, 1u);
  EXPECT_EQ(nearest_slices(0.7, 20).lo, 1u);
  EXPECT_EQ(nearest_slices(0.7, 20).hi, 1u);
  EXPECT_EQ(nearest_slices(-3.0, 20).hi, 0u);
  EXPECT_EQ(nearest_slices(25.0, 20).lo, 19u);
}

TEST(GoalCost, SpeedAndHeadingOutsideTheirIntervalsCount) {
  Region r;
  r.g.v_lo = 11.0;
  r.g.v_hi = 12.0;
  PreparedGoal p = prepare_goal(r.g, kN, 0.1, 4.5, 1.0);
  EXPECT_NEAR(Path(10.0, 1.5, 0.0).miss(p), 1.0, 1e-12);  // 1 m/s slow over 1 s
  r.g.v_lo = 0.0;
  r.g.has_heading = true;
  r.g.heading = {-0.1, 0.1};
  p = prepare_goal(r.g, kN, 0.1, 4.5, 1.0);
  EXPECT_EQ(Path(10.0, 1.5, 0.05).miss(p), 0.0);
  // 0.1 rad past the edge: about 0.1 rad x 4.5 m.
  const double m = std::sqrt(Path(10.0, 1.5, 0.2).miss(p));
  EXPECT_NEAR(m, 0.45, 0.01);
  // Headings given beyond 2 pi (CommonRoad does not normalise) still compare as angles.
  r.g.heading = {2.0 * M_PI - 0.1, 2.0 * M_PI + 0.1};
  p = prepare_goal(r.g, kN, 0.1, 4.5, 1.0);
  EXPECT_NEAR(Path(10.0, 1.5, 0.05).miss(p), 0.0, 1e-12);
}

TEST(GoalCost, TheHeadingMarginAimsInsideTheIntervalByAtMostAQuarterOfIt) {
  Region r;
  r.g.has_heading = true;
  r.g.heading = {-0.1, 0.1};
  // 0.05 rad in from each end: 0.04 is inside, 0.06 misses by about 0.01 rad x 4.5 m.
  PreparedGoal p = prepare_goal(r.g, kN, 0.1, 4.5, 1.0, 0.05);
  EXPECT_EQ(Path(10.0, 1.5, 0.04).miss(p), 0.0);
  EXPECT_NEAR(std::sqrt(Path(10.0, 1.5, 0.06).miss(p)), 0.045, 0.001);
  EXPECT_EQ(Path(10.0, 1.5, 0.06).miss(prepare_goal(r.g, kN, 0.1, 4.5, 1.0)), 0.0);  // without a margin: met
  // A margin wider than a quarter of the interval leaves its middle half.
  p = prepare_goal(r.g, kN, 0.1, 4.5, 1.0, 0.3);
  EXPECT_EQ(Path(10.0, 1.5, 0.049).miss(p), 0.0);
  EXPECT_GT(Path(10.0, 1.5, 0.051).miss(p), 0.0);
}

TEST(GoalCost, TheSpeedMarginJudgesInsideTheIntervalButLetsACarStandAtALowerEndOfZero) {
  // USA_US101-22_1: a plan at 17.43 m/s met [17.4155, 23.4155], and the drive crossed the
  // goal at 17.405. With the pursuit's 0.2 m/s margin, 17.5 misses by 0.1155 m/s over 1 s.
  // (Each path stands at s = 25 m, inside the goal's stretch, at the speed given.)
  const auto at = [](double v) {
    Path p(v, 1.5, 0.0);
    for (double& s : p.s) s = 25.0;
    return p;
  };
  Region r;
  r.g.v_lo = 17.4155;
  r.g.v_hi = 23.4155;
  PreparedGoal p = prepare_goal(r.g, kN, 0.1, 4.5, 1.0, 0.0, 0.2);
  EXPECT_NEAR(at(17.5).miss(p), 0.1155 * 0.1155, 1e-9);
  EXPECT_EQ(at(17.5).miss(prepare_goal(r.g, kN, 0.1, 4.5, 1.0)), 0.0);  // without a margin: met
  EXPECT_EQ(at(23.2).miss(p), 0.0);
  EXPECT_GT(at(23.3).miss(p), 0.0);
  // A stop goal [0, 0.4]: standing meets it; the top is a quarter of the width in (0.1 m/s).
  r.g.v_lo = 0.0;
  r.g.v_hi = 0.4;
  p = prepare_goal(r.g, kN, 0.1, 4.5, 1.0, 0.0, 0.2);
  EXPECT_EQ(at(0.0).miss(p), 0.0);
  EXPECT_NEAR(at(0.35).miss(p), 0.05 * 0.05, 1e-12);
}

TEST(GoalCost, BadRegionsAreNamed) {
  Region r;
  EXPECT_EQ(goal_error(r.g), nullptr);
  r.g.ds = 0.0;
  EXPECT_STREQ(goal_error(r.g), "goal.s0/ds is not finite or ds <= 0");
  r.g.ds = 1.0;
  r.slices[3] = {2.0, 1.0};
  EXPECT_STREQ(goal_error(r.g), "goal.slices: d_lo/d_hi is not an interval");
  r.slices[3] = {1.0, 2.0};
  r.g.t_hi = std::numeric_limits<double>::quiet_NaN();
  EXPECT_STREQ(goal_error(r.g), "goal.t_lo/t_hi is not a finite window");
}

TEST(GoalCost, ThePlannerSteersIntoAGoalBesideThePath) {
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  PlannerConfig config;
  ASSERT_EQ(planner->init(config, default_reference_path()), PlanStatus::Ok);
  PlannerInput in = default_planner_input();
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  const double d_without = out->trajectory[30].d;
  // A goal 0.7 to 1.3 m left of the path (a lateral sample is 1 m), over the stretch the
  // car covers in 2 to 3 s.
  const double s_now = out->start.s, v = in.ego.v;
  GoalSlice slices[40];
  for (GoalSlice& s : slices) s = {0.7, 1.3};
  in.goal.slices = slices;
  in.goal.s0 = s_now + 2.0 * v - 10.0;
  in.goal.ds = 1.0;
  in.goal.t_lo = 2.0;
  in.goal.t_hi = 3.0;
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  EXPECT_EQ(out->cost.goal, 0.0);
  bool inside = false;
  for (std::size_t i = 20; i <= 30; ++i) inside |= out->trajectory[i].d >= 0.7 && out->trajectory[i].d <= 1.3;
  EXPECT_TRUE(inside) << "without the goal the plan ends at d = " << d_without;
  EXPECT_LT(d_without, 0.7);
  // A goal no profile reaches this cycle counts for nothing: the plan is the one without it.
  const PlannerInput near_goal = in;
  in.goal.s0 = s_now + 200.0;
  in.goal.t_lo = 0.0;
  in.goal.t_hi = 100.0;
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  EXPECT_EQ(out->cost.goal, 0.0);
  EXPECT_EQ(out->trajectory[30].d, d_without);
  in = near_goal;
  // Invalid regions are InvalidInput, named.
  slices[5] = {3.0, 1.0};
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::InvalidInput);
  EXPECT_STREQ(out->error.what, "goal.slices: d_lo/d_hi is not an interval");
}

TEST(GoalCost, MeetingTheGoalOutweighsASmallSquaredMissByWGoalMiss) {
  // A goal 0.7 to 1.3 m left of the path at 2 to 3 s, and J_ref weighted so that a plan
  // that stays nearer the path and misses the goal by 0.15 m (w_goal x 0.024 m^2 = 24)
  // costs less than one that moves into it: w_goal_miss makes meeting it the better plan.
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  PlannerConfig config;
  config.pursuit.enabled = false;
  config.cost.w_ref = 10.0;
  PlannerInput in = default_planner_input();
  GoalSlice slices[40];
  for (GoalSlice& s : slices) s = {0.7, 1.3};
  in.goal.slices = slices;
  in.goal.ds = 1.0;
  in.goal.t_lo = 2.0;
  in.goal.t_hi = 3.0;
  double total[2] = {0.0, 0.0};
  for (const int with : {0, 1}) {
    config.cost.w_goal_miss = with * 1000.0;
    ASSERT_EQ(planner->init(config, default_reference_path()), PlanStatus::Ok);
    in.goal.s0 = -100.0;  // where the car is found first; then the goal 10 m before 2 s on
    ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
    in.goal.s0 = out->start.s + 2.0 * in.ego.v - 10.0;
    ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
    EXPECT_EQ(out->cost.goal_missed, with ? 0 : 1);
    EXPECT_EQ(out->cost.goal > 0.0, !with);
    if (!with) {
      EXPECT_LT(out->cost.goal, 0.1);  // a near miss, not an unreachable goal
    }
    total[with] = out->cost.total;
  }
  // Meeting the goal costs more by the other terms than the miss did, and less than it
  // with the miss penalty.
  EXPECT_GT(total[1], total[0]);
  EXPECT_LT(total[1], total[0] + 1000.0);
}

}  // namespace
}  // namespace rtplan
