#pragma once
/// Exact tests on simple polygons (convex or not) for the simulation's judge. Written apart
/// from the planner's convex-shape tests on purpose: the judge must not share a fault with
/// what it judges, and CommonRoad's obstacle polygons need not be convex.
#include <array>
#include <span>

#include "rtplan/reference_path.hpp"

namespace rtplan::sim {

/// The corners of a `length` x `width` footprint centred at (x, y) with heading `theta`
/// [m, m, rad], counter-clockwise.
std::array<Point2, 4> footprint_corners(double x, double y, double theta, double length, double width);

/// Whether simple polygons `a` and `b` share a point: an edge of one crosses or touches an
/// edge of the other, or one lies inside the other. Touching counts.
bool polygons_meet(std::span<const Point2> a, std::span<const Point2> b);

/// The distance between simple polygons `a` and `b` [m]; 0 when they meet.
double polygon_distance(std::span<const Point2> a, std::span<const Point2> b);

}  // namespace rtplan::sim
