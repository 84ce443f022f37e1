// BudgetConfig: a cycle's work bounded in evaluations and candidate checks. Within budget
// the plan is the unbudgeted one to the bit; a spent budget leaves what was not reached
// OverBudget and plans with what it has; the counts never exceed the budget.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "rtplan/default_scene.hpp"
#include "rtplan/planner.hpp"
#include "support/random_default_input.hpp"

namespace rtplan {
namespace {

struct BudgetCase {
  PlannerConfig config{};
  PlannerInput input{};
  std::vector<Obstacle> obstacles;
};

/// The default scene on its road with a random ego state, desired speed and traffic.
BudgetCase random_case(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  BudgetCase c;
  c.input = test::random_default_input(seed, rng);
  c.config.collision.prune = seed % 3 != 0;
  c.obstacles.resize(static_cast<std::size_t>(u(0, 12)));
  c.obstacles.resize(spread_obstacles(c.obstacles.size(), c.config.horizon.steps, c.config.horizon.dt, c.obstacles));
  return c;
}

struct BudgetRun : test::DefaultSceneRun {
  PlanStatus plan(const BudgetCase& c, const BudgetConfig& budget) {
    PlannerConfig config = c.config;
    config.budget = budget;
    return DefaultSceneRun::plan(config, c.input, c.obstacles);
  }
};

bool same_bits(const Trajectory& a, const Trajectory& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(&a[i], &b[i], sizeof(TrajectoryPoint)) != 0) return false;
  return true;
}

std::uint32_t over_budget(const PlannerOutput& out) {
  return out.rejections[static_cast<std::size_t>(RejectReason::OverBudget)];
}

TEST(Budget, ABudgetThatIsNotSpentPlansWhatNoBudgetPlans) {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const BudgetCase c = random_case(seed);
    BudgetRun free_run, budgeted;
    const PlanStatus a = free_run.plan(c, {});
    // Exactly what the unbudgeted cycle used: not one evaluation or check short.
    const BudgetConfig exact{true, free_run.out->evaluations > 0 ? free_run.out->evaluations : 1,
                             free_run.out->collision_checks > 0 ? free_run.out->collision_checks : 1};
    const PlanStatus b = budgeted.plan(c, exact);
    ASSERT_EQ(a, b) << "seed " << seed;
    EXPECT_TRUE(same_bits(free_run.out->trajectory, budgeted.out->trajectory)) << "seed " << seed;
    EXPECT_FALSE(budgeted.out->budget_exhausted) << "seed " << seed;
    EXPECT_EQ(over_budget(*budgeted.out), 0u);
  }
}

TEST(Budget, TheCountsNeverExceedTheBudgetAndWhatWasNotReachedIsOverBudget) {
  int exhausted = 0, chose = 0;
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    const BudgetCase c = random_case(seed);
    const BudgetConfig budget{true, static_cast<std::uint32_t>(1 + seed % 40), static_cast<std::uint32_t>(1 + seed % 3)};
    BudgetRun run;
    const PlanStatus st = run.plan(c, budget);
    ASSERT_TRUE(is_outcome(st)) << "seed " << seed;
    const PlannerOutput& out = *run.out;
    EXPECT_LE(out.evaluations, budget.evaluations) << "seed " << seed;
    // The candidates' checks within budget; the fallback's (two per level) on top.
    EXPECT_LE(out.collision_checks, budget.checks + 2 * c.config.fallback.levels) << "seed " << seed;
    if (out.budget_exhausted) {
      ++exhausted;
      EXPECT_GT(over_budget(out), 0u) << "seed " << seed;
      EXPECT_NE(st, PlanStatus::Ok) << "seed " << seed;
    } else {
      EXPECT_EQ(over_budget(out), 0u) << "seed " << seed;
      EXPECT_NE(st, PlanStatus::BudgetExhausted) << "seed " << seed;
    }
    if (st == PlanStatus::BudgetExhausted) {
      ++chose;
      ASSERT_GE(out.selected, 0);
      const Candidate& s = out.candidates[static_cast<std::size_t>(out.selected)];
      EXPECT_EQ(s.reason, RejectReason::None);
      EXPECT_TRUE(s.collision_checked);
      // The cheapest free one among those evaluated and checked.
      for (const Candidate& k : out.candidates)
        if (k.reason == RejectReason::None && k.collision_checked) {
          EXPECT_GE(k.cost.total, s.cost.total);
        }
    }
  }
  EXPECT_GT(exhausted, 60);  // the small budgets bind in most cycles ...
  EXPECT_GE(chose, 10);      // ... and still find a free candidate in some (20 of 120 with seeds 1-120)
}

TEST(Budget, WithItsChecksSpentOnCollidingCandidatesTheCycleBrakes) {
  // A car standing in the lane 20 m ahead: the cheapest candidates (keep speed) hit it.
  BudgetCase c;
  c.input = default_planner_input();
  c.input.desired_speed = 15.0;
  Obstacle o;
  const Pose p = default_road_pose(50.0, c.input.ego.y);
  o.current = p;
  c.obstacles = {o};
  BudgetRun unbudgeted, budgeted;
  ASSERT_TRUE(is_outcome(unbudgeted.plan(c, {})));
  ASSERT_GT(unbudgeted.out->rejections[static_cast<std::size_t>(RejectReason::Collision)], 0u);
  const PlanStatus st = budgeted.plan(c, {true, 1024, 1});
  EXPECT_TRUE(budgeted.out->budget_exhausted);
  EXPECT_TRUE(st == PlanStatus::Fallback || st == PlanStatus::Emergency || st == PlanStatus::BudgetExhausted);
  EXPECT_EQ(budgeted.out->rejections[static_cast<std::size_t>(RejectReason::Collision)] +
                (st == PlanStatus::BudgetExhausted ? 1u : 0u),
            1u);  // one check: it hit, or it was the one free candidate chosen
}

TEST(Budget, AZeroBudgetIsAConfigurationError) {
  PlannerConfig config;
  config.budget = {true, 0, 10};
  ErrorDetail d;
  EXPECT_EQ(validate(config, d), PlanStatus::InvalidConfig);
  EXPECT_NE(std::strstr(d.what, "budget.evaluations"), nullptr);
  config.budget = {true, 10, 0};
  EXPECT_EQ(validate(config, d), PlanStatus::InvalidConfig);
  EXPECT_NE(std::strstr(d.what, "budget.checks"), nullptr);
}

}  // namespace
}  // namespace rtplan
