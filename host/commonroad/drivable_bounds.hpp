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

/// A boundary of drivable_bounds (NaN points between its pieces) with at most `capacity`
/// points where that takes moving none by more than kBoundTolerance, doubled until it fits
/// (at most kMaxBoundTolerance): sampled every 0.5 m, a route longer than 500 m had more
/// points than a ReferencePath message carries to `rtplan node`, which refused it, while the
/// sim in process drove it. A bound within `capacity` is left as it is.
void fit_bound_to_capacity(std::vector<Point2>& bound, std::size_t capacity);

/// How far fit_bound_to_capacity first lets a point of a boundary move, and at most [m].
inline constexpr double kBoundTolerance = 0.005;
inline constexpr double kMaxBoundTolerance = 0.16;

}  // namespace rtplan::commonroad
