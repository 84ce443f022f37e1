#pragma once
/// rtplan's sampling-based Frenet planner. Lifecycle: `init` validates the configuration,
/// prepares the reference path and derives the limits (once); `plan` only computes, with
/// no allocation, no exception and no system call. All memory is inside this object.
#include <cstdint>
#include <optional>
#include <span>

#include "rtplan/arc_length_lateral.hpp"
#include "rtplan/bound_order.hpp"
#include "rtplan/candidate.hpp"
#include "rtplan/collision_checker.hpp"
#include "rtplan/obstacle_set.hpp"
#include "rtplan/road.hpp"
#include "rtplan/road_fit.hpp"
#include "rtplan/feasibility.hpp"
#include "rtplan/lateral_profiles.hpp"
#include "rtplan/longitudinal_profiles.hpp"
#include "rtplan/plan_status.hpp"
#include "rtplan/planner_config.hpp"
#include "rtplan/planner_input.hpp"
#include "rtplan/planner_output.hpp"
#include "rtplan/trajectory_verifier.hpp"
#include "rtplan/reference_path.hpp"
#include "rtplan/sampler.hpp"

namespace rtplan {

struct CostBoundContext;  // core/private/rtplan/cost_bound.hpp

/// The planner. Large (see docs/architecture.md): give it static storage or allocate it
/// once outside the cycle.
///
/// Threads: one Planner is not safe to call from two threads at once (`plan` writes its
/// own buffers and the caller's output); calls must be serialised by the caller. Distinct
/// Planner objects share nothing and may plan in parallel. `verify` and the const
/// accessors only read and may run concurrently with each other, not with `init`/`plan`.
class Planner {
public:
  /// Monotonic clock in nanoseconds, supplied by the host for the timing split.
  using ClockFn = std::uint64_t (*)();

  /// Validates `config`, prepares `reference_path` and samples the road boundaries (both
  /// empty: no road check); on error `last_error()` says what and where and the planner
  /// stays uninitialised.
  PlanStatus init(const PlannerConfig& config, std::span<const Point2> reference_path,
                  std::span<const Point2> left_boundary = {}, std::span<const Point2> right_boundary = {});
  /// Plans one cycle from `input` into `output`; returns output.status. Emergency: the
  /// strongest braking, or the candidate whose first collision comes later than its own.
  PlanStatus plan(const PlannerInput& input, PlannerOutput& output);
  /// The braking fallback alone, from `input.ego` and checked against `input.obstacles`
  /// (no candidates): for a stale input or a minimal-risk manoeuvre. Returns Fallback,
  /// Emergency (no level passes every check) or an error.
  PlanStatus brake(const PlannerInput& input, PlannerOutput& output);
  /// Verifies an external trajectory `t` (age `age` [s]) against the ego state and the
  /// obstacles of `now`, with this planner's limits, footprint, path and road.
  [[nodiscard]] VerifyResult verify(const Trajectory& t, const PlannerInput& now, double age,
                                    const VerifyTolerances& tol = {}) const;
  /// Candidate i of the last `plan` as a full trajectory (for plots); false if no such one.
  bool candidate_trajectory(std::size_t i, Trajectory& out) const;

  [[nodiscard]] const ReferencePath& reference_path() const { return path_; }
  [[nodiscard]] const Road& road() const { return road_; }
  [[nodiscard]] const FootprintSpec& footprint() const { return footprint_; }
  [[nodiscard]] const PlannerConfig& config() const { return config_; }
  [[nodiscard]] const FeasibilityLimits& limits() const { return limits_; }
  [[nodiscard]] const ErrorDetail& last_error() const { return error_; }
  [[nodiscard]] bool initialized() const { return ready_; }
  /// Fitting passes `init` applied to the path (reference.fit_road): 0 none was needed (or
  /// fitting is off); -1 - k: pass k gave no valid path, and that of the k passes before
  /// it is used.
  [[nodiscard]] int road_fit_passes() const { return fit_passes_; }
  /// Most candidates one cycle evaluates: the (tau, d, v) grid, plus those of the target
  /// profiles when a LongitudinalTarget is given, once more for each refinement pass
  /// (sampling.refine_width, refine_speed) and for the pass that may break a traffic rule
  /// (the worst-case bound of the work).
  [[nodiscard]] std::uint32_t max_candidates() const;
  /// Most collision and road checks in one cycle: each candidate at most once, each
  /// fallback level's braking profile and its steered stop.
  [[nodiscard]] std::uint32_t max_collision_checks() const;
  /// Sets the clock used to time generation and evaluation (nullptr: no timing).
  void set_clock(ClockFn clock) { clock_ = clock; }

private:
  PlanStatus fail(PlannerOutput& out, PlanStatus status, const char* what);
  void fit_path_to_road(const PlannerConfig& config, std::span<const Point2> reference_path,
                        std::span<const Point2> left, std::span<const Point2> right);
  PlanStatus begin_cycle(const PlannerInput& input, PlannerOutput& out);
  /// The desired speed, lateral target and arrival target of this cycle (after begin_cycle).
  [[nodiscard]] Pursuit steer(const PlannerInput& input) const;
  /// What the goal region (or the input) asks for, before the rules bound it.
  [[nodiscard]] Pursuit steer_to_goal(const PlannerInput& input, double limit_margin) const;
  /// How far below a limit this cycle's speeds are asked for [m/s]: rules.speed_margin, or
  /// less where the goal's speed interval starts within it below the limit at the goal (a
  /// goal asking for 3.55 m/s and more on a 3.58 m/s lanelet is met between the two).
  [[nodiscard]] double limit_margin(const PlannerInput& input) const;
  /// The stretch of goal `g` where the path's heading meets its heading interval, into `x`.
  void heading_stretch(const GoalRegion& g, PursuitContext& x) const;
  /// The curves from the car to `s_end` [m] as stretches of the speed their curvature
  /// allows (vehicle.a_lat_max within the friction circle), where that is below
  /// sampling.v_max, into `out`; how many.
  std::size_t curve_stretches(double s_end, std::span<SpeedLimit> out) const;
  /// Whether the sampling grid leaves room for an arrival target's profiles.
  [[nodiscard]] bool room_for_target() const;
  PlanStatus validate_input(const PlannerInput& in, PlannerOutput& out);
  PlanStatus start_state(const EgoState& ego, PlannerOutput& out);
  PlanStatus validate_target(const LongitudinalTarget& target, PlannerOutput& out);
  /// Step 5: the samples and the 1-D profiles; with refined_speeds the end speeds of the
  /// speed refinement pass (refine_speed_samples) instead of the grid's.
  void generate_profiles(const PlannerInput& input, double v_target, bool refined_speeds = false);
  /// The path speed s_dot [m/s] at which the car, at the start's offset, drives at `v` [m/s]
  /// (v itself where v <= 0 or the frame is near its centre of curvature).
  [[nodiscard]] double path_speed(double v) const;
  /// The cycle's rules (rules_) and the stop lines the car can no longer stand before.
  void take_rules(const TrafficRules& rules, PlannerOutput& out);
  /// The stop lines' verdict on each longitudinal profile (profile_rule_).
  void check_profile_rules();
  /// Step 9a: no candidate within the rules is free and braking meets an obstacle; once more
  /// without the limits, and the stop lines too, as RulesConfig's exceed_limit_ and
  /// break_to_avoid_collision allow (PlannerOutput::rules_broken); the free candidate or -1.
  std::int32_t break_rules(double v_des, PlannerOutput& out);
  /// The emergency plan's obstacle (PlannerOutput::collision_obstacle) is behind the car now.
  [[nodiscard]] bool braking_is_hit_from_behind(const PlannerOutput& out) const;
  [[nodiscard]] CostContext cost_context(double v_des) const;
  /// Sets the candidate's profiles and what its longitudinal profile alone decides.
  void start_candidate(Candidate& c, std::size_t p, std::size_t q) const;
  void evaluate_one(Candidate& c, std::size_t p, std::size_t q, const CostContext& ctx, PlannerOutput& out);
  [[nodiscard]] CostBoundContext bound_context(double v_des) const;
  /// Pruning: the candidate's coarse cost bound, and it joins pending_ (unless its profile
  /// rejects it).
  void defer_one(Candidate& c, std::uint16_t index, std::size_t p, std::size_t q, PlannerOutput& out);
  /// A popped candidate's bound refined from its own lateral profile; true: it is tighter,
  /// and the candidate is pending again.
  bool refine_bound(Candidate& c, std::uint16_t index, const CostBoundContext& ctx);
  /// Lazy checks with collision.prune: candidates are evaluated in bound order.
  [[nodiscard]] bool pruning() const;
  std::int32_t select_in_bound_order(const CostContext& ctx, const CostBoundContext& bound_ctx, PlannerOutput& out);
  [[nodiscard]] double ego_reach(bool with_candidates) const;
  [[nodiscard]] bool goal_within_reach() const;
  void evaluate_candidates(double v_des, PlannerOutput& out);
  /// Selects and prepares the obstacles within ego_reach of this cycle's profiles.
  void prepare_obstacles(const PlannerInput& input);
  /// The refinement pass (SamplingConfig::refine_width): the lateral samples around the
  /// current offset, evaluated and checked like the grid; the free candidate or -1.
  std::int32_t refine_lateral(const PlannerInput& input, double v_des, PlannerOutput& out);
  std::int32_t refine_speed(const PlannerInput& input, double v_des, PlannerOutput& out);
  std::int32_t cheapest_unchecked() const;
  std::int32_t select_collision_free(double v_des, PlannerOutput& out);
  /// Collision- and road-checks candidate c; a failed one gets its reason and is counted.
  bool check_and_mark(Candidate& c, PlannerOutput& out);
  /// Whether the work budget (BudgetConfig) allows one more evaluation, one more check.
  [[nodiscard]] bool may_evaluate(const PlannerOutput& out) const;
  [[nodiscard]] bool may_check() const;
  /// Candidate c is left unevaluated or unchecked by the budget (reason OverBudget, counted).
  void mark_over_budget(Candidate& c, PlannerOutput& out);
  /// The checks are spent: every feasible, unchecked candidate becomes OverBudget.
  void leave_unchecked(PlannerOutput& out);
  void build_arc_lateral(const Candidate& c, ArcLengthLateral& lat) const;
  void write_candidate(const Candidate& c, ArcLengthLateral& scratch, Trajectory& out) const;
  CollisionResult check_candidate(const Candidate& c, PlannerOutput& out);
  /// The path at the arc lengths of longitudinal profile p (refs_), computed when another
  /// profile's are there: the candidates of one profile share them.
  const ProfilePositions& refs_of(std::size_t p);
  CollisionResult check_fallback(PlannerOutput& out);
  /// Builds the steered stop at deceleration `decel` [m/s^2] from ego_ into `trajectory`,
  /// geometry_ and d_abs (|d| per step [m]); check_steered_stop builds it into
  /// out.trajectory and checks it.
  void make_steered_stop(double decel, Trajectory& trajectory, double* d_abs);
  CollisionResult check_steered_stop(double decel, PlannerOutput& out);
  CollisionResult check_geometry(PlannerOutput& out);
  /// Deceleration of fallback level l [m/s^2].
  [[nodiscard]] double fallback_level_decel(std::size_t l) const;
  /// Braking profile of level l into the fallback's slot, with its kinematics in kin_.
  void make_braking_profile(std::size_t l);
  /// The fallback's choice among its options (see planner_fallback.cpp); sets out.status
  /// (Fallback or Emergency) and, for Emergency, the collision it meets.
  std::size_t choose_fallback(PlannerOutput& out);
  /// Whether the braking profile just built keeps the cycle's speed limits and stop lines.
  [[nodiscard]] bool braking_keeps_rules() const;
  /// Whether every step of `t` needs no more than the friction circle (with the verifier's slack).
  [[nodiscard]] bool steps_within_friction(const Trajectory& t) const;
  PlanStatus write_fallback(double v_des, PlannerOutput& out);
  void take_latest_collision(PlannerOutput& out);
  /// The free candidate `best` as the cycle's plan (status Ok; no fallback, no collision).
  void take_free_candidate(std::int32_t best, PlannerOutput& out);
  void set_measured_start(const EgoState& ego, TrajectoryPoint& p) const;
  [[nodiscard]] std::uint64_t now() const { return clock_ != nullptr ? clock_() : 0; }

  PlannerConfig config_{};
  FeasibilityLimits limits_{};
  FootprintSpec footprint_{};
  double reach_ = 0.0;           ///< how far this cycle's obstacles were selected around the ego [m]
  double road_allowance_ = 0.0;  ///< this cycle's road tolerance: the config's, or what the start needs [m]
  ReferencePath path_{};
  Road road_{};
  RoadFit fit_{};                    ///< init's scratch: the path shifted to fit the road
  int fit_passes_ = 0;               ///< see road_fit_passes()
  ObstacleSet obstacles_{};
  ProximityChunks prox_chunks_{};  ///< the proximity cost's culling in s per profile, this cycle
  CandidateGeometry geometry_{};
  ProfilePositions refs_{};          ///< the path at profile refs_lon_'s arc lengths
  std::optional<std::size_t> refs_lon_{};  ///< the profile refs_ belongs to, if any
  RoadStretches stretches_{};              ///< the road's look-ups of the profile of refs_
  SampleSet samples_{};
  FrenetState start_{};
  EgoState ego_{};                   ///< this cycle's measured ego state
  LongitudinalProfiles lon_{};
  LateralProfiles lat_{};
  ArcLengthLateral arc_lat_{};       ///< the candidate's d(s) in low-speed mode
  ArcLengthLateral fallback_lat_{};  ///< the fallback's settling d(s)
  bool low_speed_ = false;           ///< this cycle plans in low-speed mode
  TrafficRules rules_{};             ///< this cycle's rules (the input's spans)
  bool limits_relaxed_ = false;      ///< this pass looks for a plan above a limit to avoid a collision
  bool lines_relaxed_ = false;       ///< ... or through a closed stop line
  Feasibility profile_rule_[kMaxLonProfiles + 1] = {};  ///< the stop lines' verdict on each longitudinal profile
  std::uint32_t candidate_checks_ = 0;  ///< candidates checked this cycle (the budget's count)
  std::uint32_t lines_passed_ = 0;   ///< stop lines not held this cycle (PlannerOutput::stop_lines_passed)
  PreparedGoal goal_{};              ///< this cycle's goal region (inactive without one)
  FixedVector<Candidate, kMaxCandidates> candidates_{};
  BoundOrder pending_{};             ///< pruning: the candidates not yet evaluated, least bound first
  double speed_envelope_[kMaxLonProfiles + 1] = {};  ///< pruning: J_vel's bound of profile p with any lateral one
  CandidateKinematics kin_{};
  ErrorDetail error_{};
  ClockFn clock_ = nullptr;
  bool ready_ = false;
};

}  // namespace rtplan
