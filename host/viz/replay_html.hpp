#pragma once
/// replay.html: a self-contained page (data and script inline, no network) with a time
/// slider and a play button showing the scene over time: lanelets, obstacles, the ego and
/// its footprint, the chosen and the candidate trajectories (by cost, or by rejection reason
/// with a toggle per reason), the obstacles' predictions, the goal, and time plots. Opened
/// with "#selftest" it steps the slider and the toggles by itself and reports in
/// <body data-selftest> what it drew.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "commonroad/scenario.hpp"

namespace rtplan::host {

/// One pose of the driven ego.
struct ReplayPose {
  double t = 0.0;      ///< [s] since the run's start
  double x = 0.0, y = 0.0;  ///< [m]
  double theta = 0.0;  ///< heading [rad]
  double v = 0.0;      ///< [m/s]
  double a = 0.0;      ///< longitudinal acceleration [m/s^2]
  double kappa = 0.0;  ///< curvature [1/m]
};

/// The limits the time plots draw as lines.
struct ReplayLimits {
  double a_min = 0.0, a_max = 0.0;  ///< longitudinal acceleration [m/s^2]
  double a_lat_max = 0.0;           ///< lateral acceleration [m/s^2]
  double kappa_max = 0.0;           ///< curvature [1/m]
};

/// A traffic light's stop line on the map and its colour at each step of the run.
struct ReplayLight {
  double x = 0.0, y = 0.0;            ///< the line's middle [m]
  std::vector<std::string> colours;   ///< "red", "redYellow", "green", "yellow", "inactive", one per step
};

/// A closed interval [lo, hi].
struct ReplayInterval {
  double lo = 0.0, hi = 0.0;
};

/// One named series over the cycles; none where the cycle has no value.
struct ReplaySeries {
  std::string name;
  std::vector<std::optional<double>> values;
};

/// The goal of the run's planning problem as the page draws it.
struct ReplayGoal {
  std::vector<std::vector<Point2>> areas;  ///< its positions as world polygons (none: anywhere)
  std::optional<ReplayInterval> speed;     ///< its speed interval [m/s]
  std::optional<ReplayInterval> time;      ///< its time window [s since the run's start]
};

/// An agent of a multi-agent run: drawn in its own colour with its plan of each cycle.
struct ReplayAgent {
  int id = 0;  ///< its obstacle id (its track in the scene)
  int k0 = 0;  ///< the run's step of its first plan
  std::vector<std::vector<Point2>> plans;  ///< its chosen trajectory per cycle
};

/// What the page shows of one run (plain data: the simulation fills it from its result).
struct ReplayRun {
  std::string title;    ///< the page's heading
  std::string outcome;  ///< how the run ended
  double dt = 0.1;      ///< step [s]
  double length = 0.0, width = 0.0;  ///< the ego's footprint [m]
  int first_step = 0;   ///< the scenario step of ego[0]
  std::vector<ReplayPose> ego;                   ///< one per step
  std::vector<std::vector<Point2>> plans;        ///< the chosen trajectory of each cycle
  std::vector<std::vector<std::vector<Point2>>> candidates;  ///< every candidate of each cycle
  std::vector<std::vector<double>> costs;        ///< their total costs (+inf rejected)
  std::vector<std::vector<std::uint8_t>> reasons;  ///< each candidate's RejectReason value (0: feasible)
  std::vector<std::string> reason_names;         ///< RejectReason names by value (the toggles' labels)
  /// The chosen candidate's weighted cost terms (w_i J_i) per cycle; none in a cycle
  /// without a chosen candidate (fallback, error).
  std::vector<ReplaySeries> cost_terms;
  ReplayGoal goal{};
  std::vector<ReplayAgent> agents;  ///< a multi-agent run's driven agents
  int prediction_steps = 0;  ///< scenario steps of the obstacles' futures drawn ahead of the slider (the plan's horizon)
  std::vector<double> v_des;                     ///< the desired speed of each cycle [m/s]
  std::vector<std::string> status;               ///< each cycle's status (Ok, Fallback, Emergency, an error)
  ReplayLimits limits{};
  std::vector<std::optional<double>> speed_limit;  ///< the posted limit at the ego each cycle, if any [m/s]
  std::vector<ReplayLight> lights;                 ///< the map's traffic lights
};

/// The replay page of one run in `scenario` (its lanelets and obstacles).
std::string replay_html(const ReplayRun& run, const commonroad::Scenario& scenario);

}  // namespace rtplan::host
