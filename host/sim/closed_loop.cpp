#include "sim/closed_loop.hpp"

#include <algorithm>
#include <chrono>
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

/// The rtplan obstacles of step `step`: one per CommonRoad shape, predictions from the record.
std::vector<rtplan::Obstacle> obstacles_at(const Scenario& sc, int step, std::size_t points, Point2 ego) {
  std::vector<std::pair<double, rtplan::Obstacle>> all;
  for (const commonroad::Obstacle& o : sc.obstacles) {
    const auto now = o.at(step);
    if (!now) continue;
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
        // A polygon in the obstacle frame: its convex hull, at most kMaxPolygonVertices.
        const auto world = commonroad::place_shapes({s}, 0.0, 0.0, 0.0)[0];
        std::vector<Point2> hull = world;
        std::sort(hull.begin(), hull.end(), [](Point2 a, Point2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
        std::vector<Point2> h;
        auto cross = [](Point2 o2, Point2 a, Point2 b) { return (a.x - o2.x) * (b.y - o2.y) - (a.y - o2.y) * (b.x - o2.x); };
        for (int pass = 0; pass < 2; ++pass) {
          const std::size_t base = h.size();
          for (const Point2& p : hull) {
            while (h.size() >= base + 2 && cross(h[h.size() - 2], h.back(), p) <= 0) h.pop_back();
            h.push_back(p);
          }
          h.pop_back();
          std::reverse(hull.begin(), hull.end());
        }
        if (h.size() > kMaxPolygonVertices || h.size() < 3) {  // too many vertices: its bounding circle
          double rad = 0.0;
          for (const Point2& p : world) rad = std::max(rad, std::hypot(p.x, p.y));
          r.shape.type = ShapeType::Circle;
          r.shape.radius = rad;
        } else {
          r.shape.type = ShapeType::Polygon;
          for (const Point2& p : h) r.shape.vertices.push_back(p);
        }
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
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<rtplan::Obstacle> out;
  for (std::size_t i = 0; i < all.size() && i < kMaxObstacles; ++i) out.push_back(all[i].second);
  return out;
}

/// Smallest distance between the ego footprint and any obstacle at `step`; -1 without obstacles.
double obstacle_distance(const Scenario& sc, int step, const EgoSample& e, const PlannerConfig& cfg, bool& collided) {
  Point2 ego[4];
  box_corners({e.x, e.y, std::cos(e.theta), std::sin(e.theta), cfg.vehicle.length / 2, cfg.vehicle.width / 2}, ego);
  double best = -1.0;
  collided = false;
  for (const commonroad::Obstacle& o : sc.obstacles) {
    const auto st = o.at(step);
    if (!st) continue;
    for (const auto& poly : commonroad::place_shapes(o.shapes, st->x, st->y, st->theta)) {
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

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

}  // namespace

bool goal_reached(const Scenario& sc, const commonroad::PlanningProblem& pp, int step, const EgoSample& e) {
  for (const commonroad::GoalState& g : pp.goals) {
    if (g.time && !g.time->contains(step)) continue;
    if (g.velocity && !g.velocity->contains(e.v)) continue;
    if (g.orientation && !angle_in(e.theta, *g.orientation)) continue;
    bool position = g.lanelets.empty() && g.shapes.empty();
    for (int id : g.lanelets) position |= commonroad::point_in_polygon({e.x, e.y}, sc.lanelets.at(id).polygon());
    for (const auto& poly : commonroad::place_shapes(g.shapes, 0.0, 0.0, 0.0))
      position |= commonroad::point_in_polygon({e.x, e.y}, poly);
    if (position) return true;
  }
  return false;
}

SimResult run_closed_loop(const Scenario& sc, std::size_t index, const SimOptions& opt) {
  SimResult res;
  res.scenario = sc.name;
  res.benchmark_id = sc.benchmark_id;
  const commonroad::PlanningProblem& pp = sc.problems.at(index);
  res.planning_problem = pp.id;
  std::vector<double> cycle_us;
  const auto fail = [&](const std::string& outcome, const std::string& msg) {
    res.outcome = outcome;
    res.message = msg;
    res.cycle_time_us_median = quantile(cycle_us, 0.5);
    res.cycle_time_us_max = quantile(cycle_us, 1.0);
    return res;
  };
  if (pp.goals.empty()) return fail("error", "the planning problem has no goal state");
  commonroad::Route route;
  try {
    route = commonroad::find_route(sc, pp);
  } catch (const std::exception& e) {
    return fail("error", std::string("route: ") + e.what());
  }
  res.reference = route.reference;
  res.left = route.left;
  res.right = route.right;
  PlannerConfig cfg = opt.config;
  cfg.horizon.dt = sc.dt;
  // Desired speed: the middle of the goal's velocity interval, else the initial speed.
  double v_des = std::max(pp.initial.v, 8.0);
  for (const auto& g : pp.goals)
    if (g.velocity) v_des = std::clamp(0.5 * (g.velocity->lo + g.velocity->hi), 1.0, 30.0);
  cfg.sampling.v_max = std::min(cfg.vehicle.v_max, std::max(cfg.sampling.v_max, v_des + 5.0));
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  PlanStatus st = PlanStatus::InvalidConfig;
  // Smooth harder when the centre lines are too kinked for the curvature bound.
  for (double smoothing : {cfg.reference.smoothing_length, 4.0, 8.0, 16.0}) {
    cfg.reference.smoothing_length = smoothing;
    st = planner->init(cfg, route.reference, route.left, route.right);
    if (st != PlanStatus::PathCurvatureTooHigh) break;
  }
  if (st != PlanStatus::Ok)
    return fail("error", std::string("reference path: ") + to_string(st) + ": " + planner->last_error().what);
  int end_step = pp.initial.step + 200;
  for (const auto& g : pp.goals)
    if (g.time) end_step = std::max(end_step, static_cast<int>(g.time->hi));
  EgoSample ego{0.0, pp.initial.x, pp.initial.y, pp.initial.theta, pp.initial.v, pp.initial.a, 0.0};
  res.ego.push_back(ego);
  double min_dist = -1.0;
  for (int step = pp.initial.step; step < pp.initial.step + opt.max_steps; ++step) {
    if (goal_reached(sc, pp, step, ego)) {
      res.time_to_goal_s = (step - pp.initial.step) * sc.dt;
      res.outcome = "goal_reached";
      break;
    }
    if (step >= end_step) return fail("timeout", "the goal's time interval ended at step " + std::to_string(end_step));
    const std::vector<rtplan::Obstacle> obstacles = obstacles_at(sc, step, cfg.horizon.steps + 1, {ego.x, ego.y});
    PlannerInput in;
    in.ego = {ego.x, ego.y, ego.theta, ego.v, ego.a, ego.kappa};
    in.desired_speed = v_des;
    in.obstacles = obstacles;
    const auto t0 = std::chrono::steady_clock::now();
    st = planner->plan(in, *out);
    cycle_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    res.statuses.push_back(static_cast<int>(st));
    if (!is_outcome(st)) {
      res.steps = step - pp.initial.step;
      return fail("error", std::string("planner at step ") + std::to_string(step) + ": " + to_string(st) + ": " + out->error.what);
    }
    if (res.candidates.empty()) {
      for (std::size_t i = 0; i < out->candidates.size(); ++i) {
        Trajectory t;
        planner->candidate_trajectory(i, t);
        res.candidates.push_back(t);
        res.candidate_costs.push_back(out->candidates[i].cost.total);
      }
    }
    res.plans.push_back({out->trajectory});
    const TrajectoryPoint& next = out->trajectory[1];
    res.max_abs_jerk = std::max(res.max_abs_jerk, std::fabs(next.a - ego.a) / sc.dt);
    ego = {ego.t + sc.dt, next.x, next.y, next.theta, next.v, next.a, next.kappa};
    res.ego.push_back(ego);
    res.max_abs_lat_accel = std::max(res.max_abs_lat_accel, std::fabs(ego.kappa * ego.v * ego.v));
    res.steps = step + 1 - pp.initial.step;
    bool collided = false;
    const double d = obstacle_distance(sc, step + 1, ego, cfg, collided);
    if (d >= 0.0) min_dist = min_dist < 0.0 ? d : std::min(min_dist, d);
    res.min_obstacle_distance_m = min_dist;
    if (collided) return fail("collision", "ego footprint meets an obstacle at step " + std::to_string(step + 1));
    Point2 corners[4];
    box_corners({ego.x, ego.y, std::cos(ego.theta), std::sin(ego.theta), cfg.vehicle.length / 2, cfg.vehicle.width / 2}, corners);
    Projection p;
    const double s_hint = planner->reference_path().project(ego.x, ego.y, p) == PlanStatus::Ok ? p.s : -1.0;
    if (!planner->road().contains(planner->reference_path(), corners, 4, s_hint, cfg.collision.road_tolerance))
      return fail("off_road", "a footprint corner left the road at step " + std::to_string(step + 1));
  }
  if (res.outcome.empty()) return fail("timeout", "max_steps reached");
  return fail(res.outcome, "");
}

}  // namespace rtplan::sim
