#pragma once
/// How `plan` obeys the traffic rules of a cycle (rtplan/traffic_rules.hpp).

namespace rtplan {

/// How `plan` obeys the rules (PlannerConfig::rules).
struct RulesConfig {
  /// The speed pursuit asks for stays this far below a limit (the tracking overshoots a
  /// little, and a lateral motion adds to the speed along the path) [m/s].
  double speed_margin = 0.1;
  /// Deceleration a lower limit ahead is braked for, so that the car meets it where it
  /// starts; a car above a limit must come down at least this fast [m/s^2], > 0.
  double limit_decel = 1.5;
  /// The front is aimed to stand this far before a closed stop line [m].
  double stop_gap = 1.0;
  /// Hardest braking a closed line is held with: a candidate that could not stop before it
  /// at this deceleration from its last state is rejected, and a line the car cannot stop
  /// before at it from where it is now is passed (said in PlannerOutput); the braking
  /// fallback brakes harder than its gentlest free level to keep a rule up to this too
  /// [m/s^2], > 0.
  double stop_decel_max = 6.0;
  /// Whether a plan may break a rule (drive above a limit, or through a closed line) when
  /// every plan that keeps the rules meets an obstacle, as a last resort before the
  /// emergency plan. Off: the rules are kept even then, and a follower that does not keep
  /// them may hit the car (a recorded car does not react to it). On, the trace says which
  /// cycles broke one (PlannerOutput::rules_broken).
  bool break_to_avoid_collision = false;
};

}  // namespace rtplan
