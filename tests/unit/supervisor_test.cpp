// rtplan::Supervisor (the freestanding state machine of the safety island): each transition,
// its named reason, the active trajectory's source, the hysteresis, the configuration check.
#include <gtest/gtest.h>

#include <limits>
#include <cmath>
#include <memory>
#include <vector>

#include "rtplan/default_scene.hpp"
#include "rtplan/supervisor.hpp"

namespace rtplan {
namespace {

struct SupervisorTest : ::testing::Test {
  void SetUp() override {
    ASSERT_EQ(planner->init(PlannerConfig{}, default_reference_path(), default_left_boundary(), default_right_boundary()),
              PlanStatus::Ok);
    input = default_planner_input();
    ASSERT_EQ(planner->plan(input, *own), PlanStatus::Ok);
    good.assign(own->trajectory.begin(), own->trajectory.end());
    ASSERT_EQ(supervisor->init(config), PlanStatus::Ok);
  }
  /// One cycle at `now` [s] with `primary` (nullptr: none received).
  const SupervisorOutput& step(double now, const std::vector<TrajectoryPoint>* primary) {
    supervisor->cycle(*planner, input, *own, {primary != nullptr, primary ? std::span(*primary) : std::span<const TrajectoryPoint>{}, 0.0},
                      now, *out);
    return *out;
  }
  std::vector<TrajectoryPoint> bad() const {
    std::vector<TrajectoryPoint> b = good;
    b[4].x = std::numeric_limits<double>::quiet_NaN();
    return b;
  }
  std::unique_ptr<Planner> planner = std::make_unique<Planner>();
  std::unique_ptr<PlannerOutput> own = std::make_unique<PlannerOutput>();
  std::unique_ptr<Supervisor> supervisor = std::make_unique<Supervisor>();
  std::unique_ptr<SupervisorOutput> out = std::make_unique<SupervisorOutput>();
  SupervisorConfig config{};
  PlannerInput input;
  std::vector<TrajectoryPoint> good;
};

TEST_F(SupervisorTest, AGoodPrimaryIsTheActiveTrajectoryAsVerified) {
  const SupervisorOutput& o = step(1.0, &good);
  EXPECT_EQ(o.state, SupervisorState::Normal);
  EXPECT_EQ(o.active, ActiveSource::Primary);
  EXPECT_TRUE(o.primary_check.ok());
  ASSERT_EQ(o.trajectory.size(), good.size());
  EXPECT_NEAR(o.trajectory[20].x, good[20].x, 1e-9);
  EXPECT_EQ(o.switches, 0u);
  EXPECT_EQ(o.cycles, 1u);
}

TEST_F(SupervisorTest, AFailedPrimaryFallsBackAtOnceNamingTheCheckAndPoint) {
  const std::vector<TrajectoryPoint> b = bad();
  const SupervisorOutput& o = step(1.0, &b);
  EXPECT_EQ(o.state, SupervisorState::Fallback);
  EXPECT_EQ(o.reason, SupervisorReason::PrimaryFailed);
  EXPECT_EQ(o.reason_check.failed, VerifyCheck::NotFinite);
  EXPECT_EQ(o.reason_check.index, 4);
  EXPECT_EQ(o.active, ActiveSource::OwnPlan);
  EXPECT_EQ(o.trajectory.back().x, own->trajectory.back().x);
  EXPECT_EQ(o.primary_failures, 1u);
}

TEST_F(SupervisorTest, APrimaryThatRunsARedLightFallsBackToTheOwnPlanThatStops) {
  // A red light the primary (planned without it) drives through; rtplan's own plan of the
  // cycle, given the same rules, stops before it and becomes the active trajectory.
  const double half_length = 0.5 * PlannerConfig{}.vehicle.length;
  const StopLine red[] = {{good.back().s + half_length - 2.0, 0.0, 30.0}};
  input.rules.stop_lines = red;
  ASSERT_GE(static_cast<int>(planner->plan(input, *own)), 0);
  const SupervisorOutput& o = step(1.0, &good);
  EXPECT_EQ(o.state, SupervisorState::Fallback);
  EXPECT_EQ(o.reason_check.failed, VerifyCheck::StopLine) << to_string(o.reason_check.failed);
  EXPECT_EQ(o.active, ActiveSource::OwnPlan);
  ASSERT_FALSE(o.trajectory.empty());
  EXPECT_LT(o.trajectory.back().s + half_length, red[0].s);
}

TEST_F(SupervisorTest, NormalOnlyAfterRecoverCyclesPassingPrimariesInARow) {
  const std::vector<TrajectoryPoint> b = bad();
  step(1.0, &b);
  for (std::uint32_t i = 1; i < config.recover_cycles; ++i) EXPECT_EQ(step(1.0 + 0.1 * i, &good).state, SupervisorState::Fallback);
  step(1.5, &b);  // a failure restarts the count
  for (std::uint32_t i = 1; i < config.recover_cycles; ++i) EXPECT_EQ(step(1.5 + 0.1 * i, &good).state, SupervisorState::Fallback);
  const SupervisorOutput& o = step(3.0, &good);
  EXPECT_EQ(o.state, SupervisorState::Normal);
  EXPECT_EQ(o.reason, SupervisorReason::Recovered);
  EXPECT_EQ(o.switches, 2u);
}

TEST_F(SupervisorTest, ALongFallbackStartsTheBrakingManoeuvre) {
  config.fallback_timeout = 0.25;
  ASSERT_EQ(supervisor->init(config), PlanStatus::Ok);
  EXPECT_EQ(step(1.0, nullptr).primary_check.failed, VerifyCheck::Stale);
  EXPECT_EQ(out->state, SupervisorState::Fallback);
  step(1.2, nullptr);
  EXPECT_EQ(out->state, SupervisorState::Fallback);
  const SupervisorOutput& o = step(1.3, nullptr);
  EXPECT_EQ(o.state, SupervisorState::MrmOperating);
  EXPECT_EQ(o.reason, SupervisorReason::FallbackTimeout);
  EXPECT_EQ(o.active, ActiveSource::Brake);
  EXPECT_LT(o.trajectory.back().v, o.trajectory[0].v);
}

TEST_F(SupervisorTest, WithoutAnOwnPlanAFailedPrimaryBrakesAtOnce) {
  own->status = PlanStatus::OutsideProjectionDomain;
  const SupervisorOutput& o = step(1.0, nullptr);
  EXPECT_EQ(o.state, SupervisorState::MrmOperating);
  EXPECT_EQ(o.reason, SupervisorReason::PrimaryFailed);
  EXPECT_EQ(o.active, ActiveSource::Brake);
}

TEST_F(SupervisorTest, TheManoeuvreSucceedsAtAStandstill) {
  own->status = PlanStatus::OutsideProjectionDomain;
  step(1.0, nullptr);
  input.ego.v = 0.5 * config.standstill_speed;
  const SupervisorOutput& o = step(1.1, nullptr);
  EXPECT_EQ(o.state, SupervisorState::MrmSucceeded);
  EXPECT_EQ(o.reason, SupervisorReason::StandingStill);
}

TEST_F(SupervisorTest, AStalePrimaryIsStaleWhateverItHolds) {
  std::vector<TrajectoryPoint> b = bad();
  supervisor->cycle(*planner, input, *own, {true, b, config.tolerances.max_age + 0.1}, 1.0, *out);
  EXPECT_EQ(out->primary_check.failed, VerifyCheck::Stale);
}

TEST_F(SupervisorTest, ResetStartsANewDriveInNormal) {
  const std::vector<TrajectoryPoint> b = bad();
  step(1.0, &b);
  supervisor->reset();
  EXPECT_EQ(supervisor->state(), SupervisorState::Normal);
  EXPECT_EQ(step(2.0, &good).reason, SupervisorReason::NewReference);
}

TEST_F(SupervisorTest, InitRejectsWhatCannotWork) {
  Supervisor s;
  SupervisorConfig c;
  c.recover_cycles = 0;
  EXPECT_EQ(s.init(c), PlanStatus::InvalidConfig);
  EXPECT_STREQ(s.last_error().what, "supervisor.recover_cycles is less than 1");
  c = {};
  c.fallback_timeout = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(s.init(c), PlanStatus::InvalidConfig);
  c = {};
  c.standstill_speed = -1.0;
  EXPECT_EQ(s.init(c), PlanStatus::InvalidConfig);
  EXPECT_EQ(s.init({}), PlanStatus::Ok);
}

TEST(SupervisorNames, EveryStateReasonAndSourceHasAName) {
  EXPECT_STREQ(to_string(SupervisorState::MrmOperating), "MRM_OPERATING");
  EXPECT_STREQ(to_string(SupervisorReason::FallbackTimeout), "fallback_timeout passed");
  EXPECT_STREQ(to_string(ActiveSource::Brake), "Brake");
  for (int r = 0; r <= static_cast<int>(SupervisorReason::NothingPasses); ++r)
    EXPECT_STRNE(to_string(static_cast<SupervisorReason>(r)), "unknown");
}

}  // namespace
}  // namespace rtplan
