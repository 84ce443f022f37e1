// The planner and the cycle's traffic rules: the stop lines' verdict per longitudinal
// profile, and the pass that may break a rule to avoid a collision (step 9a).
#include "rtplan/planner.hpp"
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

std::int32_t Planner::break_rules(double v_des, PlannerOutput& out) {
  if (!config_.rules.break_to_avoid_collision) return -1;
  // When the rules rejected nothing, the same candidates again would change nothing.
  if (out.rejections[static_cast<std::size_t>(RejectReason::SpeedLimit)] +
          out.rejections[static_cast<std::size_t>(RejectReason::StopLine)] == 0)
    return -1;
  rules_relaxed_ = true;
  evaluate_candidates(v_des, out);
  const std::int32_t best = select_collision_free(v_des, out);
  rules_relaxed_ = false;
  out.rules_broken = best >= 0;
  return best;
}

}  // namespace rtplan
