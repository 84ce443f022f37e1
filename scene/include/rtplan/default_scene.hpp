#pragma once
/// The built-in default scene: a curved road (40 m straight, a 90 deg left curve of 60 m
/// radius, 60 m straight), 3.5 m either side of its reference path, an ego state before
/// the curve and two obstacles (a parked car on the right edge, a slower car ahead on the
/// left). Freestanding (static data, no heap), so host, tests and the target share it.
#include <cstddef>
#include <span>

#include "rtplan/obstacle.hpp"
#include "rtplan/planner_input.hpp"
#include "rtplan/reference_path.hpp"
#include "rtplan/trajectory.hpp"

namespace rtplan {

/// Half-width of the scene's road around the reference path [m].
inline constexpr double kDefaultRoadHalfWidth = 3.5;

/// The scene's reference path polyline, one point per metre [m].
std::span<const Point2> default_reference_path();
/// The road's left boundary (offset +kDefaultRoadHalfWidth) [m].
std::span<const Point2> default_left_boundary();
/// The road's right boundary (offset -kDefaultRoadHalfWidth) [m].
std::span<const Point2> default_right_boundary();
/// The scene's ego state: 30 m along the road, 0.8 m left of the centre line, 12 m/s.
PlannerInput default_planner_input();
/// The scene's two obstacles with predictions for `steps` steps of dt [s].
std::span<const Obstacle> default_obstacles(std::size_t steps, double dt);
/// Fills `out` with k obstacles spread along the road with constant-speed predictions
/// (for benchmarks); returns how many were written (at most out.size()).
std::size_t spread_obstacles(std::size_t k, std::size_t steps, double dt, std::span<Obstacle> out);
/// `t` as a real primary planner sends it (Autoware: 100 to 200 points spaced by distance):
/// out.size() (>= 2) points over its time span at times growing as u^1.5, u = j / (n - 1),
/// interpolated (rtplan::interpolate). For supervisor tests and stand-ins.
void spread_like_a_primary(std::span<const TrajectoryPoint> t, std::span<TrajectoryPoint> out);
/// The road's centre-line pose at arc length s [m], offset d [m] to the left.
Pose default_road_pose(double s, double d);

}  // namespace rtplan
