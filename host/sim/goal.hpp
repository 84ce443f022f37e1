#pragma once
/// The goal of a planning problem as CommonRoad judges it (every condition met at one
/// step); how the planner steers to it is rtplan/goal_pursuit.hpp.
#include <string>
#include <vector>

#include "commonroad/scenario.hpp"
#include "sim/ego_sample.hpp"

namespace rtplan::sim {

/// Euclidean distance from the ego's centre to the nearest goal position (its shapes or
/// lanelets) [m]; 0 inside one or for a goal without a position.
double goal_distance(const commonroad::Scenario& scenario, const commonroad::PlanningProblem& problem, const EgoSample& ego);

/// The conditions of each goal state that `ego` misses at `step` (for messages).
std::string goal_failures(const commonroad::Scenario& scenario, const commonroad::PlanningProblem& problem, int step,
                          const EgoSample& ego);
/// True if `ego` (centre state, at `step`) satisfies some goal state of `problem`.
bool goal_reached(const commonroad::Scenario& scenario, const commonroad::PlanningProblem& problem, int step,
                  const EgoSample& ego);

}  // namespace rtplan::sim
