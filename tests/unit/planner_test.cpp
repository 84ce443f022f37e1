#include "rtplan/planner.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <cmath>
#include <cstring>
#include <memory>

#include "rtplan/default_scene.hpp"
#include "support/test_paths.hpp"

namespace rtplan {
namespace {

struct PlannerTest : ::testing::Test {
  std::unique_ptr<Planner> planner = std::make_unique<Planner>();
  std::unique_ptr<PlannerOutput> out = std::make_unique<PlannerOutput>();
  PlannerConfig config{};
  void SetUp() override { ASSERT_EQ(planner->init(config, default_reference_path()), PlanStatus::Ok); }
  /// The paper's 4 x 4 x 4 grid, the default scene without obstacles, the ego's projection.
  void init_paper_grid(PlannerInput& in, Projection& p) {
    config.sampling.t_count = config.sampling.d_count = config.sampling.v_count = 4;
    ASSERT_EQ(planner->init(config, default_reference_path()), PlanStatus::Ok);
    in = default_planner_input();
    in.obstacles = {};
    ASSERT_EQ(planner->reference_path().project(in.ego.x, in.ego.y, p), PlanStatus::Ok);
  }
};

TEST_F(PlannerTest, DefaultScenePlansOk) {
  const PlannerInput in = default_planner_input();
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  EXPECT_EQ(out->candidate_count, 336u);  // 6 x 7 x 8
  ASSERT_EQ(out->trajectory.size(), 31u);
  EXPECT_GE(out->selected, 0);
  EXPECT_NEAR(out->trajectory[0].x, in.ego.x, 1e-9);
  EXPECT_NEAR(out->trajectory[0].y, in.ego.y, 1e-9);
  EXPECT_NEAR(out->trajectory[0].v, in.ego.v, 1e-9);
  EXPECT_NEAR(out->trajectory[0].theta, in.ego.theta, 1e-9);
  EXPECT_NEAR(out->trajectory[30].t, 3.0, 1e-12);
  std::uint32_t rejected = 0;
  for (auto r : out->rejections) rejected += r;
  EXPECT_EQ(rejected + out->feasible_count, out->candidate_count);
  // The selected candidate is the cheapest feasible one.
  for (const Candidate& c : out->candidates)
    if (c.reason == RejectReason::None) { EXPECT_GE(c.cost.total, out->cost.total); }
  EXPECT_EQ(out->cost.total, out->candidates[static_cast<std::size_t>(out->selected)].cost.total);
}

// Issue 42 item 15: a looser curvature-rate limit never leaves fewer feasible candidates.
// kappa_dot_max 1000 made the swept boxes of the in-step collision check metres wide (the
// curvature within a step bounded by its ends' plus kappa_dot_max dt, not by kappa_max):
// 82 feasible became 0 and the default scene an Emergency.
TEST_F(PlannerTest, ALooserCurvatureRateLimitNeverLeavesFewerFeasibleCandidates) {
  const PlannerInput in = default_planner_input();
  std::uint32_t before = 0;
  for (const double kappa_dot_max : {0.4, 1.0, 10.0, 1000.0}) {
    PlannerConfig c;
    c.vehicle.kappa_dot_max = kappa_dot_max;
    ASSERT_EQ(planner->init(c, default_reference_path(), default_left_boundary(), default_right_boundary()), PlanStatus::Ok);
    ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok) << kappa_dot_max;
    EXPECT_GE(out->feasible_count, before) << kappa_dot_max;
    EXPECT_GT(out->feasible_count, 0u) << kappa_dot_max;
    before = out->feasible_count;
  }
}

TEST_F(PlannerTest, CandidateTrajectoryReproducesTheSelection) {
  ASSERT_EQ(planner->plan(default_planner_input(), *out), PlanStatus::Ok);
  Trajectory t;
  ASSERT_TRUE(planner->candidate_trajectory(static_cast<std::size_t>(out->selected), t));
  ASSERT_EQ(t.size(), out->trajectory.size());
  EXPECT_EQ(std::memcmp(t.data(), out->trajectory.data(), t.size() * sizeof(TrajectoryPoint)), 0);
  EXPECT_FALSE(planner->candidate_trajectory(336, t));
}

TEST_F(PlannerTest, BitIdenticalAcrossRuns) {
  auto other = std::make_unique<Planner>();
  auto out2 = std::make_unique<PlannerOutput>();
  ASSERT_EQ(other->init(config, default_reference_path()), PlanStatus::Ok);
  planner->plan(default_planner_input(), *out);
  other->plan(default_planner_input(), *out2);
  other->plan(default_planner_input(), *out2);  // a second cycle must not depend on the first
  ASSERT_EQ(out->trajectory.size(), out2->trajectory.size());
  EXPECT_EQ(std::memcmp(out->trajectory.data(), out2->trajectory.data(), out->trajectory.size() * sizeof(TrajectoryPoint)), 0);
}

TEST_F(PlannerTest, NaNStateIsInvalidInput) {
  for (int field = 0; field < 6; ++field) {
    PlannerInput in = default_planner_input();
    double* f[] = {&in.ego.x, &in.ego.y, &in.ego.theta, &in.ego.v, &in.ego.a, &in.ego.kappa};
    *f[field] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(planner->plan(in, *out), PlanStatus::InvalidInput) << field;
    EXPECT_TRUE(out->trajectory.empty());
    EXPECT_GT(std::strlen(out->error.what), 0u);
  }
  PlannerInput in = default_planner_input();
  in.ego.v = -1.0;
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::InvalidInput);
}

TEST_F(PlannerTest, EgoOutsideProjectionDomain) {
  PlannerInput in = default_planner_input();
  in.ego.y = 20.0;  // 20 m beside a road whose projection domain is 5 m wide
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::OutsideProjectionDomain);
  in = default_planner_input();
  in.ego.x = -5.0;  // before the start of the path
  in.ego.y = 0.0;
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::OutsideProjectionDomain);
  in = default_planner_input();
  in.ego.theta = M_PI;  // driving against the path
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::OutsideProjectionDomain);
}

TEST(PlannerInit, BadPathsAndConfigsHaveExactStatus) {
  auto p = std::make_unique<Planner>();
  PlannerConfig config;
  EXPECT_EQ(p->init(config, {}), PlanStatus::PathTooShort);
  const std::vector<Point2> cross = {{0, 0}, {20, 0}, {20, 20}, {10, 20}, {10, -10}};
  EXPECT_EQ(p->init(config, cross), PlanStatus::PathSelfIntersecting);
  EXPECT_FALSE(p->initialized());
  auto out = std::make_unique<PlannerOutput>();
  EXPECT_EQ(p->plan(default_planner_input(), *out), PlanStatus::NotInitialized);
  config.sampling.t_count = 0;
  EXPECT_EQ(p->init(config, default_reference_path()), PlanStatus::InvalidConfig);
  EXPECT_STREQ(p->last_error().what, "sampling.t_count must be >= 1");
  config = {};
  config.vehicle.wheelbase = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(p->init(config, default_reference_path()), PlanStatus::InvalidConfig);
  config = {};
  config.sampling.t_count = kMaxTimeSamples + 1;
  EXPECT_EQ(p->init(config, default_reference_path()), PlanStatus::Capacity);
  config = {};
  config.horizon.steps = kMaxSteps + 1;
  EXPECT_EQ(p->init(config, default_reference_path()), PlanStatus::Capacity);
}

TEST(PlannerSampling, CurrentStateIsAlwaysACandidate) {
  auto p = std::make_unique<Planner>();
  PlannerConfig config;
  // Only violent samples: 0.5 s to reach d = 3 m at 40 m/s. The current offset and speed
  // replace them, so "keep going" is a candidate and it is feasible.
  config.sampling = {0.5, 0.5, 1, 3.0, 3.0, 1, 40.0, 40.0, 1};
  ASSERT_EQ(p->init(config, test::straight_path(200.0)), PlanStatus::Ok);
  PlannerInput in;
  in.ego = {20.0, 0.5, 0.0, 15.0, 0.0, 0.0};
  auto out = std::make_unique<PlannerOutput>();
  ASSERT_EQ(p->plan(in, *out), PlanStatus::Ok);
  EXPECT_DOUBLE_EQ(out->candidates[0].d_end, 0.5);
  EXPECT_DOUBLE_EQ(out->candidates[0].v_end, 15.0);
}

TEST(PlannerFallback, FallbackTrajectoryIsBrakingInLane) {
  auto p = std::make_unique<Planner>();
  PlannerConfig config;
  // 0.3 s to end the ego's lateral drift (heading 0.1 rad off the path): all infeasible.
  config.sampling = {0.3, 0.3, 1, -3.0, 3.0, 2, 10.0, 20.0, 2};
  ASSERT_EQ(p->init(config, test::straight_path(300.0)), PlanStatus::Ok);
  PlannerInput in;
  in.ego = {20.0, 0.5, 0.1, 15.0, 0.0, 0.0};
  auto out = std::make_unique<PlannerOutput>();
  const PlanStatus st = p->plan(in, *out);
  ASSERT_EQ(st, PlanStatus::Fallback);
  EXPECT_EQ(out->selected, -1);
  EXPECT_EQ(out->feasible_count, 0u);
  EXPECT_DOUBLE_EQ(out->fallback_decel, config.fallback.comfort_decel);
  ASSERT_EQ(out->trajectory.size(), 31u);
  for (std::size_t i = 1; i < out->trajectory.size(); ++i) {
    EXPECT_LE(out->trajectory[i].v, out->trajectory[i - 1].v + 1e-9) << i;
    EXPECT_NEAR(out->trajectory[i].d, 0.5, 1.0) << i;  // drifts, then settles back
    EXPECT_TRUE(std::isfinite(out->trajectory[i].x));
  }
  EXPECT_NEAR(out->trajectory[30].d, 0.5, 1e-9);  // back at the offset after settle_time
  EXPECT_NEAR(out->trajectory[10].v, 15.0 - 3.0 * 1.0, 0.3);  // comfort_decel for 1 s
}

}  // namespace
TEST_F(PlannerTest, ArrivalTargetIsReachedInItsWindow) {
  // Worked out on the paper's 4 x 4 x 4 grid, where the target profile is the cheapest.
  PlannerInput in;
  Projection p;
  ASSERT_NO_FATAL_FAILURE(init_paper_grid(in, p));
  in.target = LongitudinalTarget{p.s + 20.0, 2.0, 2.0, 8.0};  // 20 m ahead in exactly 2 s, at 8 m/s
  in.desired_speed = 8.0;
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  EXPECT_EQ(out->candidate_count, 64u + 16u);  // one target profile x 16 lateral profiles
  EXPECT_NEAR(out->trajectory[20].s, p.s + 20.0, 1e-6);
  EXPECT_NEAR(out->trajectory[20].v, 8.0, 0.05);
  EXPECT_NEAR(out->cost.target, 0.0, 1e-9);
  // A window of 1.5 s to 2.5 s: three arrival steps, the cost is the best one's miss.
  in.target = LongitudinalTarget{p.s + 20.0, 1.5, 2.5, 8.0};
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  EXPECT_EQ(out->candidate_count, 64u + 48u);
  double best_miss = std::numeric_limits<double>::infinity();  // the candidates on a target profile arrive exactly
  for (const Candidate& c : out->candidates)
    if (c.reason == RejectReason::None) best_miss = std::fmin(best_miss, c.cost.target);
  EXPECT_LT(best_miss, 1e-6);
  // A window beyond the horizon adds nothing.
  in.target = LongitudinalTarget{p.s + 80.0, 5.0, 6.0, 8.0};
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  EXPECT_EQ(out->candidate_count, 64u);
  EXPECT_EQ(out->cost.target, 0.0);
}

TEST_F(PlannerTest, NoArrivalProfileEndsBeforeTheShortestSampledEndTime) {
  // A quintic one step long moves the car any distance at any speed, and the checks see
  // its acceleration only at the grid points: target profiles start at sampling.t_min.
  PlannerInput in;
  Projection p;
  ASSERT_NO_FATAL_FAILURE(init_paper_grid(in, p));
  in.target = LongitudinalTarget{p.s + 5.0, 0.1, 0.5, 0.0};  // closes before t_min = 0.8 s: no profile
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  EXPECT_EQ(out->candidate_count, 64u);
  in.target = LongitudinalTarget{p.s + 5.0, 0.1, 0.8, 0.0};  // reaches t_min: one profile, ending there
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  EXPECT_EQ(out->candidate_count, 64u + 16u);
  double v_at_min = std::numeric_limits<double>::infinity();  // the profile that arrives at rest does so at 0.8 s, not before
  for (std::size_t i = 64; i < out->candidate_count; ++i) {
    Trajectory t;
    ASSERT_TRUE(planner->candidate_trajectory(i, t));
    EXPECT_GT(t[7].v, 0.5);
    v_at_min = std::fmin(v_at_min, t[8].v);
  }
  EXPECT_NEAR(v_at_min, 0.0, 1e-9);
}

TEST_F(PlannerTest, BadArrivalTargetIsRejectedWithItsField) {
  PlannerInput in = default_planner_input();
  in.target = LongitudinalTarget{std::numeric_limits<double>::quiet_NaN(), 1.0, 2.0, 5.0};
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::InvalidInput);
  EXPECT_NE(std::strstr(out->error.what, "target.s"), nullptr);
  in.target = LongitudinalTarget{10.0, 2.0, 1.0, 5.0};
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::InvalidInput);
  EXPECT_NE(std::strstr(out->error.what, "target.t_lo"), nullptr);
  in.target = LongitudinalTarget{10.0, 1.0, 2.0, -1.0};
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::InvalidInput);
  EXPECT_NE(std::strstr(out->error.what, "target.v"), nullptr);
  in.target = LongitudinalTarget{1e6, 1.0, 2.0, 5.0};
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::InvalidInput);
  in.target = LongitudinalTarget{-1.0, 1.0, 2.0, 5.0};  // "no target" is an empty optional, not a negative s
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::InvalidInput);
  EXPECT_NE(std::strstr(out->error.what, "target.s"), nullptr);
}

TEST_F(PlannerTest, DesiredSpeedIsTheConfigsWhenNoneIsGivenAndANegativeOneIsAnError) {
  PlannerInput in = default_planner_input();
  in.goal = {};
  in.desired_speed.reset();
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  EXPECT_EQ(out->pursuit.desired_speed, PlannerConfig{}.cost.desired_speed);
  in.desired_speed = 5.0;
  ASSERT_EQ(planner->plan(in, *out), PlanStatus::Ok);
  EXPECT_EQ(out->pursuit.desired_speed, 5.0);
  in.desired_speed = -1.0;
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::InvalidInput);
  EXPECT_NE(std::strstr(out->error.what, "desired_speed"), nullptr);
}

TEST(PlannerCapacity, TargetNeedsRoomInTheCandidateCapacity) {
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  PlannerConfig config;
  config.sampling.t_count = 16;  // 16 x 8 = kMaxLonProfiles longitudinal profiles: no room for targets
  config.sampling.v_count = 8;
  ASSERT_EQ(planner->init(config, default_reference_path()), PlanStatus::Ok);
  PlannerInput in = default_planner_input();
  in.target = LongitudinalTarget{50.0, 1.0, 2.0, 5.0};
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::Capacity);
  in.target.reset();
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::Ok);
}

TEST(PlannerConfigValidation, HugeSmoothingLengthIsRejected) {
  PlannerConfig c;
  ErrorDetail e;
  c.reference.smoothing_length = 1e300;  // would overflow the window's sample count
  EXPECT_EQ(validate(c, e), PlanStatus::InvalidConfig);
  EXPECT_NE(std::strstr(e.what, "smoothing_length"), nullptr);
  c.reference.smoothing_length = 1000.0;
  EXPECT_EQ(validate(c, e), PlanStatus::Ok);
}

TEST(PlannerConfigValidation, ManoeuvresShorterThanAStepAreRejected) {
  // Found by the planner fuzzer: t_min = 1e-300 s overflowed the quartic's coefficients to
  // NaN, which then indexed the reference path.
  PlannerConfig c;
  ErrorDetail e;
  c.sampling.t_min = 1e-300;
  EXPECT_EQ(validate(c, e), PlanStatus::InvalidConfig);
  EXPECT_STREQ(e.what, "sampling.t_min must be >= horizon.dt");
  c = PlannerConfig{};
  c.horizon.dt = 1e-300;
  EXPECT_EQ(validate(c, e), PlanStatus::InvalidConfig);
  c = PlannerConfig{};
  c.sampling.t_max = 1e9;
  EXPECT_EQ(validate(c, e), PlanStatus::InvalidConfig);
}

TEST(ReferencePathEval, NaNArcLengthGivesNaNNotAnIndex) {
  auto path = std::make_unique<ReferencePath>();
  ErrorDetail e;
  ASSERT_EQ(path->init(default_reference_path(), ReferenceConfig{}, e), PlanStatus::Ok);
  EXPECT_TRUE(std::isnan(path->eval(std::numeric_limits<double>::quiet_NaN()).x));
  EXPECT_TRUE(std::isnan(path->eval_frame(std::numeric_limits<double>::quiet_NaN()).kappa) || path->eval_frame(std::numeric_limits<double>::quiet_NaN()).kappa == 0.0);
}

}  // namespace rtplan

namespace rtplan {
namespace {

/// Plans from rest (or crawling) with the car 0.25 rad off the path's heading; returns the
/// status and, in `check`, the planner's own verdict on its trajectory.
PlanStatus plan_off_heading(double v, double low_speed, PlannerOutput& out, VerifyResult& check) {
  auto planner = std::make_unique<Planner>();
  PlannerConfig config;
  config.sampling.low_speed = low_speed;
  if (planner->init(config, test::straight_path(300.0)) != PlanStatus::Ok) return PlanStatus::InvalidConfig;
  PlannerInput in;
  in.ego = {20.0, 0.3, 0.25, v, 0.0, 0.0};
  in.desired_speed = 8.0;
  const PlanStatus st = planner->plan(in, out);
  check = planner->verify(out.trajectory, in, 0.0);
  return st;
}

TEST(PlannerLowSpeed, AtRestTheHeadingStaysAndThePlanPassesItsOwnChecks) {
  auto out = std::make_unique<PlannerOutput>();
  VerifyResult check;
  for (const double v : {0.0, 0.5, 1.5}) {
    EXPECT_EQ(plan_off_heading(v, 2.0, *out, check), PlanStatus::Ok) << v;
    EXPECT_TRUE(check.ok()) << v << ": " << to_string(check.failed) << " at " << check.index;
    // Until it has moved, the car points where it pointed: the heading changes only with
    // the distance driven (|dtheta| <= kappa_max ds).
    const Trajectory& t = out->trajectory;
    for (std::size_t i = 1; i < t.size(); ++i) {
      const double ds = std::hypot(t[i].x - t[i - 1].x, t[i].y - t[i - 1].y);
      EXPECT_LE(std::fabs(t[i].theta - t[i - 1].theta), 0.72 * ds + 1e-9) << v << " point " << i;
    }
    EXPECT_NEAR(t[1].theta, 0.25, 0.01) << v;
  }
  // The time-domain lateral profiles (low-speed mode off) lose the heading at rest: the
  // car would turn in place, which the planner's own verification rejects.
  EXPECT_EQ(plan_off_heading(0.0, 0.0, *out, check), PlanStatus::Ok);
  EXPECT_EQ(check.failed, VerifyCheck::YawRate);
  EXPECT_NEAR(out->trajectory[1].theta, 0.0, 1e-6);
}

TEST(PlannerBrake, BrakesToAStandstillWithinTheLimitsAndChecksObstacles) {
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  PlannerInput in = default_planner_input();
  EXPECT_EQ(planner->brake(in, *out), PlanStatus::NotInitialized);
  ASSERT_EQ(planner->init(PlannerConfig{}, default_reference_path(), default_left_boundary(), default_right_boundary()),
            PlanStatus::Ok);
  ASSERT_EQ(planner->brake(in, *out), PlanStatus::Fallback);
  EXPECT_EQ(out->candidate_count, 0u);
  EXPECT_GT(out->fallback_decel, 0.0);
  ASSERT_EQ(out->trajectory.size(), PlannerConfig{}.horizon.steps + 1u);
  EXPECT_EQ(out->trajectory[0].x, in.ego.x);
  for (std::size_t i = 1; i < out->trajectory.size(); ++i) EXPECT_LE(out->trajectory[i].v, out->trajectory[i - 1].v + 1e-12);
  EXPECT_GE(out->trajectory.back().v, 0.0);
  // An obstacle standing in the lane just ahead: the braking trajectory is checked against it.
  Obstacle wall;
  wall.current = default_road_pose(in.ego.x + 6.0, 0.0);
  wall.shape.length = 2.0;
  wall.shape.width = 10.0;
  const Obstacle walls[] = {wall};
  in.obstacles = walls;
  EXPECT_EQ(planner->brake(in, *out), PlanStatus::Emergency);
  EXPECT_EQ(out->collision_obstacle, 0);
  in.ego.v = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(planner->brake(in, *out), PlanStatus::InvalidInput);
}

}  // namespace
}  // namespace rtplan
