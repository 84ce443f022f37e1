// The planner's last resorts: the braking fallback (also alone, `brake`) and, when even
// braking collides, the candidate that collides latest.
#include <optional>

#include "rtplan/fallback.hpp"
#include "rtplan/planner.hpp"

#include "rtplan/traffic_rules.hpp"
#include "rtplan/trajectory_verifier.hpp"
#include "rtplan/steered_stop.hpp"

namespace rtplan {

CollisionResult Planner::check_fallback(PlannerOutput& out) {
  if (obstacles_.count == 0 && !road_.enabled()) return {};
  // The fallback's profile slot changes with every level: its path points are not kept.
  reference_positions(path_, lon_, kMaxLonProfiles, refs_);
  stretches_.reset(lat_.d_abs_max, lon_.points);
  refs_lon_.reset();
  candidate_geometry(refs_, lon_, kMaxLonProfiles, fallback_lat_, geometry_);
  return check_geometry(out);
}

void Planner::make_steered_stop(double decel, Trajectory& trajectory, double* d_abs) {
  // Back to the offset it starts at, as the braking profiles settle.
  const SteeredStopSpec spec{decel,  start_.d, config_.fallback.settle_time, config_.vehicle.wheelbase,
                             config_.horizon.dt, lon_.points, start_.s};
  build_steered_stop(ego_, path_, limits_, spec, trajectory, geometry_, d_abs);
}

CollisionResult Planner::check_steered_stop(double decel, PlannerOutput& out) {
  double d_abs[kMaxPoints];
  make_steered_stop(decel, out.trajectory, d_abs);
  if (obstacles_.count == 0 && !road_.enabled()) return {};
  stretches_.reset(d_abs, lon_.points);
  refs_lon_.reset();
  return check_geometry(out);
}

namespace {

/// Speeds closer than this are the same impact speed [m/s]: at a meeting in step 0 every
/// plan has the start speed but for rounding, which must not choose the plan (a map 5 km
/// away had chosen the steered stop instead of the gentlest braking, and the drive differed).
constexpr double kSameImpactSpeed = 1e-6;

/// When a drivable plan meets an obstacle: its step (none: past the horizon) and its speed
/// then, the emergency's order: the later the better, at the same step the slower.
struct Impact {
  std::int32_t step = -1;  ///< -1: no plan yet
  double speed = 0.0;      ///< [m/s]

  [[nodiscard]] bool better_than(const Impact& o) const {
    return step > o.step || (step == o.step && speed < o.speed - kSameImpactSpeed);
  }
};

/// The impact of a plan with collision result r and speed speeds[i] at step i [m/s].
template <class Speeds>
Impact impact_of(const CollisionResult& r, const Speeds& speed_at) {
  if (r.reason == RejectReason::None) return {static_cast<std::int32_t>(kMaxPoints), 0.0};
  return {r.step, speed_at(r.step)};
}

}  // namespace

double Planner::fallback_level_decel(std::size_t l) const {
  return fallback_decel(config_.fallback.comfort_decel, -config_.vehicle.a_min, l, config_.fallback.levels);
}

void Planner::make_braking_profile(std::size_t l) {
  const std::size_t p = kMaxLonProfiles;
  build_braking_profile(start_, fallback_level_decel(l), path_, config_.horizon.dt, p, lon_);
  build_settling_lateral(start_, lon_, p, config_.fallback.settle_time, lat_.d_target, fallback_lat_);
  compute_kinematics(lon_, p, fallback_lat_, kin_);
}

bool Planner::steps_within_friction(const Trajectory& t) const {
  // Its points are within the friction circle; the steps between them must be too, as the
  // supervisor's check and the simulation's judge measure them (speed change and heading
  // change over each step): an emergency that brakes while turning needed 12.3 m/s^2
  // between two points that each needed less than 11.5.
  const double cap = limits_.friction_max * (1.0 + VerifyTolerances{}.friction);
  for (std::size_t i = 1; i < t.size(); ++i)
    if (step_acceleration(t[i - 1], t[i]) > cap) return false;
  return true;
}

bool Planner::braking_keeps_rules() const {
  const std::size_t p = kMaxLonProfiles;
  if (check_speed_limits(lon_.s[p], fallback_lat_.d, kin_.v, lon_.time, lon_.points, rules_, config_.rules.limit_decel)
          .reason != RejectReason::None)
    return false;
  return rules_.stop_lines.empty() ||
         check_stop_lines(lon_.s[p], lon_.s_dot[p], lon_.time, lon_.points, footprint_.half_length, rules_,
                          config_.rules.stop_decel_max, lines_passed_)
                 .reason == RejectReason::None;
}

std::size_t Planner::choose_fallback(PlannerOutput& out) {
  // Only drivable plans count. First the braking profiles (gentlest first) that pass the
  // kinematic checks, friction circle included; then the steered stops, drivable by
  // construction. The first collision-free one is the Fallback; if none is free
  // (Emergency), the drivable one whose collision comes latest, at the same step the one
  // that is slowest then. Index l < levels: braking profile l; else steered stop l - levels.
  // A free braking profile that breaks a rule (a lower limit ahead it does not meet where
  // it starts, a closed line it passes) gives way to a harder one that keeps them, and is
  // taken if none up to rules.stop_decel_max does.
  const std::size_t levels = config_.fallback.levels;
  std::size_t chosen = 2 * levels - 1;
  Impact chosen_impact{};
  CollisionResult chosen_hit{};
  std::optional<std::size_t> lawless;
  out.status = PlanStatus::Emergency;
  for (std::size_t l = 0; l < 2 * levels && out.status == PlanStatus::Emergency; ++l) {
    // A harder level is tried for the rules' sake only up to rules.stop_decel_max, the
    // hardest braking a closed line is held with too.
    if (lawless && (l >= levels || fallback_level_decel(l) > config_.rules.stop_decel_max)) {
      chosen = *lawless;
      out.status = PlanStatus::Fallback;
      break;
    }
    CollisionResult hit{};
    if (l < levels) {
      make_braking_profile(l);
      if (check_feasibility(kin_, lon_.ref_dtheta[kMaxLonProfiles], lon_.points, limits_).reason != RejectReason::None)
        continue;
      write_trajectory(path_, lon_, kMaxLonProfiles, fallback_lat_, config_.horizon.dt, out.trajectory);
      if (!steps_within_friction(out.trajectory)) continue;
      hit = check_fallback(out);
      if (hit.reason == RejectReason::None && !braking_keeps_rules()) {
        if (!lawless) lawless = l;
        continue;
      }
    } else {
      hit = check_steered_stop(fallback_level_decel(l - levels), out);
      if (!steps_within_friction(out.trajectory)) continue;
    }
    const Impact impact = impact_of(hit, [&](std::size_t i) { return l < levels ? kin_.v[i] : out.trajectory[i].v; });
    if (!impact.better_than(chosen_impact)) continue;
    chosen = l;
    chosen_hit = hit;
    chosen_impact = impact;
    if (hit.reason == RejectReason::None) out.status = PlanStatus::Fallback;
  }
  if (out.status == PlanStatus::Emergency) {
    out.collision_obstacle = chosen_hit.obstacle;
    out.collision_step = chosen_hit.reason == RejectReason::None ? -1 : chosen_hit.step;
  }
  return chosen;
}

PlanStatus Planner::write_fallback(double v_des, PlannerOutput& out) {
  const std::size_t levels = config_.fallback.levels;
  const std::size_t chosen = choose_fallback(out);
  out.fallback_steered = chosen >= levels;
  out.fallback_decel = fallback_level_decel(out.fallback_steered ? chosen - levels : chosen);
  if (out.fallback_steered) {
    // Not a sampled candidate: it has no cost of the candidates' kind.
    double d_abs[kMaxPoints];
    make_steered_stop(out.fallback_decel, out.trajectory, d_abs);
    out.cost = {};
    return out.status;
  }
  const std::size_t p = kMaxLonProfiles;
  make_braking_profile(chosen);
  const CostContext ctx{v_des, config_.horizon.dt, &obstacles_, footprint_.half_length, footprint_.half_width, &goal_};
  out.cost = candidate_cost(lon_, p, fallback_lat_, kin_, ctx, config_.cost);
  write_trajectory(path_, lon_, p, fallback_lat_, config_.horizon.dt, out.trajectory);
  return out.status;
}

void Planner::take_latest_collision(PlannerOutput& out) {
  // Every kinematically feasible candidate was collision-checked (none was free). One that
  // meets an obstacle later than braking does leaves the scene more time to change and the
  // next cycles room to find a way out: braking in front of a car from behind, or in a
  // crossing car's path, is the worse choice. Off-road candidates do not count; ties keep
  // braking, then the lowest index.
  std::int32_t best = -1;
  std::int32_t best_step = out.collision_step;
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    const Candidate& c = candidates_[i];
    if (c.reason == RejectReason::Collision && static_cast<std::int32_t>(c.fail_step) > best_step) {
      best = static_cast<std::int32_t>(i);
      best_step = c.fail_step;
    }
  }
  if (best < 0) return;
  const Candidate& c = candidates_[static_cast<std::size_t>(best)];
  write_candidate(c, arc_lat_, out.trajectory);
  out.selected = best;
  out.cost = c.cost;
  out.fallback_decel = 0.0;
  out.collision_obstacle = c.obstacle;
  out.collision_step = best_step;
}

PlanStatus Planner::brake(const PlannerInput& input, PlannerOutput& out) {
  if (begin_cycle(input, out) != PlanStatus::Ok) return out.status;
  take_rules(input.rules, out);
  out.pursuit = steer(input);
  const double v_des = out.pursuit.desired_speed;
  lon_.set_time_grid(config_.horizon.steps + 1, config_.horizon.dt);
  obstacles_.prepare(input.obstacles, config_.horizon.steps + 1, config_.horizon.dt, path_, {input.ego.x, input.ego.y},
                     input.obstacles.empty() ? 0.0 : ego_reach(false));
  write_fallback(v_des, out);
  set_measured_start(input.ego, out.trajectory[0]);
  return out.status;
}

}  // namespace rtplan
