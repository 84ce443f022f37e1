#pragma once
/// `rtplan sim --record-inputs`: the recorded planner inputs of a run as C++ source for the
/// embedded scene runner (embedded/recorded_scene.hpp), exact to the bit (hex floats).
#include <string>

#include "sim/closed_loop.hpp"

namespace rtplan::sim {

/// The embedded profile's capacities the recorded cycles must fit.
struct RecordCapacity {
  std::size_t obstacles = 0;  ///< the nearest to the ego are kept
  std::size_t speed_limits = 0;  ///< more in a cycle: std::runtime_error naming the cycle
  std::size_t stop_lines = 0;    ///< likewise
  std::size_t goal_slices = 0;   ///< likewise
};

/// The source defining `const RecordedScene& <function>()` (its data in namespace
/// <function>_data, so that several scenes share a translation unit): each cycle's ego,
/// targets, obstacles (at most cap.obstacles, the nearest to the ego), traffic rules and
/// goal region (where its window meets the horizon).
/// `from_step` > 0: the cycles were recorded from that scenario step on (said in the header).
std::string recorded_scene_source(const SimResult& r, const std::string& function, RecordCapacity cap, int from_step = 0);

}  // namespace rtplan::sim
