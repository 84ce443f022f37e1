#pragma once
/// A CommonRoad goal state as the planner's GoalRegion: its position cut into slices
/// across the reference path (the lateral extent inside the goal at each arc length),
/// its time window, speed and heading intervals.
#include <vector>

#include "commonroad/scenario.hpp"
#include "rtplan/goal_region.hpp"
#include "rtplan/reference_path.hpp"

namespace rtplan::sim {

/// The goal's position along a reference path, computed once per run.
struct GoalSlices {
  double s0 = 0.0;                 ///< arc length of the first slice [m]
  double ds = 0.5;                 ///< spacing [m]
  std::vector<GoalSlice> slices;   ///< empty: the goal has no position the path reaches
};

/// How much of the goal's edge the slices leave out: the tracking error of the closed loop
/// and the slicing's own approximation stay inside the goal [m].
inline constexpr double kGoalMargin = 0.25;

/// The slices of goal state `g` along `path`: at each arc length, the offsets of the
/// normal line that lie inside one of the goal's lanelets or shapes (the interval nearest
/// the path), less kGoalMargin; the first stretch of arc length where there are any (of
/// those that reach s_from [m] or beyond: one wholly behind the car's start is left out).
GoalSlices goal_slices(const commonroad::Scenario& sc, const commonroad::GoalState& g, const ReferencePath& path,
                       double s_from = 0.0);

/// The planner's GoalRegion at simulation step `step` (window relative to it); refers to
/// `slices`, which must outlive the cycle.
GoalRegion goal_region(const commonroad::GoalState& g, const GoalSlices& slices, int step, double dt);

}  // namespace rtplan::sim
