// The cycle record (host/sim/cycle_record writes it, embedded/cycle_record reads it): a run
// and a cycle written, read back and planned again give the recorded plan to the bit; a
// frame cut short, one of another build, or a count beyond the capacities is refused.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "cycle_record.hpp"
#include "rtplan/default_scene.hpp"
#include "rtplan/planner.hpp"
#include "sim/cycle_record.hpp"

namespace rtplan {
namespace {

/// Frame k of `bytes` (its count word, then the words) as doubles.
std::vector<double> frame(const std::string& bytes, std::size_t k) {
  std::size_t at = 0;
  for (;;) {
    double n = 0.0;
    std::memcpy(&n, bytes.data() + at, sizeof n);
    const std::size_t words = static_cast<std::size_t>(n);
    if (k-- == 0) {
      std::vector<double> w(words);
      std::memcpy(w.data(), bytes.data() + at + sizeof n, words * sizeof(double));
      return w;
    }
    at += sizeof n + words * sizeof(double);
  }
}

struct Recorded {
  std::string bytes;
  std::unique_ptr<Planner> planner = std::make_unique<Planner>();
  std::unique_ptr<PlannerOutput> out = std::make_unique<PlannerOutput>();
  PlannerConfig config{};
  std::vector<GoalSlice> slices = std::vector<GoalSlice>(20, GoalSlice{-2.0, 2.0});
  Recorded() {
    config.cost.desired_speed = 11.0;
    EXPECT_EQ(planner->init(config, default_reference_path(), default_left_boundary(), default_right_boundary()), PlanStatus::Ok);
    sim::append_run_frame(bytes, "default scene", config, default_reference_path(), default_left_boundary(),
                          default_right_boundary());
    PlannerInput in = default_planner_input();
    in.obstacles = default_obstacles(config.horizon.steps + 1, config.horizon.dt);
    in.goal.slices = slices;
    in.goal.s0 = 60.0;
    in.goal.t_hi = 5.0;
    const SpeedLimit limits[] = {{0.0, 100.0, 13.0}};
    in.rules.speed_limits = limits;
    EXPECT_TRUE(is_outcome(planner->plan(in, *out)));
    sim::append_cycle_frame(bytes, 7, in, *out, 123.5);
  }
};

TEST(CycleRecord, ARecordedCycleReplaysToTheRecordedPlan) {
  Recorded r;
  const std::vector<double> run_words = frame(r.bytes, 0);
  embedded::RecordedRun run;
  std::vector<Point2> pool(4096);
  ASSERT_EQ(embedded::decode_run(run_words.data(), run_words.size(), run, pool.data(), pool.size()), nullptr);
  EXPECT_EQ(std::string(run.name, run.name_length), "default scene");
  EXPECT_EQ(std::memcmp(&run.config, &r.config, sizeof(PlannerConfig)), 0);
  ASSERT_EQ(run.path_count, default_reference_path().size());
  const std::vector<double> cycle_words = frame(r.bytes, 1);
  embedded::RecordedCycle cycle;
  auto storage = std::make_unique<embedded::RecordedCycleStorage>();
  std::int32_t step = 0;
  embedded::RecordedOutcome outcome;
  ASSERT_EQ(embedded::decode_cycle(cycle_words.data(), cycle_words.size(), cycle, *storage, step, outcome), nullptr);
  EXPECT_EQ(step, 7);
  EXPECT_EQ(outcome.cycle_us, 123.5);
  EXPECT_EQ(outcome.status, static_cast<int>(r.out->status));
  EXPECT_EQ(outcome.selected, r.out->selected);
  // Planned again from what was read: the same plan, every state to the bit.
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  ASSERT_EQ(planner->init(run.config, {run.path, run.path_count}, {run.left, run.left_count}, {run.right, run.right_count}),
            PlanStatus::Ok);
  auto inputs = std::make_unique<embedded::CycleStorage>();
  const PlannerInput in = embedded::to_input(cycle, *inputs);
  EXPECT_EQ(in.obstacles.size(), 2u);
  EXPECT_EQ(in.goal.slices.size(), r.slices.size());
  EXPECT_EQ(in.rules.speed_limits.size(), 1u);
  ASSERT_EQ(planner->plan(in, *out), r.out->status);
  ASSERT_EQ(out->trajectory.size(), r.out->trajectory.size());
  for (std::size_t i = 0; i < out->trajectory.size(); ++i)
    EXPECT_EQ(std::memcmp(&out->trajectory[i], &r.out->trajectory[i], sizeof(TrajectoryPoint)), 0) << "point " << i;
}

TEST(CycleRecord, AFrameCutShortOrOfAnotherBuildIsRefused) {
  Recorded r;
  std::vector<double> run_words = frame(r.bytes, 0);
  embedded::RecordedRun run;
  std::vector<Point2> pool(4096);
  EXPECT_NE(embedded::decode_run(run_words.data(), run_words.size() - 1, run, pool.data(), pool.size()), nullptr);
  EXPECT_NE(embedded::decode_run(run_words.data(), run_words.size(), run, pool.data(), 10), nullptr);  // no room
  std::vector<double> other = run_words;
  other[0] = 1.0;  // not the magic word
  EXPECT_STREQ(embedded::decode_run(other.data(), other.size(), run, pool.data(), pool.size()),
               "not a cycle record (its first word is not RTPCYC01)");
  other = run_words;
  other[5] += 8.0;  // a configuration of another size (after magic, version, the name length and its 2 words)
  EXPECT_NE(embedded::decode_run(other.data(), other.size(), run, pool.data(), pool.size()), nullptr);
  std::vector<double> cycle_words = frame(r.bytes, 1);
  embedded::RecordedCycle cycle;
  auto storage = std::make_unique<embedded::RecordedCycleStorage>();
  std::int32_t step = 0;
  embedded::RecordedOutcome outcome;
  EXPECT_NE(embedded::decode_cycle(cycle_words.data(), cycle_words.size() - 3, cycle, *storage, step, outcome), nullptr);
  cycle_words[15] = static_cast<double>(kMaxObstacles + 1);  // the obstacle count
  EXPECT_NE(embedded::decode_cycle(cycle_words.data(), cycle_words.size(), cycle, *storage, step, outcome), nullptr);
  cycle_words[15] = 2.5;  // not a count
  EXPECT_NE(embedded::decode_cycle(cycle_words.data(), cycle_words.size(), cycle, *storage, step, outcome), nullptr);
}

}  // namespace
}  // namespace rtplan
