#include "sim/vehicle_run.hpp"

#include "sim/plan_sample.hpp"

#include <bit>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "rtplan/trajectory_verifier.hpp"
#include "sim/cycle_record.hpp"
#include "sim/goal.hpp"
#include "sim/quantile.hpp"

namespace rtplan::sim {
namespace {

}  // namespace

double initial_curvature(const commonroad::State& s, double kappa_max) {
  // The path's curvature is the yaw rate over the speed; standing, the yaw rate says
  // nothing of the steering: straight.
  if (!s.yaw_rate || !(s.v > 0.0)) return 0.0;
  return std::clamp(*s.yaw_rate / s.v, -kappa_max, kappa_max);
}

VehicleRun::VehicleRun(const commonroad::Scenario& sc, const commonroad::PlanningProblem& pp, std::string run_dir,
                       const SimOptions& opt, VehicleRole role)
    : sc_(sc), pp_(pp), opt_(opt), role_(std::move(role)) {
  res_.scenario = sc.name;
  res_.benchmark_id = sc.benchmark_id;
  res_.planning_problem = pp_.id;
  res_.run_dir = std::move(run_dir);
}

bool VehicleRun::start() {
  if (pp_.goals.empty()) {
    end(RunOutcome::Error, "the planning problem has no goal state");
    return false;
  }
  if (const std::string err = setup(); !err.empty()) {
    if (!started_in_goal(err)) end(RunOutcome::Error, err);
    return false;
  }
  // Step 0 is judged like every other: a start inside an obstacle or off the road is
  // what it is, not a goal reached.
  if (const std::optional<RunOutcome> e = check_step(pp_.initial.step)) {
    end(*e, end_message_);
    return false;
  }
  return true;
}

PlannerConfig VehicleRun::with_role_size(PlannerConfig c) const {
  if (role_.length) c.vehicle.length = *role_.length;
  if (role_.width) c.vehicle.width = *role_.width;
  return c;
}

bool VehicleRun::started_in_goal(const std::string& why_no_drive) {
  // A start that already meets a goal needs no route (a test file without lanelets, or
  // one that starts far from its map): judged at step 0 like any start, it ends there.
  const EgoSample start{0.0, pp_.initial.x, pp_.initial.y, pp_.initial.theta, pp_.initial.v, pp_.initial.a, 0.0};
  if (!goal_reached(sc_, pp_, pp_.initial.step, start)) return false;
  cfg_ = with_role_size(opt_.config);
  ego_ = start;
  res_.ego = {ego_};
  res_.config = cfg_;
  judge_ = std::make_unique<RoadJudge>(sc_, opt_.road_tolerance);
  if (const std::optional<RunOutcome> e = check_step(pp_.initial.step)) {
    end(*e, end_message_);
  } else {
    res_.time_to_goal_s = 0.0;
    end(RunOutcome::GoalReached, "the initial state meets the goal; not driven (" + why_no_drive + ")");
  }
  return true;
}

bool VehicleRun::prepare(int step) {
  if (step >= pp_.initial.step + opt_.max_steps) {
    end(RunOutcome::Timeout, "max_steps reached");
  } else if (goal_reached(sc_, pp_, step, ego_)) {
    // Rounded to the nanosecond: steps x dt in binary is 3.3000000000000003 for 3.3 s.
    res_.time_to_goal_s = std::round((step - pp_.initial.step) * sc_.dt * 1e9) / 1e9;
    end(RunOutcome::GoalReached, "");
  } else if (step >= end_step_) {
    end(RunOutcome::Timeout, timeout_message(step));
  } else if (opt_.stop != nullptr && opt_.stop->load()) {
    end(RunOutcome::Interrupted, "stopped at step " + std::to_string(step));
  }
  return !ended_;
}

bool VehicleRun::plan(int step) {
  const PlanStatus st = plan_cycle(step);
  if (is_outcome(st)) return true;
  res_.steps = step - pp_.initial.step;
  char what[256];
  std::string why = describe(out_->error, what, sizeof what);
  // An obstacle's index means nothing to the user: name its CommonRoad id.
  const std::int32_t k = out_->error.index;
  if (std::string(out_->error.what != nullptr ? out_->error.what : "").rfind("obstacle", 0) == 0 && k >= 0 &&
      static_cast<std::size_t>(k) < obstacles_.size())
    why = std::string(out_->error.what) + " (obstacle " + std::to_string(obstacles_[static_cast<std::size_t>(k)].id) + ")";
  end(RunOutcome::Error, std::string("planner at step ") + std::to_string(step) + ": " + to_string(st) + ": " + why);
  return false;
}

bool VehicleRun::judge(int step) {
  rules_judge_->observe(step + 1, ego_);
  res_.rules = rules_judge_->counts();
  if (const std::optional<RunOutcome> e = check_step(step + 1)) end(*e, end_message_);
  return !ended_;
}

void VehicleRun::end(RunOutcome outcome, const std::string& message) {
  if (ended_) return;
  ended_ = true;
  res_.outcome = outcome;
  res_.message = message;
  if (opt_.exchange != nullptr) res_.exchange_summary = opt_.exchange->summary();
  res_.cycle_time_us_median = quantile(cycle_us_, 0.5);
  res_.cycle_time_us_max = quantile(cycle_us_, 1.0);
}

SimResult VehicleRun::result() { return std::move(res_); }

void VehicleRun::scene_changed() {
  scene_ = std::make_unique<SceneObstacles>(sc_, pp_);
  scene_->predict_with(predictor_.get());
}

double VehicleRun::desired_speed(int step) const {
  if (role_.desired_speeds.empty()) return std::max(v_des_, deadline_speed(step, {ego_.x, ego_.y}));
  const auto i = static_cast<std::size_t>(std::clamp(step - role_.speeds_from_step, 0, static_cast<int>(role_.desired_speeds.size()) - 1));
  return role_.desired_speeds[i];
}

/// Route, reference path and planner; an error message, or empty on success.
std::string VehicleRun::setup() {
  // Cruise speed: the initial speed, at least 8 m/s (the planner replaces it by the
  // middle of the goal's speed interval, PursuitConfig); the sampled speeds reach 5 m/s
  // beyond the faster of the two.
  v_des_ = std::max(pp_.initial.v, 8.0);
  for (const double v : role_.desired_speeds) v_des_ = std::max(v_des_, v);  // an agent's top recorded speed
  PlannerConfig base = opt_.config;
  // The car is simulated at the scenario's time step, which must be one the planner could
  // step at too: a step outside that is the file's, not the configuration's (issue 42:
  // timeStepSize 1e-9 was blamed on horizon.dt).
  base.horizon.dt = sc_.dt;
  if (ErrorDetail d{}; validate(base, d) != PlanStatus::Ok && std::string(d.what).rfind("horizon.dt must be", 0) == 0) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "the scenario's timeStepSize %g s: the car is simulated at the scenario's time step, and %s",
                  sc_.dt, d.what);
    return buf;
  }
  // The planner plans at the scenario's step, or at the configured one where the
  // scenario's is finer (sim/plan_sample.hpp).
  base.horizon.dt = planning_step(sc_.dt, opt_.config.horizon.dt);
  if (base.horizon.dt != sc_.dt) scene_->predict_every(base.horizon.dt);
  base = with_role_size(base);
  const double cruise =
      goal_cruise_speed(goal_region(pp_.goals[0], {}, pp_.initial.step, sc_.dt), base.pursuit, v_des_, base.vehicle.v_max);
  base.sampling.v_max = std::min(base.vehicle.v_max, std::max(base.sampling.v_max, cruise + kCruiseHeadroom));
  commonroad::Route route;
  if (std::string err = init_on_route(base, route); !err.empty()) return err;
  if (opt_.record_every_cycle && opt_.exchange == nullptr)
    append_run_frame(res_.cycle_record, res_.run_dir.empty() ? res_.scenario : res_.run_dir, cfg_, route.reference, route.left,
                     route.right);
  if (opt_.exchange != nullptr)
    if (std::string err = opt_.exchange->start(cfg_, route.reference, route.left, route.right); !err.empty())
      return "exchange: " + err;
  // Time-out: after the goals' time intervals (300 steps for a goal without one).
  for (const auto& g : pp_.goals)
    end_step_ = std::max(end_step_, g.time ? static_cast<int>(g.time->hi) : pp_.initial.step + 300);
  judge_ = std::make_unique<RoadJudge>(sc_, opt_.road_tolerance);
  if (opt_.prediction == PredictionSource::Model) {
    predictor_ = std::make_unique<LanePredictor>(sc_, opt_.prediction_settings);
    scene_->predict_with(predictor_.get());
  }
  Projection start{};
  planner_->reference_path().project(pp_.initial.x, pp_.initial.y, start);
  goal_slices_ = goal_slices(sc_, pp_.goals[0], planner_->reference_path(), start.s);
  if (opt_.traffic_rules) {
    rules_ = commonroad::RouteRules(sc_, route, planner_->reference_path());
    priorities_ = commonroad::RoutePriorities(sc_, route, planner_->reference_path());
  }
  // The judge sees the map's rules whether or not the planner obeys them (--ignore-rules).
  const commonroad::RouteRules judged = opt_.traffic_rules ? rules_ : commonroad::RouteRules(sc_, route, planner_->reference_path());
  rules_judge_ = std::make_unique<RulesJudge>(sc_, judged, planner_->reference_path(), 0.5 * cfg_.vehicle.length);
  ego_ = {0.0, pp_.initial.x, pp_.initial.y, pp_.initial.theta, pp_.initial.v, pp_.initial.a,
          initial_curvature(pp_.initial, planner_->limits().kappa_max)};
  res_.ego.push_back(ego_);
  rules_judge_->observe(pp_.initial.step, ego_);
  res_.rules = rules_judge_->counts();
  return "";
}

/// Finds the route and initialises the planner on it with `base` (cfg_ is what it ran
/// with); an error message, or empty on success.
std::string VehicleRun::init_on_route(const PlannerConfig& base, commonroad::Route& route) {
  PlanStatus st = PlanStatus::PathSelfIntersecting;
  // Beyond the goal, as far as a candidate gets over the horizon at the top sampled speed:
  // a candidate that runs past the path's end is rejected (OutsidePath), and a car that must
  // reach a goal near the route's end at speed had only the slow ones left (ZAM_Sandra-4213,
  // 6 s horizon at dt 0.2 s: 120 m at 20 m/s against a 60 m tail).
  const double reach = base.sampling.v_max * base.horizon.dt * static_cast<double>(base.horizon.steps);
  // A route that comes back near itself beyond the goal (a roundabout): a shorter tail.
  for (const double tail : {std::max(commonroad::kRouteTail, reach), 30.0, 15.0}) {
    if (st != PlanStatus::PathSelfIntersecting) break;
    try {
      route = commonroad::find_route(sc_, pp_, tail, base.sampling.v_max);
    } catch (const std::exception& e) {
      return std::string("route: ") + e.what();
    }
    cfg_ = base;
    st = init_planner(*planner_, cfg_, route);
  }
  // A tube narrower than the car fits, or none, or the route is longer than the planner
  // holds: a window onto the route instead.
  if ((st == PlanStatus::PathSelfIntersecting || st == PlanStatus::PathCapacity ||
       (st == PlanStatus::Ok && cfg_.reference.projection_width < kWindowTube)) &&
      open_route_window(base, route))
    st = PlanStatus::Ok;
  res_.config = cfg_;
  res_.reference = route.reference;
  res_.left = route.left;
  res_.right = route.right;
  return st == PlanStatus::Ok ? "" : reference_message(st, route);
}

/// Builds the input of cycle `step`, plans, and records the cycle.
PlanStatus VehicleRun::plan_cycle(int step) {
  follow_route_window();
  obstacles_ = scene_->at(step, cfg_.horizon.steps + 1, {ego_.x, ego_.y}, reach());
  // The cruise speed and the goal: the planner derives the speed, lateral target and
  // arrival target it drives with (PursuitConfig), as it does in `rtplan node`.
  PlannerInput in;
  in.ego = {ego_.x, ego_.y, ego_.theta, ego_.v, ego_.a, ego_.kappa};
  in.desired_speed = desired_speed(step);
  in.goal = goal_region(pp_.goals[0], goal_slices_, step, sc_.dt);
  Projection here{};
  planner_->reference_path().project(ego_.x, ego_.y, here);
  in.obstacles = obstacles_;
  const double half_length = 0.5 * cfg_.vehicle.length;
  rules_.observe(here.s + half_length, ego_.v);
  rules_.cycle(step, sc_.dt, here.s, half_length, cycle_rules_);
  in.rules = cycle_rules_.view();
  const bool recorded_now = step >= opt_.record_from && static_cast<int>(res_.recorded.size()) < opt_.record_cycles;
  if (recorded_now) {
    SimResult::RecordedInput rec{in, obstacles_, cycle_rules_.limits, cycle_rules_.lines, false, {}};
    rec.goal_in_horizon = prepare_goal(in.goal, cfg_.horizon.steps + 1, cfg_.horizon.dt, 0.0, 0.0).active;
    if (rec.goal_in_horizon) {
      rec.goal_slices.assign(in.goal.slices.begin(), in.goal.slices.end());
      rec.input.goal.slices = {};
    } else {
      rec.input.goal = {};
    }
    rec.input.rules = {};  // its spans end with the cycle: rec.limits and rec.lines own them
    res_.recorded.push_back(std::move(rec));
  }
  const auto t0 = std::chrono::steady_clock::now();
  const PlanStatus st = opt_.exchange != nullptr ? exchange_plan(in, step) : planner_->plan(in, *out_);
  cycle_us_.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  // A replay holds one run frame: the cycles of the first route window only.
  if (opt_.record_every_cycle && opt_.exchange == nullptr && !window_moved_)
    append_cycle_frame(res_.cycle_record, step, in, *out_, cycle_us_.back());
  res_.statuses.push_back(static_cast<int>(st));
  // A recorded input whose goal does not meet the horizon goes without it: it carries what
  // the planner derived from the goal instead (one that does is recorded whole).
  if (recorded_now && opt_.exchange == nullptr && !res_.recorded.back().goal_in_horizon) {
    PlannerInput& r = res_.recorded.back().input;
    r.desired_speed = out_->pursuit.desired_speed;
    r.lateral_target = out_->pursuit.lateral_target;
    r.target = out_->pursuit.target;
  }
  trace_cycle(step, st, in, here);
  if (is_outcome(st) && held_ == 0) record_cycle();
  return st;
}

/// What cycle `step` was asked (`in`, the ego at `here`) and what it chose.
void VehicleRun::trace_cycle(int step, PlanStatus st, const PlannerInput& in, const Projection& here) {
  CycleTrace t;
  t.step = step;
  t.status = static_cast<int>(st);
  t.s = here.s;
  t.d = here.d;
  t.kappa_r = here.ref.kappa;
  t.dkappa_r = here.ref.dkappa;
  t.v_des = in.desired_speed.value_or(cfg_.cost.desired_speed);
  t.d_target = in.lateral_target;
  t.target = in.target;
  if (const double limit = limit_at(in.rules, here.s, here.d); limit >= 0.0) t.speed_limit = limit;
  t.closed_lines = static_cast<int>(in.rules.stop_lines.size());
  const bool own = opt_.exchange == nullptr && is_outcome(st);
  if (own) {
    t.v_des = out_->pursuit.desired_speed;
    t.d_target = out_->pursuit.lateral_target;
    t.target = out_->pursuit.target;
    t.selected = out_->selected;
    if (out_->selected >= 0) {
      const Candidate& c = out_->candidates[static_cast<std::size_t>(out_->selected)];
      t.tau = c.tau;
      t.d_end = c.d_end;
      t.v_end = c.v_end;
    }
    t.cost = out_->cost;
    t.candidates = out_->candidate_count;
    t.feasible = out_->feasible_count;
    t.rejections = out_->rejections;
    t.blocking_obstacle = blocking_obstacle();
    t.rules_broken = out_->rules_broken;
    t.lines_passed = std::popcount(out_->stop_lines_passed);
  }
  res_.trace.push_back(t);
}

/// The plan through the exchange; a missed one, or a planner not (yet again) initialised,
/// keeps the previous trajectory (held_ counts the steps since it was planned, each counts
/// as a deadline miss); any other status without a trajectory is the planner's error.
PlanStatus VehicleRun::exchange_plan(const PlannerInput& in, int step) {
  Trajectory received;
  ExchangeResult r = opt_.exchange->plan(in, (step - pp_.initial.step) * sc_.dt, received);
  // A planner that restarted says NotInitialized until its reference path arrives again:
  // like a missed deadline, the car follows the plan it has.
  const bool no_plan = r.missed || r.status == PlanStatus::NotInitialized;
  if (no_plan && !out_->trajectory.empty()) {
    ++res_.deadline_misses;
    ++held_;
    return PlanStatus::Ok;
  }
  if (r.missed) out_->error.what = "no plan arrived before the first deadline";
  if (r.missed || !is_outcome(r.status)) {
    exchange_message_ = r.message;
    out_->error.what = exchange_message_.c_str();
    return r.missed ? PlanStatus::NotInitialized : r.status;
  }
  if (r.late) ++res_.deadline_misses;
  held_ = 0;
  out_->trajectory = received;
  out_->candidates = {};
  return r.status;
}

/// The CommonRoad id of the obstacle that most of this cycle's candidates collide with, -1 none.
int VehicleRun::blocking_obstacle() const {
  std::vector<int> hits(obstacles_.size(), 0);
  for (const Candidate& c : out_->candidates)
    if (c.reason == RejectReason::Collision && c.obstacle >= 0 && static_cast<std::size_t>(c.obstacle) < hits.size())
      ++hits[static_cast<std::size_t>(c.obstacle)];
  const auto most = std::max_element(hits.begin(), hits.end());
  return most == hits.end() || *most == 0 ? -1 : obstacles_[static_cast<std::size_t>(most - hits.begin())].id;
}

/// Keeps the chosen trajectory and every candidate (for the snapshot and the replay).
void VehicleRun::record_cycle() {
  const bool first = res_.candidates.empty();
  res_.plans.push_back({out_->trajectory});
  if (!role_.keep_candidates) return;
  res_.cycle_candidates.emplace_back();
  res_.cycle_costs.emplace_back();
  res_.cycle_reasons.emplace_back();
  for (std::size_t i = 0; i < out_->candidates.size(); ++i) {
    Trajectory t;
    planner_->candidate_trajectory(i, t);
    std::vector<Point2> xy;
    for (std::size_t j = 0; j < t.size(); j += 2) xy.push_back({t[j].x, t[j].y});
    res_.cycle_candidates.back().push_back(std::move(xy));
    res_.cycle_costs.back().push_back(out_->candidates[i].cost.total);
    res_.cycle_reasons.back().push_back(static_cast<std::uint8_t>(out_->candidates[i].reason));
    if (first) {
      res_.candidates.push_back(t);
      res_.candidate_costs.push_back(out_->candidates[i].cost.total);
    }
  }
}

/// The ego reaches step 1 of the plan (a perfect tracking controller).
void VehicleRun::advance(int step) {
  // The plan one scenario step on, or further along a held one (a missed deadline); at its
  // end, stop. On the planner's own grid that is a point of the plan, else between two.
  const Trajectory& plan = out_->trajectory;
  const bool on_grid = cfg_.horizon.dt == sc_.dt;
  const std::size_t index = std::min<std::size_t>(1 + held_, plan.size() - 1);
  const double t = static_cast<double>(1 + held_) * sc_.dt;
  const bool beyond = on_grid ? index < 1 + held_ : t > plan[plan.size() - 1].t;
  TrajectoryPoint next = on_grid ? plan[index] : plan_at(plan, t);
  if (beyond) next.v = next.a = 0.0;
  res_.max_abs_jerk = std::max(res_.max_abs_jerk, std::fabs(next.a - ego_.a) / sc_.dt);
  // The vehicle cannot steer beyond its limit: an emergency plan near a standstill can
  // carry a larger curvature, which the next cycle would reject as input.
  const double k = planner_->limits().kappa_max;
  // A step of the plan must move the car as far as its speeds drive it (a held plan's
  // end, where it stands, is the harness's doing, not the plan's).
  if (!beyond) {
    jump_from_ = ego_;
    const TrajectoryPoint from{0.0, ego_.x, ego_.y, ego_.theta, ego_.v, ego_.a, ego_.kappa};
    TrajectoryPoint to = next;
    to.t = sc_.dt;
    jump_ = motion_excess(from, to);
    step_accel_ = step_acceleration(from, to);
  }
  ego_ = {ego_.t + sc_.dt, next.x, next.y, next.theta, next.v, next.a, std::clamp(next.kappa, -k, k)};
  res_.ego.push_back(ego_);
  res_.max_abs_lat_accel = std::max(res_.max_abs_lat_accel, std::fabs(ego_.kappa * ego_.v * ego_.v));
  res_.steps = step + 1 - pp_.initial.step;
}

/// Collision, OffRoad or InvalidPlan (one that jumps) with end_message_ when the new state
/// ends the run, else none.
std::optional<RunOutcome> VehicleRun::check_step(int step) {
  const Proximity near = scene_->proximity(step, ego_, cfg_);
  if (near.distance) res_.min_obstacle_distance_m = std::min(res_.min_obstacle_distance_m.value_or(*near.distance), *near.distance);
  if (near.collided) {
    collided_with_ = near.collided_with;
    end_message_ = collision_message(step, near);
    return RunOutcome::Collision;
  }
  if (jump_ > 0.0) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "the plan moved the ego %.2f m in the step to %d where its speeds drive %.2f m (a jump)",
                  std::hypot(ego_.x - jump_from_.x, ego_.y - jump_from_.y), step,
                  0.5 * (std::fabs(jump_from_.v) + std::fabs(ego_.v)) * sc_.dt);
    end_message_ = buf;
    return RunOutcome::InvalidPlan;
  }
  // The tyres carry what the friction circle allows: a step that needs more is one no car
  // drives (the judge's slack covers a smooth motion's sampling, as the verifier's does).
  const double friction = cfg_.vehicle.friction_max;
  if (step_accel_ > friction * (1.0 + opt_.friction_slack)) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "the step to %d needs %.2f m/s^2 of acceleration, beyond the friction circle of %.2f m/s^2 "
                  "(vehicle.friction_max)",
                  step, step_accel_, friction);
    end_message_ = buf;
    return RunOutcome::InvalidPlan;
  }
  const double outside = judge_->outside(ego_.x, ego_.y, ego_.theta, cfg_.vehicle.length, cfg_.vehicle.width);
  if (outside > opt_.road_tolerance) {
    char buf[120];
    std::snprintf(buf, sizeof buf, "the footprint is %.2f m outside the lanelets at step %d", outside, step);
    end_message_ = buf;
    return RunOutcome::OffRoad;
  }
  return std::nullopt;
}

/// How far from the ego an obstacle can matter this cycle [m]: the farthest the ego can
/// drive in the horizon at v_max, its footprint's radius and the proximity cost's reach.
double VehicleRun::reach() const {
  const double horizon_s = cfg_.horizon.steps * cfg_.horizon.dt;
  return cfg_.vehicle.v_max * horizon_s + std::hypot(cfg_.vehicle.length / 2, cfg_.vehicle.width / 2) + cfg_.cost.prox_distance;
}

}  // namespace rtplan::sim
