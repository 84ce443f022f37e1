#include "sumo/recorded_routes.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <deque>
#include <numbers>

#include "commonroad/polyline.hpp"
#include "sim/scene_obstacles.hpp"
#include "sumo/plain_network.hpp"

namespace rtplan::sumo {
namespace {

using commonroad::Obstacle;
using commonroad::Scenario;
using commonroad::State;

constexpr const char* kDriven[] = {"car", "truck", "bus", "motorcycle", "taxi"};
/// How far beside a centre line a state still lies on that lanelet [m], and how far its
/// heading may turn from the lane's [rad].
constexpr double kOnLane = 2.5, kHeading = 0.8;
/// Below this top speed a record stands (a parked car) [m/s].
constexpr double kStanding = 0.1;
/// Lanelets searched between two recorded lanelets that are not successors [-].
constexpr int kGapDepth = 6;

/// The lanelet a state lies on (nearest centre line within kOnLane, heading within
/// kHeading) and its arc length there; 0 for none.
commonroad::LaneletId lanelet_of(const Scenario& sc, const State& s, double& arc) {
  commonroad::LaneletId best = 0;
  double best_d = kOnLane;
  for (const auto& [id, l] : sc.lanelets) {
    if (l.center.size() < 2) continue;
    const double d = commonroad::polyline_distance({s.x, s.y}, l.center);
    if (d >= best_d) continue;
    const double a = commonroad::arc_of(l.center, {s.x, s.y});
    const Point2 p0 = commonroad::point_at(l.center, std::max(0.0, a - 0.5)), p1 = commonroad::point_at(l.center, a + 0.5);
    const double heading = std::atan2(p1.y - p0.y, p1.x - p0.x);
    if (std::fabs(std::remainder(heading - s.theta, 2.0 * std::numbers::pi)) > kHeading) continue;
    best = id, best_d = d, arc = a;
  }
  return best;
}

/// The successors from `from` to `to` (without `from`, with `to`) by breadth-first search,
/// at most kGapDepth lanelets; empty when `to` is not so reachable.
std::vector<commonroad::LaneletId> path_between(const Scenario& sc, commonroad::LaneletId from, commonroad::LaneletId to) {
  std::map<commonroad::LaneletId, commonroad::LaneletId> parent{{from, from}};
  std::deque<std::pair<commonroad::LaneletId, int>> open{{from, 0}};
  while (!open.empty()) {
    const auto [at, depth] = open.front();
    open.pop_front();
    if (at == to) {
      std::vector<commonroad::LaneletId> path;
      for (commonroad::LaneletId k = to; k != from; k = parent[k]) path.push_back(k);
      std::reverse(path.begin(), path.end());
      return path;
    }
    if (depth == kGapDepth) continue;
    for (const commonroad::LaneletId s : sc.lanelets.at(at).successors)
      if (sc.lanelets.count(s) != 0 && parent.emplace(s, at).second) open.push_back({s, depth + 1});
  }
  return {};
}

/// The route of a record: its lanelets in order, gaps between successors closed, lanelets
/// it reaches only by a lane change left out (it stays in its lane).
std::vector<commonroad::LaneletId> route_of(const Scenario& sc, const Obstacle& o) {
  std::vector<commonroad::LaneletId> route;
  double arc = 0.0;
  std::vector<const State*> states{&o.initial};
  for (const State& s : o.trajectory) states.push_back(&s);
  for (const State* s : states) {
    const commonroad::LaneletId l = lanelet_of(sc, *s, arc);
    if (l == 0 || (!route.empty() && l == route.back())) continue;
    if (route.empty()) {
      route.push_back(l);
      continue;
    }
    if (std::find(route.begin(), route.end(), l) != route.end()) continue;
    const std::vector<commonroad::LaneletId> path = path_between(sc, route.back(), l);
    route.insert(route.end(), path.begin(), path.end());
  }
  return route;
}

/// The top speed of a record [m/s]: the states' speeds, or where a file gives none (0 while
/// the obstacle moves) the distance between states over their time.
double top_speed(const Obstacle& o, double dt) {
  double v = std::fabs(o.initial.v);
  const State* before = &o.initial;
  for (const State& s : o.trajectory) {
    v = std::max(v, std::fabs(s.v));
    if (s.step > before->step) v = std::max(v, std::hypot(s.x - before->x, s.y - before->y) / ((s.step - before->step) * dt));
    before = &s;
  }
  return v;
}

}  // namespace

RecordedRoutes recorded_routes(const Scenario& sc, const commonroad::PlanningProblem& pp, const std::set<std::string>& edges,
                               int first_step) {
  RecordedRoutes out;
  out.routes = "<routes>\n";
  for (const Obstacle& o : sc.obstacles) {
    if (!o.dynamic || sim::is_ego_recording(o, pp)) continue;
    if (std::find(std::begin(kDriven), std::end(kDriven), o.type) == std::end(kDriven)) {
      out.recorded.push_back({o.id, "a " + (o.type.empty() ? std::string("obstacle of no type") : o.type)});
      continue;
    }
    if (o.shapes.size() != 1 || o.shapes[0].kind != commonroad::Shape::Kind::Rectangle) {
      out.recorded.push_back({o.id, "its shape is not one rectangle"});
      continue;
    }
    // A vehicle recorded before the first step starts where it is then.
    const std::optional<State> start = o.initial.step >= first_step ? std::optional<State>(o.initial) : o.at(first_step);
    if (!start) {
      out.recorded.push_back({o.id, "its record ends before the first step"});
      continue;
    }
    std::string route;
    for (const commonroad::LaneletId l : route_of(sc, o))
      if (edges.count(edge_id(l)) != 0) route += (route.empty() ? "" : " ") + edge_id(l);
    if (route.empty()) {
      out.recorded.push_back({o.id, "its record is on no lanelet in its direction"});
      continue;
    }
    const std::string id = std::to_string(o.id);
    const double top = top_speed(o, sc.dt);
    out.routes += "  <vType id=\"t" + id + "\" length=\"" + sumo_number(o.shapes[0].length) + "\" width=\"" + sumo_number(o.shapes[0].width) +
                  "\" maxSpeed=\"" + sumo_number(std::max(top, kStanding)) + "\" accel=\"2.6\" decel=\"4.5\" emergencyDecel=\"9.0\" sigma=\"0\" minGap=\"2.0\"/>\n" +
                  "  <route id=\"r" + id + "\" edges=\"" + route + "\"/>\n";
    out.insertions.push_back({start->step, id, "r" + id, "t" + id, start->x, start->y, start->theta, std::fabs(start->v), o.shapes[0].length,
                             top < kStanding});
  }
  out.routes += "</routes>\n";
  std::stable_sort(out.insertions.begin(), out.insertions.end(), [](const Insertion& a, const Insertion& b) { return a.step < b.step; });
  return out;
}

}  // namespace rtplan::sumo
