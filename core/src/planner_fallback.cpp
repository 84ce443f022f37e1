// The planner's last resorts: the braking fallback (also alone, `brake`) and, when even
// braking collides, the candidate that collides latest.
#include "rtplan/fallback.hpp"
#include "rtplan/planner.hpp"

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

PlanStatus Planner::write_fallback(double v_des, PlannerOutput& out) {
  const std::size_t p = kMaxLonProfiles;
  const double dt = config_.horizon.dt;
  const std::size_t levels = config_.fallback.levels;
  // The first deceleration that passes the kinematic and the collision checks is used;
  // otherwise (Emergency) the first collision-free one, otherwise the strongest.
  std::size_t chosen = levels - 1;
  bool found_free = false;
  out.status = PlanStatus::Emergency;
  for (std::size_t l = 0; l < levels; ++l) {
    const double decel = fallback_decel(config_.fallback.comfort_decel, -config_.vehicle.a_min, l, levels);
    build_braking_profile(start_, decel, path_, dt, p, lon_);
    build_settling_lateral(start_, lon_, p, config_.fallback.settle_time, lat_.d_target, fallback_lat_);
    compute_kinematics(lon_, p, fallback_lat_, kin_);
    const bool kinematic_ok = check_feasibility(kin_, lon_.ref_dtheta[p], lon_.points, limits_).reason == RejectReason::None;
    const bool collision_free = check_fallback(out).reason == RejectReason::None;
    if (collision_free && kinematic_ok) {
      chosen = l;
      out.status = PlanStatus::Fallback;
      break;
    }
    if (collision_free && !found_free) {
      chosen = l;
      found_free = true;
    }
  }
  out.fallback_decel = fallback_decel(config_.fallback.comfort_decel, -config_.vehicle.a_min, chosen, levels);
  build_braking_profile(start_, out.fallback_decel, path_, dt, p, lon_);
  build_settling_lateral(start_, lon_, p, config_.fallback.settle_time, lat_.d_target, fallback_lat_);
  compute_kinematics(lon_, p, fallback_lat_, kin_);
  if (!found_free && out.status == PlanStatus::Emergency) {
    const CollisionResult hit = check_fallback(out);
    out.collision_obstacle = hit.obstacle;
    out.collision_step = hit.reason == RejectReason::None ? -1 : hit.step;
  }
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
