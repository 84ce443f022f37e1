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
  /// Whether a plan may drive above a posted limit when every plan within the rules meets
  /// an obstacle and braking is hit from behind, as a last resort before the emergency plan:
  /// a car that started above the limit with a faster follower close behind keeps ahead of it
  /// instead of braking into its path (a closed stop line is still kept). The trace says
  /// which cycles broke the limit (PlannerOutput::rules_broken).
  bool exceed_limit_to_avoid_collision = true;
  /// Whether a plan may also pass a closed stop line then (a red light, a stop sign). Off: a
  /// follower that drives through a red light the car stops for may hit it (a recorded car
  /// does not react to it); crossing on red to flee it meets the crossing traffic instead.
  bool break_to_avoid_collision = false;
};

}  // namespace rtplan
