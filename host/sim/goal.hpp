#pragma once
/// The goal of a planning problem as the closed loop steers to it (where along the
/// reference path, when, how fast) and as CommonRoad judges it (every condition met).
#include <string>
#include <vector>

#include "commonroad/scenario.hpp"
#include "rtplan/reference_path.hpp"
#include "sim/ego_sample.hpp"

namespace rtplan::sim {

/// A goal whose speed interval ends below this asks the car to stop there [m/s]: it is
/// approached at cruise speed and then braked for, to stand at the goal's middle.
inline constexpr double kStoppedGoalSpeed = 1.0;
/// The deceleration a stop goal is braked for at [m/s^2]: the speed asked for is the one
/// that stops at the goal's middle at this rate. Gentle, because the planner's profiles
/// follow a falling speed with a lag (a lower rate started later ends rolling into the
/// time limit).
inline constexpr double kStopGoalDecel = 1.5;

/// Where and when the goal is to be reached along the reference path.
struct GoalTarget {
  double s = -1.0;        ///< arc length of the goal's middle [m], -1 unknown
  double d = 0.0;         ///< its lateral offset from the reference path [m]
  double t = -1.0;        ///< middle of the goal's time interval since the start [s], -1 none
  double step_lo = -1.0, step_hi = -1.0;  ///< the goal's time interval [time steps], -1 none
  double v_lo = 0.0, v_hi = 1e9;  ///< goal velocity interval [m/s]
};

struct GoalSlices;

/// The first goal state of `pp` on `path` (the route's lanelets place lanelet goals; where
/// that point is off the path's tube, the middle of the goal's `slices`).
GoalTarget goal_target(const commonroad::Scenario& sc, const commonroad::PlanningProblem& pp, const ReferencePath& path,
                       const std::vector<int>& route, const GoalSlices& slices);

/// The cruise speed `fallback`, replaced by the speed that reaches the goal's middle at the
/// middle of its time window while that window lies ahead, and kept within the goal's
/// velocity interval near the goal (a stop goal: at most the speed that stops at its
/// middle at kStopGoalDecel); `t` is the time since the start [s], result [m/s].
double desired_speed(const GoalTarget& g, const ReferencePath& path, const EgoSample& e, double t, double fallback,
                     double v_cap);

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
