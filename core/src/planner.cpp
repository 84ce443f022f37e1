#include "rtplan/planner.hpp"

#include <cmath>

#include "rtplan/cost_bound.hpp"
#include "rtplan/fallback.hpp"
#include "rtplan/geometry.hpp"
#include "rtplan/portable_math.hpp"

namespace rtplan {
namespace {

/// Below this 1 - kappa_r d the start is near the frame's centre of curvature (a planner
/// check rejects q <= 0): the path speed of a speed is not converted there [-].
constexpr double kMinPathSpeedFactor = 0.5;

}  // namespace

PlanStatus Planner::init(const PlannerConfig& config, std::span<const Point2> reference_path,
                         std::span<const Point2> left_boundary, std::span<const Point2> right_boundary) {
  ready_ = false;
  error_ = {};
  PlanStatus st = validate(config, error_);
  if (st != PlanStatus::Ok) return st;
  st = path_.init(reference_path, config.reference, error_);
  if (st != PlanStatus::Ok) return st;
  st = road_.init(path_, left_boundary, right_boundary, error_);
  if (st != PlanStatus::Ok) return st;
  if (config.reference.fit_road) fit_path_to_road(config, reference_path, left_boundary, right_boundary);
  config_ = config;
  limits_ = FeasibilityLimits::from(config.vehicle, config.horizon.dt);
  footprint_ = {0.5 * config.vehicle.length, 0.5 * config.vehicle.width, limits_.kappa_step_max,
                config.collision.road_tolerance, limits_.kappa_max};
  ready_ = true;
  return PlanStatus::Ok;
}

void Planner::fit_path_to_road(const PlannerConfig& config, std::span<const Point2> reference_path,
                               std::span<const Point2> left, std::span<const Point2> right) {
  // The fitted points are prepared like the caller's (smoothing pulls them back a little
  // into the corner, hence more passes). Points that give no valid path (it comes too
  // near itself, or curves too tightly: an outward bulge sharpens the turn at its apex)
  // are tried once more with half the shift, then not used: the last valid ones stay.
  fit_passes_ = 0;
  std::span<const Point2> base = reference_path;
  const double hl = 0.5 * config.vehicle.length, hw = 0.5 * config.vehicle.width;
  for (int pass = 0; pass < kRoadFitPasses; ++pass) {
    if (!fit_.fit(path_, road_, hl, hw, config.reference)) return;
    bool valid = false;
    for (double scale : {1.0, 0.5}) {
      // (path_ and road_ are those of `base` here, the ones fitted.)
      if (!fit_.shift_points(path_, base, scale)) return;
      ErrorDetail ignored;
      valid = path_.init(fit_.shifted(), config.reference, ignored) == PlanStatus::Ok &&
              road_.init(path_, left, right, ignored) == PlanStatus::Ok;
      if (valid) break;
      // Both succeeded on `base` before.
      (void)path_.init(base, config.reference, ignored);
      (void)road_.init(path_, left, right, ignored);
    }
    if (!valid) {
      fit_passes_ = -1 - pass;
      return;
    }
    base = fit_.shifted();
    fit_.accept();
    ++fit_passes_;
  }
}

std::uint32_t Planner::max_candidates() const {
  const SamplingConfig& s = config_.sampling;
  // The grid, each refinement pass, and the pass that may break a traffic rule (9a).
  const std::uint32_t passes = 2 + (s.refine_width > 0.0 ? 1 : 0) + (s.refine_speed > 0.0 && s.v_count >= 2 ? 1 : 0);
  return passes * (s.v_count + static_cast<std::uint32_t>(kMaxTargetProfiles)) * s.t_count * s.d_count;
}

std::uint32_t Planner::max_collision_checks() const { return max_candidates() + 2 * config_.fallback.levels; }

/// Resets `out` and runs the steps every cycle starts with (validate, Frenet start, obstacles).
PlanStatus Planner::begin_cycle(const PlannerInput& input, PlannerOutput& out) {
  out.trajectory.clear();
  out.selected = -1;
  out.cost = {};
  out.rejections = {};
  out.candidate_count = out.feasible_count = 0;
  out.fallback_decel = 0.0;
  out.fallback_steered = false;
  out.collision_checks = out.narrow_tests = out.road_projections = 0;
  out.evaluations = 0;
  out.budget_exhausted = false;
  candidate_checks_ = 0;
  out.collision_obstacle = out.collision_step = -1;
  out.collision_ns = 0;
  out.candidates = {};
  out.error = {};
  out.generation_ns = out.evaluation_ns = 0;
  out.pursuit = {};
  out.stop_lines_passed = 0;
  out.rules_broken = false;
  goal_ = {};  // set by plan once the input is valid; it refers to the caller's slices
  if (!ready_) return fail(out, PlanStatus::NotInitialized, "plan called before a successful init");
  // 1. Validate the input.
  if (validate_input(input, out) != PlanStatus::Ok) return out.status;
  // 2. The ego state in the Frenet frame.
  ego_ = input.ego;
  if (start_state(input.ego, out) != PlanStatus::Ok) return out.status;
  // 3. Validate the obstacles.
  out.status = obstacles_.validate(input.obstacles, out.error);
  // The measured footprint may already reach beyond the road (by less than a judge's
  // tolerance, or after a disturbance): no plan can undo that at step 0, so this cycle
  // allows as much as the start needs instead of rejecting every candidate.
  road_allowance_ = config_.collision.road_tolerance;
  if (out.status == PlanStatus::Ok && road_.enabled()) {
    Point2 corners[4];
    box_corners({input.ego.x, input.ego.y, pm::cos(input.ego.theta), pm::sin(input.ego.theta), footprint_.half_length,
                 footprint_.half_width},
                corners);
    road_allowance_ = road_.start_allowance(path_, corners, 4, start_.s, road_allowance_);
  }
  return out.status;
}

PlanStatus Planner::plan(const PlannerInput& input, PlannerOutput& out) {
  // 1.-3. Validate the input, the Frenet start state, validate the obstacles.
  if (begin_cycle(input, out) != PlanStatus::Ok) return out.status;
  const std::uint64_t t0 = now();
  take_rules(input.rules, out);
  // 4. What to drive with: the input's speed and targets, or those the goal asks for.
  out.pursuit = steer(input);
  PlannerInput in = input;
  in.lateral_target = out.pursuit.lateral_target;
  in.target = out.pursuit.target;
  const double v_des = out.pursuit.desired_speed;
  // 5. Samples and the 1-D profiles, each computed once.
  lat_.d_target = in.lateral_target;
  low_speed_ = start_.s_dot < config_.sampling.low_speed;
  generate_profiles(in, v_des);
  goal_ = prepare_goal(input.goal, config_.horizon.steps + 1, config_.horizon.dt, config_.vehicle.length,
                       config_.cost.goal_speed_time, config_.cost.goal_heading_margin, config_.pursuit.speed_margin);
  // A goal no profile reaches this cycle does not count: its miss would only reward
  // rushing towards it from afar.
  if (goal_.active && !goal_within_reach()) goal_.active = false;
  mark_inside(goal_, start_.s, start_.d);
  const std::uint64_t t1 = now();
  // 6. The obstacles within reach of some candidate: swept shapes and Frenet positions.
  prepare_obstacles(input);
  const std::uint64_t t_obstacles = now();
  // 7. Combine, transform, check kinematics and cost every candidate.
  evaluate_candidates(v_des, out);
  // 8. Collision and road checks in cost order: the cheapest free candidate, 9. or brake.
  const std::uint64_t t_checks = now();
  std::int32_t best = select_collision_free(v_des, out);
  // 8b. None is free: once more with the lateral offsets refined around the current one.
  // (None of the passes once the work budget is spent: they would evaluate nothing.)
  if (best < 0 && !out.budget_exhausted && config_.sampling.refine_width > 0.0) best = refine_lateral(input, v_des, out);
  // 8c. Still none, and obstacles are why: once more with the end speeds refined around
  // the current one (the speed between a follower and a leader).
  if (best < 0 && !out.budget_exhausted && config_.sampling.refine_speed > 0.0 && config_.sampling.v_count >= 2 &&
      out.rejections[static_cast<std::size_t>(RejectReason::Collision)] > 0)
    best = refine_speed(in, v_des, out);
  out.collision_ns = (now() - t_checks) + (t_obstacles - t1);
  if (best >= 0) {
    take_free_candidate(best, out);
  } else if (write_fallback(v_des, out) == PlanStatus::Emergency && out.collision_step >= 0) {
    // 9a. Braking meets an obstacle too: where the rules config allows, a free candidate
    // that breaks a traffic rule to avoid it, 9b. else the candidate that meets one latest,
    // if later.
    best = out.budget_exhausted ? -1 : break_rules(v_des, out);
    if (best >= 0) take_free_candidate(best, out);
    else take_latest_collision(out);
  }
  if (best >= 0 && out.budget_exhausted) out.status = PlanStatus::BudgetExhausted;
  // 10. State 0 is the measured state, exactly (the Frenet round trip is ill-conditioned
  // for the heading at a near standstill).
  set_measured_start(input.ego, out.trajectory[0]);
  const std::uint64_t t2 = now();
  out.generation_ns = t1 - t0;
  out.evaluation_ns = t2 - t1;
  return out.status;
}

void Planner::take_free_candidate(std::int32_t best, PlannerOutput& out) {
  const Candidate& c = candidates_[static_cast<std::size_t>(best)];
  write_candidate(c, arc_lat_, out.trajectory);
  out.selected = best;
  out.cost = c.cost;
  out.status = PlanStatus::Ok;
  out.fallback_decel = 0.0;
  out.fallback_steered = false;
  out.collision_obstacle = out.collision_step = -1;
}

PlanStatus Planner::fail(PlannerOutput& out, PlanStatus status, const char* what) {
  out.status = status;
  out.error = {what, -1};
  return status;
}

PlanStatus Planner::validate_input(const PlannerInput& in, PlannerOutput& out) {
  const EgoState& e = in.ego;
  if (!std::isfinite(e.x) || !std::isfinite(e.y)) return fail(out, PlanStatus::InvalidInput, "ego.x/ego.y is not finite");
  if (!std::isfinite(e.theta) || std::fabs(e.theta) > 1e6)
    return fail(out, PlanStatus::InvalidInput, "ego.theta is not finite or |theta| > 1e6 rad");
  if (!std::isfinite(e.v) || e.v < 0.0 || e.v > limits_.v_max)
    return fail(out, PlanStatus::InvalidInput, "ego.v is not finite or outside [0, vehicle.v_max]");
  if (!std::isfinite(e.a) || std::fabs(e.a) > 100.0)
    return fail(out, PlanStatus::InvalidInput, "ego.a is not finite or |a| > 100 m/s^2");
  if (!std::isfinite(e.kappa) || std::fabs(e.kappa) > 10.0)
    return fail(out, PlanStatus::InvalidInput, "ego.kappa is not finite or |kappa| > 10 1/m");
  if (in.desired_speed && (!std::isfinite(*in.desired_speed) || *in.desired_speed < 0.0 || *in.desired_speed > limits_.v_max))
    return fail(out, PlanStatus::InvalidInput, "desired_speed is not finite or outside [0, vehicle.v_max]");
  if (!std::isfinite(in.lateral_target) || std::fabs(in.lateral_target) > path_.projection_width())
    return fail(out, PlanStatus::InvalidInput, "lateral_target is not finite or beyond projection_width");
  if (const char* bad = goal_error(in.goal)) return fail(out, PlanStatus::InvalidInput, bad);
  if (const char* bad = rules_error(in.rules)) return fail(out, PlanStatus::InvalidInput, bad);
  return in.target ? validate_target(*in.target, out) : PlanStatus::Ok;
}

PlanStatus Planner::validate_target(const LongitudinalTarget& t, PlannerOutput& out) {
  if (!std::isfinite(t.s) || t.s < 0.0 || t.s > path_.length())
    return fail(out, PlanStatus::InvalidInput, "target.s is not finite or outside [0, the reference path's length]");
  if (!std::isfinite(t.t_lo) || !std::isfinite(t.t_hi) || t.t_lo < 0.0 || t.t_hi < t.t_lo)
    return fail(out, PlanStatus::InvalidInput, "target.t_lo/t_hi is not a finite window 0 <= t_lo <= t_hi");
  if (!std::isfinite(t.v) || t.v < 0.0 || t.v > limits_.v_max)
    return fail(out, PlanStatus::InvalidInput, "target.v is not finite or outside [0, vehicle.v_max]");
  if (!room_for_target())
    return fail(out, PlanStatus::Capacity,
                "target: (v_count + kMaxTargetProfiles) * t_count * d_count exceeds kMaxCandidates");
  return PlanStatus::Ok;
}

PlanStatus Planner::start_state(const EgoState& ego, PlannerOutput& out) {
  Projection p;
  if (path_.project(ego.x, ego.y, p) != PlanStatus::Ok)
    return fail(out, PlanStatus::OutsideProjectionDomain,
                "ego position projects beyond the path ends or farther than projection_width");
  if (to_frenet(p, ego, start_) != PlanStatus::Ok)
    return fail(out, PlanStatus::OutsideProjectionDomain, "ego heading is 90 deg or more off the path");
  out.start = start_;
  return PlanStatus::Ok;
}

const ProfilePositions& Planner::refs_of(std::size_t p) {
  if (refs_lon_ != p) {
    reference_positions(path_, lon_, p, refs_);
    stretches_.reset(lat_.d_abs_max, lon_.points);
    refs_lon_ = p;
  }
  return refs_;
}

void Planner::generate_profiles(const PlannerInput& input, double v_target, bool refined_speeds) {
  refs_lon_.reset();  // new profiles: the path points of the last checked one are stale
  const std::size_t n = config_.horizon.steps + 1;
  make_samples(config_.sampling, start_.d, start_.s_dot, config_.vehicle.v_max, samples_, input.lateral_target, v_target);
  if (refined_speeds) refine_speed_samples(config_.sampling, start_.s_dot, config_.vehicle.v_max, samples_);
  lon_.build(start_, samples_, path_, n, config_.horizon.dt, input.target);
  check_profile_rules();
  lat_.build(start_, samples_, n, config_.horizon.dt);
}

double Planner::path_speed(double v) const {
  // The end speeds are path speeds s_dot; the car's own speed, which the limits judge, is
  // s_dot (1 - kappa_r d) at its offset: 2 m inside a curve of radius 40 m a path speed at
  // the limit drives 5 % below it.
  const double q = 1.0 - path_.eval(start_.s).kappa * start_.d;
  return v > 0.0 && q > kMinPathSpeedFactor ? v / q : v;
}

bool Planner::goal_within_reach() const {
  const GoalRegion& g = goal_.region;
  const double first = g.s0 - 0.5 * g.ds;
  // The (tau, v_end) grid only: the arrival target's profiles end where they are told,
  // however far that is.
  for (std::size_t p = 0; p < lon_.grid_count; ++p)
    if (lon_.s[p][goal_.step_hi] >= first) return true;
  return false;
}

void Planner::evaluate_candidates(double v_des, PlannerOutput& out) {
  const std::size_t nt = samples_.t.size();
  const std::size_t nv = samples_.v.size();
  const std::size_t nd = samples_.d.size();
  const std::size_t n_target = lon_.count - lon_.grid_count;
  // Within capacity: the grid is checked by validate() in init, the target by validate_target.
  candidates_.resize((nv + n_target) * nt * nd);
  const CostContext ctx = cost_context(v_des);
  const CostBoundContext bound_ctx = bound_context(v_des);
  pending_.reset(candidates_.data());
  // The coarse bounds' J_vel share, once per longitudinal profile (for all lateral ones).
  if (pruning() && !low_speed_)
    for (std::size_t p = 0; p < lon_.count; ++p) speed_envelope_[p] = envelope_speed_bound(lon_, p, lat_, bound_ctx);
  std::size_t index = 0;
  // Evaluated now, or (pruning) given its cost's bound and evaluated in bound order later.
  const auto visit = [&](std::size_t p, std::size_t q) {
    Candidate& c = candidates_[index];
    if (pruning())
      defer_one(c, static_cast<std::uint16_t>(index), p, q, out);
    else
      evaluate_one(c, p, q, ctx, out);
    ++index;
  };
  // The (tau, d_end, v_end) grid: longitudinal and lateral profile share tau.
  for (std::size_t it = 0; it < nt; ++it)
    for (std::size_t iv = 0; iv < nv; ++iv)
      for (std::size_t id = 0; id < nd; ++id) {
        Candidate& c = candidates_[index];
        c.tau = samples_.t[it];
        c.d_end = samples_.d[id];
        c.v_end = samples_.v[iv];
        visit(it * nv + iv, it * nd + id);
      }
  // Each target profile with every lateral profile; tau is the lateral end time here.
  for (std::size_t k = 0; k < n_target; ++k)
    for (std::size_t q = 0; q < nt * nd; ++q) {
      Candidate& c = candidates_[index];
      c.tau = samples_.t[q / nd];
      c.d_end = samples_.d[q % nd];
      c.v_end = lon_.s_dot[lon_.grid_count + k][lon_.points - 1];
      visit(lon_.grid_count + k, q);
    }
  pending_.build();
  // Summed over the passes of a cycle (the refinement adds its own).
  out.candidate_count += static_cast<std::uint32_t>(candidates_.size());
  out.candidates = candidates_.span();
}

CostContext Planner::cost_context(double v_des) const {
  const bool shared_prox = obstacles_.relevant_count > 0 && config_.cost.w_prox > 0.0;  // prepare_obstacles made it
  return {v_des, config_.horizon.dt, &obstacles_, footprint_.half_length, footprint_.half_width,
          &goal_, shared_prox ? &prox_chunks_ : nullptr};
}

void Planner::start_candidate(Candidate& c, std::size_t p, std::size_t q) const {
  c.reason = lon_.reason[p];
  c.fail_step = lon_.fail_step[p];
  if (c.reason == RejectReason::None && !lines_relaxed_) {
    c.reason = profile_rule_[p].reason;
    c.fail_step = profile_rule_[p].step;
  }
  c.lon = static_cast<std::uint16_t>(p);
  c.lat = static_cast<std::uint16_t>(q);
  c.collision_checked = false;
  c.obstacle = -1;
}

void Planner::evaluate_one(Candidate& c, std::size_t p, std::size_t q, const CostContext& ctx, PlannerOutput& out) {
  start_candidate(c, p, q);
  if (c.reason == RejectReason::None && !may_evaluate(out)) {
    mark_over_budget(c, out);
    return;
  }
  if (c.reason == RejectReason::None) {
    ++out.evaluations;
    if (low_speed_) {
      build_arc_lateral(c, arc_lat_);
      compute_kinematics(lon_, p, arc_lat_, kin_);
    } else {
      compute_kinematics(lon_, p, lat_, q, kin_);
    }
    Feasibility f = check_feasibility(kin_, lon_.ref_dtheta[p], lon_.points, limits_);
    if (f.reason == RejectReason::None && !rules_.speed_limits.empty() && !limits_relaxed_)
      f = check_speed_limits(lon_.s[p], low_speed_ ? arc_lat_.d : lat_.d[q], kin_.v, lon_.time, lon_.points, rules_,
                             config_.rules.limit_decel);
    c.reason = f.reason;
    c.fail_step = f.step;
    if (c.reason == RejectReason::None && ctx.prox_chunks != nullptr)
      prox_chunks_.ensure(p, lon_, obstacles_, footprint_.half_length, config_.cost.prox_distance);
    if (c.reason == RejectReason::None)
      c.cost = low_speed_ ? candidate_cost(lon_, p, arc_lat_, kin_, ctx, config_.cost)
                          : candidate_cost(lon_, p, lat_, q, kin_, ctx, config_.cost);
  }
  if (c.reason != RejectReason::None) {
    c.cost = {};
    c.cost.total = kInfinity;
    ++out.rejections[static_cast<std::size_t>(c.reason)];
  } else {
    ++out.feasible_count;
  }
}

void Planner::build_arc_lateral(const Candidate& c, ArcLengthLateral& lat) const {
  // The lateral motion ends where the longitudinal profile is at the horizon's end, over
  // at least kLowSpeedMinSpan (a car that barely moves then barely moves sideways). A motion
  // back towards the lateral target may end beyond it, where the curvature rate allows no
  // shorter span: a creeping car that swerved returns to its lane over the metres it needs
  // (a swerve away from it must be done within the horizon, else waiting is the plan).
  const std::size_t last = lon_.points - 1;
  const double driven = lon_.s[c.lon][last] - lon_.s[c.lon][0];
  double span = std::fmax(driven, kLowSpeedMinSpan);
  if (std::fabs(c.d_end - lat_.d_target) < std::fabs(start_.d - lat_.d_target)) {
    const double v = std::fmax(lon_.s_dot[c.lon][0], lon_.s_dot[c.lon][last]);
    span = std::fmax(span, rate_limited_span(c.d_end - start_.d, v, config_.vehicle.kappa_dot_max));
  }
  lat.build(start_, lon_, c.lon, c.d_end, span, lat_.d_target);
}

void Planner::write_candidate(const Candidate& c, ArcLengthLateral& scratch, Trajectory& out) const {
  if (!low_speed_) {
    write_trajectory(path_, lon_, c.lon, lat_, c.lat, config_.horizon.dt, out);
    return;
  }
  build_arc_lateral(c, scratch);
  write_trajectory(path_, lon_, c.lon, scratch, config_.horizon.dt, out);
}

CollisionResult Planner::check_candidate(const Candidate& c, PlannerOutput& out) {
  if (obstacles_.count == 0 && !road_.enabled()) return {};
  if (low_speed_) {
    build_arc_lateral(c, arc_lat_);
    candidate_geometry(refs_of(c.lon), lon_, c.lon, arc_lat_, geometry_);
  } else {
    candidate_geometry(refs_of(c.lon), lon_, c.lon, lat_, c.lat, geometry_);
  }
  return check_geometry(out);
}

CollisionResult Planner::check_geometry(PlannerOutput& out) {
  FootprintSpec spec = footprint_;
  spec.road_tolerance = road_allowance_;
  const CollisionResult r = check_collisions(geometry_, obstacles_, road_, path_, spec, stretches_);
  ++out.collision_checks;
  out.narrow_tests += r.narrow_tests;
  out.road_projections += r.road_projections;
  return r;
}

void Planner::set_measured_start(const EgoState& ego, TrajectoryPoint& p) const {
  p.x = ego.x;
  p.y = ego.y;
  p.theta = pm::wrap_angle(ego.theta);
  p.v = ego.v;
  p.a = ego.a;
  p.kappa = ego.kappa;
  p.s = start_.s;
  p.d = start_.d;
}

bool Planner::candidate_trajectory(std::size_t i, Trajectory& out) const {
  if (i >= candidates_.size()) return false;
  ArcLengthLateral scratch;  // const: the planner's own scratch stays untouched
  write_candidate(candidates_[i], scratch, out);
  return true;
}

}  // namespace rtplan
