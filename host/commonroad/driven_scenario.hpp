#pragma once
/// The drive as a CommonRoad scenario (`driven.xml` of a run among live traffic): the map,
/// the rules and the planning problems of the source file as they are, its dynamic
/// obstacles replaced by the vehicles as they really drove, so that an independent checker
/// judges the ego against what happened.
#include <string>
#include <vector>

#include "commonroad/scenario.hpp"

namespace rtplan::commonroad {

/// The CommonRoad file `source` (read again, written back with pugixml) with planning
/// problem `problem` only (the traffic is that run's), its dynamic obstacles but those in
/// `keep` (the ones that stayed recorded: their elements as they are) replaced by `driven`
/// (a rectangle, the initial state and the trajectory, each state's position, orientation,
/// time, velocity and acceleration exact to the bit), in the file's own form (2020a
/// dynamicObstacle, 2018b obstacle with role dynamic). An obstacle of one state has no
/// trajectory, which the format requires: it is left out and counted in `left_out`. Throws
/// LoadError when `source` cannot be read.
std::string driven_scenario_xml(const std::string& source, int problem, const std::vector<Obstacle>& driven,
                                const std::vector<int>& keep, std::size_t& left_out);

}  // namespace rtplan::commonroad
