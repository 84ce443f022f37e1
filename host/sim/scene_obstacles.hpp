#pragma once
/// The scenario's obstacles as the planner sees them (shapes and recorded futures) and as
/// the simulation judges them (footprint distance and collision at one step).
#include <cstddef>
#include <vector>

#include "commonroad/scenario.hpp"
#include "rtplan/planner_config.hpp"
#include "rtplan/obstacle.hpp"
#include "rtplan/reference_path.hpp"
#include "sim/ego_sample.hpp"

namespace rtplan::sim {

/// True for a dynamic obstacle that is the ego's own recording (same initial state as the
/// planning problem), which some files contain; it is not an obstacle of the ego.
bool is_ego_recording(const commonroad::Obstacle& o, const commonroad::PlanningProblem& pp);

/// The rtplan obstacles of step `step` with `points` predicted poses each (the record,
/// then its last pose), the nearest kMaxObstacles to `ego` when there are more.
std::vector<rtplan::Obstacle> obstacles_at(const commonroad::Scenario& sc, const commonroad::PlanningProblem& pp,
                                           int step, std::size_t points, Point2 ego);

/// Smallest distance between the ego footprint and any obstacle at `step` [m]; -1 without
/// obstacles; `collided` tells whether the footprints intersect.
double obstacle_distance(const commonroad::Scenario& sc, const commonroad::PlanningProblem& pp, int step,
                         const EgoSample& e, const PlannerConfig& cfg, bool& collided);

}  // namespace rtplan::sim
