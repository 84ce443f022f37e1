#include "sim/multi_agent.hpp"

#include <algorithm>
#include <limits>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <numbers>
#include <optional>
#include <thread>

#include "sim/plan_sample.hpp"
#include "sim/scene_obstacles.hpp"
#include "sim/vehicle_run.hpp"

namespace rtplan::sim {
namespace {

using commonroad::Obstacle;
using commonroad::PlanningProblem;
using commonroad::Scenario;

/// The obstacle types a planner for cars can drive.
constexpr const char* kAgentTypes[] = {"car", "truck", "bus", "motorcycle"};

bool candidate(const Obstacle& o) { return o.dynamic && !o.trajectory.empty(); }

/// The obstacles (indices into sc.obstacles) the selection asks for, in the scene's order;
/// `missing` gets the ids it names that are no such obstacle.
std::vector<std::size_t> chosen(const Scenario& sc, const PlanningProblem& pp, const AgentSelection& sel,
                                std::vector<int>& missing) {
  std::vector<std::size_t> all;
  for (std::size_t i = 0; i < sc.obstacles.size(); ++i)
    if (candidate(sc.obstacles[i]) && !is_ego_recording(sc.obstacles[i], pp)) all.push_back(i);
  if (sel.kind == AgentSelection::Kind::All) return all;
  if (sel.kind == AgentSelection::Kind::Ids) {
    std::vector<std::size_t> out;
    for (const int id : sel.ids) {
      const auto it = std::find_if(all.begin(), all.end(), [&](std::size_t i) { return sc.obstacles[i].id == id; });
      if (it == all.end()) missing.push_back(id);
      else if (std::find(out.begin(), out.end(), *it) == out.end()) out.push_back(*it);
    }
    std::sort(out.begin(), out.end());
    return out;
  }
  // The nearest to the ego's start, ties to the lower id.
  auto distance = [&](std::size_t i) { return std::hypot(sc.obstacles[i].initial.x - pp.initial.x, sc.obstacles[i].initial.y - pp.initial.y); };
  std::stable_sort(all.begin(), all.end(), [&](std::size_t a, std::size_t b) { return distance(a) < distance(b); });
  all.resize(std::min(all.size(), sel.count));
  std::sort(all.begin(), all.end());
  return all;
}

/// The speed of every recorded step from the initial one [m/s]: the record's, or where it
/// gives none (0 while the obstacle moves) the distance it moved over the step's time.
std::vector<double> recorded_speeds(const Obstacle& o, double dt) {
  std::vector<double> v{std::fabs(o.initial.v)};
  const commonroad::State* before = &o.initial;
  for (const commonroad::State& st : o.trajectory) {
    const int steps = std::max(1, st.step - before->step);
    const double moved = std::hypot(st.x - before->x, st.y - before->y) / (steps * dt);
    v.push_back(st.v != 0.0 ? std::fabs(st.v) : moved);
    before = &st;
  }
  return v;
}

/// An agent's problem: from its initial state to its record's last pose, a rectangle of
/// goal_length x goal_width along its heading, within goal_time of the record's end.
PlanningProblem agent_problem(const Obstacle& o, const AgentSelection& sel, double dt) {
  PlanningProblem p;
  p.id = o.id;
  p.initial = o.initial;
  const commonroad::State& last = o.trajectory.back();
  commonroad::GoalState g;
  const double window = std::round(sel.goal_time / dt);
  g.time = commonroad::Interval{std::max(static_cast<double>(o.initial.step + 1), last.step - window), last.step + window};
  commonroad::Shape area;
  area.kind = commonroad::Shape::Kind::Rectangle;
  area.length = sel.goal_length;
  area.width = sel.goal_width;
  area.center = {last.x, last.y};
  area.orientation = last.theta;
  g.shapes = {area};
  p.goals = {g};
  return p;
}

/// The first point of plan `a` within `reach` [m] of some point of plan `b` (the same time
/// grid) and that point of `b`; none when they never come that near.
std::optional<std::pair<std::size_t, std::size_t>> first_meeting(const Trajectory& a, const Trajectory& b, double reach) {
  const double r2 = reach * reach;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) {
      const double dx = a[i].x - b[j].x, dy = a[i].y - b[j].y;
      if (dx * dx + dy * dy < r2) return std::pair{i, j};
    }
  return std::nullopt;
}

/// Whether two headings [rad] are within `limit` [rad] of each other.
bool alike(double a, double b, double limit) {
  const double d = std::remainder(a - b, 2.0 * std::numbers::pi);
  return std::fabs(d) < limit;
}

/// Whether plans `a` and `b` can come within `reach` [m]: their boxes, grown by it, meet.
bool boxes_meet(const Trajectory& a, const Trajectory& b, double reach) {
  auto box = [](const Trajectory& t, double (&lo)[2], double (&hi)[2]) {
    lo[0] = hi[0] = t[0].x;
    lo[1] = hi[1] = t[0].y;
    for (std::size_t i = 1; i < t.size(); ++i) {
      lo[0] = std::min(lo[0], t[i].x), hi[0] = std::max(hi[0], t[i].x);
      lo[1] = std::min(lo[1], t[i].y), hi[1] = std::max(hi[1], t[i].y);
    }
  };
  double alo[2], ahi[2], blo[2], bhi[2];
  box(a, alo, ahi);
  box(b, blo, bhi);
  return alo[0] - reach < bhi[0] && blo[0] - reach < ahi[0] && alo[1] - reach < bhi[1] && blo[1] - reach < ahi[1];
}

/// f(0) .. f(n - 1) on `threads` threads (item i on thread i mod threads); what one throws
/// is thrown here once all are done.
template <typename F>
void in_parallel(std::size_t n, unsigned threads, F&& f) {
  if (threads <= 1 || n <= 1) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  const std::size_t k = std::min<std::size_t>(threads, n);
  std::vector<std::exception_ptr> errors(k);
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < k; ++t)
    pool.emplace_back([&, t] {
      try {
        for (std::size_t i = t; i < n; i += k) f(i);
      } catch (...) {
        errors[t] = std::current_exception();
      }
    });
  for (std::thread& th : pool) th.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

/// One vehicle of the run: the ego (agent == nullptr) or an agent.
struct Vehicle {
  std::unique_ptr<PlanningProblem> problem;  ///< stable: the run keeps a reference
  std::unique_ptr<VehicleRun> run;
  std::size_t obstacle = 0;  ///< its obstacle in the live scene
  std::size_t driven = 0;    ///< driven states in that obstacle's trajectory (after the initial one)
  bool started = false;
  bool settled = false;      ///< its end is in the scene
  bool recorded = false;     ///< an agent that could not start: it stays recorded
  AgentResult* agent = nullptr;
};

/// The vehicle's obstacle after it advanced to step + 1: its driven states, then its plan
/// from step + 2 on (what the others predict), at the scenario's steps of `dt` [s].
void show_plan(Obstacle& o, Vehicle& v, int step, double dt) {
  o.trajectory.resize(v.driven);
  const EgoSample& s = v.run->state();
  o.trajectory.push_back({step + 1, s.x, s.y, s.theta, s.v, s.a, std::nullopt});
  ++v.driven;
  const Trajectory& plan = v.run->last_plan();
  if (v.run->config().horizon.dt == dt) {
    for (std::size_t j = 2; j < plan.size(); ++j)
      o.trajectory.push_back({step + static_cast<int>(j), plan[j].x, plan[j].y, plan[j].theta, plan[j].v, plan[j].a, std::nullopt});
    return;
  }
  // A plan on a coarser grid than the scenario's (sim/plan_sample.hpp): where it is at each step.
  for (int j = 2; plan.size() > 0 && j * dt <= plan[plan.size() - 1].t; ++j) {
    const TrajectoryPoint p = plan_at(plan, j * dt);
    o.trajectory.push_back({step + j, p.x, p.y, p.theta, p.v, p.a, std::nullopt});
  }
}

/// The vehicle's obstacle once its run ended: gone after its goal or its goal's time (as a
/// record that ends: a late car does not freeze in the road), else (a collision, off the
/// road, an error) standing where it ended up to step `until`.
void settle(Obstacle& o, Vehicle& v, int until) {
  o.trajectory.resize(v.driven);
  if (v.run->outcome() == RunOutcome::GoalReached || v.run->outcome() == RunOutcome::Timeout) return;
  commonroad::State last = o.trajectory.empty() ? o.initial : o.trajectory.back();
  last.v = last.a = 0.0;
  for (int k = last.step + 1; k <= until; ++k) {
    last.step = k;
    o.trajectory.push_back(last);
  }
}

/// The obstacle that stands for the ego in the agents' scene: a box of the configured
/// size from the ego's initial state, its id above every id of the scenario.
Obstacle ego_as_obstacle(const Scenario& sc, const PlanningProblem& pp, const PlannerConfig& cfg) {
  Obstacle o;
  o.id = pp.id;
  for (const Obstacle& x : sc.obstacles) o.id = std::max(o.id, x.id);
  // (Lanelet ids beyond the 32 bits of an obstacle's cannot be its id anyway.)
  for (const auto& [id, l] : sc.lanelets)
    if (id <= std::numeric_limits<int>::max()) o.id = std::max(o.id, static_cast<int>(id));
  ++o.id;
  o.dynamic = true;
  o.type = "car";
  o.shapes = {commonroad::Shape{}};
  o.shapes[0].length = cfg.vehicle.length;
  o.shapes[0].width = cfg.vehicle.width;
  o.initial = pp.initial;
  return o;
}

/// The run's steps over the live scene (see the header): every vehicle plans from one
/// snapshot, advances, the snapshot follows, every vehicle is judged.
class Lockstep {
public:
  Lockstep(const Scenario& sc, std::size_t index, const SimOptions& opt) : opt_(opt), sel_(*opt.agents), agent_opt_(opt), m_{{}, sc} {
    const PlanningProblem& pp = sc.problems.at(index);
    // The ego's own recordings go: the agents would see the ego twice.
    std::erase_if(m_.scene.obstacles, [&](const Obstacle& o) { return is_ego_recording(o, pp); });
    std::vector<int> missing;
    const std::vector<std::size_t> picked = chosen(m_.scene, pp, sel_, missing);
    m_.scene.obstacles.push_back(ego_as_obstacle(m_.scene, pp, opt.config));  // no reallocation after this: runs keep pointers
    ego_id_ = m_.scene.obstacles.back().id;
    agents_.reserve(picked.size() + missing.size());  // no reallocation: the vehicles point at their rows
    agent_opt_.agents.reset();
    agent_opt_.exchange = nullptr;
    agent_opt_.record_cycles = 0;
    agent_opt_.record_every_cycle = false;
    add_ego(pp, run_dir(sc, index));
    for (const std::size_t i : picked) add_agent(i);
    for (const int id : missing) {
      AgentResult& a = agents_.emplace_back();
      a.id = id;
      a.message = "no dynamic obstacle with this id";
    }
    // Every live vehicle may drive at up to v_max: every run keeps it in view accordingly.
    for (Vehicle& v : vehicles_)
      for (const Vehicle& other : vehicles_) v.run->assume_speed(m_.scene.obstacles[other.obstacle].id, opt.config.vehicle.v_max);
  }

  MultiAgentRun run() {
    int first = vehicles_[0].problem->initial.step;
    for (const Vehicle& v : vehicles_) first = std::min(first, v.problem->initial.step);
    int step = first;
    // A vehicle that stands stays to the end of the last step any run can reach, and a horizon.
    // (The scenario's steps a plan covers: more where the planner plans on a coarser grid.)
    const double plan_dt = planning_step(m_.scene.dt, opt_.config.horizon.dt);
    const int steps = static_cast<int>(opt_.config.horizon.steps);
    const int covered = plan_dt == m_.scene.dt ? steps : static_cast<int>(std::ceil(steps * plan_dt / m_.scene.dt));
    until_ = first + opt_.max_steps + 1 + covered;
    for (; running() && step < first + opt_.max_steps + 1; ++step) {
      if (!start_due(step)) break;  // no run of the ego: nothing to drive it with
      const auto t0 = std::chrono::steady_clock::now();  // the planning step proper, without the starts
      advance_all(step);
      step_ms_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    collect(step);
    m_.ego = vehicles_[0].run->result();
    m_.ego.agents = std::move(agents_);
    m_.ego.throughput = throughput();
    m_.scene.obstacles.pop_back();  // the ego: the run's files draw it themselves
    return std::move(m_);
  }

private:
  void add_ego(const PlanningProblem& pp, std::string dir) {
    Vehicle& v = vehicles_.emplace_back();
    v.problem = std::make_unique<PlanningProblem>(pp);
    v.obstacle = m_.scene.obstacles.size() - 1;
    VehicleRole role;
    role.ego_obstacle = ego_id_;
    v.run = std::make_unique<VehicleRun>(m_.scene, *v.problem, std::move(dir), opt_, role);
  }

  /// Obstacle `i` as an agent, or as a row that says why it stays recorded.
  void add_agent(std::size_t i) {
    const Obstacle& o = m_.scene.obstacles[i];
    AgentResult& a = agents_.emplace_back();
    a.id = o.id;
    a.type = o.type;
    a.message = agent_refusal(o, sel_);
    if (!a.message.empty()) {
      a.message += ": stays recorded";
      return;
    }
    VehicleRole role;
    role.desired_speeds = recorded_speeds(o, m_.scene.dt);
    role.speeds_from_step = o.initial.step;
    role.keep_candidates = false;
    role.length = o.shapes[0].length;
    role.width = o.shapes[0].width;
    role.name = "agent";
    role.ego_obstacle = ego_id_;
    Vehicle& v = vehicles_.emplace_back();
    v.problem = std::make_unique<PlanningProblem>(agent_problem(o, sel_, m_.scene.dt));
    v.obstacle = i;
    v.agent = &a;
    v.run = std::make_unique<VehicleRun>(m_.scene, *v.problem, "", agent_opt_, std::move(role));
  }

  bool running() const {
    return std::any_of(vehicles_.begin(), vehicles_.end(), [](const Vehicle& v) { return !v.started || v.run->running(); });
  }

  /// Starts the vehicles whose first step `step` is; false: the ego could not start.
  bool start_due(int step) {
    for (Vehicle& v : vehicles_) {
      if (v.started || v.problem->initial.step != step) continue;
      v.started = true;
      const bool ok = v.run->start();
      if (v.agent == nullptr && !ok) return !(ego_failed_ = true);
      if (ok || v.agent == nullptr) continue;
      // No route, or a start off the road or in another vehicle: it stays recorded.
      v.agent->message = v.run->message() + ": stays recorded";
      v.recorded = v.settled = true;
    }
    return true;
  }

  /// One step of every running vehicle, each phase for all before the next.
  void advance_all(int step) {
    std::vector<Vehicle*> live;
    for (Vehicle& v : vehicles_)
      if (v.started && v.run->running()) live.push_back(&v);
    if (sel_.right_of_way) give_way(live);
    // Planning and judging read the snapshot only: each vehicle on any thread, the same result.
    std::vector<char> planned(live.size(), 0);
    in_parallel(live.size(), opt_.agent_threads, [&](std::size_t i) {
      planned[i] = live[i]->run->prepare(step) && live[i]->run->plan(step) ? 1 : 0;
    });
    for (std::size_t i = 0; i < live.size(); ++i)
      if (planned[i] != 0) {
        ++work_.vehicle_cycles;
        work_.candidates += live[i]->run->candidate_count();
      }
    for (Vehicle* v : live)  // the snapshot changes: one vehicle after the other
      if (v->run->running()) {
        v->run->advance(step);
        show_plan(m_.scene.obstacles[v->obstacle], *v, step, m_.scene.dt);
      }
    in_parallel(live.size(), opt_.agent_threads, [&](std::size_t i) {
      if (live[i]->run->running()) live[i]->run->judge(step);
    });
    for (Vehicle* v : live)
      if (!v->run->running()) {
        settle(m_.scene.obstacles[v->obstacle], *v, until_);
        v->settled = true;
      }
  }

  /// Who goes first where two last plans meet (within the two footprints' radii): the one
  /// the signs of their approaches give the right of way (RoutePriorities), else the one
  /// that reaches the meeting first, at a tie the lower obstacle id. It predicts the other
  /// to hold its position (the other yields); the other sees its plan. Without this, two
  /// vehicles whose routes cross each slow down for the other's plan, and neither goes.
  void give_way(const std::vector<Vehicle*>& live) {
    std::vector<std::vector<int>> holds(live.size());
    for (std::size_t i = 0; i < live.size(); ++i)
      for (std::size_t j = i + 1; j < live.size(); ++j) {
        const Trajectory &a = live[i]->run->last_plan(), &b = live[j]->run->last_plan();
        if (a.empty() || b.empty()) continue;
        const double reach = radius(*live[i]) + radius(*live[j]);
        if (!boxes_meet(a, b, reach)) continue;
        const auto ma = first_meeting(a, b, reach);
        if (!ma) continue;
        // One behind the other in about the same direction: the follower sees the leader's
        // plan, the leader has nothing to yield to (a "hold" would stop the follower).
        if (alike(a[ma->first].theta, b[ma->second].theta, sel_.same_direction)) continue;
        const std::size_t ka = ma->first, kb = first_meeting(b, a, reach)->first;  // they meet: both have a first point
        const int ia = m_.scene.obstacles[live[i]->obstacle].id, ib = m_.scene.obstacles[live[j]->obstacle].id;
        // The signs first (issue 40: the right of way of the map), then the first to arrive.
        const std::optional<bool> by_sign = commonroad::goes_first(live[i]->run->approach_rank(a[ka].s), a[ka].theta,
                                                                   live[j]->run->approach_rank(b[kb].s), b[kb].theta);
        if (by_sign) ++work_.yields_by_sign;
        const bool a_first = by_sign ? *by_sign : ka < kb || (ka == kb && ia < ib);
        holds[a_first ? i : j].push_back(a_first ? ib : ia);
      }
    for (std::size_t i = 0; i < live.size(); ++i) live[i]->run->hold(std::move(holds[i]));
  }

  static double radius(const Vehicle& v) { return std::hypot(v.run->config().vehicle.length / 2, v.run->config().vehicle.width / 2); }

  /// Each agent's row from its run (ended at `step` if it still ran).
  void collect(int step) {
    for (Vehicle& v : vehicles_) {
      if (v.agent == nullptr || v.recorded) continue;
      if (ego_failed_ || !v.started) {
        v.agent->message = ego_failed_ ? "not driven: the ego's run did not start" : "not driven: the run ended before its start";
        continue;
      }
      v.run->end(RunOutcome::Timeout, "the multi-agent run ended at step " + std::to_string(step));
      SimResult r = v.run->result();
      AgentResult& a = *v.agent;
      a.driven = true;
      a.outcome = r.outcome;
      a.message = r.message;
      a.steps = r.steps;
      a.time_to_goal_s = r.time_to_goal_s;
      a.states = std::move(r.ego);
      a.first_step = v.problem->initial.step;
      for (const auto& p : r.plans) {
        std::vector<Point2> pts;
        for (std::size_t j = 0; j < p[0].size(); j += 2) pts.push_back({p[0][j].x, p[0][j].y});
        a.plans.push_back(std::move(pts));
      }
    }
  }

  AgentThroughput throughput() {
    AgentThroughput t = work_;
    t.vehicles = 1 + static_cast<std::size_t>(std::count_if(m_.ego.agents.begin(), m_.ego.agents.end(), [](const AgentResult& a) { return a.driven; }));
    for (const double ms : step_ms_) t.plan_s += ms / 1000.0;
    std::sort(step_ms_.begin(), step_ms_.end());
    if (!step_ms_.empty()) {
      t.step_ms_median = step_ms_[step_ms_.size() / 2];
      t.step_ms_max = step_ms_.back();
    }
    return t;
  }

  const SimOptions& opt_;
  const AgentSelection& sel_;
  SimOptions agent_opt_;  ///< the agents': in-process, no recording
  MultiAgentRun m_;
  int ego_id_ = 0;
  std::vector<AgentResult> agents_;
  std::vector<Vehicle> vehicles_;  ///< the ego first
  AgentThroughput work_{};
  std::vector<double> step_ms_;
  int until_ = 0;  ///< the last step a standing vehicle must be in the scene
  bool ego_failed_ = false;
};

}  // namespace

std::string agent_refusal(const Obstacle& o, const AgentSelection& sel) {
  if (std::find(std::begin(kAgentTypes), std::end(kAgentTypes), o.type) == std::end(kAgentTypes))
    return "a " + (o.type.empty() ? std::string("obstacle of no type") : o.type) + ", not a car, truck, bus or motorcycle";
  const bool one_box = o.shapes.size() == 1 && o.shapes[0].kind == commonroad::Shape::Kind::Rectangle &&
                       o.shapes[0].center.x == 0.0 && o.shapes[0].center.y == 0.0 && o.shapes[0].orientation == 0.0;
  if (!one_box) return "its shape is not one rectangle about its position";
  if (o.trajectory.size() < sel.min_record_steps)
    return "its record has " + std::to_string(o.trajectory.size()) + " steps, fewer than " + std::to_string(sel.min_record_steps);
  return "";
}

MultiAgentRun run_multi_agent(const Scenario& sc, std::size_t index, const SimOptions& opt) {
  if (!opt.agents) return {run_closed_loop(sc, index, opt), sc};
  return Lockstep(sc, index, opt).run();
}

}  // namespace rtplan::sim
