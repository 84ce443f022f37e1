#include "commonroad/loader.hpp"

#include "commonroad/rules_reader.hpp"

#include <pugixml.hpp>

#include <algorithm>

#include <cerrno>
#include <cmath>
#include <limits>
#include <filesystem>
#include <initializer_list>
#include <fstream>
#include <set>
#include <sstream>

namespace rtplan::commonroad {
namespace {

/// Error context: the file and the element being read.
struct Ctx {
  const std::string& file;
  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& what) const {
    std::string where = std::string("<") + n.name();
    if (n.attribute("id")) where += std::string(" id=\"") + n.attribute("id").value() + "\"";
    throw LoadError(file + ": " + where + ">: " + what);
  }
};

/// XSD's lexical form of a decimal or double without INF and NaN: [+-] digits [. digits]
/// [(e|E) [+-] digits], a digit somewhere in the mantissa. strtod alone takes "1.5.5" as
/// 1.5, "15abc" as 15 and "0x23" as 35.
bool is_xsd_number(const std::string& t) {
  std::size_t i = 0, digits = 0;
  const auto digit = [&] { return i < t.size() && t[i] >= '0' && t[i] <= '9'; };
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  for (; digit(); ++i) ++digits;
  if (i < t.size() && t[i] == '.')
    for (++i; digit(); ++i) ++digits;
  if (digits == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    std::size_t exponent = 0;
    for (; digit(); ++i) ++exponent;
    if (exponent == 0) return false;
  }
  return i == t.size();
}

/// The text of element e as XML reads it: its character data (comments aside), without the
/// white space around it; an element inside makes it no number.
std::string element_text(const Ctx& c, const pugi::xml_node& e) {
  std::string text;
  for (const pugi::xml_node k : e.children()) {
    if (k.type() == pugi::node_pcdata || k.type() == pugi::node_cdata) text += k.value();
    else if (k.type() == pugi::node_element) c.fail(e, std::string("<") + k.name() + "> inside a number");
  }
  const std::size_t first = text.find_first_not_of(" \t\r\n"), last = text.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}

/// `text` as a finite number, or the error naming element n, what and the text.
double parse_number(const Ctx& c, const pugi::xml_node& n, const std::string& what, const std::string& text) {
  const double v = is_xsd_number(text) ? std::strtod(text.c_str(), nullptr) : std::numeric_limits<double>::quiet_NaN();
  if (!std::isfinite(v)) c.fail(n, what + " is not a finite number: '" + text + "'");
  return v;
}

double number(const Ctx& c, const pugi::xml_node& n, const char* child) {
  const pugi::xml_node e = n.child(child);
  if (!e) c.fail(n, std::string("missing <") + child + ">");
  return parse_number(c, n, std::string("<") + child + ">", element_text(c, e));
}

/// Attribute `attr` of n as an integer of CommonRoad's (xsd:integer), within 64 bits.
long long integer_attr64(const Ctx& c, const pugi::xml_node& n, const char* attr) {
  const pugi::xml_attribute a = n.attribute(attr);
  if (!a) c.fail(n, std::string("missing attribute ") + attr);
  const std::string text = a.value();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0') c.fail(n, std::string("attribute ") + attr + " is not an integer: '" + text + "'");
  if (errno == ERANGE) c.fail(n, std::string("attribute ") + attr + " is outside the 64-bit integer range: '" + text + "'");
  return v;
}

/// A lanelet id or reference: 64-bit (maps drawn from OpenStreetMap number beyond 32 bits).
LaneletId lanelet_id(const Ctx& c, const pugi::xml_node& n, const char* attr) { return integer_attr64(c, n, attr); }

/// An obstacle's or planning problem's id: 32-bit here (the planner's obstacle ids and the
/// DDS messages are), so a larger one is an error, never wrapped onto another id.
int integer_attr(const Ctx& c, const pugi::xml_node& n, const char* attr) {
  const long long v = integer_attr64(c, n, attr);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    c.fail(n, std::string("attribute ") + attr + " is outside the 32-bit integer range: '" + n.attribute(attr).value() + "'");
  return static_cast<int>(v);
}

/// A time step: an integer (CommonRoad's nonNegativeInteger) up to kMaxTimeStep.
double time_step(const Ctx& c, const pugi::xml_node& n, const char* child) {
  const double v = number(c, n, child);
  if (v < 0.0 || v > kMaxTimeStep || v != std::floor(v))
    c.fail(n, std::string("<") + child + "> is not a time step (an integer in [0, " + std::to_string(kMaxTimeStep) +
                  "]): '" + element_text(c, n.child(child)) + "'");
  return v;
}

/// <exact> or <intervalStart>/<intervalEnd>, each read by `value`.
using ValueReader = double (*)(const Ctx&, const pugi::xml_node&, const char*);
Interval interval_of(const Ctx& c, const pugi::xml_node& n, ValueReader value) {
  if (n.child("exact")) {
    const double v = value(c, n, "exact");
    return {v, v};
  }
  if (n.child("intervalStart") && n.child("intervalEnd")) {
    Interval i{value(c, n, "intervalStart"), value(c, n, "intervalEnd")};
    if (i.lo > i.hi) c.fail(n, "intervalStart > intervalEnd");
    return i;
  }
  c.fail(n, "expected <exact> or <intervalStart> and <intervalEnd>");
}

/// A real interval (orientation, velocity, ...).
Interval interval(const Ctx& c, const pugi::xml_node& n) { return interval_of(c, n, number); }
/// A <time> element: time steps.
Interval time_interval(const Ctx& c, const pugi::xml_node& n) { return interval_of(c, n, time_step); }

std::vector<Point2> points(const Ctx& c, const pugi::xml_node& n) {
  std::vector<Point2> out;
  for (const pugi::xml_node p : n.children("point")) out.push_back({number(c, p, "x"), number(c, p, "y")});
  return out;
}

Shape shape(const Ctx& c, const pugi::xml_node& n) {
  Shape s;
  const std::string kind = n.name();
  if (kind == "rectangle") {
    s.kind = Shape::Kind::Rectangle;
    s.length = number(c, n, "length");
    s.width = number(c, n, "width");
    if (!(s.length > 0 && s.width > 0)) c.fail(n, "length and width must be > 0");
  } else if (kind == "circle") {
    s.kind = Shape::Kind::Circle;
    s.radius = number(c, n, "radius");
    if (!(s.radius > 0)) c.fail(n, "radius must be > 0");
  } else if (kind == "polygon") {
    s.kind = Shape::Kind::Polygon;
    s.vertices = points(c, n);
    if (s.vertices.size() < 3) c.fail(n, "a polygon needs at least 3 points");
  } else {
    c.fail(n, "unknown shape");
  }
  if (const pugi::xml_node ctr = n.child("center")) s.center = {number(c, ctr, "x"), number(c, ctr, "y")};
  if (n.child("orientation")) s.orientation = number(c, n, "orientation");
  return s;
}

std::vector<Shape> shapes(const Ctx& c, const pugi::xml_node& n) {
  std::vector<Shape> out;
  for (const pugi::xml_node e : n.children()) {
    const std::string k = e.name();
    if (k == "shapeGroup") {
      for (const pugi::xml_node g : e.children()) out.push_back(shape(c, g));
    } else if (k == "rectangle" || k == "circle" || k == "polygon") {
      out.push_back(shape(c, e));
    }
  }
  return out;
}

/// A state: position as a point (an exact position) or a region (its centre), orientation,
/// time, velocity, acceleration, yaw rate.
State state(const Ctx& c, const pugi::xml_node& n, bool need_time) {
  State s;
  const pugi::xml_node pos = n.child("position");
  if (!pos) c.fail(n, "missing <position>");
  if (const pugi::xml_node pt = pos.child("point")) {
    s.x = number(c, pt, "x");
    s.y = number(c, pt, "y");
  } else {
    // A position known as a region (CommonRoad allows shapes): its centre, the middle of
    // the shapes' centres (a polygon's: the middle of its vertices' extent).
    const std::vector<Shape> region = shapes(c, pos);
    if (region.empty()) c.fail(pos, "a position needs a <point> or a shape (rectangle, circle, polygon)");
    for (const Shape& r : region) {
      Point2 m = r.center;
      if (r.kind == Shape::Kind::Polygon) {
        double lo_x = r.vertices[0].x, hi_x = lo_x, lo_y = r.vertices[0].y, hi_y = lo_y;
        for (const Point2& v : r.vertices) {
          lo_x = std::min(lo_x, v.x), hi_x = std::max(hi_x, v.x), lo_y = std::min(lo_y, v.y), hi_y = std::max(hi_y, v.y);
        }
        m = {0.5 * (lo_x + hi_x), 0.5 * (lo_y + hi_y)};
      }
      s.x += m.x / static_cast<double>(region.size());
      s.y += m.y / static_cast<double>(region.size());
    }
  }
  if (n.child("orientation")) s.theta = interval(c, n.child("orientation")).lo;
  if (n.child("time")) {
    s.step = static_cast<int>(time_interval(c, n.child("time")).lo);
  } else if (need_time) {
    c.fail(n, "missing <time>");
  }
  if (n.child("velocity")) s.v = interval(c, n.child("velocity")).lo;
  if (n.child("acceleration")) s.a = interval(c, n.child("acceleration")).lo;
  if (n.child("yawRate")) s.yaw_rate = interval(c, n.child("yawRate")).lo;
  return s;
}

Lanelet lanelet(const Ctx& c, const pugi::xml_node& n) {
  Lanelet l;
  l.id = lanelet_id(c, n, "id");
  l.left = points(c, n.child("leftBound"));
  l.right = points(c, n.child("rightBound"));
  if (l.left.size() < 2 || l.right.size() < 2) c.fail(n, "leftBound and rightBound need at least 2 points each");
  if (l.left.size() != l.right.size()) {
    // Unequal bounds: resample the shorter onto the longer's count by arc length.
    auto resample = [](const std::vector<Point2>& p, std::size_t m) {
      std::vector<double> acc{0.0};
      for (std::size_t i = 1; i < p.size(); ++i) acc.push_back(acc.back() + std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y));
      std::vector<Point2> out;
      std::size_t j = 0;
      for (std::size_t k = 0; k < m; ++k) {
        const double s = acc.back() * static_cast<double>(k) / static_cast<double>(m - 1);
        while (j + 2 < p.size() && acc[j + 1] < s) ++j;
        const double seg = acc[j + 1] - acc[j];
        const double u = seg > 0 ? std::clamp((s - acc[j]) / seg, 0.0, 1.0) : 0.0;
        out.push_back({p[j].x + u * (p[j + 1].x - p[j].x), p[j].y + u * (p[j + 1].y - p[j].y)});
      }
      return out;
    };
    const std::size_t m = std::max(l.left.size(), l.right.size());
    l.left = resample(l.left, m);
    l.right = resample(l.right, m);
  }
  for (std::size_t i = 0; i < l.left.size(); ++i)
    l.center.push_back({0.5 * (l.left[i].x + l.right[i].x), 0.5 * (l.left[i].y + l.right[i].y)});
  for (const pugi::xml_node s : n.children("successor")) l.successors.push_back(lanelet_id(c, s, "ref"));
  for (const pugi::xml_node s : n.children("predecessor")) l.predecessors.push_back(lanelet_id(c, s, "ref"));
  if (const pugi::xml_node a = n.child("adjacentLeft")) {
    l.adjacent_left = lanelet_id(c, a, "ref");
    l.left_same_direction = std::string(a.attribute("drivingDir").value()) != "opposite";
  }
  if (const pugi::xml_node a = n.child("adjacentRight")) {
    l.adjacent_right = lanelet_id(c, a, "ref");
    l.right_same_direction = std::string(a.attribute("drivingDir").value()) != "opposite";
  }
  for (const pugi::xml_node t : n.children("laneletType")) l.types.push_back(t.text().get());
  return l;
}

Obstacle obstacle(const Ctx& c, const pugi::xml_node& n, bool dynamic) {
  Obstacle o;
  o.id = integer_attr(c, n, "id");
  o.dynamic = dynamic;
  o.type = n.child("type").text().get();
  o.shapes = shapes(c, n.child("shape"));
  if (o.shapes.empty()) c.fail(n, "missing or empty <shape>");
  const pugi::xml_node init = n.child("initialState");
  if (!init) c.fail(n, "missing <initialState>");
  o.initial = state(c, init, false);
  for (const pugi::xml_node occ : n.child("occupancySet").children("occupancy")) {
    Occupancy oc;
    if (!occ.child("time")) c.fail(occ, "missing <time>");
    oc.time = time_interval(c, occ.child("time"));
    oc.shapes = shapes(c, occ.child("shape"));
    if (oc.shapes.empty()) c.fail(occ, "missing or empty <shape>");
    o.occupancies.push_back(oc);
  }
  for (const pugi::xml_node s : n.child("trajectory").children("state")) {
    State st = state(c, s, true);
    if (st.step <= o.initial.step) continue;  // real files repeat time 0: the initial state wins
    if (!o.trajectory.empty() && st.step <= o.trajectory.back().step) c.fail(s, "trajectory times must increase");
    o.trajectory.push_back(st);
  }
  return o;
}

/// Fails on an element child of `n` whose name is not in `known`: where the format allows
/// no other element, one it does not have (a misspelling: <Time>, <dynamicobstacle>, an
/// <ellipse>) would otherwise be dropped and, in a goal, weaken it.
void only_known_children(const Ctx& c, const pugi::xml_node& n, std::initializer_list<const char*> known) {
  for (const pugi::xml_node e : n.children()) {
    if (e.type() != pugi::node_element) continue;
    const std::string k = e.name();
    if (std::none_of(known.begin(), known.end(), [&](const char* x) { return k == x; }))
      c.fail(n, "unknown element <" + k + "> (CommonRoad has no such element here; it would be dropped)");
  }
}

GoalState goal(const Ctx& c, const pugi::xml_node& n) {
  GoalState g;
  only_known_children(c, n, {"time", "position", "orientation", "velocity"});
  if (const pugi::xml_node pos = n.child("position"))
    only_known_children(c, pos, {"point", "rectangle", "circle", "polygon", "lanelet", "shapeGroup"});
  if (n.child("time")) g.time = time_interval(c, n.child("time"));
  if (n.child("velocity")) g.velocity = interval(c, n.child("velocity"));
  if (n.child("orientation")) g.orientation = interval(c, n.child("orientation"));
  if (const pugi::xml_node pos = n.child("position")) {
    for (const pugi::xml_node l : pos.children("lanelet")) g.lanelets.push_back(lanelet_id(c, l, "ref"));
    for (const pugi::xml_node e : pos.children()) {
      const std::string k = e.name();
      if (k == "rectangle" || k == "circle" || k == "polygon") g.shapes.push_back(shape(c, e));
      if (k == "shapeGroup")
        for (const pugi::xml_node s : e.children()) g.shapes.push_back(shape(c, s));
    }
    if (pos.child("point")) {
      Shape pt;  // an exact goal point: a tiny circle
      pt.kind = Shape::Kind::Circle;
      pt.radius = 0.5;
      pt.center = {number(c, pos.child("point"), "x"), number(c, pos.child("point"), "y")};
      g.shapes.push_back(pt);
    }
  }
  return g;
}

}  // namespace

std::vector<Point2> Lanelet::polygon() const {
  std::vector<Point2> p = left;
  p.insert(p.end(), right.rbegin(), right.rend());
  return p;
}

std::optional<State> Obstacle::at(int step) const {
  if (step == initial.step) return initial;
  if (!dynamic) return step >= initial.step ? std::optional<State>(initial) : std::nullopt;
  // A record of consecutive steps (the usual one, and a multi-agent run's live one) is
  // indexed directly; any other is searched.
  if (!trajectory.empty() && step >= trajectory.front().step) {
    const auto i = static_cast<std::size_t>(step - trajectory.front().step);
    if (i < trajectory.size() && trajectory[i].step == step) return trajectory[i];
  }
  for (const State& s : trajectory)
    if (s.step == step) return s;
  return std::nullopt;
}

std::vector<std::vector<Point2>> Obstacle::occupied_at(int step) const {
  if (const auto st = at(step)) return place_shapes(shapes, st->x, st->y, st->theta);
  std::vector<std::vector<Point2>> out;
  for (const Occupancy& oc : occupancies)
    if (oc.time.contains(step))
      for (auto& p : place_shapes(oc.shapes, 0.0, 0.0, 0.0)) out.push_back(std::move(p));
  return out;
}

std::vector<std::vector<Point2>> place_shapes(const std::vector<Shape>& shapes, double x, double y, double theta) {
  std::vector<std::vector<Point2>> out;
  const double c = std::cos(theta), s = std::sin(theta);
  for (const Shape& sh : shapes) {
    std::vector<Point2> local;
    if (sh.kind == Shape::Kind::Rectangle) {
      const double l = sh.length / 2, w = sh.width / 2;
      local = {{l, w}, {-l, w}, {-l, -w}, {l, -w}};
    } else if (sh.kind == Shape::Kind::Circle) {
      for (int k = 0; k < 16; ++k) local.push_back({sh.radius * std::cos(k * M_PI / 8), sh.radius * std::sin(k * M_PI / 8)});
    } else {
      local = sh.vertices;  // a polygon's vertices, in the frame the shape belongs to
    }
    const double co = std::cos(sh.orientation), so = std::sin(sh.orientation);
    std::vector<Point2> world;
    for (const Point2& p : local) {
      const double lx = sh.center.x + co * p.x - so * p.y, ly = sh.center.y + so * p.x + co * p.y;
      world.push_back({x + c * lx - s * ly, y + s * lx + c * ly});
    }
    out.push_back(world);
  }
  return out;
}

Scenario parse_scenario(const std::string& xml, const std::string& name) {
  pugi::xml_document doc;
  const pugi::xml_parse_result res = doc.load_buffer(xml.data(), xml.size());
  if (!res) {
    // Report the line of the byte offset.
    const std::size_t off = static_cast<std::size_t>(res.offset);
    const long line = 1 + std::count(xml.begin(), xml.begin() + static_cast<long>(std::min(off, xml.size())), '\n');
    throw LoadError(name + ":" + std::to_string(line) + ": invalid XML: " + res.description());
  }
  const Ctx c{name};
  const pugi::xml_node root = doc.child("commonRoad");
  if (!root) throw LoadError(name + ": the root element is not <commonRoad>");
  Scenario sc;
  sc.file = name;
  sc.name = std::filesystem::path(name).stem().string();
  sc.benchmark_id = root.attribute("benchmarkID").value();
  sc.version = root.attribute("commonRoadVersion").value();
  sc.dt = root.attribute("timeStepSize") ? parse_number(c, root, "timeStepSize", root.attribute("timeStepSize").value()) : 0.1;
  if (!(sc.dt > 0.0 && sc.dt <= 1.0)) c.fail(root, "timeStepSize must be in (0, 1] s");
  only_known_children(c, root, {"location", "scenarioTags", "lanelet", "trafficSign", "trafficLight", "intersection",
                                "staticObstacle", "dynamicObstacle", "phantomObstacle", "environmentObstacle",
                                "planningProblem", "obstacle"});
  for (const pugi::xml_node n : root.children("lanelet")) {
    Lanelet l = lanelet(c, n);
    if (!sc.lanelets.emplace(l.id, l).second) c.fail(n, "duplicate lanelet id");
  }
  // References must resolve; a dangling one is an error (the meaning is not clear).
  for (const auto& [id, l] : sc.lanelets) {
    std::vector<LaneletId> refs = l.successors;
    refs.insert(refs.end(), l.predecessors.begin(), l.predecessors.end());
    if (l.adjacent_left) refs.push_back(l.adjacent_left);
    if (l.adjacent_right) refs.push_back(l.adjacent_right);
    for (const LaneletId r : refs)
      if (!sc.lanelets.count(r))
        throw LoadError(name + ": <lanelet id=\"" + std::to_string(id) + "\">: reference to missing lanelet " + std::to_string(r));
  }
  read_traffic_rules(root, name, sc);
  for (const pugi::xml_node n : root.children("staticObstacle")) sc.obstacles.push_back(obstacle(c, n, false));
  for (const pugi::xml_node n : root.children("dynamicObstacle")) sc.obstacles.push_back(obstacle(c, n, true));
  // 2018b: <obstacle> with <role>static|dynamic</role>.
  for (const pugi::xml_node n : root.children("obstacle"))
    sc.obstacles.push_back(obstacle(c, n, std::string(n.child("role").text().get()) == "dynamic"));
  // Ids are unique in a file (the schema's key): two obstacles or two planning problems of
  // one id would share a run folder, a solution and a verdict. (Files at hand repeat an id
  // across kinds, a lanelet's as a sign's: that much is read.)
  std::set<int> obstacle_ids, problem_ids;
  for (const Obstacle& o : sc.obstacles)
    if (!obstacle_ids.insert(o.id).second)
      throw LoadError(name + ": obstacle id " + std::to_string(o.id) + " is given twice (CommonRoad ids are unique in a file)");
  for (const pugi::xml_node n : root.children("planningProblem")) {
    PlanningProblem p;
    p.id = integer_attr(c, n, "id");
    if (!problem_ids.insert(p.id).second) c.fail(n, "planning problem id given twice (CommonRoad ids are unique in a file)");
    const pugi::xml_node init = n.child("initialState");
    if (!init) c.fail(n, "missing <initialState>");
    p.initial = state(c, init, false);
    for (const pugi::xml_node g : n.children("goalState")) {
      GoalState gs = goal(c, g);
      for (const LaneletId l : gs.lanelets)
        if (!sc.lanelets.count(l)) c.fail(g, "goal references missing lanelet " + std::to_string(l));
      p.goals.push_back(gs);
    }
    sc.problems.push_back(p);
  }
  return sc;
}

Scenario load_scenario(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw LoadError(path + ": is a directory, not a scenario file");
  // A FIFO or a device is read until its writer ends, which a signal does not interrupt,
  // or forever (/dev/zero): a scenario is a file.
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw LoadError(path + ": not a regular file (a FIFO, socket or device), not a scenario file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError(path + ": cannot open the scenario file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string xml = ss.str();
  if (xml.find_first_not_of(" \t\r\n") == std::string::npos) throw LoadError(path + ": the scenario file is empty");
  return parse_scenario(xml, path);
}

Interval normalised_orientation(const Interval& iv) {
  const double turn = 2.0 * M_PI;
  const double width = std::min(iv.hi - iv.lo, turn);
  double lo = std::remainder(iv.lo, turn);  // in [-pi, pi]
  if (lo <= -M_PI) lo += turn;
  return {lo, lo + width};
}

}  // namespace rtplan::commonroad
