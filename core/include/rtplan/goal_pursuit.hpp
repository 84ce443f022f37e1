#pragma once
/// Goal pursuit: the per-cycle behaviour that drives to PlannerInput::goal. From the goal
/// region and where the ego is, `plan` derives the speed it asks for (arrive in the time
/// window, slow into the speed interval, brake to stand in a stop goal), the lateral
/// offset it aims at near the goal, and the arrival target. It runs inside `plan`, so the
/// simulation, `rtplan node` and the Python module drive with the same behaviour.
#include <cstdint>

#include <optional>

#include "rtplan/goal_region.hpp"
#include "rtplan/arrival_speed.hpp"
#include "rtplan/longitudinal_target.hpp"

namespace rtplan {

/// How `plan` pursues a goal region (PlannerConfig::pursuit).
struct PursuitConfig {
  /// true: `plan` derives desired speed, lateral target and arrival target from the goal
  /// region (the input's values are what it uses away from the goal); false: the goal only
  /// adds J_goal and the input's values are used as given
  bool enabled = true;
  /// A goal whose speed interval ends below this asks the car to stop in it [m/s]: it is
  /// approached at cruise speed and braked for, to stand at the goal's middle.
  double stop_speed = 1.0;
  /// Deceleration a stop goal is braked for [m/s^2], > 0. Gentle, because the profiles
  /// follow a falling speed with a lag (braking harder, started later, rolls into the
  /// time limit).
  double stop_decel = 1.5;
  /// A car inside a stop goal whose time window ends in T brakes to stand by this
  /// fraction of T, harder than stop_decel if need be (tracking lags the plan) [-], in (0, 1].
  double stop_time_fraction = 0.5;
  /// Within max(approach_distance, approach_time x speed) of the goal's middle the speed
  /// asked for stays inside the goal's speed interval [m].
  double approach_distance = 25.0;
  double approach_time = 2.5;  ///< see approach_distance [s]
  /// Within this arc length of the goal's middle the lateral target is the middle's offset [m].
  double lateral_distance = 80.0;
  /// The lateral target near the goal is at most this fraction of projection_width [-].
  double lateral_fraction = 0.8;
  /// Lowest cruise speed a goal's speed interval sets (its middle, when it is no stop goal) [m/s].
  double min_cruise = 1.0;
  /// With a time window, the car is to be inside the middle arrival_band of the goal's
  /// length at the window's middle: the cruise speed where that holds, else the nearest
  /// speed that does (1: anywhere in the goal; 0: exactly at its middle) [-].
  double arrival_band = 0.3;
  /// Near the goal the speed asked for keeps this far inside the goal's speed interval
  /// (at most a quarter of its width) [m/s].
  double speed_margin = 0.2;
  /// The arrival time law (speed = remaining distance / time to the window's middle) stops
  /// when the middle is this close, where it would divide by almost nothing; from then on,
  /// the window still open, the car aims at the goal's start before the window ends [s].
  double timing_horizon = 0.5;
};

/// Where the ego is this cycle and what bounds the speeds `pursue` asks for.
struct PursuitContext {
  double s = 0.0;                 ///< ego arc length on the reference path [m]
  double v = 0.0;                 ///< ego speed [m/s]
  double cruise = 0.0;            ///< speed asked for away from the goal (the input's v_des) [m/s]
  double lateral_target = 0.0;    ///< offset aimed at away from the goal (the input's) [m]
  double v_cap = 0.0;             ///< highest speed to ask for (sampling.v_max) [m/s]
  double v_max = 0.0;             ///< the vehicle's top speed [m/s]
  double horizon = 0.0;           ///< planning horizon N dt [s]
  double dt = 0.1;                ///< step [s]
  double path_length = 0.0;       ///< reference path length [m]
  double projection_width = 0.0;  ///< |d| bound of the reference path [m]
  /// For a goal with a heading interval: the stretch of its slices where the reference
  /// path's heading lies inside it (a car that follows the path meets the heading only
  /// there), from `heading_s_lo` to `heading_s_hi` [m]; false: the whole goal.
  bool heading_stretch = false;
  double heading_s_lo = 0.0;  ///< [m]
  double heading_s_hi = 0.0;  ///< [m]
  /// What slows the car on the way, which the arrival law counts (rtplan/arrival_speed.hpp):
  /// the posted limits in the band at offset `road_d`, and the curves.
  ArrivalRoad road{};
  double road_d = 0.0;  ///< [m]
};

/// What `plan` drives with this cycle.
struct Pursuit {
  double desired_speed = 0.0;   ///< v_des [m/s]
  double lateral_target = 0.0;  ///< d_target [m]
  std::optional<LongitudinalTarget> target{};  ///< arrival at the goal's middle inside its window, if any
};

/// The cruise speed a goal sets: the middle of its speed interval, unless it asks to stop
/// or its interval bounds nothing below the vehicle's top speed; else `cruise` [m/s].
double goal_cruise_speed(const GoalRegion& goal, const PursuitConfig& config, double cruise, double v_max);

/// The desired speed, lateral target and arrival target that steer to `goal` from `x`.
/// A goal without slices (no position on the path) only sets the cruise speed.
Pursuit pursue(const GoalRegion& goal, const PursuitConfig& config, const PursuitContext& x);

}  // namespace rtplan
