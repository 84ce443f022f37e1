// The embedded capacity profile (100 candidates x 31 points): the whole planner fits in
// 256 KiB of static memory and plans the default scene with 100 candidates.
#include <gtest/gtest.h>

#include <cstdio>

#include "rtplan/default_scene.hpp"
#include "rtplan/planner.hpp"

namespace rtplan {
namespace {

Planner g_planner;  // static storage, as on the target
PlannerOutput g_output;

TEST(SmallProfile, PlannerFitsIn256KiB) {
  std::printf("sizeof(Planner) = %zu bytes, sizeof(PlannerOutput) = %zu bytes (capacities: %zu candidates, %zu points)\n",
              sizeof(Planner), sizeof(PlannerOutput), kMaxCandidates, kMaxPoints);
  EXPECT_EQ(kMaxCandidates, 100u);
  EXPECT_EQ(kMaxPoints, 31u);
  EXPECT_LE(sizeof(Planner) + sizeof(PlannerOutput), 256u * 1024u);
}

TEST(SmallProfile, Plans100Candidates) {
  PlannerConfig config;
  config.sampling.t_count = 4;
  config.sampling.d_count = 5;
  config.sampling.v_count = 5;
  ASSERT_EQ(g_planner.init(config, default_reference_path()), PlanStatus::Ok) << g_planner.last_error().what;
  ASSERT_EQ(g_planner.plan(default_planner_input(), g_output), PlanStatus::Ok);
  EXPECT_EQ(g_output.candidate_count, 100u);
  EXPECT_EQ(g_output.trajectory.size(), 31u);
  config.sampling.v_count = 6;  // 120 candidates exceed the profile
  EXPECT_EQ(g_planner.init(config, default_reference_path()), PlanStatus::Capacity);
}

}  // namespace
}  // namespace rtplan
