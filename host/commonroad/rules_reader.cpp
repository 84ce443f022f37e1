// Traffic signs, lights, stop lines and incomings of a CommonRoad file (rules_reader.hpp).
#include "commonroad/rules_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "commonroad/loader.hpp"

namespace rtplan::commonroad {
namespace {

[[noreturn]] void fail(const std::string& file, const pugi::xml_node& n, const std::string& what) {
  std::string where = std::string("<") + n.name();
  if (n.attribute("id")) where += std::string(" id=\"") + n.attribute("id").value() + "\"";
  throw LoadError(file + ": " + where + ">: " + what);
}

std::string trimmed(const char* text) {
  const std::string t = text;
  const std::size_t a = t.find_first_not_of(" \t\r\n"), b = t.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? std::string() : t.substr(a, b - a + 1);
}

/// The text of `n` as a whole finite number, or nothing.
std::optional<double> number_of(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (*end != '\0' || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
  return v;
}

int id_of(const std::string& file, const pugi::xml_node& n, const char* attr) {
  const std::optional<double> v = number_of(trimmed(n.attribute(attr).value()));
  if (!v || *v != std::floor(*v) || std::fabs(*v) > 2147483647.0)
    fail(file, n, std::string("attribute ") + attr + " is not a 32-bit integer: '" + n.attribute(attr).value() + "'");
  return static_cast<int>(*v);
}

/// A lanelet id or reference: an integer within 64 bits (OpenStreetMap maps number their
/// lanelets beyond 32).
LaneletId lanelet_id_of(const std::string& file, const pugi::xml_node& n, const char* attr) {
  const std::string text = trimmed(n.attribute(attr).value());
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE)
    fail(file, n, std::string("attribute ") + attr + " is not a 64-bit integer: '" + n.attribute(attr).value() + "'");
  return v;
}

std::vector<int> refs(const std::string& file, const pugi::xml_node& n, const char* tag) {
  std::vector<int> out;
  for (const pugi::xml_node r : n.children(tag)) out.push_back(id_of(file, r, "ref"));
  return out;
}

std::vector<LaneletId> lanelet_refs(const std::string& file, const pugi::xml_node& n, const char* tag) {
  std::vector<LaneletId> out;
  for (const pugi::xml_node r : n.children(tag)) out.push_back(lanelet_id_of(file, r, "ref"));
  return out;
}

LightColor color_of(const std::string& file, const pugi::xml_node& n, const std::string& name) {
  if (name == "red") return LightColor::Red;
  if (name == "redYellow") return LightColor::RedYellow;
  if (name == "green") return LightColor::Green;
  if (name == "yellow") return LightColor::Yellow;
  if (name == "inactive") return LightColor::Inactive;
  fail(file, n, "unknown light colour '" + name + "' (red, redYellow, green, yellow, inactive)");
}

/// A whole number of steps >= lo in `n`'s child `tag`, or `fallback` where there is none.
int steps_of(const std::string& file, const pugi::xml_node& n, const char* tag, int lo, int fallback) {
  const pugi::xml_node e = n.child(tag);
  if (!e) return fallback;
  const std::optional<double> v = number_of(trimmed(e.text().get()));
  if (!v || *v != std::floor(*v) || *v < lo || *v > 1e9)
    fail(file, n, std::string("<") + tag + "> is not a whole number of steps >= " + std::to_string(lo) + ": '" +
                      e.text().get() + "'");
  return static_cast<int>(*v);
}

TrafficLight light(const std::string& file, const pugi::xml_node& n) {
  TrafficLight l;
  l.id = id_of(file, n, "id");
  const pugi::xml_node cycle = n.child("cycle");
  for (const pugi::xml_node e : cycle.children("cycleElement"))
    l.cycle.push_back({color_of(file, e, trimmed(e.child("color").text().get())), steps_of(file, e, "duration", 1, 0)});
  l.offset = steps_of(file, cycle, "timeOffset", 0, steps_of(file, n, "timeOffset", 0, 0));
  if (const pugi::xml_node a = n.child("active")) l.active = trimmed(a.text().get()) != "false";
  if (const pugi::xml_node d = n.child("direction")) l.direction = trimmed(d.text().get());
  if (l.active && l.cycle.empty()) fail(file, n, "an active light without a <cycle> of <cycleElement>s");
  return l;
}

void read_lanelet_rules(const std::string& file, const pugi::xml_node& n, Lanelet& l) {
  l.signs = refs(file, n, "trafficSignRef");
  l.lights = refs(file, n, "trafficLightRef");
  if (const pugi::xml_node s = n.child("stopLine")) {
    StopLineDef def;
    for (const pugi::xml_node p : s.children("point")) {
      const std::optional<double> x = number_of(trimmed(p.child("x").text().get()));
      const std::optional<double> y = number_of(trimmed(p.child("y").text().get()));
      if (!x || !y) fail(file, s, "a stop line point is not two finite numbers");
      def.points.push_back({*x, *y});
    }
    if (def.points.size() == 1 || def.points.size() > 2) fail(file, s, "a stop line has two points or none");
    def.signs = refs(file, s, "trafficSignRef");
    def.lights = refs(file, s, "trafficLightRef");
    l.stop_line = def;
  }
  if (const pugi::xml_node v = n.child("speedLimit")) {
    const pugi::xml_node exact = v.child("exact");
    const std::optional<double> limit = number_of(trimmed((exact ? exact : v).text().get()));
    if (!limit || *limit < 0.0) fail(file, v, "<speedLimit> is not a finite speed >= 0");
    l.speed_limit = *limit;
  }
}

}  // namespace

void read_traffic_rules(const pugi::xml_node& root, const std::string& file, Scenario& sc) {
  for (const pugi::xml_node n : root.children("trafficSign")) {
    TrafficSign s;
    s.id = id_of(file, n, "id");
    for (const pugi::xml_node e : n.children("trafficSignElement")) {
      TrafficSignElement el{trimmed(e.child("trafficSignID").text().get()), {}};
      for (const pugi::xml_node v : e.children("additionalValue")) el.values.push_back(trimmed(v.text().get()));
      s.elements.push_back(el);
    }
    sc.signs[s.id] = s;
  }
  for (const pugi::xml_node n : root.children("trafficLight")) {
    TrafficLight l = light(file, n);
    sc.lights[l.id] = l;
  }
  for (const pugi::xml_node n : root.children("lanelet")) {
    const auto it = sc.lanelets.find(lanelet_id_of(file, n, "id"));
    if (it != sc.lanelets.end()) read_lanelet_rules(file, n, it->second);
  }
  for (const pugi::xml_node x : root.children("intersection"))
    for (const pugi::xml_node n : x.children("incoming"))
      sc.incomings.push_back({lanelet_refs(file, n, "incomingLanelet"), lanelet_refs(file, n, "successorsLeft"),
                              lanelet_refs(file, n, "successorsStraight"), lanelet_refs(file, n, "successorsRight")});
}

// The sign and light semantics (scenario.hpp).

std::optional<double> TrafficSign::max_speed() const {
  std::optional<double> out;
  for (const TrafficSignElement& e : elements) {
    const bool max_sign = e.id == "R2-1" || e.id == "274" || e.id.rfind("274.", 0) == 0 || e.id.rfind("274-", 0) == 0;
    if (!max_sign) continue;
    for (const std::string& v : e.values)
      if (const std::optional<double> limit = number_of(v); limit && *limit >= 0.0) {
        out = out ? std::fmin(*out, *limit) : *limit;
        break;
      }
  }
  return out;
}

bool TrafficSign::is_stop() const {
  for (const TrafficSignElement& e : elements)
    if (e.id == "206" || e.id == "R1-1") return true;
  return false;
}

std::optional<SignPriority> TrafficSign::priority() const {
  // A post with a give-way sign and a priority sign under it (a priority road turning)
  // gives way: the lower right of way wins.
  std::optional<SignPriority> out;
  const auto lower = [&](SignPriority p) { out = out ? std::min(*out, p) : p; };
  for (const TrafficSignElement& e : elements) {
    if (e.id == "205" || e.id == "R1-2" || e.id == "206" || e.id == "R1-1") lower(SignPriority::Yield);
    else if (e.id == "102") lower(SignPriority::RightBeforeLeft);
    else if (e.id == "306" || e.id == "301") lower(SignPriority::Priority);
  }
  return out;
}

LightColor TrafficLight::color_at(long long k) const {
  if (!active) return LightColor::Inactive;
  long long period = 0;
  for (const LightPhase& p : cycle) period += p.duration;
  long long r = ((k - offset) % period + period) % period;
  for (const LightPhase& p : cycle) {
    if (r < p.duration) return p.color;
    r -= p.duration;
  }
  return cycle.back().color;
}

bool TrafficLight::governs(const std::string& turn) const {
  if (turn.empty() || direction == "all") return true;
  if (direction == "left" || direction == "straight" || direction == "right") return direction == turn;
  if (direction == "leftStraight") return turn == "left" || turn == "straight";
  if (direction == "straightRight") return turn == "straight" || turn == "right";
  if (direction == "leftRight") return turn == "left" || turn == "right";
  return true;  // a direction this reader does not know governs every turn
}

}  // namespace rtplan::commonroad
