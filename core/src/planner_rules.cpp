// The planner and the cycle's traffic rules: the stop lines' verdict per longitudinal
// profile, and the pass that may break a rule to avoid a collision (step 9a).
#include "rtplan/planner.hpp"
#include "rtplan/portable_math.hpp"
#include "rtplan/traffic_rules.hpp"

namespace rtplan {

void Planner::take_rules(const TrafficRules& rules, PlannerOutput& out) {
  rules_ = rules;
  lines_passed_ = unstoppable_lines(rules_, start_.s + footprint_.half_length, start_.s_dot, config_.rules.stop_decel_max);
  out.stop_lines_passed = lines_passed_;
}

void Planner::check_profile_rules() {
  if (rules_.stop_lines.empty()) {
    for (std::size_t p = 0; p < lon_.count; ++p) profile_rule_[p] = {};
    return;
  }
  for (std::size_t p = 0; p < lon_.count; ++p)
    profile_rule_[p] = lon_.reason[p] != RejectReason::None
                           ? Feasibility{}
                           : check_stop_lines(lon_.s[p], lon_.s_dot[p], lon_.time, lon_.points, footprint_.half_length,
                                              rules_, config_.rules.stop_decel_max, lines_passed_);
}

bool Planner::braking_is_hit_from_behind(const PlannerOutput& out) const {
  if (out.collision_obstacle < 0) return false;
  // Along the car's heading, in the plane: a follower may be behind the path's start.
  const std::size_t k = static_cast<std::size_t>(out.collision_obstacle);
  return (obstacles_.cx[k][0] - ego_.x) * pm::cos(ego_.theta) + (obstacles_.cy[k][0] - ego_.y) * pm::sin(ego_.theta) < 0.0;
}

std::int32_t Planner::break_rules(double v_des, PlannerOutput& out) {
  const bool lines = config_.rules.break_to_avoid_collision;
  // A limit alone is exceeded only to keep ahead of a follower: speeding does not avoid a
  // car ahead or beside that braking meets.
  const bool limits = lines || (config_.rules.exceed_limit_to_avoid_collision && braking_is_hit_from_behind(out));
  const auto rejected = [&](RejectReason r) { return out.rejections[static_cast<std::size_t>(r)]; };
  // When the rules it may break rejected nothing, the same candidates again would change nothing.
  if (!limits || rejected(RejectReason::SpeedLimit) + (lines ? rejected(RejectReason::StopLine) : 0) == 0) return -1;
  limits_relaxed_ = true;
  lines_relaxed_ = lines;
  evaluate_candidates(v_des, out);
  const std::int32_t best = select_collision_free(v_des, out);
  limits_relaxed_ = lines_relaxed_ = false;
  out.rules_broken = best >= 0;
  return best;
}

}  // namespace rtplan
