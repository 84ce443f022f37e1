#include "commonroad/route.hpp"

#include "commonroad/drivable_bounds.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <stdexcept>

namespace rtplan::commonroad {
namespace {

/// Farthest a road boundary is placed from the reference [m]: beyond the planner's
/// projection tube (at most a few metres) a boundary changes nothing.
constexpr double kMaxRoadWidth = 8.0;

double length(const std::vector<Point2>& p) {
  double l = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) l += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
  return l;
}

/// Heading of the centre line near p.
double heading_near(const Lanelet& l, Point2 p) {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < l.center.size(); ++i) {
    const double d = std::hypot(0.5 * (l.center[i].x + l.center[i + 1].x) - p.x, 0.5 * (l.center[i].y + l.center[i + 1].y) - p.y);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return std::atan2(l.center[best + 1].y - l.center[best].y, l.center[best + 1].x - l.center[best].x);
}

double angle_diff(double a, double b) { return std::fabs(std::remainder(a - b, 2.0 * M_PI)); }

/// The lanelets under p, best heading match first.
std::vector<int> lanelets_at(const Scenario& sc, Point2 p, double heading) {
  std::vector<std::pair<double, int>> hits;
  for (const auto& [id, l] : sc.lanelets)
    if (point_in_polygon(p, l.polygon())) hits.push_back({angle_diff(heading_near(l, p), heading), id});
  std::sort(hits.begin(), hits.end());
  std::vector<int> out;
  for (const auto& h : hits)
    if (h.first < M_PI / 2) out.push_back(h.second);
  if (!out.empty()) return out;
  // Not inside any lanelet (a state just beside the road): the nearest centre line within
  // 5 m whose direction fits.
  double best = 5.0;
  int id_best = 0;
  for (const auto& [id, l] : sc.lanelets)
    for (const Point2& c : l.center) {
      const double d = std::hypot(c.x - p.x, c.y - p.y);
      if (d < best && angle_diff(heading_near(l, p), heading) < M_PI / 2) {
        best = d;
        id_best = id;
      }
    }
  if (id_best) out.push_back(id_best);
  return out;
}

std::vector<int> goal_lanelets(const Scenario& sc, const PlanningProblem& pp) {
  std::vector<int> out;
  for (const GoalState& g : pp.goals) {
    out.insert(out.end(), g.lanelets.begin(), g.lanelets.end());
    for (const Shape& s : g.shapes) {
      Point2 c = s.center;
      if (s.kind == Shape::Kind::Polygon && !s.vertices.empty()) {
        c = {0, 0};
        for (const Point2& v : s.vertices) c = {c.x + v.x / s.vertices.size(), c.y + v.y / s.vertices.size()};
      }
      for (const auto& [id, l] : sc.lanelets)
        if (point_in_polygon(c, l.polygon())) out.push_back(id);
    }
  }
  return out;
}

/// Two bounds closer than this at a lanelet's middle are one shared bound [m] (maps that
/// omit the adjacency links still draw neighbouring lanes on one line).
constexpr double kSharedBound = 0.3;
/// Largest direction difference of two lanelets that are lanes of one road [rad].
constexpr double kSameDirection = 0.5;

/// Distance from p to the polyline pts [m].
double polyline_distance(Point2 p, const std::vector<Point2>& pts) {
  double best = INFINITY;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) best = std::min(best, segment_distance(p, pts[i], pts[i + 1]));
  return best;
}

/// The same-direction neighbour of l on side `side` (+1 left, -1 right): its adjacency
/// link, or where the file gives none, a lanelet whose opposite bound runs along l's bound
/// at l's middle in l's direction (0: none).
int neighbour(const Scenario& sc, const Lanelet& l, int side) {
  const int linked = side > 0 ? l.adjacent_left : l.adjacent_right;
  if (linked) return (side > 0 ? l.left_same_direction : l.right_same_direction) ? linked : 0;
  const std::vector<Point2>& bound = side > 0 ? l.left : l.right;
  if (bound.size() < 2 || l.center.size() < 2) return 0;
  const Point2 mid = bound[bound.size() / 2];
  const double heading = heading_near(l, l.center[l.center.size() / 2]);
  for (const auto& [id, other] : sc.lanelets) {
    if (id == l.id || other.center.size() < 2) continue;
    const std::vector<Point2>& shared = side > 0 ? other.right : other.left;
    if (polyline_distance(mid, shared) < kSharedBound && angle_diff(heading_near(other, mid), heading) < kSameDirection)
      return id;
  }
  return 0;
}

/// Dijkstra over successors and same-direction lane changes.
std::vector<int> search(const Scenario& sc, int start, const std::vector<int>& goals) {
  std::map<int, double> dist;
  std::map<int, int> prev;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[start] = 0.0;
  open.push({0.0, start});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[u]) continue;
    if (std::find(goals.begin(), goals.end(), u) != goals.end()) {
      std::vector<int> route{u};
      while (route.back() != start) route.push_back(prev[route.back()]);
      std::reverse(route.begin(), route.end());
      return route;
    }
    const Lanelet& l = sc.lanelets.at(u);
    std::vector<std::pair<int, double>> edges;
    for (int s : l.successors) edges.push_back({s, length(l.center)});
    // A lane change costs 10 m, and more the later it comes: of routes with the same
    // changes, the one that changes first wins (it reaches the goal's lane in time).
    const double change = 10.0 + 0.05 * d;
    for (int side : {1, -1})
      if (const int n = neighbour(sc, l, side)) edges.push_back({n, change});
    for (const auto& [v, w] : edges) {
      if (!dist.count(v) || d + w < dist[v]) {
        dist[v] = d + w;
        prev[v] = u;
        open.push({d + w, v});
      }
    }
  }
  return {};
}

/// Longest successor chain from start (first successors), up to max_length metres.
std::vector<int> follow(const Scenario& sc, int start, double max_length) {
  std::vector<int> route{start};
  double total = length(sc.lanelets.at(start).center);
  while (total < max_length) {
    const Lanelet& l = sc.lanelets.at(route.back());
    if (l.successors.empty() || std::find(route.begin(), route.end(), l.successors[0]) != route.end()) break;
    route.push_back(l.successors[0]);
    total += length(sc.lanelets.at(route.back()).center);
  }
  return route;
}

bool adjacent(const Scenario& sc, const Lanelet& a, int b) {
  return neighbour(sc, a, 1) == b || neighbour(sc, a, -1) == b;
}

std::size_t nearest_index(const std::vector<Point2>& pts, Point2 p) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (std::hypot(pts[i].x - p.x, pts[i].y - p.y) < std::hypot(pts[best].x - p.x, pts[best].y - p.y)) best = i;
  return best;
}

/// The index `distance` metres of polyline ahead of index i (clamped to the end).
std::size_t index_ahead(const std::vector<Point2>& pts, std::size_t i, double distance) {
  double run = 0.0;
  while (i + 1 < pts.size() && run < distance) {
    run += std::hypot(pts[i + 1].x - pts[i].x, pts[i + 1].y - pts[i].y);
    ++i;
  }
  return i;
}

void append(std::vector<Point2>& out, const std::vector<Point2>& pts, std::size_t from, std::size_t to) {
  for (std::size_t i = from; i < to && i < pts.size(); ++i) {
    if (!out.empty() && std::hypot(out.back().x - pts[i].x, out.back().y - pts[i].y) < 0.05) continue;
    out.push_back(pts[i]);
  }
}

std::vector<Point2> straight(Point2 from, Point2 dir_from, double len, bool forward) {
  const double dx = from.x - dir_from.x, dy = from.y - dir_from.y, n = std::hypot(dx, dy);
  std::vector<Point2> out;
  if (n <= 0) return out;
  for (double s = 2.0; s <= len; s += 2.0) out.push_back({from.x + dx / n * s, from.y + dy / n * s});
  if (!forward) std::reverse(out.begin(), out.end());
  return out;
}

}  // namespace

double segment_distance(Point2 p, Point2 a, Point2 b) {
  const double ex = b.x - a.x, ey = b.y - a.y, l2 = ex * ex + ey * ey;
  const double t = l2 > 0.0 ? std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(a.x + t * ex - p.x, a.y + t * ey - p.y);
}

bool point_in_polygon(Point2 p, const std::vector<Point2>& poly) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    if ((poly[i].y > p.y) != (poly[j].y > p.y) &&
        p.x < (poly[j].x - poly[i].x) * (p.y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x)
      inside = !inside;
  }
  return inside;
}

std::optional<Point2> goal_point(const Scenario& sc, const PlanningProblem& pp, const std::vector<int>& route) {
  for (const GoalState& g : pp.goals) {
    if (!g.lanelets.empty()) {
      // The goal lanelet the route ends in, else the first one.
      int id = g.lanelets[0];
      for (int l : g.lanelets)
        if (std::find(route.begin(), route.end(), l) != route.end()) id = l;
      const auto& c = sc.lanelets.at(id).center;
      return c[c.size() / 2];
    }
    if (!g.shapes.empty()) {
      const auto poly = place_shapes({g.shapes[0]}, 0.0, 0.0, 0.0)[0];
      Point2 c{0.0, 0.0};
      for (const Point2& p : poly) c = {c.x + p.x / poly.size(), c.y + p.y / poly.size()};
      return c;
    }
  }
  return std::nullopt;
}

/// Why no lanelet starts the route: where the initial state is and how far the nearest
/// centre line is (an initial state off the map lacks what planning needs).
std::string no_start_message(const Scenario& sc, Point2 p) {
  double best = INFINITY;
  int id = 0;
  for (const auto& [lid, l] : sc.lanelets)
    for (const Point2& c : l.center)
      if (const double d = std::hypot(c.x - p.x, c.y - p.y); d < best) {
        best = d;
        id = lid;
      }
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "no lanelet under the initial state (%.2f, %.2f) in driving direction; the nearest centre line "
                "(lanelet %d) is %.1f m away",
                p.x, p.y, id, best);
  return buf;
}

Route find_route(const Scenario& sc, const PlanningProblem& pp, double tail_length) {
  if (sc.lanelets.empty()) throw std::runtime_error("the scenario has no lanelets");
  const Point2 p0{pp.initial.x, pp.initial.y};
  const std::vector<int> starts = lanelets_at(sc, p0, pp.initial.theta);
  if (starts.empty()) throw std::runtime_error(no_start_message(sc, p0));
  const std::vector<int> goals = goal_lanelets(sc, pp);
  Route r;
  if (goals.empty()) {
    r.lanelets = follow(sc, starts[0], 500.0);
  } else {
    for (int s : starts) {
      r.lanelets = search(sc, s, goals);
      if (!r.lanelets.empty()) break;
    }
    if (r.lanelets.empty()) throw std::runtime_error("no route from the initial lanelet to a goal lanelet");
  }
  // Beyond the goal: successors for 60 m.
  std::vector<int> extension = follow(sc, r.lanelets.back(), 60.0 + length(sc.lanelets.at(r.lanelets.back()).center));
  std::vector<int> full = r.lanelets;
  full.insert(full.end(), extension.begin() + 1, extension.end());
  // Centre lines; a lane change leaves the first lanelet at its middle and joins the next at its middle.
  std::vector<Point2>& ref = r.reference;
  const Lanelet& first = sc.lanelets.at(full[0]);
  if (!first.predecessors.empty()) {
    const Lanelet& pre = sc.lanelets.at(first.predecessors[0]);
    append(ref, pre.center, pre.center.size() / 2, pre.center.size());
  } else {
    ref = straight(first.center[0], first.center[1], 10.0, false);
  }
  // A lane change starts early (8 m after the ego, or a quarter into the lanelet) and
  // joins the new lane 20 m further on: long lanelets must not delay it past the goal.
  std::size_t from = 0;
  for (std::size_t i = 0; i < full.size(); ++i) {
    const Lanelet& l = sc.lanelets.at(full[i]);
    const bool change_next = i + 1 < full.size() && adjacent(sc, l, full[i + 1]);
    std::size_t to = l.center.size();
    if (change_next) {
      const std::size_t start = i == 0 ? nearest_index(l.center, p0) : from;
      to = std::max(from + 1, index_ahead(l.center, start, i == 0 ? 8.0 : 0.25 * length(l.center))) + 1;
      to = std::min(to, l.center.size());
    }
    append(ref, l.center, from, to);
    if (change_next) {
      const Lanelet& next = sc.lanelets.at(full[i + 1]);
      from = index_ahead(next.center, nearest_index(next.center, l.center[to - 1]), 20.0);
    } else {
      from = 1;
    }
  }
  const std::vector<Point2> tail = straight(ref.back(), ref[ref.size() - 2], 30.0, true);
  append(ref, tail, 0, tail.size());
  // Keep [start - 20 m, goal + 60 m] of it (a lanelet can be kilometres long).
  std::vector<double> acc{0.0};
  for (std::size_t i = 1; i < ref.size(); ++i) acc.push_back(acc.back() + std::hypot(ref[i].x - ref[i - 1].x, ref[i].y - ref[i - 1].y));
  // Arc length of the foot point of p on the polyline (nearest segment).
  auto arc_of = [&](Point2 p) {
    double best = std::numeric_limits<double>::infinity(), s_best = 0.0;
    for (std::size_t i = 0; i + 1 < ref.size(); ++i) {
      const double ex = ref[i + 1].x - ref[i].x, ey = ref[i + 1].y - ref[i].y, l2 = ex * ex + ey * ey;
      const double t = l2 > 0 ? std::clamp(((p.x - ref[i].x) * ex + (p.y - ref[i].y) * ey) / l2, 0.0, 1.0) : 0.0;
      const double d = std::hypot(ref[i].x + t * ex - p.x, ref[i].y + t * ey - p.y);
      if (d < best) {
        best = d;
        s_best = acc[i] + t * (acc[i + 1] - acc[i]);
      }
    }
    return s_best;
  };
  const double s_start = arc_of(p0);
  double s_goal = s_start + 500.0;
  if (const auto g = goal_point(sc, pp, r.lanelets)) s_goal = std::max(arc_of(*g), s_start);
  // Whole segments only: from the last vertex before start - 20 m to the first after goal + tail.
  std::size_t i0 = 0, i1 = ref.size() - 1;
  while (i0 + 1 < ref.size() && acc[i0 + 1] <= s_start - 20.0) ++i0;
  while (i1 > i0 + 1 && acc[i1 - 1] >= s_goal + tail_length) --i1;
  const std::vector<Point2> cut(ref.begin() + static_cast<long>(i0), ref.begin() + static_cast<long>(i1) + 1);
  if (cut.size() >= 2) ref = cut;
  // The road: how far the map's lanelets reach on each side of the reference.
  drivable_bounds(LaneletUnion(sc), ref, kMaxRoadWidth, r.left, r.right);
  return r;
}

}  // namespace rtplan::commonroad
