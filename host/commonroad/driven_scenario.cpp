#include "commonroad/driven_scenario.hpp"

#include <algorithm>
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

void add_obstacle(pugi::xml_node o, const Obstacle& ob, bool v2018b) {
  o.append_attribute("id").set_value(ob.id);
  if (v2018b) o.append_child("role").text().set("dynamic");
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

std::string driven_scenario_xml(const std::string& source, int problem, const std::vector<Obstacle>& driven,
                                const std::vector<int>& keep, std::size_t& left_out) {
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_file(source.c_str(), pugi::parse_default | pugi::parse_declaration);
  if (!r) throw LoadError(source + ": " + r.description() + " at byte " + std::to_string(r.offset));
  pugi::xml_node root = doc.child("commonRoad");
  if (!root) throw LoadError(source + ": no <commonRoad> element");
  // The file's form: 2018b has <obstacle> with a role, 2020a <dynamicObstacle>.
  const bool v2018b = std::string(root.attribute("commonRoadVersion").value()) == "2018b";
  const auto kept = [&](pugi::xml_node n) { return std::find(keep.begin(), keep.end(), n.attribute("id").as_int()) != keep.end(); };
  for (pugi::xml_node n = root.first_child(); n;) {
    const pugi::xml_node next = n.next_sibling();
    const std::string tag = n.name();
    const bool dynamic = tag == "dynamicObstacle" || (tag == "obstacle" && std::string(n.child_value("role")) == "dynamic");
    if (dynamic && !kept(n)) root.remove_child(n);
    n = next;
  }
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
  const char* tag = v2018b ? "obstacle" : "dynamicObstacle";
  for (const Obstacle& ob : driven) {
    if (ob.trajectory.empty() || ob.shapes.empty()) {
      ++left_out;
      continue;
    }
    add_obstacle(before ? root.insert_child_before(tag, before) : root.append_child(tag), ob, v2018b);
  }
  std::ostringstream out;
  doc.save(out, "  ");
  return out.str();
}

}  // namespace rtplan::commonroad
