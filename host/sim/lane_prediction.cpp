#include "sim/lane_prediction.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "commonroad/polyline.hpp"

namespace rtplan::sim {
namespace {

double heading_gap(double a, double b) { return std::fabs(std::remainder(a - b, 2.0 * std::numbers::pi)); }

/// The heading of a polyline's segment i -> i + 1 [rad].
double segment_heading(const std::vector<Point2>& p, std::size_t i) { return std::atan2(p[i + 1].y - p[i].y, p[i + 1].x - p[i].x); }

/// The pose at arc length s of a polyline with arc lengths `arc`, moved d to its left;
/// beyond its end straight on along its last segment.
Pose pose_on(const std::vector<Point2>& p, const std::vector<double>& arc, double s, double d) {
  std::size_t i = static_cast<std::size_t>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin());
  i = std::clamp<std::size_t>(i, 1, p.size() - 1) - 1;
  const double len = arc[i + 1] - arc[i];
  const double ux = (p[i + 1].x - p[i].x) / len, uy = (p[i + 1].y - p[i].y) / len;
  const double along = s - arc[i];
  return {p[i].x + ux * along - uy * d, p[i].y + uy * along + ux * d, std::atan2(uy, ux)};
}

}  // namespace

double predicted_distance(double v, double a, double t) {
  if (a >= 0.0 || v <= 0.0) return v * t;
  const double t_stop = v / -a;
  const double tt = std::min(t, t_stop);
  return v * tt + 0.5 * a * tt * tt;
}

LanePredictor::LanePredictor(const commonroad::Scenario& sc, PredictionSettings settings) : settings_(settings) {
  std::vector<commonroad::LaneletId> ids;
  for (const auto& [id, l] : sc.lanelets) {
    // A centre line of fewer than two distinct points has no direction to drive along.
    std::vector<Point2> pts;
    for (const Point2& p : l.center)
      if (pts.empty() || std::hypot(p.x - pts.back().x, p.y - pts.back().y) > 1e-6) pts.push_back(p);
    if (pts.size() < 2) continue;
    Lane lane;
    lane.id = id;
    lane.s.push_back(0.0);
    for (std::size_t i = 1; i < pts.size(); ++i) lane.s.push_back(lane.s.back() + std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y));
    lane.lo = lane.hi = pts[0];
    for (const Point2& p : pts) {
      lane.lo = {std::min(lane.lo.x, p.x), std::min(lane.lo.y, p.y)};
      lane.hi = {std::max(lane.hi.x, p.x), std::max(lane.hi.y, p.y)};
    }
    lane.points = std::move(pts);
    lanes_.push_back(std::move(lane));
    ids.push_back(id);
  }
  // Successors as indices, in id order (sc.lanelets is ordered by id): the same branches on every run.
  for (Lane& lane : lanes_) {
    std::vector<commonroad::LaneletId> succ = sc.lanelets.at(lane.id).successors;
    std::sort(succ.begin(), succ.end());
    for (const commonroad::LaneletId s : succ) {
      const auto it = std::lower_bound(ids.begin(), ids.end(), s);
      if (it != ids.end() && *it == s) lane.successors.push_back(static_cast<std::size_t>(it - ids.begin()));
    }
  }
}

/// The lanelet the vehicle is on: within match_distance of its centre line and within
/// match_heading of its direction, the nearest such centre line (ties: the lower id).
bool LanePredictor::match(const commonroad::State& now, Match& out) const {
  const double r = settings_.match_distance;
  double best = r;
  bool found = false;
  for (std::size_t k = 0; k < lanes_.size(); ++k) {
    const Lane& l = lanes_[k];
    if (now.x < l.lo.x - r || now.x > l.hi.x + r || now.y < l.lo.y - r || now.y > l.hi.y + r) continue;
    for (std::size_t i = 0; i + 1 < l.points.size(); ++i) {
      const Point2 a = l.points[i], b = l.points[i + 1];
      const double len = l.s[i + 1] - l.s[i];
      const double ux = (b.x - a.x) / len, uy = (b.y - a.y) / len;
      const double along = std::clamp((now.x - a.x) * ux + (now.y - a.y) * uy, 0.0, len);
      const double px = a.x + ux * along, py = a.y + uy * along;
      const double dist = std::hypot(now.x - px, now.y - py);
      if (dist >= best || heading_gap(now.theta, std::atan2(uy, ux)) > settings_.match_heading) continue;
      best = dist;
      found = true;
      out = {k, l.s[i] + along, (now.y - a.y) * ux - (now.x - a.x) * uy};
    }
  }
  return found;
}

/// The successor of lane `from` that turns least from its end (none: `from` itself).
std::size_t LanePredictor::straightest(std::size_t from) const {
  const Lane& l = lanes_[from];
  const double end_heading = segment_heading(l.points, l.points.size() - 2);
  std::size_t best = from;
  double gap = 10.0;
  for (const std::size_t s : l.successors) {
    const double g = heading_gap(end_heading, segment_heading(lanes_[s].points, 0));
    if (g < gap) gap = g, best = s;
  }
  return best;
}

/// The lane sequences from the match that cover `length` [m] beyond it: one per successor
/// at the first fork (at most max_hypotheses), the straightest at later forks; a sequence
/// that meets a lane without a successor ends there (the vehicle goes on straight).
std::vector<std::vector<std::size_t>> LanePredictor::branches(const Match& m, double length) const {
  struct Branch {
    std::vector<std::size_t> lanes;
    double covered = 0.0;  ///< beyond the vehicle [m]
  };
  std::vector<Branch> open{{{m.lane}, lanes_[m.lane].s.back() - m.s}};
  std::vector<std::vector<std::size_t>> out;
  bool forked = false;
  while (!open.empty()) {
    Branch b = std::move(open.back());
    open.pop_back();
    const std::vector<std::size_t>& succ = lanes_[b.lanes.back()].successors;
    // Long enough, at a lane without a successor, or round a loop of lanelets: done.
    if (b.covered >= length || succ.empty() || b.lanes.size() > lanes_.size()) {
      out.push_back(std::move(b.lanes));
      continue;
    }
    std::vector<std::size_t> next{straightest(b.lanes.back())};
    if (!forked && succ.size() > 1) {
      forked = true;
      next.assign(succ.begin(), succ.begin() + static_cast<std::ptrdiff_t>(std::min(succ.size(), settings_.max_hypotheses)));
    }
    for (auto it = next.rbegin(); it != next.rend(); ++it) {  // reversed: the lowest id is taken first
      Branch grown = b;
      grown.lanes.push_back(*it);
      grown.covered += lanes_[*it].s.back();
      open.push_back(std::move(grown));
    }
  }
  return out;
}

std::vector<std::vector<Pose>> LanePredictor::predict(const commonroad::State& now, std::size_t points, double dt) const {
  const double v = std::fabs(now.v);
  const double horizon = points > 0 ? static_cast<double>(points - 1) * dt : 0.0;
  // A vehicle speeding up gets a second future that goes on doing so (a follower closing in
  // is a threat as fast as it may come, not as it is now).
  const bool speeding = now.a > settings_.speeding_accel;
  const double length = speeding ? v * horizon + 0.5 * now.a * horizon * horizon : predicted_distance(v, now.a, horizon);
  Match m;
  if (v < settings_.standing_speed || !match(now, m)) {
    // Standing, or on no lanelet in its direction: where it is, or straight on at its speed.
    std::vector<Pose> line;
    for (std::size_t i = 0; i < points; ++i) {
      const double ds = v < settings_.standing_speed ? 0.0 : predicted_distance(v, now.a, static_cast<double>(i) * dt);
      line.push_back({now.x + ds * std::cos(now.theta), now.y + ds * std::sin(now.theta), now.theta});
    }
    return {line};
  }
  std::vector<std::vector<Pose>> out;
  for (const std::vector<std::size_t>& lanes : branches(m, length)) {
    // The branch's centre lines as one polyline from the vehicle's lane on.
    std::vector<Point2> path = lanes_[lanes[0]].points;
    for (std::size_t k = 1; k < lanes.size(); ++k)
      for (const Point2& p : lanes_[lanes[k]].points) commonroad::append_point(path, p);
    std::vector<double> arc{0.0};
    for (std::size_t i = 1; i < path.size(); ++i) arc.push_back(arc.back() + std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y));
    std::vector<Pose> poses{{now.x, now.y, now.theta}};
    for (std::size_t i = 1; i < points; ++i) poses.push_back(pose_on(path, arc, m.s + predicted_distance(v, now.a, static_cast<double>(i) * dt), m.d));
    out.push_back(std::move(poses));
    if (!speeding) continue;
    std::vector<Pose> faster{{now.x, now.y, now.theta}};
    for (std::size_t i = 1; i < points; ++i) {
      const double t = static_cast<double>(i) * dt;
      faster.push_back(pose_on(path, arc, m.s + v * t + 0.5 * now.a * t * t, m.d));
    }
    out.push_back(std::move(faster));
  }
  return out;
}

}  // namespace rtplan::sim
