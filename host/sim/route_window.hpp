#pragma once
/// The part of a route the planner drives on when the whole route has no projection tube
/// the car fits in (a route that comes back near itself, a U-turn through a roundabout or a
/// loop, left a tube of 1 m or none, and every candidate's corners were off the road), or is
/// longer than the planner's reference holds. The window runs from a little behind the car as
/// far ahead as a tube of kWindowTube holds, and moves on before the car nears its end: the
/// route provider's part in a deployment, which sends the planner its next stretch of
/// reference.
#include <cstddef>
#include <memory>
#include <vector>

#include "commonroad/lanelet_union.hpp"
#include "commonroad/route.hpp"
#include "rtplan/planner.hpp"

namespace rtplan::sim {

/// The narrowest projection tube a window is prepared with [m]: the car's half width and the
/// sampled lateral offsets fit it (the ladder narrows it in 1 m steps from 5 m).
inline constexpr double kWindowTube = 3.0;
/// How far behind the car a window starts [m]: its rear and the last plan's start lie on it.
inline constexpr double kWindowBack = 10.0;
/// The least a window reaches ahead of the car [m]; a shorter one is no window.
inline constexpr double kWindowMinAhead = 20.0;
/// How much farther than the current one a new window must reach to replace it [m].
inline constexpr double kWindowStep = 10.0;
/// The share of the time left in a goal's interval that the cruise speed to a goal beyond the
/// window plans to cover the route in (a reserve for curves and traffic) [-].
inline constexpr double kDeadlineShare = 0.9;

/// A window onto a route's reference; see the header comment.
class RouteWindow {
public:
  /// For `route` (its whole reference) on the scenario's lanelets.
  RouteWindow(const commonroad::Scenario& sc, commonroad::Route route);
  /// Initialises `planner` on the window from kWindowBack behind p (the car) as far ahead as
  /// it fits a kWindowTube tube, `cfg` from `base`; `route` gets its reference and bounds.
  /// Only a window that reaches at least `min_last` points into the route counts (the next one
  /// must reach beyond the current one). False: none; planner, cfg and route are then as the
  /// current window left them (prepared on it once more), or in any state before the first.
  bool place(Point2 p, const PlannerConfig& base, Planner& planner, PlannerConfig& cfg, commonroad::Route& route,
             std::size_t min_last = 0);
  /// Whether the window reaches the route's end.
  [[nodiscard]] bool at_end() const { return last_ + 1 >= full_.reference.size(); }
  /// The index of the route's point a window must reach at least to replace this one
  /// (kWindowStep beyond its end).
  [[nodiscard]] std::size_t next_min_last() const;
  /// Arc length along the whole route where the window starts [m] (its path's s = 0).
  [[nodiscard]] double start_arc() const { return arc_[first_]; }
  /// Arc length along the whole route where the window ends [m].
  [[nodiscard]] double end_arc() const { return arc_[last_]; }
  /// Arc length along the whole route of p's foot on the route's first pass near it at or
  /// beyond arc length `from` [m] (a goal beyond the window).
  [[nodiscard]] double arc_beyond(Point2 p, double from) const;

private:
  bool fits(std::size_t first, std::size_t last, const PlannerConfig& base, Planner& planner, PlannerConfig& cfg,
            commonroad::Route& route) const;
  std::size_t nearest(Point2 p) const;

  commonroad::Route full_;
  std::unique_ptr<commonroad::LaneletUnion> road_;
  std::vector<double> arc_;  ///< arc length of each point of the full reference [m]
  std::size_t first_ = 0, last_ = 0;
  bool placed_ = false;
};

}  // namespace rtplan::sim
