// NodeCore: what `rtplan node` does with messages, without DDS.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "dds/message_buffers.hpp"
#include "dds/node_core.hpp"
#include "commonroad/loader.hpp"
#include "commonroad/route.hpp"
#include "sim/closed_loop.hpp"
#include "sim/transport/wire_exchange.hpp"
#include "rtplan/default_scene.hpp"

namespace rtplan::dds {
namespace {

struct NodeFixture : ::testing::Test {
  void SetUp() override {
    const std::span<const Point2> ref = default_reference_path();
    reference.fill(ref, default_left_boundary(), default_right_boundary(), PlannerConfig{}, to_time(0.0));
    input = default_planner_input();
    const std::span<const Obstacle> obs = default_obstacles(30, 0.1);
    obstacles.assign(obs.begin(), obs.end());
    input.obstacles = obstacles;
    messages.fill(input, 1.0, 0.1);
  }
  NodeInputs inputs() const { return {&messages.odometry, &messages.acceleration, &messages.objects.msg(), &messages.goal}; }
  ReferenceBuffer reference;
  PlannerInput input;
  std::vector<Obstacle> obstacles;
  InputMessages messages;
  NodeCore node{PlannerConfig{}};
};

TEST_F(NodeFixture, PlansOnceInitialisedAndStampsWithTheState) {
  EXPECT_FALSE(node.cycle(inputs()));
  EXPECT_STREQ(node.diagnostics().status_name, "NotInitialized");
  ASSERT_TRUE(node.on_reference(reference.msg())) << node.diagnostics().message;
  ASSERT_TRUE(node.cycle(inputs())) << node.diagnostics().message;
  EXPECT_EQ(node.diagnostics().status, 0);
  EXPECT_GT(node.diagnostics().candidates, 0u);
  EXPECT_EQ(node.trajectory().header.stamp.sec, 1);
  EXPECT_EQ(node.trajectory().points._length, 31u);
  EXPECT_EQ(node.diagnostics().header.stamp.sec, 1);
}

TEST_F(NodeFixture, ANewPathSaysItReplacedTheOneInUseAndCarriesItsId) {
  // Diagnostics.reference_id: the digest of the path the node plans on, so that a sender
  // sees a path it did not send (issue 42, item 17: a foreign ReferencePath mid-run).
  EXPECT_EQ(node.diagnostics().reference_id, 0u);
  ASSERT_TRUE(node.on_reference(reference.msg()));
  const std::uint64_t first = node.diagnostics().reference_id;
  EXPECT_NE(first, 0u);
  auto decoded = std::make_unique<ReferenceInput>();
  DecodeError err;
  ASSERT_TRUE(decode_reference(reference.msg(), PlannerConfig{}, *decoded, err));
  EXPECT_EQ(reference_digest(*decoded), first);  // what a sender computes from its own message
  EXPECT_STREQ(node.diagnostics().message, "initialised on a new reference path");
  ASSERT_TRUE(node.on_reference(reference.msg()));  // the same path again: no change said
  EXPECT_EQ(node.diagnostics().reference_id, first);
  EXPECT_STREQ(node.diagnostics().message, "initialised on a new reference path");
  // Another path (the centre line shifted 0.5 m left): both ids named.
  std::vector<Point2> other(default_reference_path().begin(), default_reference_path().end());
  for (Point2& p : other) p.y += 0.5;
  ReferenceBuffer foreign;
  foreign.fill(other, default_left_boundary(), default_right_boundary(), PlannerConfig{}, to_time(0.5));
  ASSERT_TRUE(node.on_reference(foreign.msg()));
  const std::uint64_t second = node.diagnostics().reference_id;
  EXPECT_NE(second, first);
  char expected[80];
  std::snprintf(expected, sizeof expected, "reference path changed (%016llx -> %016llx)", static_cast<unsigned long long>(first),
                static_cast<unsigned long long>(second));
  EXPECT_EQ(std::string(node.diagnostics().message).rfind(expected, 0), 0u) << node.diagnostics().message;
  ASSERT_TRUE(node.cycle(inputs()));
  EXPECT_EQ(node.diagnostics().reference_id, second);  // and every cycle after it
}

TEST_F(NodeFixture, SamePlanAsTheInProcessPlannerUpToTheWireRounding) {
  ASSERT_TRUE(node.on_reference(reference.msg()));
  ASSERT_TRUE(node.cycle(inputs()));
  Planner planner;
  ASSERT_EQ(planner.init(PlannerConfig{}, default_reference_path(), default_left_boundary(), default_right_boundary()),
            PlanStatus::Ok);
  auto out = std::make_unique<PlannerOutput>();
  ASSERT_TRUE(is_outcome(planner.plan(input, *out)));
  Trajectory got;
  DecodeError err;
  ASSERT_TRUE(decode_trajectory(node.trajectory(), PlannerConfig{}.vehicle.wheelbase, got, err));
  ASSERT_EQ(got.size(), out->trajectory.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].x, out->trajectory[i].x, 1e-9) << i;
    EXPECT_NEAR(got[i].y, out->trajectory[i].y, 1e-9) << i;
    EXPECT_NEAR(got[i].v, out->trajectory[i].v, 1e-5) << i;
  }
}

TEST_F(NodeFixture, MalformedInputsAreRejectedWithAReasonAndCounted) {
  ASSERT_TRUE(node.on_reference(reference.msg()));
  messages.odometry.pose.pose.position.y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(node.cycle(inputs()));
  EXPECT_STREQ(node.diagnostics().status_name, "InvalidInput");
  EXPECT_STREQ(node.diagnostics().message, "rejected input: state.pose.pose is not finite");
  EXPECT_EQ(node.diagnostics().rejected_inputs, 1u);
  messages.fill(input, 1.0, 0.1);
  messages.goal.desired_speed_mps = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(node.cycle(inputs()));
  EXPECT_STREQ(node.diagnostics().message, "rejected input: goal field is not finite");
  EXPECT_EQ(node.diagnostics().rejected_inputs, 2u);
  messages.fill(input, 1.0, 0.1);
  EXPECT_TRUE(node.cycle(inputs()));  // and it plans again
}

TEST_F(NodeFixture, ABadReferencePathKeepsTheOldOne) {
  ASSERT_TRUE(node.on_reference(reference.msg()));
  const std::vector<Point2> empty;
  ReferenceBuffer bad;
  bad.fill(empty, {}, {}, PlannerConfig{}, to_time(2.0));
  EXPECT_FALSE(node.on_reference(bad.msg()));
  EXPECT_STREQ(node.diagnostics().message, "rejected input: reference.centre_line needs at least 2 points");
  const std::vector<Point2> loop{{0.0, 0.0}, {10.0, 0.0}, {10.0, 10.0}, {0.0, 10.0}, {5.0, -5.0}};
  bad.fill(loop, {}, {}, PlannerConfig{}, to_time(3.0));
  EXPECT_FALSE(node.on_reference(bad.msg()));
  EXPECT_LT(node.diagnostics().status, 0);
  EXPECT_TRUE(node.ready());
  EXPECT_TRUE(node.cycle(inputs()));
}

TEST_F(NodeFixture, AnAutowarePathPlansAsTheReferencePathDoes) {
  ASSERT_TRUE(node.on_reference(reference.msg()));
  ASSERT_TRUE(node.cycle(inputs()));
  const Trajectory via_reference = node.plan();
  PathBuffer path;
  path.fill(default_reference_path(), default_left_boundary(), default_right_boundary(), 30.0, to_time(2.0));
  ASSERT_TRUE(node.on_path(path.msg())) << node.diagnostics().message;
  EXPECT_STREQ(node.diagnostics().message, "initialised on a new reference path (an Autoware Path)");
  ASSERT_TRUE(node.cycle(inputs()));
  ASSERT_EQ(node.plan().size(), via_reference.size());
  EXPECT_EQ(node.plan().back().x, via_reference.back().x);  // a cap above the desired speed changes nothing
  ASSERT_TRUE(node.on_path(path.msg()));  // Autoware sends it every cycle
  EXPECT_STREQ(node.diagnostics().message, "the same Autoware Path again: kept");
}

TEST_F(NodeFixture, AnAutowarePathsVelocitiesCapTheDesiredSpeed) {
  PathBuffer path;
  path.fill(default_reference_path(), default_left_boundary(), default_right_boundary(), 30.0, to_time(2.0));
  ASSERT_TRUE(node.on_path(path.msg()));
  ASSERT_TRUE(node.cycle(inputs()));
  const double free_end = node.plan().back().v;
  path.fill(default_reference_path(), default_left_boundary(), default_right_boundary(), 4.0, to_time(3.0));
  ASSERT_TRUE(node.on_path(path.msg()));
  ASSERT_TRUE(node.cycle(inputs()));
  EXPECT_LT(node.plan().back().v, free_end - 3.0) << "the 4 m/s of the path do not slow the plan";
}

TEST_F(NodeFixture, AMalformedAutowarePathIsRejectedAndTheOldOneKept) {
  ASSERT_TRUE(node.on_reference(reference.msg()));
  PathBuffer path;
  path.fill(default_reference_path(), {}, {}, -1.0, to_time(2.0));
  EXPECT_FALSE(node.on_path(path.msg()));
  EXPECT_STREQ(node.diagnostics().message, "rejected input: path.points[i].longitudinal_velocity_mps is not finite and >= 0 (index 0)");
  EXPECT_TRUE(node.cycle(inputs()));
}

TEST_F(NodeFixture, BrakeFromTheLastStateWhenStale) {
  ASSERT_TRUE(node.on_reference(reference.msg()));
  EXPECT_FALSE(node.brake(to_time(9.0)));  // no state yet
  EXPECT_TRUE(node.diagnostics().stale_state);
  ASSERT_TRUE(node.cycle(inputs()));
  ASSERT_TRUE(node.brake(to_time(9.0)));
  EXPECT_TRUE(node.diagnostics().stale_state);
  EXPECT_STREQ(node.diagnostics().message, "stale ego state: braking fallback from the last state");
  const TrajectoryMsg& t = node.trajectory();
  EXPECT_EQ(t.header.stamp.sec, 9);
  const float v0 = t.points._buffer[0].longitudinal_velocity_mps;
  const float v_end = t.points._buffer[t.points._length - 1].longitudinal_velocity_mps;
  EXPECT_GT(v0, 1.0F);
  EXPECT_LT(v_end, v0);
  for (std::uint32_t i = 1; i < t.points._length; ++i)
    EXPECT_LE(t.points._buffer[i].longitudinal_velocity_mps, t.points._buffer[i - 1].longitudinal_velocity_mps + 1e-6F);
}

TEST(WireExchange, PlansThroughTheNodeCore) {
  WireExchange ex{PlannerConfig{}};
  ASSERT_EQ(ex.start(PlannerConfig{}, default_reference_path(), default_left_boundary(), default_right_boundary()), "");
  Trajectory t;
  const sim::ExchangeResult r = ex.plan(default_planner_input(), 0.0, t);
  EXPECT_FALSE(r.missed);
  EXPECT_EQ(r.status, PlanStatus::Ok) << r.message;
  EXPECT_EQ(t.size(), 31u);
  const std::vector<Point2> one{{0.0, 0.0}};
  WireExchange bad{PlannerConfig{}};
  EXPECT_NE(bad.start(PlannerConfig{}, one, {}, {}), "");
}

TEST(WireExchange, TheTrafficRulesScenariosDriveThroughTheNodeAsInProcess) {
  // Issue 40: the rules travel in rtplan_msgs/Goal (speed_limits, stop_lines) and the node
  // obeys them with the same plan(): the closed loop through the node's messages is the
  // in-process one, state for state, on the hand-made limit, red, yellow and stop scenarios.
  for (const char* name : {"ZAM_SpeedLimit-1_1_T-1", "ZAM_RedLight-1_1_T-1", "ZAM_YellowLight-1_1_T-1", "ZAM_StopSign-1_1_T-1"}) {
    const commonroad::Scenario sc = commonroad::load_scenario(std::string(RTPLAN_SHIPPED_SCENARIOS) + "/" + name + ".xml");
    const sim::SimResult own = sim::run_closed_loop(sc, 0, {});
    WireExchange wire{PlannerConfig{}};
    sim::SimOptions through;
    through.exchange = &wire;
    const sim::SimResult node = sim::run_closed_loop(sc, 0, through);
    EXPECT_EQ(own.outcome, sim::RunOutcome::GoalReached) << name << ": " << own.message;
    EXPECT_EQ(node.outcome, own.outcome) << name << ": " << node.message;
    // The trajectory message carries float speeds: the same drive to within rounding, so
    // the front reaches the line (x = 100 m) within a step of the in-process run, and never
    // faster than the limit beyond it.
    const auto crossing = [](const sim::SimResult& r) {
      for (std::size_t i = 0; i < r.ego.size(); ++i)
        if (r.ego[i].x + 2.254 > 100.0) return static_cast<int>(i);
      return -1;
    };
    EXPECT_NEAR(crossing(node), crossing(own), 1) << name;
    if (std::string(name) != "ZAM_SpeedLimit-1_1_T-1") continue;
    for (const sim::EgoSample& e : node.ego) {
      if (e.x >= 100.0) {
        EXPECT_LE(e.v, 8.33 + 1e-6) << "at x " << e.x;
      }
    }
  }
}

TEST(WireExchange, ARouteLongerThanTheBoundsOnceCarriedDrivesThroughTheNode) {
  // The follower file's 600 m road: its bounds, sampled every 0.5 m, had 1,200 points, more
  // than the ReferencePath message carries (kMaxPathPoints), and the node refused the route
  // the sim drove in process. Simplified within 5 mm they fit, and the drive through the
  // node reaches the goal as the one in process does.
  const commonroad::Scenario sc = commonroad::load_scenario(std::string(RTPLAN_SHIPPED_SCENARIOS) + "/ZAM_Follower-1_1_T-1.xml");
  const commonroad::Route route = commonroad::find_route(sc, sc.problems[0]);
  EXPECT_LE(route.left.size(), kMaxPathPoints);
  EXPECT_LE(route.right.size(), kMaxPathPoints);
  const sim::SimResult own = sim::run_closed_loop(sc, 0, {});
  WireExchange wire{PlannerConfig{}};
  sim::SimOptions through;
  through.exchange = &wire;
  const sim::SimResult node = sim::run_closed_loop(sc, 0, through);
  EXPECT_EQ(own.outcome, sim::RunOutcome::GoalReached) << own.message;
  EXPECT_EQ(node.outcome, sim::RunOutcome::GoalReached) << node.message;
}

TEST(MessageCodec, TrafficRulesRoundTripAndBadOnesAreNamed) {
  const std::vector<SpeedLimit> limits{{0.0, 50.0, 13.9}, {50.0, 200.0, 8.3, -1.75, 1.75}, {50.0, 200.0, 5.5, 1.75, 5.0}};
  const std::vector<StopLine> lines{{80.0, 1.0, 11.0}};
  PlannerInput in;
  in.rules = {limits, lines};
  GoalMsg msg{};
  std::vector<GoalSliceMsg> slices(1);
  encode_goal(in, to_time(1.0), slices, msg);
  EXPECT_EQ(msg.speed_limits._length, 0u);  // encode_goal alone sends no rules
  std::vector<SpeedLimitMsg> wl(kMaxSpeedLimits);
  std::vector<StopLineMsg> ws(kMaxStopLines);
  encode_rules(in.rules, wl, ws, msg);
  std::array<SpeedLimit, kMaxSpeedLimits> bl{};
  std::array<StopLine, kMaxStopLines> bs{};
  PlannerInput out;
  DecodeError err;
  ASSERT_TRUE(decode_rules(msg, bl, bs, out, err)) << err.what;
  ASSERT_EQ(out.rules.speed_limits.size(), 3u);
  EXPECT_EQ(out.rules.speed_limits[1].v, 8.3);
  EXPECT_EQ(out.rules.speed_limits[1].d_lo, -1.75);  // a band's edges travel with it
  EXPECT_EQ(out.rules.speed_limits[2].d_hi, 5.0);
  EXPECT_EQ(out.rules.speed_limits[0].d_lo, -std::numeric_limits<double>::infinity());  // the whole width
  ASSERT_EQ(out.rules.stop_lines.size(), 1u);
  EXPECT_EQ(out.rules.stop_lines[0].t_hi, 11.0);
  wl[2].d_lo_m = 1.0;  // its band now overlaps the one beside it
  EXPECT_FALSE(decode_rules(msg, bl, bs, out, err));
  EXPECT_STREQ(err.what, "rules.speed_limits: two limits hold at one point (overlapping stretches on overlapping bands)");
  wl[2].d_lo_m = 1.75;
  wl[1].s_lo_m = -10.0;  // no longer sorted
  EXPECT_FALSE(decode_rules(msg, bl, bs, out, err));
  EXPECT_STREQ(err.what, "rules.speed_limits: not sorted by s_lo");
}

}  // namespace
}  // namespace rtplan::dds
