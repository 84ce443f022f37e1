#pragma once
/// `rtplan sim --traffic sumo`: the closed loop of one planning problem among SUMO's
/// vehicles (issue 41). Each step the planner sees every vehicle's present state only and
/// predicts it with the lane model (sim/lane_prediction.hpp); the ego moves to step 1 of its
/// plan, SUMO is told where it is (the others react to it) and steps; the run is judged
/// against where the vehicles really are, as a recorded run is against its record.
#include <cstddef>

#include "commonroad/scenario.hpp"
#include "sim/closed_loop.hpp"
#include "sim/multi_agent.hpp"
#include "sumo/interactive_scenario.hpp"

namespace rtplan::sumo {

/// The CommonRoad obstacle type of a SUMO vehicle class (passenger: car, truck, bus,
/// motorcycle, bicycle, pedestrian, ...; a class CommonRoad has no type for: unknown).
const char* obstacle_type(const std::string& vehicle_class);

/// Runs planning problem `index` of `sc` (the folder's CommonRoad file, read) among the
/// traffic of `isc`: the ego's result with its TrafficReport, and the scene as it happened
/// (the SUMO vehicles as dynamic obstacles with the states they drove, new CommonRoad ids
/// above every id of the file). Throws SumoError when SUMO cannot start or refuses a step.
sim::MultiAgentRun run_among_sumo(const InteractiveScenario& isc, const commonroad::Scenario& sc, std::size_t index,
                                  const sim::SimOptions& options);

}  // namespace rtplan::sumo
