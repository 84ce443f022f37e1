// collision.prune: evaluating candidates in the order of their cost bounds, and not at all
// those whose bound exceeds the selected one's cost, selects what evaluating every candidate
// selects, to the bit; only the pruned candidates' reports differ.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "rtplan/default_scene.hpp"
#include "rtplan/planner.hpp"
#include "support/random_default_input.hpp"

namespace rtplan {
namespace {

struct PruneCase {
  PlannerConfig config{};
  PlannerInput input{};
  std::vector<Obstacle> obstacles;
  bool road = false;
};

/// The default scene with a random ego state, desired speed, weights and traffic.
PruneCase random_prune_case(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  PruneCase c;
  c.input = test::random_default_input(seed, rng);
  if (seed % 5 == 0) c.input.target = LongitudinalTarget{u(40.0, 90.0), 2.0, 4.0, u(0.0, 10.0)};
  CostConfig& w = c.config.cost;
  w.w_vel = u(0.0, 3.0);
  w.w_lat_acc = u(0.0, 1.0);
  w.w_ref = u(0.0, 2.0);
  w.velocity_exponent = seed % 4 == 0 ? 1 + static_cast<std::uint32_t>(u(0, 4)) : 2;
  c.config.sampling.refine_width = seed % 3 == 0 ? 0.0 : c.config.sampling.refine_width;
  c.road = seed % 2 == 0;
  c.obstacles.resize(static_cast<std::size_t>(u(0, 12)));
  c.obstacles.resize(spread_obstacles(c.obstacles.size(), c.config.horizon.steps, c.config.horizon.dt, c.obstacles));
  return c;
}

struct PruneRun : test::DefaultSceneRun {
  PlanStatus plan(const PruneCase& c, bool prune) {
    PlannerConfig config = c.config;
    config.collision.prune = prune;
    return DefaultSceneRun::plan(config, c.input, c.obstacles, c.road);
  }
};

TEST(Pruning, SelectsWhatEvaluatingEveryCandidateSelects) {
  PruneRun all, pruned;
  std::uint64_t pruned_total = 0, candidates_total = 0, selections = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const PruneCase c = random_prune_case(seed);
    const PlanStatus st = all.plan(c, false);
    ASSERT_EQ(pruned.plan(c, true), st) << "seed " << seed;
    const PlannerOutput& a = *all.out;
    const PlannerOutput& b = *pruned.out;
    ASSERT_EQ(b.selected, a.selected) << "seed " << seed;
    ASSERT_EQ(b.trajectory.size(), a.trajectory.size()) << "seed " << seed;
    ASSERT_EQ(std::memcmp(b.trajectory.data(), a.trajectory.data(), a.trajectory.size() * sizeof(TrajectoryPoint)), 0)
        << "seed " << seed;
    ASSERT_EQ(std::memcmp(&b.cost, &a.cost, sizeof(CostTerms)), 0) << "seed " << seed;
    ASSERT_EQ(b.collision_checks, a.collision_checks) << "seed " << seed;  // the same candidates checked
    ASSERT_EQ(b.candidate_count, a.candidate_count) << "seed " << seed;
    ASSERT_EQ(a.rejections[static_cast<std::size_t>(RejectReason::Pruned)], 0u) << "seed " << seed;
    std::uint32_t sum = b.feasible_count, pruned_here = 0;
    for (std::uint32_t r : b.rejections) sum += r;
    ASSERT_EQ(sum, b.candidate_count) << "seed " << seed;
    ASSERT_EQ(a.candidates.size(), b.candidates.size()) << "seed " << seed;
    for (std::size_t i = 0; i < a.candidates.size(); ++i) {
      const Candidate& x = a.candidates[i];
      const Candidate& y = b.candidates[i];
      if (y.reason == RejectReason::Pruned) {
        ++pruned_here;
        ASSERT_GE(b.selected, 0) << "seed " << seed << ": pruned without a selection";
        ASSERT_TRUE(std::isinf(y.cost.total)) << "seed " << seed;
        // It costs more than the selection (or is rejected) when evaluated.
        ASSERT_GT(x.cost.total, b.cost.total) << "seed " << seed << " candidate " << i;
        continue;
      }
      ASSERT_EQ(y.reason, x.reason) << "seed " << seed << " candidate " << i;
      ASSERT_EQ(y.fail_step, x.fail_step) << "seed " << seed << " candidate " << i;
      ASSERT_EQ(std::memcmp(&y.cost, &x.cost, sizeof(CostTerms)), 0) << "seed " << seed << " candidate " << i;
    }
    ASSERT_EQ(b.rejections[static_cast<std::size_t>(RejectReason::Pruned)], pruned_here) << "seed " << seed;
    pruned_total += pruned_here;
    candidates_total += b.candidate_count;
    selections += b.selected >= 0 ? 1 : 0;
  }
  // Not a vacuous comparison: most cycles select, and most of their candidates go unevaluated.
  EXPECT_GT(selections, 150u);
  EXPECT_GT(pruned_total, candidates_total / 3);
  std::printf("pruning: %llu of %llu candidates pruned in 300 cycles (%llu with a selection)\n",
              static_cast<unsigned long long>(pruned_total), static_cast<unsigned long long>(candidates_total),
              static_cast<unsigned long long>(selections));
}

TEST(Pruning, CheckAllEvaluatesEveryCandidate) {
  PruneCase c = random_prune_case(2);
  c.config.collision.check_all = true;
  PruneRun run;
  ASSERT_EQ(run.plan(c, true), PlanStatus::Ok);
  EXPECT_EQ(run.out->rejections[static_cast<std::size_t>(RejectReason::Pruned)], 0u);
  for (const Candidate& x : run.out->candidates) EXPECT_NE(x.reason, RejectReason::Pruned);
}

}  // namespace
}  // namespace rtplan
