#pragma once
/// The built-in default scene: a curved road (40 m straight, a 90 deg left curve of 60 m
/// radius, 60 m straight) with its reference path and an ego state before the curve.
/// Freestanding (static data, no heap), so host, tests and the embedded target share it.
#include <span>

#include "rtplan/planner_input.hpp"
#include "rtplan/reference_path.hpp"

namespace rtplan {

/// The scene's reference path polyline, one point per metre [m].
std::span<const Point2> default_reference_path();
/// The scene's ego state: 30 m along the road, 0.8 m left of the centre line, 12 m/s.
PlannerInput default_planner_input();
/// Half-width of the scene's road around the reference path [m].
inline constexpr double kDefaultRoadHalfWidth = 3.5;

}  // namespace rtplan
