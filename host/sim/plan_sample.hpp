#pragma once
/// The state of a plan between its points: the planner plans on its own time grid
/// (horizon.dt), which a scenario with a finer step (highD's 0.04 s) does not share, so
/// the car is moved to where the plan is at the scenario's next step.
#include "rtplan/trajectory.hpp"

namespace rtplan::sim {

/// The plan's state at time `t` [s] since its start: at a point, that point exactly;
/// between two, positions on the cubic Hermite curve whose tangents are the points'
/// velocities (so a step moves the car as its speeds say), heading by the shorter way
/// round, speed, acceleration, curvature, s and d linearly. Before the first point, the
/// first; beyond the last, the last. `plan` must not be empty.
TrajectoryPoint plan_at(const Trajectory& plan, double t);

/// The time step the planner plans at in a scenario of step `scenario_dt` when configured
/// with `configured_dt` [s]: the configured one where the scenario's is finer (a horizon
/// of horizon.steps at 0.04 s would see 1.2 s ahead), else the scenario's, so that the
/// plan's points are the scenario's steps.
double planning_step(double scenario_dt, double configured_dt);

}  // namespace rtplan::sim
