#include "bench/planner_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "rtplan/capacity.hpp"
#include "rtplan/default_scene.hpp"
#include "rtplan/planner.hpp"

namespace rtplan::bench {

std::uint64_t steady_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count());
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

bool sampling_for(std::size_t n, SamplingConfig& s) {
  double best_spread = 1e9;
  bool found = false;
  for (std::size_t t = 1; t <= kMaxTimeSamples; ++t)
    for (std::size_t d = 1; d <= kMaxLateralSamples; ++d) {
      if (n % (t * d) != 0) continue;
      const std::size_t v = n / (t * d);
      if (v < 1 || v > kMaxVelocitySamples || t * v > kMaxLonProfiles || t * d > kMaxLatProfiles) continue;
      const double spread = static_cast<double>(std::max({t, d, v}) - std::min({t, d, v})) +
                            0.01 * static_cast<double>(std::max(t, v));  // prefer fewer 1-D profiles
      if (spread < best_spread) {
        best_spread = spread;
        s.t_count = static_cast<std::uint32_t>(t);
        s.d_count = static_cast<std::uint32_t>(d);
        s.v_count = static_cast<std::uint32_t>(v);
        found = true;
      }
    }
  return found && n <= kMaxCandidates;
}

void append_wall(std::vector<Obstacle>& obstacles) {
  // Discs of 0.6 m every 0.8 m from 3.2 m right to 3.2 m left of the path, 45 m along it.
  for (int j = -4; j <= 4; ++j) {
    Obstacle o;
    o.id = 100 + j;
    o.shape.type = ShapeType::Circle;
    o.shape.radius = 0.6;
    o.current = default_road_pose(45.0, 0.8 * j);
    obstacles.push_back(o);
  }
}

std::vector<BenchResult> run_bench(const std::vector<std::size_t>& counts, std::size_t cycles,
                                   const PlannerConfig& base, const BenchScene& scene) {
  std::vector<BenchResult> results;
  auto planner = std::make_unique<Planner>();
  auto output = std::make_unique<PlannerOutput>();
  planner->set_clock(&steady_ns);
  PlannerInput input = default_planner_input();
  std::vector<Obstacle> obstacles(scene.obstacles);
  obstacles.resize(spread_obstacles(scene.obstacles, base.horizon.steps, base.horizon.dt, obstacles));
  if (scene.wall) append_wall(obstacles);
  input.obstacles = obstacles;
  const std::span<const Point2> left = scene.road ? default_left_boundary() : std::span<const Point2>{};
  const std::span<const Point2> right = scene.road ? default_right_boundary() : std::span<const Point2>{};
  for (const std::size_t n : counts) {
    PlannerConfig config = base;
    if (!sampling_for(n, config.sampling))
      throw std::invalid_argument("cannot sample " + std::to_string(n) + " candidates within the capacities");
    if (planner->init(config, default_reference_path(), left, right) != PlanStatus::Ok)
      throw std::runtime_error(std::string("init failed: ") + planner->last_error().what);
    std::vector<double> cycle, gen, eval, col;
    cycle.reserve(cycles);
    gen.reserve(cycles);
    eval.reserve(cycles);
    for (std::size_t k = 0; k < cycles; ++k) {
      const std::uint64_t t0 = steady_ns();
      planner->plan(input, *output);
      const std::uint64_t t1 = steady_ns();
      cycle.push_back(static_cast<double>(t1 - t0) * 1e-3);
      gen.push_back(static_cast<double>(output->generation_ns) * 1e-3);
      eval.push_back(static_cast<double>(output->evaluation_ns) * 1e-3);
      col.push_back(static_cast<double>(output->collision_ns) * 1e-3);
    }
    BenchResult r;
    r.trajectories = n;
    r.cycles = cycles;
    r.cycle_us_median = quantile(cycle, 0.5);
    r.cycle_us_p99 = quantile(cycle, 0.99);
    r.cycle_us_max = quantile(cycle, 1.0);
    r.us_per_traj = r.cycle_us_median / static_cast<double>(n);
    r.generation_us = quantile(gen, 0.5);
    r.evaluation_us = quantile(eval, 0.5);
    r.feasible = output->feasible_count;
    r.collision_us = quantile(col, 0.5);
    r.obstacles = obstacles.size();
    r.collision_checks = output->collision_checks;
    results.push_back(r);
  }
  return results;
}

std::string format_table(const std::vector<BenchResult>& results) {
  std::string out =
      "trajectories obstacles  cycles  median_us     p99_us     max_us  us/traj  generation_us  evaluation_us"
      "  collision_us  checked  feasible\n";
  char line[256];
  for (const BenchResult& r : results) {
    std::snprintf(line, sizeof line, "%12zu %9zu %7zu %10.2f %10.2f %10.2f %8.4f %14.2f %14.2f %13.2f %8zu %9zu\n",
                  r.trajectories, r.obstacles, r.cycles, r.cycle_us_median, r.cycle_us_p99, r.cycle_us_max, r.us_per_traj,
                  r.generation_us, r.evaluation_us, r.collision_us, r.collision_checks, r.feasible);
    out += line;
  }
  return out;
}

std::string format_json(const std::vector<BenchResult>& results) {
  nlohmann::json arr = nlohmann::json::array();
  for (const BenchResult& r : results)
    arr.push_back({{"trajectories", r.trajectories}, {"cycles", r.cycles}, {"cycle_us_median", r.cycle_us_median},
                   {"cycle_us_p99", r.cycle_us_p99}, {"cycle_us_max", r.cycle_us_max},
                   {"us_per_traj", r.us_per_traj}, {"generation_us", r.generation_us},
                   {"evaluation_us", r.evaluation_us}, {"collision_us", r.collision_us}, {"obstacles", r.obstacles},
                   {"collision_checks", r.collision_checks}, {"feasible", r.feasible}});
  return arr.dump(2) + "\n";
}

}  // namespace rtplan::bench
