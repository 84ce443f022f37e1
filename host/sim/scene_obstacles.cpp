#include "sim/scene_obstacles.hpp"

#include "sim/polygon_judge.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rtplan/nearest_obstacles.hpp"
#include "sim/polygon_judge.hpp"

namespace rtplan::sim {
namespace {

using commonroad::Scenario;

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


/// The radius about the obstacle's position that holds all of its shapes [m].
double shapes_radius(const std::vector<commonroad::Shape>& shapes) {
  double r = 0.0;
  for (const commonroad::Shape& s : shapes) {
    double own = 0.0;
    if (s.kind == commonroad::Shape::Kind::Rectangle) own = std::hypot(s.length / 2, s.width / 2);
    else if (s.kind == commonroad::Shape::Kind::Circle) own = s.radius;
    else
      for (const Point2& p : s.vertices) own = std::max(own, std::hypot(p.x, p.y));
    r = std::max(r, std::hypot(s.center.x, s.center.y) + own);
  }
  return r;
}

/// Where the prediction's points lie: `ratio` scenario steps apart (1: on the scenario's
/// steps, the planner's grid when they are the same).
struct PredictionGrid {
  double scenario_dt = 0.1;  ///< [s]
  double ratio = 1.0;        ///< planning step / scenario step [-]
};

/// The recorded pose `f` scenario steps after `step` (f >= 0, fractional): between two
/// recorded states on the line between them (heading the shorter way round); beyond the
/// record, from its last state at that state's speed and heading. `last` is the latest
/// recorded state found so far (updated).
Pose recorded_pose(const commonroad::Obstacle& o, int step, double f, double scenario_dt, commonroad::State& last) {
  const int k = static_cast<int>(std::floor(f));
  const double u = f - k;
  const auto a = o.at(step + k);
  if (a) {
    last = *a;
    if (u == 0.0) return {a->x, a->y, a->theta};
    if (const auto b = o.at(step + k + 1)) {
      const double turn = std::remainder(b->theta - a->theta, 2.0 * M_PI);
      return {a->x + u * (b->x - a->x), a->y + u * (b->y - a->y), std::remainder(a->theta + u * turn, 2.0 * M_PI)};
    }
  }
  const double ds = last.v * (f - (last.step - step)) * scenario_dt;
  return {last.x + ds * std::cos(last.theta), last.y + ds * std::sin(last.theta), last.theta};
}

/// The obstacle's shape `s` at its state `now` of step `step`, with `points` predicted
/// poses: those of `future` where given (a prediction model's), else its record's. Beyond
/// its record the obstacle keeps its last speed and heading: a vehicle whose record ends
/// has left the recorded area, it has not stopped there.
rtplan::Obstacle state_obstacle(const commonroad::Obstacle& o, const commonroad::Shape& s, const commonroad::State& now,
                                int step, std::size_t points, PredictionGrid grid, const std::vector<Pose>* future) {
  rtplan::Obstacle r;
  r.id = o.id;
  Point2 offset{0.0, 0.0};  // where the shape's own centre lies in the obstacle's frame [m]
  const bool centred = s.center.x == 0.0 && s.center.y == 0.0 && s.orientation == 0.0;
  if (s.kind == commonroad::Shape::Kind::Rectangle && centred) {
    r.shape.type = ShapeType::Rectangle;
    r.shape.length = s.length;
    r.shape.width = s.width;
  } else if (s.kind == commonroad::Shape::Kind::Circle && centred) {
    r.shape.type = ShapeType::Circle;
    r.shape.radius = s.radius;
  } else {
    // Its points about their centre: a shape given in map coordinates (a static obstacle at
    // the origin, its polygon kilometres away) is the same shape at its centre's pose.
    std::vector<Point2> local = commonroad::place_shapes({s}, 0.0, 0.0, 0.0)[0];
    double lo_x = local[0].x, hi_x = local[0].x, lo_y = local[0].y, hi_y = local[0].y;
    for (const Point2& p : local) {
      lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x), lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
    }
    offset = {0.5 * (lo_x + hi_x), 0.5 * (lo_y + hi_y)};
    for (Point2& p : local) p = {p.x - offset.x, p.y - offset.y};
    set_polygon_shape(local, r.shape);
  }
  // The obstacle's pose moved by `offset` in its own frame.
  const auto place = [&](double x, double y, double theta) {
    const double c = std::cos(theta), sn = std::sin(theta);
    return Pose{x + c * offset.x - sn * offset.y, y + sn * offset.x + c * offset.y, theta};
  };
  commonroad::State last = now;
  if (future != nullptr) {
    for (std::size_t i = 0; i < points; ++i) r.prediction.push_back(place((*future)[i].x, (*future)[i].y, (*future)[i].theta));
  } else if (grid.ratio != 1.0) {
    // The planner's grid between the scenario's steps: the record in between.
    for (std::size_t i = 0; i < points; ++i) {
      const Pose p = recorded_pose(o, step, static_cast<double>(i) * grid.ratio, grid.scenario_dt, last);
      r.prediction.push_back(place(p.x, p.y, p.theta));
    }
  } else {
    double beyond = 0.0;  // time since the last recorded state [s]
    for (std::size_t i = 0; i < points; ++i) {
      if (const auto st = o.at(step + static_cast<int>(i))) {
        last = *st;
        beyond = 0.0;
      } else {
        beyond += grid.scenario_dt;
      }
      const double ds = last.v * beyond;
      r.prediction.push_back(place(last.x + ds * std::cos(last.theta), last.y + ds * std::sin(last.theta), last.theta));
    }
  }
  r.current = place(now.x, now.y, now.theta);
  r.speed = now.v;
  return r;
}


}  // namespace

bool is_ego_recording(const commonroad::Obstacle& o, const commonroad::PlanningProblem& pp) {
  // Its state at the problem's first step, not only its first state: some files record the
  // ego from before the problem starts (scenarios_lg_borregas_ave_59's obstacle 999999 from
  // step 0, the problem from step 10), and the ego then stood inside itself from the start.
  if (!o.dynamic) return false;
  const std::optional<commonroad::State> s = o.at(pp.initial.step);
  return s && std::hypot(s->x - pp.initial.x, s->y - pp.initial.y) < kSameAsEgo;
}

SceneObstacles::SceneObstacles(const Scenario& sc, const commonroad::PlanningProblem& pp) : sc_(sc) {
  for (const commonroad::Obstacle& o : sc.obstacles) {
    if (is_ego_recording(o, pp)) continue;
    obstacles_.push_back(&o);
    radius_.push_back(shapes_radius(o.shapes));
    // The top speed the record says or moves at (a state's velocity is optional in the
    // format: a file without it must not make a moving car look parked).
    double v = std::fabs(o.initial.v);
    const commonroad::State* before = &o.initial;
    for (const commonroad::State& st : o.trajectory) {
      const int steps = st.step - before->step;
      if (steps > 0) v = std::max(v, std::hypot(st.x - before->x, st.y - before->y) / (steps * sc.dt));
      v = std::max(v, std::fabs(st.v));
      before = &st;
    }
    max_speed_.push_back(v);
  }
}

void SceneObstacles::assume_speed(int id, double v) {
  for (std::size_t k = 0; k < obstacles_.size(); ++k)
    if (obstacles_[k]->id == id) max_speed_[k] = std::max(max_speed_[k], v);
}

std::vector<rtplan::Obstacle> SceneObstacles::at(int step, std::size_t points, Point2 ego, double reach) const {
  const double dt = predict_dt_.value_or(sc_.dt);
  const PredictionGrid grid{sc_.dt, predict_dt_ ? *predict_dt_ / sc_.dt : 1.0};
  const double horizon_s = points > 0 ? static_cast<double>(points - 1) * dt : 0.0;
  struct Entry {
    Point2 at;        ///< where its distance is measured from
    double distance;  ///< from the ego [m]
    rtplan::Obstacle obstacle;
  };
  std::vector<Entry> all;
  for (std::size_t k = 0; k < obstacles_.size(); ++k) {
    const commonroad::Obstacle& o = *obstacles_[k];
    const auto now = o.at(step);
    if (!now) {
      for (std::size_t i = 0; i < points && !o.occupancies.empty(); ++i)
        for (const auto& world : o.occupied_at(step + static_cast<int>(std::lround(static_cast<double>(i) * grid.ratio))))
          all.push_back({world[0], std::hypot(world[0].x - ego.x, world[0].y - ego.y), occupancy_obstacle(o.id, world, i)});
      continue;
    }
    const double distance = std::hypot(now->x - ego.x, now->y - ego.y);
    if (distance - radius_[k] - max_speed_[k] * horizon_s > reach) continue;  // cannot come near in the horizon
    const bool held = std::find(held_.begin(), held_.end(), o.id) != held_.end();
    if (predictor_ != nullptr && o.dynamic && !held) {
      // One obstacle per hypothesis of the model: the planner keeps clear of each.
      for (const std::vector<Pose>& future : predictor_->predict(*now, points, dt))
        for (const commonroad::Shape& shape : o.shapes)
          all.push_back({{now->x, now->y}, distance, state_obstacle(o, shape, *now, step, points, grid, &future)});
      continue;
    }
    for (const commonroad::Shape& shape : o.shapes)
      all.push_back({{now->x, now->y}, distance, state_obstacle(o, shape, *now, step, held ? 1 : points, grid, nullptr)});
    if (held)  // its current pose at every point, standing
      for (std::size_t j = all.size() - o.shapes.size(); j < all.size(); ++j) {
        rtplan::Obstacle& r = all[j].obstacle;
        while (r.prediction.size() < points) r.prediction.push_back(r.prediction.back());
        r.speed = 0.0;
      }
  }
  // The nearest kMaxObstacles when there are more (the core's one policy), nearest first.
  NearestObstacles nearest(ego, kMaxObstacles);
  for (std::size_t i = 0; i < all.size(); ++i) nearest.offer(i, all[i].at);
  std::vector<std::pair<double, std::size_t>> kept;
  for (const std::size_t i : nearest.kept()) kept.push_back({all[i].distance, i});
  std::stable_sort(kept.begin(), kept.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<rtplan::Obstacle> out;
  for (const auto& [d, i] : kept) out.push_back(std::move(all[i].obstacle));
  return out;
}

Proximity SceneObstacles::proximity(int step, const EgoSample& e, const PlannerConfig& cfg) const {
  const std::array<Point2, 4> ego = footprint_corners(e.x, e.y, e.theta, cfg.vehicle.length, cfg.vehicle.width);
  const double ego_radius = std::hypot(cfg.vehicle.length / 2, cfg.vehicle.width / 2);
  Proximity p;
  for (std::size_t k = 0; k < obstacles_.size(); ++k) {
    const commonroad::Obstacle& o = *obstacles_[k];
    if (p.distance && o.occupancies.empty()) {
      const auto now = o.at(step);
      if (!now) continue;
      if (std::hypot(now->x - e.x, now->y - e.y) - radius_[k] - ego_radius > *p.distance) continue;
    }
    for (const auto& poly : o.occupied_at(step)) {
      const double d = polygon_distance(ego, poly);
      if (d == 0.0 && !p.collided) {
        p.collided_with = o.id;
        const auto now = o.at(step);
        p.other_centre = now ? Point2{now->x, now->y} : poly[0];
      }
      p.collided = p.collided || d == 0.0;
      p.distance = std::min(p.distance.value_or(d), d);
    }
  }
  return p;
}

}  // namespace rtplan::sim
