#pragma once
/// Output of one planning cycle: the trajectory, its status, the selected candidate and
/// the per-reason rejection counts.
#include <array>
#include <cstdint>
#include <span>

#include "rtplan/candidate.hpp"
#include "rtplan/goal_pursuit.hpp"
#include "rtplan/plan_status.hpp"
#include "rtplan/reject_reason.hpp"
#include "rtplan/trajectory.hpp"

namespace rtplan {

/// Result of `Planner::plan`.
struct PlannerOutput {
  PlanStatus status = PlanStatus::NotInitialized;  ///< outcome or error
  ErrorDetail error{};            ///< what was wrong, for errors
  Trajectory trajectory{};        ///< xi_t: N + 1 states (empty on error)
  std::int32_t selected = -1;     ///< index into `candidates`, -1 for the fallback
  CostTerms cost{};               ///< cost terms of the returned trajectory
  std::array<std::uint32_t, kRejectReasonCount> rejections{};  ///< candidates per reason
  std::uint32_t candidate_count = 0;  ///< candidates generated (both passes with a refinement)
  std::uint32_t feasible_count = 0;   ///< candidates without a rejection (both passes)
  double fallback_decel = 0.0;    ///< deceleration of the fallback, when used [m/s^2]
  /// The fallback is the steered stop (no sampled braking profile was drivable or free);
  /// it has no candidate cost.
  bool fallback_steered = false;
  /// Bit k set: stop line k of the input was not held this cycle, the car being too close
  /// to stand before it at RulesConfig::stop_decel_max (it is driven through).
  std::uint32_t stop_lines_passed = 0;
  /// The plan breaks a traffic rule to avoid a collision: no candidate within the rules was
  /// free (the candidates' SpeedLimit and StopLine counts say which rules were in the way).
  bool rules_broken = false;
  std::uint32_t evaluations = 0;       ///< candidates evaluated: kinematics, rules, cost (all passes)
  /// The work budget (BudgetConfig) ran out this cycle: candidates were left unevaluated or
  /// unchecked (reason OverBudget).
  bool budget_exhausted = false;
  std::uint32_t collision_checks = 0;  ///< candidates that ran the collision and road checks
  std::uint32_t narrow_tests = 0;      ///< exact shape tests after the broad phase
  std::uint32_t road_projections = 0;  ///< footprints the road check tested corner by corner (its quick test could not settle them whole)
  std::int32_t collision_obstacle = -1;  ///< for Emergency: index of the obstacle the returned trajectory hits
  std::int32_t collision_step = -1;      ///< for Emergency: the step at which it first hits it, -1 none
  FrenetState start{};            ///< the ego state in the Frenet frame
  /// What the cycle drove with: the input's desired speed, lateral target and arrival
  /// target, or those `plan` derived from the goal region (PursuitConfig::enabled).
  Pursuit pursuit{};
  /// Every candidate of this cycle; a view into the planner, valid until the next plan.
  std::span<const Candidate> candidates{};
  std::uint64_t generation_ns = 0;  ///< sampling + 1-D profiles [ns] (0 without a clock)
  std::uint64_t evaluation_ns = 0;  ///< transform, checks, cost, selection, output [ns]
  std::uint64_t collision_ns = 0;   ///< the part of evaluation_ns spent in collision and road checks [ns]
};

}  // namespace rtplan
