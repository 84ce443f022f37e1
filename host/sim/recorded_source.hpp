#pragma once
/// `rtplan sim --record-inputs`: the recorded planner inputs of a run as C++ source for the
/// embedded scene runner (embedded/recorded_scene.hpp), exact to the bit (hex floats).
#include <string>

#include "sim/closed_loop.hpp"

namespace rtplan::sim {

/// The source defining `const RecordedScene& <function>()`; at most max_obstacles obstacles
/// per cycle (the nearest to the ego), so that the embedded capacity holds them.
std::string recorded_scene_source(const SimResult& r, const std::string& function, std::size_t max_obstacles);

}  // namespace rtplan::sim
