// The traffic rules in the core: validation, the checks of a candidate (speed limits) and of
// a longitudinal profile (stop lines), the speed pursuit asks for, and `plan` obeying them in
// a closed loop on a straight road (a limit that drops, a red light, a stop sign, the
// yellow dilemma), with a seeded property: no Ok plan breaks a rule.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "rtplan/capacity.hpp"
#include "rtplan/planner.hpp"
#include "rtplan/traffic_rules.hpp"
#include "support/test_paths.hpp"

namespace rtplan {
namespace {

TrafficRules rules_of(const std::vector<SpeedLimit>& l, const std::vector<StopLine>& s = {}) { return {l, s}; }

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kOnPath[kMaxPoints] = {};  // d = 0 at every point

TEST(TrafficRules, InvalidRulesAreNamed) {
  EXPECT_EQ(rules_error({}), nullptr);
  const std::vector<SpeedLimit> ok{{0, 10, 5}, {10, 20, 8}};
  EXPECT_EQ(rules_error(rules_of(ok)), nullptr);
  const std::vector<SpeedLimit> unsorted{{10, 20, 8}, {0, 10, 5}};
  EXPECT_STREQ(rules_error(rules_of(unsorted)), "rules.speed_limits: not sorted by s_lo");
  const std::vector<SpeedLimit> overlapping{{0, 11, 5}, {10, 20, 8}};
  EXPECT_NE(rules_error(rules_of(overlapping)), nullptr);
  // Overlapping stretches on disjoint bands are one stretch split across the path; on
  // overlapping bands two limits would hold at one point.
  const std::vector<SpeedLimit> bands{{0, 20, 5, -kInf, 1.75}, {0, 20, 8, 1.75, kInf}, {10, 30, 3, 4.0, 6.0}};
  EXPECT_NE(rules_error(rules_of(bands)), nullptr);
  const std::vector<SpeedLimit> beside{{0, 20, 5, -kInf, 1.75}, {0, 20, 8, 1.75, kInf}, {20, 30, 3, 4.0, 6.0}};
  EXPECT_EQ(rules_error(rules_of(beside)), nullptr);
  const std::vector<SpeedLimit> no_band{{0, 20, 5, 1.0, 1.0}};
  EXPECT_NE(rules_error(rules_of(no_band)), nullptr);
  const std::vector<SpeedLimit> empty_stretch{{5, 5, 5}};
  EXPECT_NE(rules_error(rules_of(empty_stretch)), nullptr);
  const std::vector<SpeedLimit> negative{{0, 5, -1}};
  EXPECT_NE(rules_error(rules_of(negative)), nullptr);
  const std::vector<SpeedLimit> nan{{0, std::nan(""), 5}};
  EXPECT_NE(rules_error(rules_of(nan)), nullptr);
  const std::vector<StopLine> backwards{{10, 2, 1}};
  EXPECT_STREQ(rules_error(rules_of({}, backwards)), "rules.stop_lines: a line is not finite or has t_hi < t_lo");
  const std::vector<StopLine> many(kMaxStopLines + 1, StopLine{10, 0, 1});
  EXPECT_STREQ(rules_error(rules_of({}, many)), "rules.stop_lines: more than kMaxStopLines");
}

TEST(TrafficRules, LimitAtFindsTheStretch) {
  const std::vector<SpeedLimit> l{{0, 10, 5}, {20, 30, 8}};
  EXPECT_EQ(limit_at(rules_of(l), 5.0, 0.0), 5.0);
  EXPECT_EQ(limit_at(rules_of(l), 10.0, 0.0), -1.0);  // s_hi is outside
  EXPECT_EQ(limit_at(rules_of(l), 15.0, 0.0), -1.0);
  EXPECT_EQ(limit_at(rules_of(l), 20.0, 0.0), 8.0);
  EXPECT_EQ(limit_at(rules_of(l), 20.0, -50.0), 8.0);  // across the whole width
}

TEST(TrafficRules, LimitAtFindsTheBandAcrossThePath) {
  // The path's lane at 13.9 m/s to d = 1.75 m, the lane beside at 8.3 m/s, and a stretch
  // ahead that starts inside the first one's (sorted by s_lo, not by s_hi).
  const std::vector<SpeedLimit> l{{0, 100, 13.9, -kInf, 1.75}, {0, 50, 8.3, 1.75, kInf}, {50, 60, 5.0, 1.75, 5.25}};
  ASSERT_EQ(rules_error(rules_of(l)), nullptr);
  EXPECT_EQ(limit_at(rules_of(l), 20.0, 0.0), 13.9);
  EXPECT_EQ(limit_at(rules_of(l), 20.0, 1.75), 8.3);  // d_lo is inside
  EXPECT_EQ(limit_at(rules_of(l), 20.0, 1.7), 13.9);
  EXPECT_EQ(limit_at(rules_of(l), 55.0, 3.0), 5.0);
  EXPECT_EQ(limit_at(rules_of(l), 55.0, 6.0), -1.0);
  EXPECT_EQ(limit_at(rules_of(l), 90.0, -3.0), 13.9);
}

TEST(TrafficRules, ACandidateMovingIntoALaneWithALowerLimitMeetsItWhereItEntersTheLane) {
  // 12 m/s along the path, limit 13.9; the lane beside (from d = 1.75 m) is limited to 8.3.
  const std::vector<SpeedLimit> l{{0, 100, 13.9, -kInf, 1.75}, {0, 100, 8.3, 1.75, kInf}};
  const double t[] = {0.0, 1.0, 2.0, 3.0};
  const double s[] = {0.0, 12.0, 24.0, 36.0};
  const double v[] = {12.0, 12.0, 12.0, 12.0};
  const double staying[] = {0.0, 0.5, 1.0, 1.5};
  EXPECT_EQ(check_speed_limits(s, staying, v, t, 4, rules_of(l), 1.5).reason, RejectReason::None);
  const double changing[] = {0.0, 1.0, 2.5, 3.5};
  const Feasibility f = check_speed_limits(s, changing, v, t, 4, rules_of(l), 1.5);
  EXPECT_EQ(f.reason, RejectReason::SpeedLimit);
  EXPECT_EQ(f.step, 2);
  const double slowed[] = {12.0, 10.0, 8.3, 8.3};
  EXPECT_EQ(check_speed_limits(s, changing, slowed, t, 4, rules_of(l), 1.5).reason, RejectReason::None);
}

TEST(TrafficRules, PursuitAsksForTheLimitOfTheBandTheCarIsIn) {
  const std::vector<SpeedLimit> l{{0, 100, 13.9, -kInf, 1.75}, {0, 100, 8.3, 1.75, kInf}};
  RulesConfig config;
  config.speed_margin = 0.0;
  RulesContext x{.s = 10.0, .v = 12.0, .half_length = 2.25, .d = 0.0};
  EXPECT_DOUBLE_EQ(rules_speed(rules_of(l), config, x, 30.0), 13.9);
  x.d = 3.5;
  EXPECT_DOUBLE_EQ(rules_speed(rules_of(l), config, x, 30.0), 8.3);
}

TEST(TrafficRules, ASpeedAboveTheLimitIsRejectedAtItsStep) {
  const std::vector<SpeedLimit> l{{12.0, 100.0, 10.0}};
  const double t[] = {0.0, 0.1, 0.2, 0.3};
  const double s[] = {10.0, 11.0, 12.0, 13.0};
  const double under[] = {10.0, 10.0, 10.0, 10.0};
  EXPECT_EQ(check_speed_limits(s, kOnPath, under, t, 4, rules_of(l), 1.5).reason, RejectReason::None);
  const double over[] = {10.0, 10.2, 10.2, 10.2};  // over only where the limit holds, from step 2
  const Feasibility f = check_speed_limits(s, kOnPath, over, t, 4, rules_of(l), 1.5);
  EXPECT_EQ(f.reason, RejectReason::SpeedLimit);
  EXPECT_EQ(f.step, 2);
}

TEST(TrafficRules, ACarAboveTheLimitMayComeDownAtTheComfortableRate) {
  const std::vector<SpeedLimit> l{{0.0, 100.0, 10.0}};
  const double t[] = {0.0, 1.0, 2.0, 3.0};
  const double s[] = {0.0, 14.0, 27.0, 39.0};
  const double coming_down[] = {15.0, 13.5, 12.0, 10.0};  // 1.5 m/s^2 or faster
  EXPECT_EQ(check_speed_limits(s, kOnPath, coming_down, t, 4, rules_of(l), 1.5).reason, RejectReason::None);
  const double too_slowly[] = {15.0, 14.0, 13.0, 12.0};  // 1 m/s^2
  const Feasibility f = check_speed_limits(s, kOnPath, too_slowly, t, 4, rules_of(l), 1.5);
  EXPECT_EQ(f.reason, RejectReason::SpeedLimit);
  EXPECT_EQ(f.step, 1);
}

TEST(TrafficRules, AFrontPassingAClosedLineIsRejected) {
  const double t[] = {0.0, 1.0, 2.0, 3.0};
  const double s[] = {0.0, 10.0, 20.0, 30.0};
  const double v[] = {10.0, 10.0, 10.0, 10.0};
  // Half length 2: the front passes s = 15 between steps 1 and 2 (front at 12, then 22).
  const std::vector<StopLine> red_then{{15.0, 1.5, 5.0}};
  const Feasibility f = check_stop_lines(s, v, t, 4, 2.0, rules_of({}, red_then), 6.0, 0);
  EXPECT_EQ(f.reason, RejectReason::StopLine);
  EXPECT_EQ(f.step, 2);
  // Closed only before the front gets there, or only after it passed: no rejection.
  const std::vector<StopLine> before{{15.0, 0.0, 1.5}};
  EXPECT_EQ(check_stop_lines(s, v, t, 4, 2.0, rules_of({}, before), 6.0, 0).reason, RejectReason::None);
  const std::vector<StopLine> after{{15.0, 2.5, 9.0}};
  EXPECT_EQ(check_stop_lines(s, v, t, 4, 2.0, rules_of({}, after), 6.0, 0).reason, RejectReason::None);
  // A line the front has passed already, and a waived line, are not held.
  const std::vector<StopLine> behind{{1.0, 0.0, 9.0}};
  EXPECT_EQ(check_stop_lines(s, v, t, 4, 2.0, rules_of({}, behind), 6.0, 0).reason, RejectReason::None);
  EXPECT_EQ(check_stop_lines(s, v, t, 4, 2.0, rules_of({}, red_then), 6.0, 1u).reason, RejectReason::None);
}

TEST(TrafficRules, AProfileThatCouldNoLongerStandBeforeAClosedLineIsRejected) {
  const double t[] = {0.0, 1.0, 2.0};
  const double s[] = {0.0, 10.0, 20.0};
  const double v[] = {10.0, 10.0, 10.0};
  // Its front ends at 22 at 10 m/s; at 6 m/s^2 it needs 8.3 m: a line at 28 is too close,
  // one at 35 is not.
  const std::vector<StopLine> near{{28.0, 0.0, 30.0}}, far{{35.0, 0.0, 30.0}};
  const Feasibility f = check_stop_lines(s, v, t, 3, 2.0, rules_of({}, near), 6.0, 0);
  EXPECT_EQ(f.reason, RejectReason::StopLine);
  EXPECT_EQ(f.step, 2);
  EXPECT_EQ(check_stop_lines(s, v, t, 3, 2.0, rules_of({}, far), 6.0, 0).reason, RejectReason::None);
  // A line that closes only after the car is through at its speed (front at 28 by t = 2.6).
  const std::vector<StopLine> later{{28.0, 3.0, 30.0}};
  EXPECT_EQ(check_stop_lines(s, v, t, 3, 2.0, rules_of({}, later), 6.0, 0).reason, RejectReason::None);
}

TEST(TrafficRules, UnstoppableLinesAreTheOnesTooCloseToStandBefore) {
  const std::vector<StopLine> lines{{5.0, 0, 9}, {50.0, 0, 9}, {-1.0, 0, 9}};
  // 10 m/s at 6 m/s^2: 8.3 m. The first is too close, the second is not, the third is behind.
  EXPECT_EQ(unstoppable_lines(rules_of({}, lines), 0.0, 10.0, 6.0), 1u);
}

TEST(TrafficRules, PursuitBrakesForALowerLimitAheadAndKeepsUnderIt) {
  const std::vector<SpeedLimit> l{{100.0, 200.0, 8.0}};
  const RulesConfig c{};
  const RulesContext far{0.0, 14.0, 2.0, 1.5, 0};
  const RulesContext near{90.0, 14.0, 2.0, 1.5, 0};
  const RulesContext in{150.0, 8.0, 2.0, 1.5, 0};
  const double under = 8.0 - c.speed_margin;
  EXPECT_EQ(rules_speed(rules_of(l), c, far, 14.0), 14.0);  // sqrt(under^2 + 3 * 100) > 14
  EXPECT_NEAR(rules_speed(rules_of(l), c, near, 14.0), std::sqrt(under * under + 2.0 * 1.5 * 10.0), 1e-12);
  EXPECT_NEAR(rules_speed(rules_of(l), c, in, 14.0), under, 1e-12);
  EXPECT_EQ(rules_speed(rules_of(l), c, {250.0, 8.0, 2.0, 1.5, 0}, 14.0), 14.0);  // past it
}

TEST(TrafficRules, PursuitStopsForARedLightAndGoesOnAYellowItCannotStopFor) {
  const RulesConfig c{};
  // Red now and for long, the front 30 m before it at 10 m/s: braked for, to stand 1 m before.
  const std::vector<StopLine> red{{32.0, 0.0, 20.0}};
  EXPECT_NEAR(rules_speed(rules_of({}, red), c, {0.0, 10.0, 2.0, 1.5, 0}, 14.0),
              std::sqrt(2.0 * 1.5 * 29.0), 1e-12);
  // Yellow, red in 2 s: 20 m at 12 m/s would need 3.6 m/s^2 > 1.5: go. At 5 m/s it stops.
  const std::vector<StopLine> yellow{{22.0, 2.0, 20.0}};
  EXPECT_EQ(rules_speed(rules_of({}, yellow), c, {0.0, 12.0, 2.0, 1.5, 0}, 14.0), 14.0);
  EXPECT_LT(rules_speed(rules_of({}, yellow), c, {0.0, 5.0, 2.0, 1.5, 0}, 14.0), 14.0);
  // Red for another 1 s only, the car 4 s away: not held back.
  const std::vector<StopLine> ending{{42.0, 0.0, 1.0}};
  EXPECT_EQ(rules_speed(rules_of({}, ending), c, {0.0, 10.0, 2.0, 1.5, 0}, 14.0), 14.0);
}

TEST(TrafficRules, ACarTimedOntoALineAsItOpensComesNoFasterThanItCouldStandBeforeIt) {
  // DEU_Nuremberg-29_9: red-yellow for another 0.125 s, the front 0.3 m before the line at
  // 1.3 m/s. Reaching it as it opens asks for 2.4 m/s, from which the car could not stop in
  // the last 5 cm (unstoppable_lines waived the line) and crossed a step early.
  const RulesConfig c{};
  const std::vector<StopLine> opening{{10.3, 0.0, 0.125}};
  const RulesContext x{8.0, 1.3, 2.0, 1.5, 0};
  const double v = rules_speed(rules_of({}, opening), c, x, 14.0);
  EXPECT_NEAR(v, std::sqrt(2.0 * 1.5 * 0.3), 1e-12);
}

/// A closed loop on a straight 600 m road with a perfect tracker (the car reaches step 1).
struct RulesLoop : ::testing::Test {
  std::unique_ptr<Planner> planner = std::make_unique<Planner>();
  std::unique_ptr<PlannerOutput> out = std::make_unique<PlannerOutput>();
  PlannerConfig config{};
  EgoState ego{0.0, 0.0, 0.0, 14.0, 0.0, 0.0};
  double t = 0.0;
  void SetUp() override { ASSERT_EQ(planner->init(config, test::straight_path(600.0)), PlanStatus::Ok); }
  /// One cycle with `rules` (times relative to now); the car moves to step 1.
  PlanStatus step(const TrafficRules& rules, double v_des = 14.0) {
    PlannerInput in;
    in.ego = ego;
    in.desired_speed = v_des;
    in.rules = rules;
    const PlanStatus st = planner->plan(in, *out);
    if (out->trajectory.size() >= 2) {
      const TrajectoryPoint& p = out->trajectory[1];
      ego = {p.x, p.y, p.theta, p.v, p.a, p.kappa};
    }
    t += config.horizon.dt;
    return st;
  }
  [[nodiscard]] double front() const { return ego.x + 0.5 * config.vehicle.length; }
};

TEST_F(RulesLoop, ALimitThatDropsIsMetWhereItStarts) {
  // 13.9 m/s, then 8.3 m/s from s = 120 m.
  const std::vector<SpeedLimit> l{{0.0, 120.0, 13.9}, {120.0, 600.0, 8.3}};
  for (int k = 0; k < 400 && ego.x < 300.0; ++k) {
    ASSERT_EQ(step(rules_of(l), 14.0), PlanStatus::Ok) << "cycle " << k;
    EXPECT_LE(ego.v, limit_at(rules_of(l), ego.x, 0.0) + 1e-9) << "at x " << ego.x;
  }
  EXPECT_GE(ego.x, 300.0);
  EXPECT_GT(ego.v, 7.5);  // it drives at the limit, not far below it
}

TEST_F(RulesLoop, ARedLightIsStoodBeforeAndDrivenThroughOnceGreen) {
  // The light 80 m ahead is red for 12 s, then green (closed windows with a quarter step of
  // slack, as the host gives them).
  const double line = 80.0, green_at = 12.0, slack = 0.25 * config.horizon.dt;
  double closest = 1e9;
  while (t < 20.0) {
    const std::vector<StopLine> lines{{line, -slack, green_at - t - slack}};
    const double before = front();
    ASSERT_TRUE(is_outcome(step(t < green_at - slack ? rules_of({}, lines) : TrafficRules{})));
    // t is now the time of the state reached.
    if (before <= line && front() > line) {
      EXPECT_GE(t, green_at - slack) << "crossed on red";
    }
    if (t < green_at - slack) closest = std::fmin(closest, line - front());
  }
  EXPECT_GE(closest, 0.0);
  EXPECT_LE(closest, 3.0);  // it stood close to the line, not far back
  EXPECT_GT(front(), line + 10.0);  // and went on
}

TEST_F(RulesLoop, AYellowTooLateToStopForIsDrivenThrough) {
  // 14 m/s, the front 20 m before a line that turns red in 2 s: 4.9 m/s^2 to stop, more than
  // pursuit.stop_decel, and through at 14 m/s in 1.4 s.
  ego.x = 78.0 - 20.0 - 0.5 * config.vehicle.length;
  const double crossing_v = ego.v;
  for (int k = 0; k < 20; ++k) {
    const std::vector<StopLine> lines{{78.0, 2.0 - t, 20.0}};
    const double before = front();
    ASSERT_EQ(step(rules_of({}, lines)), PlanStatus::Ok) << "cycle " << k;
    if (before <= 78.0 && front() > 78.0) {
      EXPECT_LT(t, 2.0);
    }
  }
  EXPECT_GT(front(), 78.0);
  EXPECT_GT(ego.v, 0.8 * crossing_v);
}

/// A cycle with a red line ahead and `follower` behind.
PlannerInput red_line_and_a_follower(const EgoState& ego, const std::vector<StopLine>& red, const Obstacle& follower) {
  PlannerInput in;
  in.ego = ego;
  in.desired_speed = 14.0;
  in.rules = rules_of({}, red);
  in.obstacles = {&follower, 1};
  return in;
}

/// 8 m behind the ego, as wide as the samples' lateral reach, closing at 14 m/s: with a red
/// line 30 m ahead, closed beyond the horizon, every plan that stands before it is hit.
Obstacle wide_follower(const EgoState& ego) {
  Obstacle follower;
  follower.id = 7;
  follower.shape.length = 4.5;
  follower.shape.width = 12.0;
  follower.current = {ego.x - 8.0, 0.0, 0.0};
  follower.speed = 14.0;
  return follower;
}

TEST_F(RulesLoop, ByDefaultAClosedLineIsKeptEvenWhenKeepingItMeetsAnObstacle) {
  const std::vector<StopLine> red{{front() + 30.0, 0.0, 30.0}};
  const Obstacle follower = wide_follower(ego);
  const PlannerInput in = red_line_and_a_follower(ego, red, follower);
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Emergency);
  EXPECT_FALSE(out->rules_broken);
  EXPECT_GE(out->collision_step, 0);  // the follower's hit is foreseen, and taken
  for (const TrajectoryPoint& p : out->trajectory) EXPECT_LT(p.x + 0.5 * config.vehicle.length, red[0].s);
}

TEST_F(RulesLoop, WhenAllowedARuleIsBrokenOnlyWhileKeepingItMeetsAnObstacleAndIsReportedThatCycleOnly) {
  // rules.break_to_avoid_collision: this cycle's plan drives through (Ok, rules_broken). The
  // next cycle without the follower keeps the rule again, and says so.
  config.rules.break_to_avoid_collision = true;
  ASSERT_EQ(planner->init(config, test::straight_path(600.0)), PlanStatus::Ok);
  const std::vector<StopLine> red{{front() + 30.0, 0.0, 30.0}};
  const Obstacle follower = wide_follower(ego);
  PlannerInput in = red_line_and_a_follower(ego, red, follower);
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  EXPECT_TRUE(out->rules_broken);
  EXPECT_GT(out->trajectory.back().x + 0.5 * config.vehicle.length, red[0].s);
  in.obstacles = {};
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  EXPECT_FALSE(out->rules_broken);
  EXPECT_LT(out->trajectory.back().x + 0.5 * config.vehicle.length, red[0].s);
}

/// 12 m/s on a road limited to 8.3 m/s, a follower as wide as the samples' reach 12 m
/// behind at 14 m/s: every plan that comes down at rules.limit_decel is hit within the
/// horizon, one that keeps its speed up is not.
Obstacle closing_follower(const EgoState& ego) {
  Obstacle follower = wide_follower(ego);
  follower.current.x = ego.x - 12.0;
  return follower;
}

PlannerInput above_a_limit_with_a_follower(EgoState& ego, const std::vector<SpeedLimit>& l, const Obstacle& follower) {
  ego.v = 12.0;
  PlannerInput in;
  in.ego = ego;
  in.desired_speed = 14.0;
  in.rules = rules_of(l);
  in.obstacles = {&follower, 1};
  return in;
}

TEST_F(RulesLoop, ByDefaultALimitIsExceededOnlyWhileKeepingItMeetsAnObstacle) {
  const std::vector<SpeedLimit> l{{0.0, 600.0, 8.3}};
  const Obstacle follower = closing_follower(ego);
  PlannerInput in = above_a_limit_with_a_follower(ego, l, follower);
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  EXPECT_TRUE(out->rules_broken);
  EXPECT_GT(out->trajectory.back().v, l[0].v + 1.0);
  // Without the follower the same start comes down to the limit, within the rules.
  in.obstacles = {};
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  EXPECT_FALSE(out->rules_broken);
  EXPECT_LE(out->trajectory.back().v, l[0].v + 1e-9);
}

TEST_F(RulesLoop, WithExceedingTheLimitOffTheFollowersHitIsTaken) {
  config.rules.exceed_limit_to_avoid_collision = false;
  ASSERT_EQ(planner->init(config, test::straight_path(600.0)), PlanStatus::Ok);
  const std::vector<SpeedLimit> l{{0.0, 600.0, 8.3}};
  const Obstacle follower = closing_follower(ego);
  const PlannerInput in = above_a_limit_with_a_follower(ego, l, follower);
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Emergency);
  EXPECT_FALSE(out->rules_broken);
  EXPECT_GE(out->collision_step, 0);
}

TEST_F(RulesLoop, TheBrakingFallbackMeetsALimitAheadIfAHarderLevelWithinStopDecelMaxCan) {
  // 8 m/s, a 3 m/s limit 3 m ahead of the centre: no candidate (each starts at a = 0) comes
  // down in time, nor does the comfortable braking level (3 m/s^2); 8.7 m/s^2 does. With
  // rules.stop_decel_max at 12 m/s^2 that level is taken, at the default 6 m/s^2 it is too
  // hard to brake for a limit, and the comfortable one is.
  const std::vector<SpeedLimit> l{{0.0, 3.0, 14.0}, {3.0, 600.0, 3.0}};
  PlannerInput in;
  in.ego = {0.0, 0.0, 0.0, 8.0, 0.0, 0.0};
  in.desired_speed = 14.0;
  in.rules = rules_of(l);
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Fallback);
  EXPECT_EQ(out->fallback_decel, config.fallback.comfort_decel);
  config.rules.stop_decel_max = 12.0;
  ASSERT_EQ(planner->init(config, test::straight_path(600.0)), PlanStatus::Ok);
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Fallback);
  EXPECT_GT(out->fallback_decel, config.fallback.comfort_decel);
  for (const TrajectoryPoint& p : out->trajectory) {
    if (p.x >= l[1].s_lo) {
      EXPECT_LE(p.v, l[1].v + 1e-9) << "at x " << p.x;
    }
  }
}

TEST(TrafficRulesProperty, NoOkPlanBreaksARule) {
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  const PlannerConfig config{};
  ASSERT_EQ(planner->init(config, test::straight_path(600.0)), PlanStatus::Ok);
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int ok = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double x0 = 50.0 + 100.0 * u(rng), v0 = 15.0 * u(rng);
    const double cut = x0 + 80.0 * u(rng);
    const std::vector<SpeedLimit> l{{0.0, cut, 5.0 + 10.0 * u(rng)}, {cut, 600.0, 3.0 + 10.0 * u(rng)}};
    const double t_lo = 4.0 * u(rng) - 1.0;
    const std::vector<StopLine> s{{x0 + 10.0 + 60.0 * u(rng), t_lo, t_lo + 10.0 * u(rng)}};
    PlannerInput in;
    in.ego = {x0, 0.0, 0.0, v0, 0.0, 0.0};
    in.desired_speed = 14.0;
    in.rules = rules_of(l, s);
    if (planner->plan(in, *out) != PlanStatus::Ok) continue;
    ++ok;
    const Trajectory& tr = out->trajectory;
    const double half = 0.5 * config.vehicle.length;
    const bool held = (out->stop_lines_passed & 1u) == 0;
    for (std::size_t i = 1; i < tr.size(); ++i) {
      const double lim = limit_at(in.rules, tr[i].x, tr[i].y);
      const double ti = static_cast<double>(i) * config.horizon.dt;
      EXPECT_TRUE(tr[i].v <= lim + 1e-6 || tr[i].v <= v0 - config.rules.limit_decel * ti + 1e-6)
          << "trial " << trial << " step " << i;
      const bool crossing = tr[i - 1].x + half <= s[0].s && tr[i].x + half > s[0].s;
      if (held && crossing && tr[0].x + half <= s[0].s) {
        EXPECT_FALSE(ti >= s[0].t_lo && ti <= s[0].t_hi) << "trial " << trial;
      }
    }
  }
  EXPECT_GT(ok, 150);
}

}  // namespace
}  // namespace rtplan
