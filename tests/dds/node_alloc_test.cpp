// The node's part of a cycle (decode, plan, encode) allocates nothing; what Cyclone DDS
// allocates to write and take one trajectory is measured and printed.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "dds/dds_entities.hpp"
#include "dds/message_buffers.hpp"
#include "dds/node_core.hpp"
#include "sim/transport/wire_exchange.hpp"
#include "rtplan/default_scene.hpp"
#include "support/alloc_counter.hpp"

namespace rtplan::dds {
namespace {

TEST(NodeAllocation, CycleBrakeAndReferenceAllocateNothing) {
  ReferenceBuffer reference;
  reference.fill(default_reference_path(), default_left_boundary(), default_right_boundary(), PlannerConfig{}, to_time(0.0));
  PlannerInput input = default_planner_input();
  const std::span<const Obstacle> obs = default_obstacles(30, 0.1);
  input.obstacles = obs;
  InputMessages msgs;
  msgs.fill(input, 1.0, 0.1);
  InputMessages bad;
  bad.fill(input, 2.0, 0.1);
  bad.odometry.twist.twist.linear.x = -1.0;  // reversing: the planner rejects it
  NodeCore node{PlannerConfig{}};
  const long before = test::allocation_count();
  ASSERT_TRUE(node.on_reference(reference.msg()));
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(node.cycle({&msgs.odometry, &msgs.acceleration, &msgs.objects.msg(), &msgs.goal}));
  EXPECT_FALSE(node.cycle({&bad.odometry, &bad.acceleration, &bad.objects.msg(), &bad.goal}));
  EXPECT_TRUE(node.brake(to_time(3.0)));
  EXPECT_EQ(test::allocation_count(), before);
}

TEST(NodeAllocation, CycloneAllocationsPerTrajectoryArePrinted) {
  Participant pp(resolve_domain(-1));
  const dds_entity_t topic = pp.topic(autoware_planning_msgs_msg_dds__Trajectory__desc, "/rtplan_test/trajectory");
  const dds_entity_t writer = pp.writer(topic, {4, false});
  const dds_entity_t reader = pp.reader(topic, {4, false});
  Trajectory t;
  for (int i = 0; i <= 30; ++i) t.push_back({0.1 * i, 1.0 * i, 0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0});
  TrajectoryBuffer buf;
  encode_trajectory(t, 2.5, to_time(1.0), buf.msg);
  long write_allocs = 0, take_allocs = 0;
  for (int i = 0; i < 20; ++i) {
    const long a = test::allocation_count();
    ASSERT_EQ(dds_write(writer, &buf.msg), DDS_RETCODE_OK);
    const long b = test::allocation_count();
    {
      const Loan<TrajectoryMsg> got(reader, true);
      ASSERT_NE(got.get(), nullptr);
      EXPECT_EQ(got.get()->points._length, 31u);
    }
    const long c = test::allocation_count();
    if (i >= 10) {  // after warm-up
      write_allocs += b - a;
      take_allocs += c - b;
    }
  }
  std::printf("Cyclone DDS, one 31-point trajectory (local delivery, after warm-up): %.1f allocations per write, "
              "%.1f per take (deserialising into a loan) and return\n",
              write_allocs / 10.0, take_allocs / 10.0);
  EXPECT_GE(write_allocs + take_allocs, 0);
}

}  // namespace
}  // namespace rtplan::dds
