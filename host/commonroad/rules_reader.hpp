#pragma once
/// Reads a CommonRoad file's traffic rules into a Scenario: traffic signs (every element
/// kept, known or not), traffic lights with their cycles, the lanelets' sign and light
/// references, stop lines and 2018b speed limits, and the intersections' incomings.
#include <string>

#include <pugixml.hpp>

#include "commonroad/scenario.hpp"

namespace rtplan::commonroad {

/// Fills sc.signs, sc.lights, sc.incomings and the lanelets' rule fields from `root` (the
/// <commonRoad> element of `file`; sc.lanelets already read). Throws LoadError naming the
/// element for a light without a usable cycle or a number that is none.
void read_traffic_rules(const pugi::xml_node& root, const std::string& file, Scenario& sc);

}  // namespace rtplan::commonroad
