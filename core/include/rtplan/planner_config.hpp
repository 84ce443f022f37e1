#pragma once
/// Configuration aggregate of the planner: every field has a default and a unit.
/// Defaults: CommonRoad vehicle 2 (BMW 320i), 30 steps x 0.1 s, 6 x 7 x 8 = 336 candidates
/// (462 with an arrival target); see docs/architecture.md for what the grid buys.
#include <cstdint>

#include "rtplan/goal_pursuit.hpp"
#include "rtplan/plan_status.hpp"
#include "rtplan/rules_config.hpp"

namespace rtplan {

/// Vehicle geometry and limits (CommonRoad vehicle model 2, BMW 320i).
struct VehicleParams {
  double length = 4.508;            ///< body length [m]
  double width = 1.610;             ///< body width [m]
  double wheelbase = 2.578913;      ///< l_f + l_r [m]
  double max_steering_angle = 1.066;  ///< delta_max [rad]
  double a_max = 11.5;              ///< maximum longitudinal acceleration [m/s^2]
  double a_min = -11.5;             ///< minimum (braking) acceleration [m/s^2], negative
  double v_switch = 7.319;          ///< speed above which a_max * v_switch / v applies [m/s]
  double v_max = 50.8;              ///< maximum speed [m/s]
  double kappa_dot_max = 0.4;       ///< maximum curvature rate [1/(m s)]
  double a_lat_max = 11.5;          ///< maximum lateral acceleration |kappa| v^2 [m/s^2]
  /// The friction circle's radius: the tyres carry sqrt(a^2 + (kappa v^2)^2) <= this, the
  /// longitudinal and the lateral acceleration together (CommonRoad's a_max) [m/s^2].
  double friction_max = 11.5;
};

/// Sampling ranges of the end states; every combination is one candidate.
struct SamplingConfig {
  double t_min = 0.8;               ///< shortest end time tau [s]
  double t_max = 5.0;               ///< longest end time tau [s]
  std::uint32_t t_count = 6;        ///< number of end-time samples [-]
  double d_min = -3.0;              ///< smallest lateral end offset (right of the path) [m]
  double d_max = 3.0;               ///< largest lateral end offset [m]
  std::uint32_t d_count = 7;        ///< number of lateral samples [-]
  double v_min = 0.0;               ///< lowest end velocity [m/s]
  double v_max = 20.0;              ///< highest end velocity [m/s]
  std::uint32_t v_count = 8;        ///< number of velocity samples [-]
  /// Below this start speed the lateral profiles are quintics in arc length, d(s), ending
  /// where each longitudinal profile is at the horizon's end (Werling's low-speed mode: the
  /// heading stays defined at a standstill); 0: never [m/s].
  double low_speed = 2.0;
  /// When no candidate of the grid is collision-free and on the road, a second pass
  /// samples d_count lateral offsets in d_now +- refine_width (within [d_min, d_max] and
  /// d_now): a gap narrower than the grid's spacing (a parked car on one side, a moving one
  /// on the other) has free candidates the coarse grid steps over; 0: no second pass [m].
  double refine_width = 1.0;
  /// When the lateral pass finds nothing free either, a third samples v_count end speeds in
  /// v_now +- refine_speed (within [0, vehicle.v_max]) with the grid's end times and
  /// offsets: the speed that stays ahead of a follower (or behind a leader) may lie between
  /// two of the grid's coarse end speeds; 0: no third pass [m/s].
  double refine_speed = 4.0;
};

/// Output horizon: N steps of dt; the trajectory has N + 1 states.
struct HorizonConfig {
  std::uint32_t steps = 30;  ///< N [-]
  double dt = 0.1;           ///< time increment [s]
};

/// Cost weights (omega_i) and parameters of the cost terms.
struct CostConfig {
  double w_ref = 1.0;         ///< weight of J_ref = sum d_i^2 [1/m^2]
  double w_vel = 1.0;         ///< weight of J_vel = sum |v_i - v_des|^p
  double w_lat_acc = 0.2;     ///< weight of J_lat = int a_lat^2 dt
  double w_lon_acc = 0.2;     ///< weight of J_lon = int a_lon^2 dt
  double w_lon_jerk = 0.05;   ///< weight of int s_dddot^2 dt
  double w_lat_jerk = 0.05;   ///< weight of int d_dddot^2 dt
  std::uint32_t velocity_exponent = 2;  ///< integer p of J_vel in [1, 8] [-]
  double w_prox = 1.0;        ///< weight of J_prox = sum over steps and obstacles of max(0, prox_distance - clearance)^2 [1/m^2]
  double prox_distance = 2.0;  ///< clearance below which J_prox grows [m]
  double w_target = 10.0;     ///< weight of J_target, the squared miss of PlannerInput::target [1/m^2]
  double desired_speed = 13.89;    ///< v_des used when the input gives none [m/s]
  double w_goal = 1000.0;     ///< weight of J_goal, the squared miss of PlannerInput::goal at its best step [1/m^2]
  /// Added to a candidate that misses the goal at every step of its window while another
  /// may meet it (J_goal > 0): meeting the goal outweighs a little more speed or comfort,
  /// which a squared miss of a few decimetres does not [-].
  double w_goal_miss = 1000.0;
  /// Weight of J_hold [1/m^2]: before the goal's window comes within the horizon, a plan
  /// that ends in the goal's stretch beside it (passing a queue in the goal lane) pays for
  /// the offset, so a car in a long goal lane waits in it for the window rather than
  /// leave it for a gap it cannot come back from in time. A tenth of w_goal: a lean, not
  /// a wall (its full weight kept cars behind what they had to pass).
  double w_goal_hold = 100.0;
  /// Weight of J_stay [-]: a plan that leaves sideways the goal the car is already in
  /// (rtplan/goal_cost.hpp goal_left). A wall, above any speed cost a queue in the goal
  /// lane makes (J_vel of 31 points at 20 m/s below v_des is 12,400): only a collision
  /// or the road makes the car leave.
  double w_goal_stay = 100000.0;
  double goal_speed_time = 1.0;  ///< J_goal counts a speed outside the goal's interval over this time as distance [s]
  /// J_goal counts the goal's heading interval shrunk by this at each end (at most a
  /// quarter of its width): a plan that ends at the very edge is missed by a hair [rad]
  double goal_heading_margin = 0.05;
};

/// Reference path preparation (done once in `init`).
struct ReferenceConfig {
  double ds = 0.5;                  ///< uniform resampling step [m]
  double min_point_distance = 0.01;  ///< raw points closer than this are dropped [m]
  double smoothing_length = 2.0;    ///< width of the position smoothing window [m]
  bool keep_curves = true;          ///< true: a filter that keeps lines and circles in place; false: plain averaging, which also cuts tight corners
  double kappa_max = 0.15;          ///< bound on |kappa_r| after smoothing [1/m]
  double projection_width = 5.0;    ///< half-width of the projection domain |d| [m]
  /// true: where the footprint centred on the smoothed path would leave the road (a smoothed
  /// corner cut short, a narrowing), `init` shifts the path sideways until it fits
  bool fit_road = true;
  double fit_margin = 0.2;      ///< clearance the fitted path leaves between footprint and road limits [m]
  double fit_max_shift = 1.5;   ///< largest sideways shift of the path [m] (at most half the projection width)
  double fit_slope = 0.05;      ///< how fast the shift grows and fades along the path (gentler adds less curvature) [m/m]
};

/// Braking fallback when no candidate is feasible.
struct FallbackConfig {
  double comfort_decel = 3.0;  ///< first deceleration tried [m/s^2], positive
  std::uint32_t levels = 4;    ///< decelerations tried from comfort_decel to -a_min [-]
  double settle_time = 3.0;    ///< time in which the lateral motion settles at the current offset [s]
};

/// Collision and road checks.
struct CollisionConfig {
  bool check_all = false;  ///< true: check every feasible candidate (diagnostics); false: lazily in cost order
  /// With lazy checks: candidates are evaluated in the order of a lower bound of their cost,
  /// and those whose bound exceeds the selected candidate's cost are not evaluated at all
  /// (reason Pruned; the same selection). false: every candidate's kinematics and cost.
  bool prune = true;
  /// How far the footprint may reach beyond a road limit [m]. 0: the road model samples the
  /// boundaries along the path normals, so planning exactly to the limit leaves its
  /// approximation error (a few centimetres in tight turns) inside a judge's tolerance.
  double road_tolerance = 0.0;
};

/// A deterministic bound on a cycle's work (docs/wcet.md), counted in work, not time, so that
/// the same inputs give the same plan on every target: once either count is spent, the
/// cycle plans with what it has (the cheapest free candidate among those evaluated and
/// checked, status BudgetExhausted, else the fallback). The fallback's own checks (two per
/// fallback level) are not counted: it is always computed.
struct BudgetConfig {
  bool enabled = false;              ///< false: every candidate the selection needs
  std::uint32_t evaluations = 1024;  ///< candidates evaluated (kinematics, rules, cost) per cycle, all passes [-]
  std::uint32_t checks = 256;        ///< candidates collision- and road-checked per cycle, all passes [-]
};

/// Everything `Planner::init` needs besides the reference path.
struct PlannerConfig {
  VehicleParams vehicle{};
  SamplingConfig sampling{};
  HorizonConfig horizon{};
  CostConfig cost{};
  ReferenceConfig reference{};
  FallbackConfig fallback{};
  CollisionConfig collision{};
  PursuitConfig pursuit{};
  RulesConfig rules{};
  BudgetConfig budget{};
};

/// Checks every field (finite, in range, within capacity); the first problem is
/// described in `detail`. Returns Ok, InvalidConfig or Capacity.
PlanStatus validate(const PlannerConfig& config, ErrorDetail& detail);

}  // namespace rtplan
