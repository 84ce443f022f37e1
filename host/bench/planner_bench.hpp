#pragma once
/// The benchmark behind `rtplan bench`: K cycles of `plan` on the default scene per
/// candidate count; cycle time median / p99 / max and the generation / evaluation split.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "rtplan/obstacle.hpp"
#include "rtplan/planner_config.hpp"

namespace rtplan::bench {

/// Figures of one candidate count.
struct BenchResult {
  std::size_t trajectories = 0;  ///< candidates per cycle
  std::size_t cycles = 0;        ///< cycles measured
  double cycle_us_median = 0.0;  ///< [us]
  double cycle_us_p99 = 0.0;     ///< [us]
  double cycle_us_max = 0.0;     ///< [us]
  double us_per_traj = 0.0;      ///< median cycle time / trajectories [us]
  double generation_us = 0.0;    ///< median generation time [us]
  double evaluation_us = 0.0;    ///< median evaluation time [us]
  double collision_us = 0.0;     ///< median time in obstacle preparation and collision/road checks [us]
  std::size_t obstacles = 0;     ///< obstacles per cycle
  std::size_t collision_checks = 0;  ///< candidates collision-checked in the last cycle
  std::size_t feasible = 0;      ///< feasible candidates in the last cycle
};

/// CLOCK_MONOTONIC (steady_clock) in nanoseconds: the planner's clock in the benchmarks.
std::uint64_t steady_ns();
/// The q-quantile (0..1, nearest rank) of v; 0 when v is empty.
double quantile(std::vector<double> v, double q);
/// Sampling counts (t, d, v) whose product is n, as close to a cube as the capacities
/// allow; false if n cannot be factored within them.
bool sampling_for(std::size_t n, SamplingConfig& sampling);
/// What the benchmark scene contains besides the default road.
struct BenchScene {
  std::size_t obstacles = 0;  ///< obstacles spread along the road, with predictions
  bool road = false;          ///< road boundary check on
  /// A wall of standing obstacles across the road ahead: no candidate is free, every one is
  /// evaluated and checked (the worst case of lazy checks and pruning).
  bool wall = false;
};

/// Adds BenchScene::wall's obstacles.
void append_wall(std::vector<Obstacle>& obstacles);

/// Runs `cycles` cycles for each count in `counts` on the default scene.
std::vector<BenchResult> run_bench(const std::vector<std::size_t>& counts, std::size_t cycles,
                                   const PlannerConfig& base, const BenchScene& scene = {});
/// The results as a printable table.
std::string format_table(const std::vector<BenchResult>& results);
/// The results as a JSON array with the documented keys.
std::string format_json(const std::vector<BenchResult>& results);

}  // namespace rtplan::bench
