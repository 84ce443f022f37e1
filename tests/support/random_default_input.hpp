#pragma once
// Seeded property tests on the built-in default scene: its input with the ego at a random
// place, heading, speed and desired speed on the road.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <random>
#include <span>

#include "rtplan/default_scene.hpp"
#include "rtplan/planner.hpp"

namespace rtplan::test {

/// A uniform draw in [lo, hi) from `rng`.
inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// The default scene's input, the ego 5 to 40 m along the road, within 1.5 m of its centre,
/// up to 0.2 rad off its heading, at 2 to 20 m/s (below 2 m/s, the low-speed mode, for one
/// seed in six), asked for 0 to 25 m/s.
inline PlannerInput random_default_input(std::uint64_t seed, std::mt19937_64& rng) {
  PlannerInput in = default_planner_input();
  const Pose at = default_road_pose(uniform(rng, 5.0, 40.0), uniform(rng, -1.5, 1.5));
  in.ego.x = at.x;
  in.ego.y = at.y;
  in.ego.theta = at.theta + uniform(rng, -0.2, 0.2);
  in.ego.v = seed % 6 == 0 ? uniform(rng, 0.0, 2.0) : uniform(rng, 2.0, 20.0);
  in.ego.a = uniform(rng, -2.0, 2.0);
  in.desired_speed = uniform(rng, 0.0, 25.0);
  return in;
}

/// A planner and its output (on the heap: they are large) planning the default scene.
struct DefaultSceneRun {
  std::unique_ptr<Planner> planner = std::make_unique<Planner>();
  std::unique_ptr<PlannerOutput> out = std::make_unique<PlannerOutput>();
  /// Initialises with `config` on the scene's path (and its road where `road`), then plans
  /// `in` with `obstacles`.
  PlanStatus plan(const PlannerConfig& config, PlannerInput in, std::span<const Obstacle> obstacles, bool road = true) {
    const std::span<const Point2> left = road ? default_left_boundary() : std::span<const Point2>{};
    const std::span<const Point2> right = road ? default_right_boundary() : std::span<const Point2>{};
    EXPECT_EQ(planner->init(config, default_reference_path(), left, right), PlanStatus::Ok);
    in.obstacles = obstacles;
    return planner->plan(in, *out);
  }
};

}  // namespace rtplan::test
