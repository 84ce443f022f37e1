#pragma once
/// `rtplan bench --paper`: the paper's timing evaluation (Section IV, Table I) for rtplan.
/// For each candidate count, `runs` runs of `cycles` periodic cycles on the default scene
/// without obstacles (30 steps x 0.1 s), under four conditions: idle or with synthetic load
/// (a busy thread on every other CPU), real-time settings off or on. Per cycle: runtime
/// T_i, generation and evaluation time, release latency, overrun.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "rtplan/planner_config.hpp"

namespace rtplan::bench {

/// Options of the evaluation.
struct PaperOptions {
  std::vector<std::size_t> counts{16, 32, 64, 100, 1000};
  std::size_t runs = 4;
  std::size_t cycles = 500;
  std::int64_t period_ns = 2000000;  ///< cycle period [ns] (the paper runs back to back; its T_i are what matter)
  int priority = 80;                 ///< SCHED_FIFO priority with real-time settings on
  int cpu = 0;                       ///< CPU of the planning thread with real-time settings on
};

/// One planning cycle's figures.
struct PaperSample {
  std::string condition;  ///< idle/load x rt-off/rt-on, e.g. "load, rt on"
  std::size_t trajectories = 0;
  std::size_t run = 0;
  std::size_t cycle = 0;
  double runtime_ms = 0.0;     ///< T_i
  double generation_ms = 0.0;  ///< sampling and 1-D profiles
  double evaluation_ms = 0.0;  ///< combination, transformation, checks and costs
  double latency_us = 0.0;     ///< start - planned release
  bool overrun = false;
};

/// Table I figures of one (condition, count) over all runs.
struct PaperStats {
  std::string condition;
  std::size_t trajectories = 0;
  double min_ms = 0.0, max_ms = 0.0, avg_ms = 0.0;
  double jitter_ms = 0.0;   ///< J = max |T_i - T_avg|
  double jitter_pct = 0.0;  ///< J / T_avg [%]
  double per_trajectory_ms = 0.0;
  double generation_ms = 0.0, evaluation_ms = 0.0;  ///< averages
  std::size_t overruns = 0;
  double max_latency_us = 0.0;
  std::uint32_t max_evaluations = 0;       ///< most candidates evaluated in one cycle
  std::uint32_t max_collision_checks = 0;  ///< most collision checks in one cycle
};

/// Everything one evaluation produced.
struct PaperResult {
  std::vector<PaperSample> samples;
  std::vector<PaperStats> stats;
  std::vector<std::string> warnings;  ///< real-time settings that were not permitted, and why
  double period_ms = 0.0;             ///< the cycle period used [ms]
};

/// Runs the evaluation.
PaperResult run_paper_bench(const PaperOptions& options, const PlannerConfig& base);
/// Table I as Markdown, one table per condition.
std::string paper_markdown(const PaperResult& r);
/// Every sample as CSV.
std::string paper_csv(const PaperResult& r);
/// SVG plots: runtime over cycles per condition (`count`), box plots over the runs per
/// condition, and stacked generation/evaluation bars per candidate count.
std::string plot_runtime_over_cycles(const PaperResult& r, std::size_t count);
std::string plot_run_boxes(const PaperResult& r, std::size_t count);
std::string plot_generation_evaluation(const PaperResult& r);

}  // namespace rtplan::bench
