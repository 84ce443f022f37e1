#pragma once
/// The traffic rules along one route's reference path, in the planner's terms: the posted
/// limits as stretches of arc length, and the stop lines of the route's lanelets (their
/// lights, or a stop sign) at arc lengths, with the times each is closed from a scenario
/// step on. Prepared once per run; `cycle` gives one cycle's rtplan::TrafficRules.
///
/// Semantics as CommonRoad 2020a gives them (and ../shared/checker/rules.py reads them):
/// a lanelet's limit is the smallest max-speed sign it names (274, 274.x, R2-1) or its
/// 2018b <speedLimit>; a point is limited where every lanelet under it has a limit, by the
/// largest of theirs. A cycle's limits are stretches of arc length on bands across the path:
/// a car's centre at (s, d) is held to the lowest limit within RulesReach::lateral of it
/// across. A stop line is the lanelet's <stopLine> or, without points, its end; it is closed while a light that governs the route's turn there is red
/// or red-yellow, and for a stop sign (206, R1-1) until the car has stood before it.
#include <optional>
#include <vector>

#include "commonroad/route.hpp"
#include "commonroad/scenario.hpp"
#include "rtplan/reference_path.hpp"
#include "rtplan/traffic_rules.hpp"

namespace rtplan::commonroad {

/// The posted limit at a point of the map: where every lanelet under it has one, the largest
/// of theirs (a lanelet's: its smallest max-speed sign, or its 2018b <speedLimit>, the lower
/// of the two sources).
class MapLimits {
public:
  explicit MapLimits(const Scenario& sc);
  /// The limit at p [m/s], if one applies there.
  [[nodiscard]] std::optional<double> at(Point2 p) const;

private:
  struct Area {
    const Lanelet* lanelet = nullptr;
    std::vector<Point2> polygon;
    double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;  ///< its bounding box [m]
  };
  const Scenario* sc_;
  std::vector<Area> areas_;
};

/// How far ahead a cycle's rules reach.
struct RulesReach {
  double behind = 10.0;     ///< limits that end up to this far behind the car are kept [m]
  double ahead = 300.0;     ///< limits and lines up to this far ahead [m]
  double lookahead = 20.0;  ///< a light's closed windows up to this far from now [s]
  /// A limit holds at (s, d) where it holds anywhere across within this of d [m]: the map
  /// is looked at this far apart across the path, so a lanelet's edge between two looks
  /// binds the band on either side of it (a limit starts up to a look early, never late).
  double lateral = 0.5;
  /// How far beside the path the bands reach [m]; the outermost ones hold beyond it. The
  /// planner's lateral samples reach 3 m.
  double beside = 3.5;
};

/// One stop line along the path.
struct RouteStopLine {
  double s = 0.0;            ///< arc length on the reference path [m]
  LaneletId lanelet = 0;     ///< the lanelet whose line it is
  std::vector<int> lights;   ///< the lights that govern the route's turn there
  bool stop_sign = false;    ///< a stop sign: closed until the car has stood before it
  bool stood = false;        ///< (stop sign) the car has stood before it
};

/// Whether a light of `line` shows red or red-yellow at scenario step `step` (its stop sign
/// aside): the light's part of the line being closed.
bool lights_closed(const RouteStopLine& line, const Scenario& sc, long long step);

/// One cycle's rules, owned here, with the view the planner takes.
struct CycleRules {
  std::vector<SpeedLimit> limits;
  std::vector<StopLine> lines;
  [[nodiscard]] TrafficRules view() const { return {limits, lines}; }
};

/// The rules along a route.
class RouteRules {
public:
  RouteRules() = default;
  /// From the scenario's signs, lights and stop lines, along `path` (the planner's prepared
  /// reference on `route`), for a car whose front is half_length ahead of its centre.
  RouteRules(const Scenario& sc, const Route& route, const ReferencePath& path, RulesReach reach = {});
  /// The rules of the cycle at scenario step `step` (time step dt [s]) with the car's centre
  /// at arc length s [m], into `out`: the banded limits from RulesReach::behind to ahead
  /// (whole stretches, as many as kMaxSpeedLimits holds) and the lines ahead.
  void cycle(long long step, double dt, double s, double half_length, CycleRules& out) const;
  /// After a step: a car standing (v <= 0.1 m/s) with its front 0 to 5 m before a stop
  /// sign's line has stood there.
  void observe(double s_front, double v);
  /// The path's own limits along its whole length (the band at d = 0, across the whole width).
  [[nodiscard]] const std::vector<SpeedLimit>& limits() const { return limits_; }
  /// The limits along the whole path on their bands, sorted by s_lo.
  [[nodiscard]] const std::vector<SpeedLimit>& banded() const { return banded_; }
  [[nodiscard]] const std::vector<RouteStopLine>& lines() const { return lines_; }
  [[nodiscard]] bool empty() const { return limits_.empty() && lines_.empty(); }

private:
  void add_closed_windows(const RouteStopLine& line, long long step, double dt, CycleRules& out) const;

  /// The limit binding a centre at sample k and band column j (-bands_..bands_): the lowest
  /// within `lateral` across.
  [[nodiscard]] std::optional<double> column_limit(std::size_t k, int j) const;
  /// The path's own limits (limits_) and its stretches and bands (banded_).
  void build_limits();
  [[nodiscard]] std::size_t row() const { return static_cast<std::size_t>(2 * d_half_ + 1); }

  const Scenario* sc_ = nullptr;
  RulesReach reach_{};
  double d_step_ = 0.5;  ///< the grid's spacing across the path [m]
  int d_half_ = 0;       ///< its offsets on each side
  int bands_ = 0;        ///< the band columns on each side (out to `beside`)
  int reach_cols_ = 0;   ///< `lateral` in columns
  double length_ = 0.0;  ///< the path's [m]
  std::vector<std::optional<double>> grid_;  ///< the limit at each metre (rows) and offset (columns)
  std::vector<SpeedLimit> limits_;
  std::vector<SpeedLimit> banded_;
  std::vector<RouteStopLine> lines_;
};

}  // namespace rtplan::commonroad
