// SupervisorCore: verification of the primary, the state machine and its hysteresis.
#include <gtest/gtest.h>

#include <limits>
#include <cmath>
#include <vector>

#include "dds/message_buffers.hpp"
#include "dds/supervisor_core.hpp"
#include "sim/transport/wire_exchange.hpp"
#include "rtplan/default_scene.hpp"

namespace rtplan::dds {
namespace {

struct SupervisorFixture : ::testing::Test {
  void SetUp() override {
    reference.fill(default_reference_path(), default_left_boundary(), default_right_boundary(), PlannerConfig{}, to_time(0.0));
    ASSERT_TRUE(primary_planner.on_reference(reference.msg()));
    ASSERT_TRUE(supervisor.on_reference(reference.msg()));
    input = default_planner_input();
  }
  /// One cycle at time t [s] with the primary good, bad (NaN), or absent.
  bool step(double t, const char* primary) {
    messages.fill(input, t, 0.1);
    const NodeInputs in{&messages.odometry, &messages.acceleration, &messages.objects.msg(), &messages.goal};
    if (std::string(primary) == "none") return supervisor.cycle(in, nullptr, 0.0);
    EXPECT_TRUE(primary_planner.cycle(in));
    bad.points.assign(primary_planner.trajectory().points._buffer,
                      primary_planner.trajectory().points._buffer + primary_planner.trajectory().points._length);
    bad.msg = primary_planner.trajectory();
    bind_sequence(bad.msg.points, bad.points.data(), bad.points.size(), bad.points.size());
    if (std::string(primary) == "bad") bad.points[4].pose.position.x = std::numeric_limits<double>::quiet_NaN();
    return supervisor.cycle(in, &bad.msg, 0.0);
  }
  ReferenceBuffer reference;
  PlannerInput input;
  InputMessages messages;
  NodeCore primary_planner{PlannerConfig{}};
  TrajectoryBuffer bad;
  SupervisorConfig config{};
  SupervisorCore supervisor{PlannerConfig{}, config};
};

TEST_F(SupervisorFixture, AGoodPrimaryIsForwarded) {
  ASSERT_TRUE(step(1.0, "good"));
  EXPECT_EQ(supervisor.state(), SupervisorState::Normal);
  EXPECT_STREQ(supervisor.status().primary_check_name, "None");
  EXPECT_EQ(supervisor.active().points._length, primary_planner.trajectory().points._length);
  // Forwarded as verified: resampled onto the check grid, which a 0.1 s primary already is.
  EXPECT_NEAR(supervisor.active().points._buffer[10].pose.position.x, primary_planner.trajectory().points._buffer[10].pose.position.x, 1e-9);
  EXPECT_EQ(supervisor.decision().active, ActiveSource::Primary);
}

TEST_F(SupervisorFixture, ABadPrimarySwitchesToRtplanAtOnceWithTheReason) {
  ASSERT_TRUE(step(1.0, "good"));
  ASSERT_TRUE(step(1.1, "bad"));
  EXPECT_EQ(supervisor.state(), SupervisorState::Fallback);
  EXPECT_STREQ(supervisor.status().reason, "primary failed NotFinite at point 4");
  EXPECT_EQ(supervisor.decision().active, ActiveSource::OwnPlan);
  const TrajectoryMsg& own = supervisor.node().trajectory();
  ASSERT_EQ(supervisor.active().points._length, own.points._length);
  EXPECT_EQ(supervisor.active().points._buffer[own.points._length - 1].pose.position.x,
            own.points._buffer[own.points._length - 1].pose.position.x);
  EXPECT_EQ(supervisor.status().switches, 1u);
}

TEST_F(SupervisorFixture, NoFlappingUnderAnAlternatingPrimary) {
  for (int i = 0; i < 30; ++i) ASSERT_TRUE(step(1.0 + 0.1 * i, i % 2 == 0 ? "good" : "bad"));
  EXPECT_EQ(supervisor.state(), SupervisorState::Fallback);
  EXPECT_EQ(supervisor.status().switches, 1u);
  EXPECT_EQ(supervisor.status().primary_failures, 15u);
  for (std::uint32_t i = 0; i < config.recover_cycles; ++i) ASSERT_TRUE(step(5.0 + 0.1 * i, "good"));
  EXPECT_EQ(supervisor.state(), SupervisorState::Normal);
  EXPECT_EQ(supervisor.status().switches, 2u);
}

TEST_F(SupervisorFixture, AMissingPrimaryIsStaleAndALongFallbackBrakes) {
  SupervisorConfig quick;
  quick.fallback_timeout = 0.25;
  SupervisorCore s{PlannerConfig{}, quick};
  ASSERT_TRUE(s.on_reference(reference.msg()));
  messages.fill(input, 1.0, 0.1);
  const NodeInputs in{&messages.odometry, &messages.acceleration, &messages.objects.msg(), &messages.goal};
  ASSERT_TRUE(s.cycle(in, nullptr, 0.0));
  EXPECT_EQ(s.state(), SupervisorState::Fallback);
  EXPECT_STREQ(s.status().primary_check_name, "Stale");
  for (double t : {1.1, 1.2, 1.3, 1.4}) {
    messages.fill(input, t, 0.1);
    ASSERT_TRUE(s.cycle(in, nullptr, 0.0));
  }
  EXPECT_EQ(s.state(), SupervisorState::MrmOperating);
  EXPECT_STREQ(s.status().reason, "fallback_timeout passed");
  const TrajectoryMsg& brake = s.active();
  EXPECT_LT(brake.points._buffer[brake.points._length - 1].longitudinal_velocity_mps, brake.points._buffer[0].longitudinal_velocity_mps);
}

TEST_F(SupervisorFixture, AnInvalidStateGivesNoOutput) {
  messages.fill(input, 1.0, 0.1);
  messages.odometry.pose.pose.position.x = std::numeric_limits<double>::quiet_NaN();
  const NodeInputs in{&messages.odometry, &messages.acceleration, &messages.objects.msg(), &messages.goal};
  EXPECT_FALSE(supervisor.cycle(in, nullptr, 0.0));
  EXPECT_STREQ(supervisor.status().reason, "rejected input: state.pose.pose is not finite");
}

}  // namespace
}  // namespace rtplan::dds
