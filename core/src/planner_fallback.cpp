// The planner's last resorts: the braking fallback (also alone, `brake`) and, when even
// braking collides, the candidate that collides latest.
#include "rtplan/fallback.hpp"
#include "rtplan/planner.hpp"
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

void Planner::make_steered_stop(double decel) {
  // Back to the offset it starts at, as the braking profiles settle.
  const SteeredStopSpec spec{decel,  start_.d, config_.fallback.settle_time, config_.vehicle.wheelbase,
                             config_.horizon.dt, lon_.points, start_.s};
  build_steered_stop(ego_, path_, limits_, spec, steered_, geometry_, steered_d_abs_);
}

CollisionResult Planner::check_steered_stop(double decel, PlannerOutput& out) {
  make_steered_stop(decel);
  if (obstacles_.count == 0 && !road_.enabled()) return {};
  stretches_.reset(steered_d_abs_, lon_.points);
  refs_lon_.reset();
  return check_geometry(out);
}

namespace {

/// A drivable plan's collision: none (-1 step) beats any, a later one an earlier one.
bool later_collision(const CollisionResult& r, std::int32_t than_step) {
  const std::int32_t step = r.reason == RejectReason::None ? kMaxPoints : r.step;
  return step > than_step;
}

}  // namespace

PlanStatus Planner::write_fallback(double v_des, PlannerOutput& out) {
  const std::size_t p = kMaxLonProfiles;
  const double dt = config_.horizon.dt;
  const std::size_t levels = config_.fallback.levels;
  const auto decel_of = [&](std::size_t l) {
    return fallback_decel(config_.fallback.comfort_decel, -config_.vehicle.a_min, l, levels);
  };
  // Only drivable plans count. First the braking profiles (gentlest first) that pass the
  // kinematic checks, friction circle included; then the steered stops, drivable by
  // construction. The first collision-free one is the Fallback; if none is free
  // (Emergency), the drivable one whose collision comes latest (ties: the first tried).
  // Index l < levels: braking profile l; l >= levels: steered stop l - levels.
  std::size_t chosen = 2 * levels - 1;
  std::int32_t chosen_step = -1;
  CollisionResult chosen_hit{};
  out.status = PlanStatus::Emergency;
  for (std::size_t l = 0; l < 2 * levels && out.status == PlanStatus::Emergency; ++l) {
    CollisionResult hit{};
    if (l < levels) {
      build_braking_profile(start_, decel_of(l), path_, dt, p, lon_);
      build_settling_lateral(start_, lon_, p, config_.fallback.settle_time, lat_.d_target, fallback_lat_);
      compute_kinematics(lon_, p, fallback_lat_, kin_);
      if (check_feasibility(kin_, lon_.ref_dtheta[p], lon_.points, limits_).reason != RejectReason::None) continue;
      hit = check_fallback(out);
    } else {
      hit = check_steered_stop(decel_of(l - levels), out);
    }
    if (!later_collision(hit, chosen_step)) continue;
    chosen = l;
    chosen_hit = hit;
    chosen_step = hit.reason == RejectReason::None ? kMaxPoints : hit.step;
    if (hit.reason == RejectReason::None) out.status = PlanStatus::Fallback;
  }
  const bool steered = chosen >= levels;
  out.fallback_decel = decel_of(steered ? chosen - levels : chosen);
  out.fallback_steered = steered;
  if (out.status == PlanStatus::Emergency) {
    out.collision_obstacle = chosen_hit.obstacle;
    out.collision_step = chosen_hit.reason == RejectReason::None ? -1 : chosen_hit.step;
  }
  if (steered) {
    // Not a sampled candidate: it has no cost of the candidates' kind.
    make_steered_stop(out.fallback_decel);
    out.trajectory = steered_;
    out.cost = {};
    return out.status;
  }
  build_braking_profile(start_, out.fallback_decel, path_, dt, p, lon_);
  build_settling_lateral(start_, lon_, p, config_.fallback.settle_time, lat_.d_target, fallback_lat_);
  compute_kinematics(lon_, p, fallback_lat_, kin_);
  const CostContext ctx{v_des, dt, &obstacles_, footprint_.half_length, footprint_.half_width, &goal_};
  out.cost = candidate_cost(lon_, p, fallback_lat_, kin_, ctx, config_.cost);
  write_trajectory(path_, lon_, p, fallback_lat_, dt, out.trajectory);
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
