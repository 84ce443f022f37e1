#include "sim/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <memory>

#include "commonroad/route.hpp"
#include "rtplan/geometry.hpp"
#include "rtplan/portable_math.hpp"

namespace rtplan::sim {
namespace {

using commonroad::Scenario;

bool angle_in(double theta, const commonroad::Interval& iv) {
  // Orientations are not normalised: try theta + 2 pi k.
  for (int k = -3; k <= 3; ++k)
    if (iv.contains(theta + 2.0 * M_PI * k)) return true;
  return false;
}

/// Some files also record the ego as a dynamic obstacle (same initial state as the
/// planning problem); it is not an obstacle of the ego.
bool is_ego_recording(const commonroad::Obstacle& o, const commonroad::PlanningProblem& pp) {
  return o.dynamic && o.initial.step == pp.initial.step && std::hypot(o.initial.x - pp.initial.x, o.initial.y - pp.initial.y) < 0.05;
}

/// The convex hull of `pts` (counter-clockwise, monotone chain).
std::vector<Point2> convex_hull(std::vector<Point2> pts) {
  std::sort(pts.begin(), pts.end(), [](Point2 a, Point2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  auto cross = [](Point2 o, Point2 a, Point2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
  std::vector<Point2> h;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = h.size();
    for (const Point2& p : pts) {
      while (h.size() >= base + 2 && cross(h[h.size() - 2], h.back(), p) <= 0) h.pop_back();
      h.push_back(p);
    }
    h.pop_back();
    std::reverse(pts.begin(), pts.end());
  }
  return h;
}

/// A shape given by points in the obstacle frame: its convex hull, or its bounding circle
/// when the hull has more than kMaxPolygonVertices vertices.
void set_polygon_shape(const std::vector<Point2>& local, rtplan::ObstacleShape& shape) {
  const std::vector<Point2> h = convex_hull(local);
  if (h.size() >= 3 && h.size() <= kMaxPolygonVertices) {
    shape.type = ShapeType::Polygon;
    shape.vertices.clear();
    for (const Point2& p : h) shape.vertices.push_back(p);
    return;
  }
  double rad = 0.0;
  for (const Point2& p : local) rad = std::max(rad, std::hypot(p.x, p.y));
  shape.type = ShapeType::Circle;
  shape.radius = std::max(rad, 0.1);
}

/// One set-based prediction entry as an obstacle that exists at step i of the horizon only.
rtplan::Obstacle occupancy_obstacle(int id, const std::vector<Point2>& world, std::size_t i) {
  Point2 c{0.0, 0.0};
  for (const Point2& p : world) c = {c.x + p.x / world.size(), c.y + p.y / world.size()};
  std::vector<Point2> local;
  for (const Point2& p : world) local.push_back({p.x - c.x, p.y - c.y});
  rtplan::Obstacle r;
  r.id = id;
  set_polygon_shape(local, r.shape);
  r.prediction.push_back({c.x, c.y, 0.0});
  r.current = {c.x, c.y, 0.0};
  r.first_step = r.last_step = static_cast<std::uint8_t>(i);
  return r;
}

/// The rtplan obstacles of step `step`: one per CommonRoad shape, predictions from the
/// record; an obstacle known only by its occupancy set gives one obstacle per entry.
std::vector<rtplan::Obstacle> obstacles_at(const Scenario& sc, const commonroad::PlanningProblem& pp, int step,
                                           std::size_t points, Point2 ego) {
  std::vector<std::pair<double, rtplan::Obstacle>> all;
  for (const commonroad::Obstacle& o : sc.obstacles) {
    if (is_ego_recording(o, pp)) continue;
    const auto now = o.at(step);
    if (!now) {
      for (std::size_t i = 0; i < points && !o.occupancies.empty(); ++i)
        for (const auto& world : o.occupied_at(step + static_cast<int>(i)))
          all.push_back({std::hypot(world[0].x - ego.x, world[0].y - ego.y), occupancy_obstacle(o.id, world, i)});
      continue;
    }
    for (const commonroad::Shape& s : o.shapes) {
      rtplan::Obstacle r;
      r.id = o.id;
      const bool centred = s.center.x == 0.0 && s.center.y == 0.0 && s.orientation == 0.0;
      if (s.kind == commonroad::Shape::Kind::Rectangle && centred) {
        r.shape.type = ShapeType::Rectangle;
        r.shape.length = s.length;
        r.shape.width = s.width;
      } else if (s.kind == commonroad::Shape::Kind::Circle && centred) {
        r.shape.type = ShapeType::Circle;
        r.shape.radius = s.radius;
      } else {
        set_polygon_shape(commonroad::place_shapes({s}, 0.0, 0.0, 0.0)[0], r.shape);
      }
      commonroad::State last = *now;
      for (std::size_t i = 0; i < points; ++i) {
        if (const auto st = o.at(step + static_cast<int>(i))) last = *st;
        r.prediction.push_back({last.x, last.y, last.theta});
      }
      r.current = {now->x, now->y, now->theta};
      r.speed = now->v;
      all.push_back({std::hypot(now->x - ego.x, now->y - ego.y), r});
    }
  }
  // The nearest kMaxObstacles when there are more.
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<rtplan::Obstacle> out;
  for (std::size_t i = 0; i < all.size() && i < kMaxObstacles; ++i) out.push_back(all[i].second);
  return out;
}

/// Smallest distance between the ego footprint and any obstacle at `step`; -1 without obstacles.
double obstacle_distance(const Scenario& sc, const commonroad::PlanningProblem& pp, int step, const EgoSample& e,
                         const PlannerConfig& cfg, bool& collided) {
  Point2 ego[4];
  box_corners({e.x, e.y, std::cos(e.theta), std::sin(e.theta), cfg.vehicle.length / 2, cfg.vehicle.width / 2}, ego);
  double best = -1.0;
  collided = false;
  for (const commonroad::Obstacle& o : sc.obstacles) {
    if (is_ego_recording(o, pp)) continue;
    for (const auto& poly : o.occupied_at(step)) {
      if (polygons_intersect(ego, 4, poly.data(), poly.size())) collided = true;
      double d = std::numeric_limits<double>::infinity();
      for (const Point2& p : poly) d = std::min(d, point_polygon_distance(p, ego, 4));
      for (const Point2& p : ego) d = std::min(d, point_polygon_distance(p, poly.data(), poly.size()));
      if (collided) d = 0.0;
      best = best < 0 ? d : std::min(best, d);
    }
  }
  return best;
}

/// Where and when the goal is to be reached along the reference path.
struct GoalTarget {
  double s = -1.0;        ///< arc length of the goal's middle [m], -1 unknown
  double d = 0.0;         ///< its lateral offset from the reference path [m]
  double t = -1.0;        ///< middle of the goal's time interval since the start [s], -1 none
  double step_lo = -1.0, step_hi = -1.0;  ///< the goal's time interval [time steps], -1 none
  double v_lo = 0.0, v_hi = 1e9;  ///< goal velocity interval [m/s]
};

GoalTarget goal_target(const Scenario& sc, const commonroad::PlanningProblem& pp, const ReferencePath& path,
                       const std::vector<int>& route) {
  GoalTarget g;
  if (pp.goals.empty()) return g;
  const commonroad::GoalState& goal = pp.goals[0];
  if (goal.time) {
    g.t = (0.5 * (goal.time->lo + goal.time->hi) - pp.initial.step) * sc.dt;
    g.step_lo = goal.time->lo;
    g.step_hi = goal.time->hi;
  }
  if (goal.velocity) {
    g.v_lo = goal.velocity->lo;
    g.v_hi = goal.velocity->hi;
  }
  const std::optional<Point2> c = commonroad::goal_point(sc, pp, route);
  Projection p;
  if (c && path.project(c->x, c->y, p) == PlanStatus::Ok) {
    g.s = p.s;
    g.d = p.d;
  }
  return g;
}

/// The cruise speed `fallback`, replaced by the speed that reaches the goal's middle at the
/// middle of its time window while that window lies ahead, and kept within the goal's
/// velocity interval for the last 2.5 s before the goal.
double desired_speed(const GoalTarget& g, const ReferencePath& path, const EgoSample& e, double t, double fallback, double v_cap) {
  Projection p;
  if (g.s < 0.0 || path.project(e.x, e.y, p) != PlanStatus::Ok) return fallback;
  const double remaining_s = g.s - p.s;
  double v = fallback;
  // Re-evaluated every cycle, so this is a feedback law: late means faster, early slower.
  if (g.t > 0.0 && g.t - t > 0.5) v = std::max(0.0, remaining_s) / (g.t - t);
  if (remaining_s < std::max(25.0, 2.5 * e.v)) v = std::clamp(v, g.v_lo, std::min(g.v_hi, v_cap));
  return std::clamp(v, 0.0, v_cap);
}

/// Initialises the planner on the route, relaxing the reference preparation step by step
/// when the centre lines need it: more smoothing for kinks, then a filter that cuts tight
/// corners (from 4 m up again), a narrower projection tube for
/// a route that comes back near itself, a coarser step for a long route, and last a higher
/// curvature bound. Each retry is reported in the result message by the caller.
PlanStatus init_planner(Planner& planner, PlannerConfig& cfg, const commonroad::Route& route) {
  PlanStatus st = PlanStatus::InvalidConfig;
  for (int attempt = 0; attempt < 16; ++attempt) {
    st = planner.init(cfg, route.reference, route.left, route.right);
    if (st == PlanStatus::PathCurvatureTooHigh && cfg.reference.smoothing_length < 16.0) {
      cfg.reference.smoothing_length *= 2.0;
    } else if (st == PlanStatus::PathCurvatureTooHigh && cfg.reference.keep_curves != 0) {
      cfg.reference.keep_curves = 0;
      cfg.reference.smoothing_length = 4.0;
    } else if (st == PlanStatus::PathCurvatureTooHigh && cfg.reference.smoothing_length < 32.0) {
      cfg.reference.smoothing_length *= 2.0;
    } else if (st == PlanStatus::PathCurvatureTooHigh && cfg.reference.kappa_max < 0.19) {
      cfg.reference.kappa_max = 0.19;
      cfg.reference.projection_width = std::min(cfg.reference.projection_width, 5.0);
    } else if (st == PlanStatus::PathSelfIntersecting && cfg.reference.projection_width > 1.5) {
      cfg.reference.projection_width -= 1.0;
    } else if (st == PlanStatus::PathCapacity && cfg.reference.ds < 2.0 && cfg.reference.kappa_max * cfg.reference.ds * 2 <= 0.2) {
      cfg.reference.ds *= 2.0;
    } else {
      break;
    }
  }
  return st;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

}  // namespace

namespace {

/// The conditions of goal state g that `e` misses at `step`, as " time velocity(..) ..."; empty if none.
std::string unmet(const Scenario& sc, const commonroad::GoalState& g, int step, const EgoSample& e) {
  std::string f;
  if (g.time && !g.time->contains(step)) f += " time";
  if (g.velocity && !g.velocity->contains(e.v)) f += " velocity(" + std::to_string(e.v) + ")";
  if (g.orientation && !angle_in(e.theta, *g.orientation)) f += " orientation(" + std::to_string(e.theta) + ")";
  bool position = g.lanelets.empty() && g.shapes.empty();
  for (int id : g.lanelets) position |= commonroad::point_in_polygon({e.x, e.y}, sc.lanelets.at(id).polygon());
  for (const auto& poly : commonroad::place_shapes(g.shapes, 0.0, 0.0, 0.0))
    position |= commonroad::point_in_polygon({e.x, e.y}, poly);
  if (!position) f += " position";
  return f;
}

}  // namespace

std::string goal_failures(const Scenario& sc, const commonroad::PlanningProblem& pp, int step, const EgoSample& e) {
  std::string out;
  for (const commonroad::GoalState& g : pp.goals) out += (out.empty() ? "" : ";") + unmet(sc, g, step, e);
  return out;
}

bool goal_reached(const Scenario& sc, const commonroad::PlanningProblem& pp, int step, const EgoSample& e) {
  for (const commonroad::GoalState& g : pp.goals)
    if (unmet(sc, g, step, e).empty()) return true;
  return false;
}

namespace {

/// One closed-loop run, in steps: set up the route and the planner, then per cycle build
/// the input, plan, record, advance the ego and check what ended.
class Run {
public:
  Run(const Scenario& sc, std::size_t index, const SimOptions& opt)
      : sc_(sc), pp_(sc.problems.at(index)), opt_(opt) {
    res_.scenario = sc.name;
    res_.benchmark_id = sc.benchmark_id;
    res_.planning_problem = pp_.id;
  }

  SimResult execute() {
    if (pp_.goals.empty()) return finish("error", "the planning problem has no goal state");
    if (const std::string err = setup(); !err.empty()) return finish("error", err);
    for (int step = pp_.initial.step; step < pp_.initial.step + opt_.max_steps; ++step) {
      if (goal_reached(sc_, pp_, step, ego_)) {
        res_.time_to_goal_s = (step - pp_.initial.step) * sc_.dt;
        return finish("goal_reached", "");
      }
      if (step >= end_step_) return finish("timeout", timeout_message(step));
      const PlanStatus st = plan_cycle(step);
      if (!is_outcome(st)) {
        res_.steps = step - pp_.initial.step;
        return finish("error", std::string("planner at step ") + std::to_string(step) + ": " + to_string(st) + ": " +
                                   out_->error.what);
      }
      advance(step);
      if (const std::string end = check_step(step + 1); !end.empty()) return finish(end, end_message_);
    }
    return finish("timeout", "max_steps reached");
  }

private:
  /// The goal's middle as the planner's arrival target once its time window is within the
  /// horizon: arrive inside the window at the desired speed within the goal's interval.
  LongitudinalTarget arrival_target(int step, double v_des) const {
    LongitudinalTarget t;
    const double horizon = cfg_.horizon.dt * static_cast<double>(cfg_.horizon.steps);
    const double t_lo = std::max(0.0, (target_.step_lo - step) * sc_.dt);
    const double t_hi = (target_.step_hi - step) * sc_.dt;
    if (target_.s < 0.0 || target_.step_lo < 0.0 || t_hi < sc_.dt || t_lo > horizon ||
        target_.s > planner_->reference_path().length())
      return t;
    t.s = target_.s;
    t.t_lo = t_lo;
    t.t_hi = t_hi;
    t.v = std::clamp(v_des, target_.v_lo, std::min(target_.v_hi, cfg_.vehicle.v_max));
    return t;
  }

  /// Route, reference path and planner; an error message, or empty on success.
  std::string setup() {
    commonroad::Route route;
    try {
      route = commonroad::find_route(sc_, pp_);
    } catch (const std::exception& e) {
      return std::string("route: ") + e.what();
    }
    // Desired speed: the middle of the goal's velocity interval, else the initial speed.
    v_des_ = std::max(pp_.initial.v, 8.0);
    for (const auto& g : pp_.goals)
      if (g.velocity) v_des_ = std::clamp(0.5 * (g.velocity->lo + g.velocity->hi), 1.0, opt_.config.vehicle.v_max);
    PlannerConfig base = opt_.config;
    base.horizon.dt = sc_.dt;
    base.sampling.v_max = std::min(base.vehicle.v_max, std::max(base.sampling.v_max, v_des_ + 5.0));
    cfg_ = base;
    PlanStatus st = init_planner(*planner_, cfg_, route);
    // A route that comes back near itself beyond the goal (a roundabout): a shorter tail.
    for (double tail : {30.0, 15.0}) {
      if (st != PlanStatus::PathSelfIntersecting) break;
      route = commonroad::find_route(sc_, pp_, tail);
      cfg_ = base;
      st = init_planner(*planner_, cfg_, route);
    }
    res_.config = cfg_;
    res_.reference = route.reference;
    res_.left = route.left;
    res_.right = route.right;
    if (st != PlanStatus::Ok) return std::string("reference path: ") + to_string(st) + ": " + planner_->last_error().what;
    if (opt_.exchange != nullptr)
      if (std::string err = opt_.exchange->start(cfg_, route.reference, route.left, route.right); !err.empty())
        return "exchange: " + err;
    // Time-out: after the goals' time intervals (300 steps for a goal without one).
    for (const auto& g : pp_.goals)
      end_step_ = std::max(end_step_, g.time ? static_cast<int>(g.time->hi) : pp_.initial.step + 300);
    target_ = goal_target(sc_, pp_, planner_->reference_path(), route.lanelets);
    ego_ = {0.0, pp_.initial.x, pp_.initial.y, pp_.initial.theta, pp_.initial.v, pp_.initial.a, 0.0};
    res_.ego.push_back(ego_);
    return "";
  }

  /// Builds the input of cycle `step`, plans, and records the cycle.
  PlanStatus plan_cycle(int step) {
    obstacles_ = obstacles_at(sc_, pp_, step, cfg_.horizon.steps + 1, {ego_.x, ego_.y});
    PlannerInput in;
    in.ego = {ego_.x, ego_.y, ego_.theta, ego_.v, ego_.a, ego_.kappa};
    in.desired_speed = desired_speed(target_, planner_->reference_path(), ego_, (step - pp_.initial.step) * sc_.dt, v_des_,
                                     cfg_.sampling.v_max);
    // Within 80 m of a goal that lies beside the reference path, aim at its offset.
    Projection here;
    if (target_.s >= 0.0 && planner_->reference_path().project(ego_.x, ego_.y, here) == PlanStatus::Ok &&
        target_.s - here.s < 80.0)
      in.lateral_target = std::clamp(target_.d, -0.8 * cfg_.reference.projection_width, 0.8 * cfg_.reference.projection_width);
    in.target = arrival_target(step, in.desired_speed);
    in.obstacles = obstacles_;
    if (static_cast<int>(res_.recorded.size()) < opt_.record_cycles) res_.recorded.push_back({in, obstacles_});
    const auto t0 = std::chrono::steady_clock::now();
    const PlanStatus st = opt_.exchange != nullptr ? exchange_plan(in, step) : planner_->plan(in, *out_);
    cycle_us_.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    res_.statuses.push_back(static_cast<int>(st));
    if (is_outcome(st) && held_ == 0) record_cycle();
    return st;
  }

  /// The plan through the exchange; a missed one keeps the previous trajectory (held_ counts
  /// the steps since it was planned), a status without a trajectory is the planner's error.
  PlanStatus exchange_plan(const PlannerInput& in, int step) {
    Trajectory received;
    ExchangeResult r = opt_.exchange->plan(in, (step - pp_.initial.step) * sc_.dt, received);
    if (r.missed && !out_->trajectory.empty()) {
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
    held_ = 0;
    out_->trajectory = received;
    out_->candidates = {};
    return r.status;
  }

  /// Keeps the chosen trajectory and every candidate (for the snapshot and the replay).
  void record_cycle() {
    const bool first = res_.candidates.empty();
    res_.plans.push_back({out_->trajectory});
    res_.cycle_candidates.emplace_back();
    res_.cycle_costs.emplace_back();
    for (std::size_t i = 0; i < out_->candidates.size(); ++i) {
      Trajectory t;
      planner_->candidate_trajectory(i, t);
      std::vector<Point2> xy;
      for (std::size_t j = 0; j < t.size(); j += 2) xy.push_back({t[j].x, t[j].y});
      res_.cycle_candidates.back().push_back(std::move(xy));
      res_.cycle_costs.back().push_back(out_->candidates[i].cost.total);
      if (first) {
        res_.candidates.push_back(t);
        res_.candidate_costs.push_back(out_->candidates[i].cost.total);
      }
    }
  }

  /// The ego reaches step 1 of the plan (a perfect tracking controller).
  void advance(int step) {
    // Step 1 of the plan, or further along a held one (a missed deadline); at its end, stop.
    const std::size_t index = std::min<std::size_t>(1 + held_, out_->trajectory.size() - 1);
    TrajectoryPoint next = out_->trajectory[index];
    if (index < 1 + held_) next.v = next.a = 0.0;
    res_.max_abs_jerk = std::max(res_.max_abs_jerk, std::fabs(next.a - ego_.a) / sc_.dt);
    // The vehicle cannot steer beyond its limit: an emergency plan near a standstill can
    // carry a larger curvature, which the next cycle would reject as input.
    const double k = planner_->limits().kappa_max;
    ego_ = {ego_.t + sc_.dt, next.x, next.y, next.theta, next.v, next.a, std::clamp(next.kappa, -k, k)};
    res_.ego.push_back(ego_);
    res_.max_abs_lat_accel = std::max(res_.max_abs_lat_accel, std::fabs(ego_.kappa * ego_.v * ego_.v));
    res_.steps = step + 1 - pp_.initial.step;
  }

  /// "collision" or "off_road" (with end_message_) when the new state ends the run, else "".
  std::string check_step(int step) {
    bool collided = false;
    const double d = obstacle_distance(sc_, pp_, step, ego_, cfg_, collided);
    if (d >= 0.0) min_dist_ = min_dist_ < 0.0 ? d : std::min(min_dist_, d);
    res_.min_obstacle_distance_m = min_dist_;
    if (collided) {
      end_message_ = "ego footprint meets an obstacle at step " + std::to_string(step);
      return "collision";
    }
    Point2 corners[4];
    box_corners({ego_.x, ego_.y, std::cos(ego_.theta), std::sin(ego_.theta), cfg_.vehicle.length / 2, cfg_.vehicle.width / 2},
                corners);
    Projection p;
    const double s_hint = planner_->reference_path().project(ego_.x, ego_.y, p) == PlanStatus::Ok ? p.s : -1.0;
    if (!planner_->road().contains(planner_->reference_path(), corners, 4, s_hint, cfg_.collision.road_tolerance)) {
      end_message_ = "a footprint corner left the road at step " + std::to_string(step);
      return "off_road";
    }
    return "";
  }

  std::string timeout_message(int step) const {
    Projection p;
    const double s_now = planner_->reference_path().project(ego_.x, ego_.y, p) == PlanStatus::Ok ? p.s : -1.0;
    char buf[160];
    std::snprintf(buf, sizeof buf, "; %.1f m before the goal's middle at %.1f m/s; unmet:", target_.s - s_now, ego_.v);
    return "the goal's time interval ended at step " + std::to_string(end_step_) + buf + goal_failures(sc_, pp_, step, ego_);
  }

  SimResult finish(const std::string& outcome, const std::string& message) {
    res_.outcome = outcome;
    res_.message = message;
    if (opt_.exchange != nullptr) res_.exchange_summary = opt_.exchange->summary();
    res_.cycle_time_us_median = quantile(cycle_us_, 0.5);
    res_.cycle_time_us_max = quantile(cycle_us_, 1.0);
    return std::move(res_);
  }

  const Scenario& sc_;
  const commonroad::PlanningProblem& pp_;
  const SimOptions& opt_;
  SimResult res_;
  PlannerConfig cfg_{};
  std::unique_ptr<Planner> planner_ = std::make_unique<Planner>();
  std::unique_ptr<PlannerOutput> out_ = std::make_unique<PlannerOutput>();
  std::vector<rtplan::Obstacle> obstacles_;
  GoalTarget target_{};
  EgoSample ego_{};
  std::vector<double> cycle_us_;
  std::size_t held_ = 0;  ///< steps the ego follows the previous plan after missed deadlines
  std::string exchange_message_;
  double v_des_ = 8.0;
  double min_dist_ = -1.0;
  int end_step_ = 0;
  std::string end_message_;
};

}  // namespace

SimResult run_closed_loop(const Scenario& sc, std::size_t index, const SimOptions& opt) {
  return Run(sc, index, opt).execute();
}

}  // namespace rtplan::sim
