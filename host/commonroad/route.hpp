#pragma once
/// Route through the lanelet graph and the planner's reference path along it.
/// Search: Dijkstra from the lanelet under the initial state (the one whose direction fits
/// the initial heading best) over successors and lane changes to adjacent same-direction
/// lanelets (where a file gives no adjacency link, a lanelet whose bound runs along this
/// one's in its direction is the neighbour) to a goal lanelet, or to the lanelet under a
/// goal shape's centre; for a goal without a position, the longest successor chain up to
/// 500 m (cut to where the car gets by the end of the goal's time interval). Each lanelet is reached at an entry offset along its centre line: a change leaves
/// 8 m after the entry (after the car on the first lanelet) and joins the neighbour 20 m on,
/// possibly on its successor; where the neighbour ends first (a goal lanelet, a lane that
/// does not go on, or a change fitted in so that another can follow) it is shortened, down
/// to 8 m. Cost: the distance driven, 10 m plus 5 % of the route before it per change (the
/// earliest change wins among equal routes), and 50 m per metre a change lacks.
/// Reference: the centre lines between the legs' entries and exits; a change runs along the
/// new lane offset by where the old one was left, the offset fading smoothly (it follows a
/// curving road); 10 m of predecessor or straight line before the start, and 60 m of
/// successors or straight line beyond the goal. Road: how far the map's lanelets (all of
/// them, open lane ends continued) reach on each side of the reference (drivable_bounds).
#include <optional>
#include <string>
#include <vector>

#include "commonroad/polyline.hpp"
#include "commonroad/scenario.hpp"
#include "rtplan/planner_config.hpp"

namespace rtplan::commonroad {

/// A route and the polylines the planner needs.
struct Route {
  std::vector<LaneletId> lanelets;  ///< in driving order
  std::vector<Point2> reference;  ///< reference path polyline [m]
  std::vector<Point2> left;       ///< left road boundary [m]
  std::vector<Point2> right;      ///< right road boundary [m]
};

/// How far the reference path reaches beyond the goal by default [m].
inline constexpr double kRouteTail = 60.0;

/// How much farther than its nearest pass a later pass of a route may lie from a point (the
/// start, a goal) and still not be where it lies (first_pass_arc) [m].
inline constexpr double kFirstPassSlack = 0.5;

/// How far the route of a goal without a position reaches at most [m].
inline constexpr double kPositionlessReach = 500.0;

/// The route for `problem`, its reference path cut to [start - 20 m, goal + tail_length];
/// throws std::runtime_error with a message saying why when there is none (no lanelet
/// under the initial state, goal unreachable). A goal without a position ends where the
/// car gets at `top_speed` [m/s] by the end of the goal's time interval (a car that only
/// has to last until then need not be routed round a roundabout and back onto itself),
/// at most kPositionlessReach; without a time interval at kPositionlessReach.
Route find_route(const Scenario& scenario, const PlanningProblem& problem, double tail_length = kRouteTail,
                 double top_speed = PlannerConfig{}.sampling.v_max);
class LaneletUnion;
/// The road boundaries of `route.reference` on `road` (the scenario's lanelets), as
/// find_route makes them: for a window of a route's reference (sim/route_window.hpp).
void bound_reference(const LaneletUnion& road, Route& route);
/// Resamples `pts` evenly by arc length to `capacity` points (its ends kept) when it has more;
/// otherwise leaves it as it is (every route the planner holds is unchanged).
void fit_to_capacity(std::vector<Point2>& pts, std::size_t capacity);

/// The middle of the first goal position (the middle of the goal lanelet on `route`, or
/// the shape centre), if any.
std::optional<Point2> goal_point(const Scenario& scenario, const PlanningProblem& problem,
                                 const std::vector<LaneletId>& route = {});

}  // namespace rtplan::commonroad
