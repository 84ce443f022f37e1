// Proves that Planner::plan and Supervisor::cycle perform zero heap allocations (support/alloc_counter.cpp
// replaces malloc and operator new with counting versions in this test binary).
#include <gtest/gtest.h>

#include <limits>
#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>

#include "rtplan/default_scene.hpp"
#include "rtplan/planner.hpp"
#include "rtplan/supervisor.hpp"
#include "support/alloc_counter.hpp"
#include "support/test_paths.hpp"

namespace rtplan {
namespace {

TEST(ZeroAllocation, CounterWorks) {
  const long before = test::allocation_count();
  auto p = std::make_unique<int>(3);
  EXPECT_GT(test::allocation_count(), before);
}

TEST(ZeroAllocation, PlanAllocatesNothing) {
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  ASSERT_EQ(planner->init(PlannerConfig{}, default_reference_path()), PlanStatus::Ok);
  PlannerInput in = default_planner_input();
  const long before = test::allocation_count();
  for (int cycle = 0; cycle < 20; ++cycle) {
    in.ego.x = 30.0 + cycle;
    EXPECT_TRUE(is_outcome(planner->plan(in, *out)));
  }
  // The supervisor's verification and the braking manoeuvre too.
  EXPECT_TRUE(planner->verify(out->trajectory, in, 0.0).ok());
  EXPECT_TRUE(is_outcome(planner->brake(in, *out)));
  // Low-speed mode (lateral profiles in arc length, built per candidate).
  in.ego.v = 0.5;
  EXPECT_TRUE(is_outcome(planner->plan(in, *out)));
  // The fallback and error paths too.
  in.ego.v = std::numeric_limits<double>::quiet_NaN();
  planner->plan(in, *out);
  EXPECT_EQ(test::allocation_count(), before);
}

TEST(ZeroAllocation, FallbackAllocatesNothing) {
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  PlannerConfig config;
  config.sampling = {0.3, 0.3, 1, -3.0, 3.0, 2, 10.0, 20.0, 2};
  ASSERT_EQ(planner->init(config, test::straight_path(300.0)), PlanStatus::Ok);
  PlannerInput in;
  in.ego = {20.0, 0.5, 0.1, 15.0, 0.0, 0.0};
  const long before = test::allocation_count();
  EXPECT_EQ(planner->plan(in, *out), PlanStatus::Fallback);
  EXPECT_EQ(test::allocation_count(), before);
}

TEST(ZeroAllocation, SupervisorCyclesAllocateNothing) {
  auto planner = std::make_unique<Planner>();
  auto own = std::make_unique<PlannerOutput>();
  auto supervisor = std::make_unique<Supervisor>();
  auto out = std::make_unique<SupervisorOutput>();
  SupervisorConfig config;
  config.fallback_timeout = 0.0;  // through Fallback into the braking manoeuvre
  ASSERT_EQ(planner->init(PlannerConfig{}, default_reference_path()), PlanStatus::Ok);
  ASSERT_EQ(supervisor->init(config), PlanStatus::Ok);
  const PlannerInput in = default_planner_input();
  ASSERT_EQ(planner->plan(in, *own), PlanStatus::Ok);
  const Trajectory primary = own->trajectory;
  const long before = test::allocation_count();
  supervisor->cycle(*planner, in, *own, {true, {primary.begin(), primary.end()}, 0.0}, 1.0, *out);
  supervisor->cycle(*planner, in, *own, {false, {}, 0.0}, 1.1, *out);
  supervisor->cycle(*planner, in, *own, {false, {}, 0.0}, 1.2, *out);
  EXPECT_EQ(out->state, SupervisorState::MrmOperating);
  EXPECT_EQ(test::allocation_count(), before);
}

}  // namespace
}  // namespace rtplan
