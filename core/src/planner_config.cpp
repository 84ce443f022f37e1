#include "rtplan/planner_config.hpp"

#include <cmath>

#include "rtplan/capacity.hpp"

namespace rtplan {
namespace {

/// Records the first failure and keeps it; later checks do not overwrite it.
struct Checker {
  ErrorDetail& detail;
  PlanStatus status = PlanStatus::Ok;

  void require(bool ok, const char* what, PlanStatus fail = PlanStatus::InvalidConfig) {
    if (ok || status != PlanStatus::Ok) return;
    status = fail;
    detail = {what, -1};
  }
  void positive(double v, const char* what) { require(std::isfinite(v) && v > 0.0, what); }
  void non_negative(double v, const char* what) { require(std::isfinite(v) && v >= 0.0, what); }
  void finite(double v, const char* what) { require(std::isfinite(v), what); }
  /// lo < v <= hi: a physical range (no loop may run for as long as a value allows).
  void within(double v, double lo, double hi, const char* what) { require(std::isfinite(v) && v > lo && v <= hi, what); }
};

/// The largest cost weight: every weighted term stays many orders below overflow.
constexpr double kMaxWeight = 1e6;

void check_vehicle(Checker& c, const VehicleParams& v) {
  // Physical ranges: a road vehicle, not a kilometre-long one (vehicle.length 1e9 had made
  // one cycle run for ever).
  c.within(v.length, 0.0, 30.0, "vehicle.length must be in (0, 30] m");
  c.within(v.width, 0.0, 5.0, "vehicle.width must be in (0, 5] m");
  c.within(v.wheelbase, 0.0, 20.0, "vehicle.wheelbase must be in (0, 20] m");
  c.require(std::isfinite(v.max_steering_angle) && v.max_steering_angle > 0.0 &&
                v.max_steering_angle < 1.5,
            "vehicle.max_steering_angle must be in (0, 1.5) rad");
  c.within(v.a_max, 0.0, 30.0, "vehicle.a_max must be in (0, 30] m/s^2");
  c.require(std::isfinite(v.a_min) && v.a_min < 0.0 && v.a_min >= -30.0, "vehicle.a_min must be in [-30, 0) m/s^2");
  c.within(v.v_switch, 0.0, 100.0, "vehicle.v_switch must be in (0, 100] m/s");
  c.within(v.v_max, 0.0, 100.0, "vehicle.v_max must be in (0, 100] m/s");
  c.within(v.kappa_dot_max, 0.0, 1000.0, "vehicle.kappa_dot_max must be in (0, 1000] 1/(m s)");
  c.within(v.a_lat_max, 0.0, 30.0, "vehicle.a_lat_max must be in (0, 30] m/s^2");
  c.within(v.friction_max, 0.0, 30.0, "vehicle.friction_max must be in (0, 30] m/s^2");
}

void check_sampling(Checker& c, const SamplingConfig& s, const VehicleParams& v) {
  c.positive(s.t_min, "sampling.t_min must be finite and > 0");
  c.require(std::isfinite(s.t_max) && s.t_max >= s.t_min && s.t_max <= 60.0, "sampling.t_max must be in [t_min, 60] s");
  c.require(std::isfinite(s.low_speed) && s.low_speed >= 0.0 && s.low_speed <= 100.0,
            "sampling.low_speed must be in [0, 100] m/s");
  c.require(std::isfinite(s.refine_width) && s.refine_width >= 0.0 && s.refine_width <= 100.0,
            "sampling.refine_width must be in [0, 100] m");
  c.require(std::isfinite(s.refine_speed) && s.refine_speed >= 0.0 && s.refine_speed <= 100.0,
            "sampling.refine_speed must be in [0, 100] m/s");
  c.finite(s.d_min, "sampling.d_min must be finite");
  c.require(std::isfinite(s.d_max) && s.d_max >= s.d_min, "sampling.d_max must be >= d_min");
  c.non_negative(s.v_min, "sampling.v_min must be finite and >= 0");
  c.require(std::isfinite(s.v_max) && s.v_max >= s.v_min && s.v_max <= v.v_max,
            "sampling.v_max must be >= v_min and <= vehicle.v_max");
  c.require(s.t_count >= 1, "sampling.t_count must be >= 1");
  c.require(s.d_count >= 1, "sampling.d_count must be >= 1");
  c.require(s.v_count >= 1, "sampling.v_count must be >= 1");
  c.require(s.t_count <= kMaxTimeSamples, "sampling.t_count exceeds kMaxTimeSamples",
            PlanStatus::Capacity);
  c.require(s.d_count <= kMaxLateralSamples, "sampling.d_count exceeds kMaxLateralSamples",
            PlanStatus::Capacity);
  c.require(s.v_count <= kMaxVelocitySamples, "sampling.v_count exceeds kMaxVelocitySamples",
            PlanStatus::Capacity);
  c.require(std::size_t{s.t_count} * s.v_count <= kMaxLonProfiles,
            "sampling.t_count * v_count exceeds kMaxLonProfiles", PlanStatus::Capacity);
  c.require(std::size_t{s.t_count} * s.d_count <= kMaxLatProfiles,
            "sampling.t_count * d_count exceeds kMaxLatProfiles", PlanStatus::Capacity);
  c.require(std::size_t{s.t_count} * s.d_count * s.v_count <= kMaxCandidates,
            "sampling.t_count * d_count * v_count exceeds kMaxCandidates", PlanStatus::Capacity);
}

void check_cost(Checker& c, const CostConfig& w) {
  c.require(std::isfinite(w.w_ref) && w.w_ref >= 0.0 && w.w_ref <= kMaxWeight, "cost.w_ref must be in [0, 1e6]");
  c.require(std::isfinite(w.w_vel) && w.w_vel >= 0.0 && w.w_vel <= kMaxWeight, "cost.w_vel must be in [0, 1e6]");
  c.require(std::isfinite(w.w_lat_acc) && w.w_lat_acc >= 0.0 && w.w_lat_acc <= kMaxWeight, "cost.w_lat_acc must be in [0, 1e6]");
  c.require(std::isfinite(w.w_lon_acc) && w.w_lon_acc >= 0.0 && w.w_lon_acc <= kMaxWeight, "cost.w_lon_acc must be in [0, 1e6]");
  c.require(std::isfinite(w.w_lon_jerk) && w.w_lon_jerk >= 0.0 && w.w_lon_jerk <= kMaxWeight, "cost.w_lon_jerk must be in [0, 1e6]");
  c.require(std::isfinite(w.w_lat_jerk) && w.w_lat_jerk >= 0.0 && w.w_lat_jerk <= kMaxWeight, "cost.w_lat_jerk must be in [0, 1e6]");
  c.require(w.velocity_exponent >= 1 && w.velocity_exponent <= 8,
            "cost.velocity_exponent must be an integer in [1, 8]");
  c.require(std::isfinite(w.desired_speed) && w.desired_speed >= 0.0 && w.desired_speed <= 100.0, "cost.desired_speed must be in [0, 100] m/s");
  c.require(std::isfinite(w.w_prox) && w.w_prox >= 0.0 && w.w_prox <= kMaxWeight, "cost.w_prox must be in [0, 1e6]");
  c.require(std::isfinite(w.w_target) && w.w_target >= 0.0 && w.w_target <= kMaxWeight, "cost.w_target must be in [0, 1e6]");
  c.require(std::isfinite(w.w_goal) && w.w_goal >= 0.0 && w.w_goal <= kMaxWeight, "cost.w_goal must be in [0, 1e6]");
  c.require(std::isfinite(w.w_goal_miss) && w.w_goal_miss >= 0.0 && w.w_goal_miss <= kMaxWeight, "cost.w_goal_miss must be in [0, 1e6]");
  c.require(std::isfinite(w.w_goal_hold) && w.w_goal_hold >= 0.0 && w.w_goal_hold <= kMaxWeight, "cost.w_goal_hold must be in [0, 1e6]");
  c.require(std::isfinite(w.w_goal_stay) && w.w_goal_stay >= 0.0 && w.w_goal_stay <= kMaxWeight, "cost.w_goal_stay must be in [0, 1e6]");
  c.require(std::isfinite(w.goal_speed_time) && w.goal_speed_time >= 0.0 && w.goal_speed_time <= 60.0,
            "cost.goal_speed_time must be in [0, 60] s");
  c.require(std::isfinite(w.goal_heading_margin) && w.goal_heading_margin >= 0.0 && w.goal_heading_margin <= 0.5,
            "cost.goal_heading_margin must be in [0, 0.5] rad");
  c.require(std::isfinite(w.prox_distance) && w.prox_distance >= 0.0 && w.prox_distance <= 50.0,
            "cost.prox_distance must be in [0, 50] m");
}

void check_reference(Checker& c, const ReferenceConfig& r) {
  c.require(std::isfinite(r.ds) && r.ds >= 0.05 && r.ds <= 5.0, "reference.ds must be in [0.05, 5] m");
  c.require(std::isfinite(r.min_point_distance) && r.min_point_distance > 0.0 &&
                r.min_point_distance < r.ds,
            "reference.min_point_distance must be in (0, ds)");
  c.require(std::isfinite(r.smoothing_length) && r.smoothing_length >= 0.0 && r.smoothing_length <= 1000.0,
            "reference.smoothing_length must be in [0, 1000] m");
  c.positive(r.kappa_max, "reference.kappa_max must be finite and > 0");
  c.positive(r.projection_width, "reference.projection_width must be finite and > 0");
  // The tube of half-width w around the path is a unique projection only if w < 1/kappa.
  c.require(r.kappa_max * r.projection_width < 1.0,
            "reference.kappa_max * projection_width must be < 1");
  // The arc kernels of the reference path use series valid for kappa * ds <= 0.2.
  c.require(r.kappa_max * r.ds <= 0.2, "reference.kappa_max * ds must be <= 0.2");
  c.require(std::isfinite(r.fit_margin) && r.fit_margin >= 0.0 && r.fit_margin <= 2.0,
            "reference.fit_margin must be in [0, 2] m");
  c.require(std::isfinite(r.fit_max_shift) && r.fit_max_shift >= 0.0 && r.fit_max_shift <= 5.0,
            "reference.fit_max_shift must be in [0, 5] m");
  c.require(std::isfinite(r.fit_slope) && r.fit_slope > 0.0 && r.fit_slope <= 1.0,
            "reference.fit_slope must be in (0, 1] m/m");
}

void check_pursuit(Checker& c, const PursuitConfig& p) {
  c.require(std::isfinite(p.stop_speed) && p.stop_speed >= 0.0 && p.stop_speed <= 10.0,
            "pursuit.stop_speed must be in [0, 10] m/s");
  c.require(std::isfinite(p.stop_decel) && p.stop_decel > 0.0 && p.stop_decel <= 20.0,
            "pursuit.stop_decel must be in (0, 20] m/s^2");
  c.require(std::isfinite(p.stop_time_fraction) && p.stop_time_fraction > 0.0 && p.stop_time_fraction <= 1.0,
            "pursuit.stop_time_fraction must be in (0, 1]");
  c.require(std::isfinite(p.approach_distance) && p.approach_distance >= 0.0 && p.approach_distance <= 1000.0,
            "pursuit.approach_distance must be in [0, 1000] m");
  c.require(std::isfinite(p.approach_time) && p.approach_time >= 0.0 && p.approach_time <= 60.0,
            "pursuit.approach_time must be in [0, 60] s");
  c.require(std::isfinite(p.lateral_distance) && p.lateral_distance >= 0.0 && p.lateral_distance <= 1000.0,
            "pursuit.lateral_distance must be in [0, 1000] m");
  c.require(std::isfinite(p.lateral_fraction) && p.lateral_fraction >= 0.0 && p.lateral_fraction <= 1.0,
            "pursuit.lateral_fraction must be in [0, 1]");
  c.require(std::isfinite(p.min_cruise) && p.min_cruise >= 0.0 && p.min_cruise <= 50.0,
            "pursuit.min_cruise must be in [0, 50] m/s");
  c.require(std::isfinite(p.arrival_band) && p.arrival_band >= 0.0 && p.arrival_band <= 1.0,
            "pursuit.arrival_band must be in [0, 1]");
  c.require(std::isfinite(p.speed_margin) && p.speed_margin >= 0.0 && p.speed_margin <= 5.0,
            "pursuit.speed_margin must be in [0, 5] m/s");
  c.require(std::isfinite(p.timing_horizon) && p.timing_horizon > 0.0 && p.timing_horizon <= 60.0,
            "pursuit.timing_horizon must be in (0, 60] s");
}

void check_rules(Checker& c, const RulesConfig& r) {
  c.require(std::isfinite(r.speed_margin) && r.speed_margin >= 0.0 && r.speed_margin <= 5.0,
            "rules.speed_margin must be in [0, 5] m/s");
  c.require(std::isfinite(r.limit_decel) && r.limit_decel > 0.0 && r.limit_decel <= 20.0,
            "rules.limit_decel must be in (0, 20] m/s^2");
  c.require(std::isfinite(r.stop_gap) && r.stop_gap >= 0.0 && r.stop_gap <= 5.0, "rules.stop_gap must be in [0, 5] m");
  c.require(std::isfinite(r.stop_decel_max) && r.stop_decel_max > 0.0 && r.stop_decel_max <= 20.0,
            "rules.stop_decel_max must be in (0, 20] m/s^2");
}

}  // namespace

PlanStatus validate(const PlannerConfig& config, ErrorDetail& detail) {
  Checker c{detail};
  check_vehicle(c, config.vehicle);
  check_sampling(c, config.sampling, config.vehicle);
  c.require(config.horizon.steps >= 1, "horizon.steps must be >= 1");
  c.require(config.horizon.steps <= kMaxSteps, "horizon.steps exceeds kMaxSteps",
            PlanStatus::Capacity);
  c.require(std::isfinite(config.horizon.dt) && config.horizon.dt >= 1e-3 && config.horizon.dt <= 1.0,
            "horizon.dt must be in [0.001, 1] s");
  // A manoeuvre shorter than one step is not sampled by the time grid (and tau -> 0 makes
  // the polynomial coefficients overflow).
  c.require(config.sampling.t_min >= config.horizon.dt, "sampling.t_min must be >= horizon.dt");
  check_cost(c, config.cost);
  check_reference(c, config.reference);
  check_pursuit(c, config.pursuit);
  check_rules(c, config.rules);
  c.require(std::isfinite(config.fallback.comfort_decel) && config.fallback.comfort_decel > 0.0 &&
                config.fallback.comfort_decel <= -config.vehicle.a_min,
            "fallback.comfort_decel must be in (0, -vehicle.a_min]");
  c.require(config.fallback.levels >= 1 && config.fallback.levels <= 16,
            "fallback.levels must be in [1, 16]");
  c.require(std::isfinite(config.fallback.settle_time) && config.fallback.settle_time >= 0.1 &&
                config.fallback.settle_time <= 30.0,
            "fallback.settle_time must be in [0.1, 30] s");
  c.require(config.budget.evaluations >= 1 && config.budget.evaluations <= 4 * kMaxCandidates,
            "budget.evaluations must be in [1, 4 kMaxCandidates]");
  c.require(config.budget.checks >= 1 && config.budget.checks <= 4 * kMaxCandidates,
            "budget.checks must be in [1, 4 kMaxCandidates]");
  c.require(std::isfinite(config.collision.road_tolerance) && config.collision.road_tolerance >= 0.0 &&
                config.collision.road_tolerance <= 2.0,
            "collision.road_tolerance must be in [0, 2] m");
  return c.status;
}

}  // namespace rtplan
