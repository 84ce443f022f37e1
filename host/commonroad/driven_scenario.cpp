#include "commonroad/driven_scenario.hpp"

#include <charconv>
#include <sstream>

#include <pugixml.hpp>

#include "commonroad/loader.hpp"

namespace rtplan::commonroad {
namespace {

/// The shortest decimal text that reads back as `v` exactly.
std::string exact(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void add_exact(pugi::xml_node parent, const char* name, const std::string& text) {
  parent.append_child(name).append_child("exact").text().set(text.c_str());
}

/// A state's elements in the order of the format's `state` type.
void add_state(pugi::xml_node n, const State& s) {
  pugi::xml_node point = n.append_child("position").append_child("point");
  point.append_child("x").text().set(exact(s.x).c_str());
  point.append_child("y").text().set(exact(s.y).c_str());
  add_exact(n, "orientation", exact(s.theta));
  add_exact(n, "time", std::to_string(s.step));
  add_exact(n, "velocity", exact(s.v));
  add_exact(n, "acceleration", exact(s.a));
}

void add_obstacle(pugi::xml_node o, const Obstacle& ob) {
  o.append_attribute("id").set_value(ob.id);
  o.append_child("type").text().set(ob.type.c_str());
  pugi::xml_node rect = o.append_child("shape").append_child("rectangle");
  const Shape& s = ob.shapes.at(0);
  rect.append_child("length").text().set(exact(s.length).c_str());
  rect.append_child("width").text().set(exact(s.width).c_str());
  add_state(o.append_child("initialState"), ob.initial);
  pugi::xml_node traj = o.append_child("trajectory");
  for (const State& st : ob.trajectory) add_state(traj.append_child("state"), st);
}

}  // namespace

std::string driven_scenario_xml(const std::string& source, int problem, const std::vector<Obstacle>& obstacles,
                                std::size_t& left_out) {
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_file(source.c_str(), pugi::parse_default | pugi::parse_declaration);
  if (!r) throw LoadError(source + ": " + r.description() + " at byte " + std::to_string(r.offset));
  pugi::xml_node root = doc.child("commonRoad");
  if (!root) throw LoadError(source + ": no <commonRoad> element");
  while (pugi::xml_node d = root.child("dynamicObstacle")) root.remove_child(d);
  for (pugi::xml_node p = root.child("planningProblem"); p;) {
    const pugi::xml_node next = p.next_sibling("planningProblem");
    if (p.attribute("id").as_int() != problem) root.remove_child(p);
    p = next;
  }
  // The format's order: dynamic obstacles after the static ones, before the rest.
  pugi::xml_node before = root.child("phantomObstacle");
  if (!before) before = root.child("environmentObstacle");
  if (!before) before = root.child("planningProblem");
  left_out = 0;
  for (const Obstacle& ob : obstacles) {
    if (!ob.dynamic) continue;
    if (ob.trajectory.empty() || ob.shapes.empty()) {
      ++left_out;
      continue;
    }
    add_obstacle(before ? root.insert_child_before("dynamicObstacle", before) : root.append_child("dynamicObstacle"), ob);
  }
  std::ostringstream out;
  doc.save(out, "  ");
  return out.str();
}

}  // namespace rtplan::commonroad
