// The planner's refinement passes (steps 8b and 8c): when the grid has no free candidate,
// the lateral offsets sampled finely around the current one, then the end speeds.
#include "rtplan/planner.hpp"
#include "rtplan/sampler.hpp"

namespace rtplan {

std::int32_t Planner::refine_lateral(const PlannerInput& input, double v_des, PlannerOutput& out) {
  // A gap narrower than the grid's lateral spacing (a parked car on one side, a moving one
  // on the other) is stepped over by the grid; the longitudinal profiles stay as they are.
  refine_lateral_samples(config_.sampling, start_.d, samples_);
  lat_.build(start_, samples_, config_.horizon.steps + 1, config_.horizon.dt);
  // The refined offsets lie within the grid's envelope, but their lateral travel is not
  // bounded by the grid's: the obstacles are selected again when it reaches farther.
  if (!input.obstacles.empty() && ego_reach(true) > reach_) prepare_obstacles(input);
  evaluate_candidates(v_des, out);
  return select_collision_free(v_des, out);
}

std::int32_t Planner::refine_speed(const PlannerInput& input, double v_des, PlannerOutput& out) {
  // A follower closing in, or a leader braking, may leave free only end speeds between two
  // of the grid's (2.9 m/s apart by default): the grid's end times and offsets again, with
  // the end speeds spread finely around the current one.
  generate_profiles(input, v_des, true);
  // New profiles: the obstacles again where they reach farther, else the proximity
  // culling per profile anew.
  if (!input.obstacles.empty() && ego_reach(true) > reach_) prepare_obstacles(input);
  else if (obstacles_.relevant_count > 0 && config_.cost.w_prox > 0.0) prox_chunks_.reset(lon_.count);
  evaluate_candidates(v_des, out);
  return select_collision_free(v_des, out);
}

}  // namespace rtplan
