#pragma once
// Seeded property tests on the built-in default scene: its input with the ego at a random
// place, heading, speed and desired speed on the road.
#include <cstdint>
#include <random>

#include "rtplan/default_scene.hpp"
#include "rtplan/planner_input.hpp"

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

}  // namespace rtplan::test
