#pragma once
/// The paper's candidate figure: every candidate of a cycle, infeasible ones in gray,
/// feasible ones green (cheap) to red (costly), the optimum in black.
#include <span>
#include <string>

#include "rtplan/planner.hpp"

namespace rtplan::host {

/// The candidates in the curvilinear frame (s, d).
std::string candidates_sd_svg(const Planner& planner, const PlannerOutput& output);
/// The candidates in the Cartesian frame (x, y) with the reference path, the road
/// boundaries and the obstacles (filled now, outlined at the end of the horizon).
std::string candidates_xy_svg(const Planner& planner, const PlannerOutput& output,
                              std::span<const Obstacle> obstacles = {}, std::span<const Point2> left = {},
                              std::span<const Point2> right = {});

}  // namespace rtplan::host
