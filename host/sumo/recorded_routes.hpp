#pragma once
/// The recorded vehicles of a CommonRoad file as SUMO vehicles (issue 41 part 5): each car,
/// truck, bus or motorcycle inserted at its initial state (time, lanelet position, speed),
/// on a route along the lanelets its record drives, at up to its top recorded speed; SUMO
/// drives it from then on, reacting to the ego. What cannot be so (other types, a start on
/// no lanelet) stays recorded.
#include <set>
#include <string>
#include <vector>

#include "commonroad/scenario.hpp"
#include "sumo/interactive_scenario.hpp"

namespace rtplan::sumo {

/// The routes file's text and what became of each recorded dynamic obstacle.
struct RecordedRoutes {
  std::string routes;           ///< SUMO's routes file (a vType and a route per vehicle)
  std::vector<Insertion> insertions;  ///< the vehicles SUMO drives, by first step
  /// Obstacles that stay recorded, with why ("a pedestrian", "starts on no lanelet").
  std::vector<std::pair<int, std::string>> recorded;
};

/// The SUMO routes of `sc`'s dynamic obstacles but the ego's own recording of `pp`.
/// `edges` are the edges of the built net; `first_step` the planning problem's first step
/// (a vehicle recorded before it starts at its state there).
RecordedRoutes recorded_routes(const commonroad::Scenario& sc, const commonroad::PlanningProblem& pp,
                               const std::set<std::string>& edges, int first_step);

}  // namespace rtplan::sumo
