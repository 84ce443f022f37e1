#include "commonroad/route.hpp"

#include "rtplan/capacity.hpp"

#include "commonroad/drivable_bounds.hpp"
#include "commonroad/polyline.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <stdexcept>
#include <string>

namespace rtplan::commonroad {
namespace {

/// Farthest a road boundary is placed from the reference [m]: beyond the planner's
/// projection tube (at most a few metres) a boundary changes nothing.
constexpr double kMaxRoadWidth = 8.0;
/// The first point of `pts` from index i on in direction `step` (+1 or -1) that differs from
/// pts[i]; pts[i] itself when there is none (repeated points give no direction).
Point2 distinct_from(const std::vector<Point2>& pts, std::size_t i, int step) {
  for (auto j = static_cast<std::ptrdiff_t>(i) + step; j >= 0 && j < static_cast<std::ptrdiff_t>(pts.size()); j += step) {
    const Point2& q = pts[static_cast<std::size_t>(j)];
    if (q.x != pts[i].x || q.y != pts[i].y) return q;
  }
  return pts[i];
}

/// A lanelet whose centre line is shorter than this has no direction to drive in: its
/// bound points (all but) coincide [m].
constexpr double kMinLaneletLength = 0.01;

/// Shortest straight tail after the route's last lanelet [m].
constexpr double kStraightTail = 30.0;

bool degenerate(const Lanelet& l) { return polyline_length(l.center) < kMinLaneletLength; }

/// How far along the centre line, each way from a vertex, its direction is taken for the
/// check of crossing bounds [m]: the segments next to a vertex can be centimetres long and
/// point anywhere (a repeated bound point shifted a little, a zigzag of the recording).
constexpr double kBoundCheckChord = 0.5;

/// The centre line's direction at vertex i: from the last vertex at least kBoundCheckChord
/// before it to the first at least that far after it (or the ends).
Point2 chord_direction(const std::vector<Point2>& c, std::size_t i) {
  std::size_t a = i, b = i;
  for (double run = 0.0; a > 0 && run < kBoundCheckChord; --a) run += std::hypot(c[a].x - c[a - 1].x, c[a].y - c[a - 1].y);
  for (double run = 0.0; b + 1 < c.size() && run < kBoundCheckChord; ++b)
    run += std::hypot(c[b + 1].x - c[b].x, c[b + 1].y - c[b].y);
  return {c[b].x - c[a].x, c[b].y - c[a].y};
}

/// The first vertex where lanelet l's left bound lies on or right of its right bound (the
/// bounds cross), seen along its centre line's direction there (chord_direction); none
/// when they do not.
std::optional<std::size_t> crossed_bounds(const Lanelet& l) {
  const std::size_t n = std::min({l.left.size(), l.right.size(), l.center.size()});
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 t = chord_direction(l.center, i);
    const double wx = l.left[i].x - l.right[i].x, wy = l.left[i].y - l.right[i].y;
    if ((t.x != 0.0 || t.y != 0.0) && t.x * wy - t.y * wx < 0.0) return i;
  }
  return std::nullopt;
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
std::vector<LaneletId> lanelets_at(const Scenario& sc, Point2 p, double heading) {
  std::vector<std::pair<double, LaneletId>> hits;
  for (const auto& [id, l] : sc.lanelets)
    if (point_in_polygon(p, l.polygon())) hits.push_back({angle_diff(heading_near(l, p), heading), id});
  std::sort(hits.begin(), hits.end());
  std::vector<LaneletId> out;
  for (const auto& h : hits)
    if (h.first < M_PI / 2) out.push_back(h.second);
  if (!out.empty()) return out;
  // Inside no lanelet of its direction (a state just beside the road, or in the lane of the
  // other direction while it overtakes): the nearest centre line within 5 m whose direction
  // fits, measured to its segments (a centre line's points can lie 20 m apart).
  double best = 5.0;
  LaneletId id_best = 0;
  for (const auto& [id, l] : sc.lanelets)
    if (const double d = polyline_distance(p, l.center); d < best && angle_diff(heading_near(l, p), heading) < M_PI / 2) {
      best = d;
      id_best = id;
    }
  if (id_best) out.push_back(id_best);
  return out;
}

/// The lanelets a route may end in, and how far along each the goal lies: a goal shape's
/// centre (a lane change must join before it), else the lanelet's end [m].
struct Goals {
  std::vector<LaneletId> ids;
  std::map<LaneletId, double> room;
  [[nodiscard]] bool has(LaneletId id) const { return std::find(ids.begin(), ids.end(), id) != ids.end(); }
};

Goals goal_lanelets(const Scenario& sc, const PlanningProblem& pp) {
  Goals out;
  for (const GoalState& g : pp.goals) {
    for (const LaneletId id : g.lanelets) {
      out.ids.push_back(id);
      out.room[id] = polyline_length(sc.lanelets.at(id).center);
    }
    for (const Shape& s : g.shapes) {
      Point2 c = s.center;
      if (s.kind == Shape::Kind::Polygon && !s.vertices.empty()) {
        c = {0, 0};
        for (const Point2& v : s.vertices) c = {c.x + v.x / s.vertices.size(), c.y + v.y / s.vertices.size()};
      }
      for (const auto& [id, l] : sc.lanelets)
        if (point_in_polygon(c, l.polygon())) {
          out.ids.push_back(id);
          const double at = arc_of(l.center, c);
          out.room[id] = out.room.count(id) ? std::max(out.room[id], at) : at;
        }
    }
  }
  return out;
}

/// Two bounds closer than this at a lanelet's middle are one shared bound [m] (maps that
/// omit the adjacency links still draw neighbouring lanes on one line).
constexpr double kSharedBound = 0.3;
/// Largest direction difference of two lanelets that are lanes of one road [rad].
constexpr double kSameDirection = 0.5;

/// The same-direction neighbour of l on side `side` (+1 left, -1 right): its adjacency
/// link, or where the file gives none, a lanelet whose opposite bound runs along l's bound
/// at l's middle in l's direction (0: none).
LaneletId neighbour(const Scenario& sc, const Lanelet& l, int side) {
  const LaneletId linked = side > 0 ? l.adjacent_left : l.adjacent_right;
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

/// A lane change leaves its lane this far after where the car entered it (after the car
/// itself on the first lanelet) [m]: early, so that long lanelets do not delay it.
constexpr double kChangeKeep = 8.0;
/// A lane change joins the neighbour this far ahead of where it leaves [m]; where the
/// neighbour ends first (a goal lanelet, a lane that does not go on), at its end, but
/// never in less than kMinChangeLength (a sideways jump) [m].
constexpr double kChangeLength = 20.0;
constexpr double kMinChangeLength = 8.0;
/// A lane change takes at least this long at the car's initial speed where the lanes have
/// the room [s]: 20 m are 2.5 s at 8 m/s, and a reference that changes lanes in 20 m at
/// 23 m/s turns at 0.04 1/m (20 m/s^2 sideways), so that every candidate near it broke the
/// curvature or acceleration limits and the car braked in front of its follower.
constexpr double kChangeTime = 2.5;
/// Spacing of the points of a lane change on the reference [m].
constexpr double kChangeStep = 1.0;
/// Route cost per metre a lane change lacks (shortened, squeezed into a lanelet's end, or
/// running past the end of a lane that does not go on) [m/m]: a route that has the room
/// wins, one without room is still found.
constexpr double kSqueezeCost = 50.0;

/// A lanelet on the route, with where the path runs along its centre line [m]. The entry
/// can lie beyond its end (a lane change that joins on its successor).
struct Leg {
  LaneletId id = 0;
  double entry = 0.0, exit = 0.0;
  bool change_next = false;  ///< the next leg is the neighbour, not a successor
  double blend_from = 0.0;   ///< entered by a change: where it starts, projected on this lane
};

/// A search node: a lanelet, and whether it was entered by a change fitted into it (so that
/// another change can follow inside it) rather than one that may run on past its end.
using Node = std::pair<LaneletId, bool>;

/// How the search reached a node: the route's length to its entry (costs included) [m],
/// the leg it has, and the exit of the leg before it [m].
struct Label {
  double dist = 0.0;
  Leg leg{};
  Node node{}, prev{};
  bool by_change = false;
  double prev_exit = 0.0;
};

/// The legs from `start` to `goal` along the labels' links.
std::vector<Leg> legs_to(const std::map<Node, Label>& label, Node start, Node goal) {
  std::vector<Node> ids{goal};
  while (ids.back() != start) ids.push_back(label.at(ids.back()).prev);
  std::reverse(ids.begin(), ids.end());
  std::vector<Leg> legs;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    legs.push_back(label.at(ids[i]).leg);
    if (i + 1 < ids.size() && label.at(ids[i + 1]).by_change) {
      legs.back().change_next = true;
      legs.back().exit = label.at(ids[i + 1]).prev_exit;
    }
  }
  return legs;
}

/// The change from lanelet `from` (entered at `entry`) to its neighbour `to`, with its cost
/// beyond the distance driven: shortened to join before the goal on a goal lanelet, or
/// before the end of a lane that does not go on (or of any with `fit`), first by leaving
/// at once, then by a shorter change.
Label change_label(const Scenario& sc, Node from, double entry, LaneletId to, bool fit, const Goals& goals, double d,
                   double change_length) {
  const std::vector<Point2>& a = sc.lanelets.at(from.first).center;
  const Lanelet& n = sc.lanelets.at(to);
  const double len = polyline_length(a);
  const double room = goals.has(to) ? goals.room.at(to)
                     : fit || n.successors.empty() ? polyline_length(n.center)
                                                   : std::numeric_limits<double>::infinity();
  double exit = std::min(entry + kChangeKeep, len);
  double base = arc_of(n.center, point_at(a, exit));
  if (base + kChangeLength > room) {
    exit = std::min(entry + std::max(0.0, kChangeKeep - (base + kChangeLength - room)), len);
    base = arc_of(n.center, point_at(a, exit));
  }
  // As long as the speed asks for where the lane has the room; the cost counts only what
  // lacks of kChangeLength, so that the routes found are the same.
  const double change = std::clamp(room - base, kMinChangeLength, std::max(kChangeLength, change_length));
  const double lack = (entry + kChangeKeep > len ? entry + kChangeKeep - len : 0.0) + std::max(0.0, kChangeLength - change) +
                      std::max(0.0, base + change - room);
  // A lane change costs 10 m, and more the later it comes: of routes with the same
  // changes, the one that changes first wins (it reaches the goal's lane in time).
  Label l;
  l.dist = d + std::max(0.0, exit - entry) + change + 10.0 + 0.05 * d + kSqueezeCost * lack;
  l.leg = {to, base + change, polyline_length(n.center), false, base};
  l.node = {to, fit};
  l.prev = from;
  l.by_change = true;
  l.prev_exit = exit;
  return l;
}

/// Dijkstra over successors and same-direction lane changes, each lanelet reached at an
/// entry offset, so that consecutive changes are placed where they fit.
std::vector<Leg> search(const Scenario& sc, LaneletId start, double start_s, const Goals& goals, double change_length) {
  std::map<Node, Label> label;
  using Item = std::pair<double, Node>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const Node first{start, false};
  const double len0 = polyline_length(sc.lanelets.at(start).center);
  label[first] = {0.0, {start, start_s, len0, false, start_s}, first, first, false, 0.0};
  open.push({0.0, first});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    const Label at = label[u];
    if (d > at.dist) continue;
    if (goals.has(u.first)) return legs_to(label, first, u);
    const Lanelet& l = sc.lanelets.at(u.first);
    const double len = at.leg.exit, e = at.leg.entry;
    std::vector<Label> edges;
    for (const LaneletId s : l.successors) {
      // Entered where the path arrives: beyond the end of a lane that does not go on (or
      // of a goal lanelet) held at its end, at a cost.
      const double n_len = polyline_length(sc.lanelets.at(s).center);
      const double carry = std::max(0.0, e - len);
      const double held = goals.has(s)                      ? std::min(carry, goals.room.at(s))
                          : sc.lanelets.at(s).successors.empty() ? std::min(carry, n_len)
                                                                 : carry;
      const double w = std::max(0.0, len - e) + kSqueezeCost * (carry - held);
      edges.push_back({d + w, {s, held, n_len, false, held}, {s, false}, u, false, 0.0});
    }
    // A change from a lanelet entered beyond its end (or near it) is squeezed into its end;
    // into a lane that goes on, both a change that may run past its end and one fitted in.
    for (int side : {1, -1})
      if (const LaneletId n = neighbour(sc, l, side))
        for (bool fit : {false, true}) edges.push_back(change_label(sc, u, e, n, fit, goals, d, change_length));
    for (const Label& edge : edges) {
      if (edge.node != first && (!label.count(edge.node) || edge.dist < label[edge.node].dist)) {
        label[edge.node] = edge;
        open.push({edge.dist, edge.node});
      }
    }
  }
  return {};
}

/// The successor chain (first successors) after `last` for up to max_length metres of
/// their centre lines, each leg entered where the previous one's path arrives.
std::vector<Leg> follow(const Scenario& sc, const Leg& last, double max_length) {
  std::vector<Leg> legs;
  double carry = std::max(0.0, last.entry - last.exit), total = 0.0;
  LaneletId id = last.id;
  while (total < max_length) {
    const Lanelet& l = sc.lanelets.at(id);
    if (l.successors.empty()) break;
    id = l.successors[0];
    if (id == last.id || std::any_of(legs.begin(), legs.end(), [&](const Leg& g) { return g.id == id; })) break;
    const double len = polyline_length(sc.lanelets.at(id).center);
    legs.push_back({id, carry, len, false});
    total += std::max(0.0, len - carry);
    carry = std::max(0.0, carry - len);
  }
  return legs;
}

/// The point `s` metres along leg i's centre line, continued on the legs after it that
/// are its successors.
Point2 point_on_legs(const Scenario& sc, const std::vector<Leg>& legs, std::size_t i, double s) {
  while (i + 1 < legs.size() && !legs[i].change_next) {
    const double len = polyline_length(sc.lanelets.at(legs[i].id).center);
    if (s <= len) break;
    s -= len;
    ++i;
  }
  return point_at(sc.lanelets.at(legs[i].id).center, s);
}

/// The lane change into leg i: along the new lane, offset by where the old one was left,
/// the offset fading smoothly (3t^2 - 2t^3) to nothing at the entry; so the path follows a
/// curving road through the change instead of cutting it with a chord.
void append_change(const Scenario& sc, const std::vector<Leg>& legs, std::size_t i, std::vector<Point2>& ref) {
  const Leg& g = legs[i];
  const Point2 from = point_at(sc.lanelets.at(legs[i - 1].id).center, legs[i - 1].exit);
  const Point2 foot = point_on_legs(sc, legs, i, g.blend_from);
  const double span = g.entry - g.blend_from;
  const int n = std::max(1, static_cast<int>(std::ceil(span / kChangeStep)));
  for (int k = 1; k < n; ++k) {
    const double t = static_cast<double>(k) / n, fade = 1.0 - t * t * (3.0 - 2.0 * t);
    const Point2 q = point_on_legs(sc, legs, i, g.blend_from + t * span);
    append_point(ref, {q.x + fade * (from.x - foot.x), q.y + fade * (from.y - foot.y)});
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

std::optional<Point2> goal_point(const Scenario& sc, const PlanningProblem& pp, const std::vector<LaneletId>& route) {
  for (const GoalState& g : pp.goals) {
    if (!g.lanelets.empty()) {
      // The goal lanelet the route ends in, else the first one.
      LaneletId id = g.lanelets[0];
      for (const LaneletId l : g.lanelets)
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
  double best = std::numeric_limits<double>::infinity();
  LaneletId id = 0;
  for (const auto& [lid, l] : sc.lanelets)
    if (const double d = l.center.size() == 1 ? std::hypot(l.center[0].x - p.x, l.center[0].y - p.y)
                                              : polyline_distance(p, l.center);
        d < best) {
      best = d;
      id = lid;
    }
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "no lanelet under the initial state (%.2f, %.2f) in driving direction; the nearest centre line "
                "(lanelet %lld) is %.1f m away",
                p.x, p.y, static_cast<long long>(id), best);
  return buf;
}

namespace {

/// The legs from the initial lanelet to a goal lanelet (or 500 m along successors when the
/// goal has no position).
std::vector<Leg> route_legs(const Scenario& sc, const std::vector<LaneletId>& starts, Point2 p0, const Goals& goals,
                            double change_length) {
  std::vector<Leg> legs;
  if (goals.ids.empty()) {
    legs = {{starts[0], 0.0, polyline_length(sc.lanelets.at(starts[0]).center), false}};
    const std::vector<Leg> more = follow(sc, legs[0], kPositionlessReach - legs[0].exit);
    legs.insert(legs.end(), more.begin(), more.end());
    return legs;
  }
  for (const LaneletId s : starts) {
    legs = search(sc, s, arc_of(sc.lanelets.at(s).center, p0), goals, change_length);
    if (!legs.empty()) return legs;
  }
  throw std::runtime_error("no route from the initial lanelet to a goal lanelet");
}

/// Centre lines from where each leg is entered to where it is left, a lead-in before the
/// first and a straight tail of `tail_length` (at least kStraightTail) after the last; a lane
/// change runs along the new lane from one leg's exit to the next one's entry (append_change).
std::vector<Point2> centre_line(const Scenario& sc, const std::vector<Leg>& legs, double tail_length) {
  std::vector<Point2> ref;
  const Lanelet& first = sc.lanelets.at(legs[0].id);
  if (!first.predecessors.empty()) {
    const std::vector<Point2>& pre = sc.lanelets.at(first.predecessors[0]).center;
    const double len = polyline_length(pre);
    append_between(ref, pre, 0.5 * len, len);
  } else {
    ref = straight(first.center[0], distinct_from(first.center, 0, 1), 10.0, false);
  }
  for (std::size_t i = 0; i < legs.size(); ++i) {
    if (i > 0 && legs[i - 1].change_next) append_change(sc, legs, i, ref);
    append_between(ref, sc.lanelets.at(legs[i].id).center, i == 0 ? 0.0 : legs[i].entry, legs[i].exit);
  }
  if (ref.empty() || polyline_length(ref) < kMinLaneletLength) {
    std::string ids;
    for (const Leg& g : legs) ids += (ids.empty() ? "" : ", ") + std::to_string(g.id);
    throw std::runtime_error("the route's lanelets (" + ids + ") have no length: their bound points coincide");
  }
  // Where the map ends the road goes on straight (the open end the road check and the
  // checker extend): as far as a candidate reaches, so that a goal near the map's end is not
  // driven through braking for the end of the path (a recorded car's last state is often
  // there, at speed).
  const std::vector<Point2> tail =
      straight(ref.back(), distinct_from(ref, ref.size() - 1, -1), std::max(kStraightTail, tail_length), true);
  ref.insert(ref.end(), tail.begin(), tail.end());
  return ref;
}

/// How near the reference may come back to its beginning beyond the goal [m]: a lane's
/// half width (a road that bends back runs a lane or more away; one that lies on itself, 0),
/// and how far along it it must be to have come back (not just gone on) [m].
constexpr double kComeBack = 2.0, kComeBackArc = 30.0;

/// The last vertex of `ref` (arc lengths `acc`) at or before i1 and beyond s_goal before
/// the reference comes back onto its part from vertex i0 to s_start + kComeBackArc (a ring:
/// the tail beyond the goal runs round onto the start, where the car's place would be
/// ambiguous); i1 when it does not.
std::size_t before_coming_back(const std::vector<Point2>& ref, const std::vector<double>& acc, std::size_t i0, std::size_t i1,
                               double s_start, double s_goal) {
  for (std::size_t i = i0 + 1; i <= i1; ++i) {
    if (acc[i] <= s_goal) continue;
    for (std::size_t j = i0; j + 1 < ref.size() && acc[j] <= s_start + kComeBackArc; ++j)
      if (acc[i] - acc[j + 1] > kComeBackArc && segment_distance(ref[i], ref[j], ref[j + 1]) < kComeBack)
        return std::max(i - 1, i0 + 1);
  }
  return i1;
}

/// `ref` cut to [start - 20 m, goal + tail_length] in whole segments (a lanelet can be
/// kilometres long): from the last vertex before the one end to the first after the other.
/// How far along the route a goal without a position lies: where `top_speed` takes the car
/// by the end of the latest time interval, at most kPositionlessReach [m].
double positionless_reach(const Scenario& sc, const PlanningProblem& pp, double top_speed) {
  double last_step = -1.0;
  for (const GoalState& g : pp.goals) {
    if (!g.time) return kPositionlessReach;  // one goal state lasts for ever
    last_step = std::max(last_step, g.time->hi);
  }
  if (last_step < 0.0) return kPositionlessReach;
  const double seconds = std::max(0.0, last_step - pp.initial.step) * sc.dt;
  return std::min(kPositionlessReach, top_speed * seconds);
}

void cut_to_problem(std::vector<Point2>& ref, const Scenario& sc, const PlanningProblem& pp, const std::vector<LaneletId>& lanelets,
                    double tail_length, double top_speed) {
  std::vector<double> acc{0.0};
  for (std::size_t i = 1; i < ref.size(); ++i) acc.push_back(acc.back() + std::hypot(ref[i].x - ref[i - 1].x, ref[i].y - ref[i - 1].y));
  // On a ring the route runs past the start again at its end (the tail beyond a goal just
  // behind the start), where the nearest foot may lie: the car starts on the first pass.
  const double s_start = first_pass_arc(ref, {pp.initial.x, pp.initial.y}, kFirstPassSlack);
  double s_goal = s_start + positionless_reach(sc, pp, top_speed);
  // The goal along the route from the start on: on a ring the goal lanelet is also behind
  // the start (the predecessor before it), where its nearest point would cut the route short.
  if (const auto g = goal_point(sc, pp, lanelets)) {
    std::size_t from = 0;
    while (from + 2 < ref.size() && acc[from + 1] <= s_start) ++from;
    const std::vector<Point2> ahead(ref.begin() + static_cast<long>(from), ref.end());
    s_goal = std::max(acc[from] + arc_of(ahead, *g), s_start);
  }
  std::size_t i0 = 0, i1 = ref.size() - 1;
  while (i0 + 1 < ref.size() && acc[i0 + 1] <= s_start - 20.0) ++i0;
  while (i1 > i0 + 1 && acc[i1 - 1] >= s_goal + tail_length) --i1;
  i1 = before_coming_back(ref, acc, i0, i1, s_start, s_goal);
  const std::vector<Point2> cut(ref.begin() + static_cast<long>(i0), ref.begin() + static_cast<long>(i1) + 1);
  if (cut.size() >= 2) ref = cut;
}

}  // namespace

void fit_to_capacity(std::vector<Point2>& pts, std::size_t capacity) {
  if (pts.size() <= capacity || capacity < 2) return;
  // Evenly by arc length, its ends kept: a map drawn with more points than the planner
  // holds (a 1 km lanelet every 0.5 m) is the same road at a spacing it holds.
  const double length = polyline_length(pts);
  std::vector<Point2> out;
  out.reserve(capacity);
  for (std::size_t i = 0; i < capacity; ++i)
    out.push_back(point_at(pts, length * static_cast<double>(i) / static_cast<double>(capacity - 1)));
  pts = std::move(out);
}

Route find_route(const Scenario& sc, const PlanningProblem& pp, double tail_length, double top_speed) {
  // 1. The start lanelets, 2. the legs to a goal lanelet and the tail beyond, 3. their centre
  // line cut to the problem, 4. the road around it.
  if (sc.lanelets.empty()) throw std::runtime_error("the scenario has no lanelets");
  const Point2 p0{pp.initial.x, pp.initial.y};
  std::vector<LaneletId> starts = lanelets_at(sc, p0, pp.initial.theta);
  if (starts.empty()) throw std::runtime_error(no_start_message(sc, p0));
  // A degenerate lanelet under the start gives no direction to drive in: one of the others.
  const LaneletId first_start = starts[0];
  std::erase_if(starts, [&](LaneletId id) { return degenerate(sc.lanelets.at(id)); });
  if (starts.empty())
    throw std::runtime_error("the start lies on lanelet " + std::to_string(first_start) +
                             " only, which is degenerate: its centre line is shorter than 0.01 m (the bound points coincide)");
  std::vector<Leg> legs = route_legs(sc, starts, p0, goal_lanelets(sc, pp), kChangeTime * std::max(0.0, pp.initial.v));
  Route r;
  for (const Leg& g : legs) {
    if (const auto i = crossed_bounds(sc.lanelets.at(g.id)))
      throw std::runtime_error("lanelet " + std::to_string(g.id) + " on the route has crossing bounds: its left bound lies right of its right bound at vertex " + std::to_string(*i));
    r.lanelets.push_back(g.id);
  }
  const std::vector<Leg> extension = follow(sc, legs.back(), std::max(kRouteTail, tail_length));
  legs.insert(legs.end(), extension.begin(), extension.end());
  r.reference = centre_line(sc, legs, tail_length);
  cut_to_problem(r.reference, sc, pp, r.lanelets, tail_length, top_speed);
  fit_to_capacity(r.reference, kMaxPathPoints);
  bound_reference(LaneletUnion(sc), r);
  return r;
}

void bound_reference(const LaneletUnion& road, Route& r) {
  drivable_bounds(road, r.reference, kMaxRoadWidth, r.left, r.right);
  fit_bound_to_capacity(r.left, kMaxPathPoints);
  fit_bound_to_capacity(r.right, kMaxPathPoints);
}

}  // namespace rtplan::commonroad
