// The embedded capacity profile (the default configuration: 462 candidates x 31 points):
// the whole planner fits in 384 KiB of static memory and plans the defaults, arrival
// target included.
#include <gtest/gtest.h>

#include <cstdio>

#include "rtplan/default_scene.hpp"
#include "rtplan/planner.hpp"

namespace rtplan {
namespace {

Planner g_planner;  // static storage, as on the target
PlannerOutput g_output;

TEST(SmallProfile, PlannerFitsIn384KiB) {
  std::printf("sizeof(Planner) = %zu bytes, sizeof(PlannerOutput) = %zu bytes (capacities: %zu candidates, %zu points)\n",
              sizeof(Planner), sizeof(PlannerOutput), kMaxCandidates, kMaxPoints);
  EXPECT_EQ(kMaxCandidates, 462u);
  EXPECT_EQ(kMaxPoints, 31u);
  EXPECT_LE(sizeof(Planner) + sizeof(PlannerOutput), 384u * 1024u);
}

TEST(SmallProfile, PlansTheDefaultConfigurationWithATarget) {
  const PlannerConfig config;
  ASSERT_EQ(g_planner.init(config, default_reference_path()), PlanStatus::Ok) << g_planner.last_error().what;
  PlannerInput in = default_planner_input();
  ASSERT_EQ(g_planner.plan(in, g_output), PlanStatus::Ok);
  EXPECT_EQ(g_output.candidate_count, 336u);
  EXPECT_EQ(g_output.trajectory.size(), 31u);
  in.target = LongitudinalTarget{g_output.start.s + 30.0, 2.0, 3.0, 8.0};  // the arrival target's 3 x 42 more
  ASSERT_EQ(g_planner.plan(in, g_output), PlanStatus::Ok);
  EXPECT_EQ(g_output.candidate_count, 462u);
  PlannerConfig bigger = config;
  bigger.sampling.v_count = 9;  // beyond the profile
  EXPECT_EQ(g_planner.init(bigger, default_reference_path()), PlanStatus::Capacity);
}

}  // namespace
}  // namespace rtplan
