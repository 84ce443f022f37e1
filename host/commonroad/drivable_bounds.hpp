#pragma once
/// Road boundaries for the planner taken from the map's drivable area itself: along the
/// reference path, how far the lanelets (their union, commonroad::LaneletUnion) reach to
/// each side. The planner then keeps the whole footprint inside exactly the area a
/// CommonRoad checker judges by, not inside a corridor of route lanelets whose bounds
/// cross gaps and slivers of the map.
#include <vector>

#include "commonroad/lanelet_union.hpp"

namespace rtplan::commonroad {

/// Left and right boundary polylines along `reference` [m]; a NaN point breaks a boundary
/// where the reference itself leaves the map (the planner leaves that stretch unlimited),
/// and a side is capped at `max_width` [m] from the reference. Throws std::runtime_error
/// for a reference segment longer than 100 km (broken coordinates).
void drivable_bounds(const LaneletUnion& road, const std::vector<Point2>& reference, double max_width,
                     std::vector<Point2>& left, std::vector<Point2>& right);

}  // namespace rtplan::commonroad
