#pragma once
/// The earliest a car can reach an arc length of its route, traffic aside: at its top
/// acceleration (a_max, power-limited above v_switch) and braking (|a_min|), below its top
/// speed, and under the route's traffic rules when given: the posted limits, a stop before
/// a stop sign's line, and no front across a line while its light is red or red-yellow.
/// Every drive that obeys those rules arrives no earlier, so a goal whose time interval ends
/// before this time needs a rule broken (issue 40: the rule wins, and the run says which).
#include <limits>
#include <vector>

#include "commonroad/route_rules.hpp"
#include "commonroad/scenario.hpp"
#include "rtplan/planner_config.hpp"
#include "rtplan/traffic_rules.hpp"

namespace rtplan::sim {

/// Where and when the drive starts, and where it is to arrive.
struct ArrivalQuery {
  double s_start = 0.0;      ///< the car's centre at the start, along the path [m]
  double v_start = 0.0;      ///< its speed then [m/s]
  double s_goal = 0.0;       ///< the centre's arc length to reach [m], > s_start
  long long start_step = 0;  ///< the scenario's time step at the start
  double dt = 0.1;           ///< the scenario's time step [s]
  double half_length = 0.0;  ///< from the car's centre to its front [m]
};

/// The rules that held the car back the most.
enum class ArrivalRule { None, SpeedLimit, Light, StopSign };

/// The earliest arrival, and what made it late.
struct Arrival {
  double t = std::numeric_limits<double>::infinity();  ///< after the start [s]; infinite: never (a line closed for good)
  ArrivalRule rule = ArrivalRule::None;  ///< of the stop lines: the one that held it longest
  commonroad::LaneletId lanelet = 0;     ///< that line's lanelet (Light, StopSign)
  double s_line = 0.0;                   ///< that line's arc length [m] (Light, StopSign)
  double t_open = 0.0;                   ///< (Light) when its front may cross it at the earliest [s]
};

/// The earliest arrival at q.s_goal under `limits` and `lines` (either may be empty; lines
/// sorted by s), with the lights of `sc`. Grid of `ds` [m] along the path.
[[nodiscard]] Arrival earliest_arrival(const ArrivalQuery& q, const VehicleParams& vehicle,
                                       const std::vector<SpeedLimit>& limits,
                                       const std::vector<commonroad::RouteStopLine>& lines,
                                       const commonroad::Scenario& sc, double ds = 0.1);

}  // namespace rtplan::sim
