#pragma once
/// Route through the lanelet graph and the planner's reference path along it.
/// Search: Dijkstra from the lanelet under the initial state (the one whose direction fits
/// the initial heading best) over successors (cost: length) and lane changes to adjacent
/// same-direction lanelets (cost: 10 m plus 5 % of the route before it, so the earliest
/// change wins among equal routes; where a file gives no adjacency link, a lanelet whose
/// bound runs along this one's in its direction is the neighbour) to a goal lanelet, or to
/// the lanelet under a goal shape's centre; for a goal without a position, the longest successor chain up to 500 m.
/// Reference: the route's centre lines (a lane change switches lanes between the middles
/// of the two lanelets), 10 m of predecessor or straight line before the start, and 60 m of
/// successors or straight line beyond the goal. Road: how far the map's lanelets (all of
/// them, open lane ends continued) reach on each side of the reference (drivable_bounds).
#include <optional>
#include <string>
#include <vector>

#include "commonroad/scenario.hpp"

namespace rtplan::commonroad {

/// A route and the polylines the planner needs.
struct Route {
  std::vector<int> lanelets;      ///< in driving order
  std::vector<Point2> reference;  ///< reference path polyline [m]
  std::vector<Point2> left;       ///< left road boundary [m]
  std::vector<Point2> right;      ///< right road boundary [m]
};

/// The route for `problem`, its reference path cut to [start - 20 m, goal + tail_length];
/// throws std::runtime_error with a message saying why when there is none (no lanelet
/// under the initial state, goal unreachable).
Route find_route(const Scenario& scenario, const PlanningProblem& problem, double tail_length = 60.0);
/// The middle of the first goal position (the middle of the goal lanelet on `route`, or
/// the shape centre), if any.
std::optional<Point2> goal_point(const Scenario& scenario, const PlanningProblem& problem,
                                 const std::vector<int>& route = {});

/// True if p lies inside the polygon (even-odd rule; any simple polygon).
bool point_in_polygon(Point2 p, const std::vector<Point2>& poly);
/// Distance from p to the segment a-b [m].
double segment_distance(Point2 p, Point2 a, Point2 b);

}  // namespace rtplan::commonroad
