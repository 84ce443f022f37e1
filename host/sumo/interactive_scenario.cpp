#include "sumo/interactive_scenario.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>
#include <pugixml.hpp>

namespace rtplan::sumo {
namespace {

namespace fs = std::filesystem;

/// The one file of `dir` whose name ends in `suffix`.
std::string one_file(const std::string& dir, const std::string& suffix) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.size() > suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0) found.push_back(e.path().string());
  }
  if (ec) throw InteractiveError(dir + ": cannot list the folder: " + ec.message());
  if (found.size() != 1)
    throw InteractiveError(dir + ": an interactive scenario folder has one *" + suffix + " file, this one has " +
                           std::to_string(found.size()));
  return found[0];
}

/// The JSON number `key` of `j` within [lo, hi] (`integer`: a whole number).
double number(const nlohmann::json& j, const std::string& file, const char* key, double lo, double hi, bool integer) {
  if (!j.contains(key)) throw InteractiveError(file + ": no \"" + key + "\"");
  const nlohmann::json& v = j.at(key);
  if (!v.is_number()) throw InteractiveError(file + ": \"" + key + "\" is " + v.dump() + ", not a number");
  const double x = v.get<double>();
  if (!std::isfinite(x) || x < lo || x > hi || (integer && x != std::floor(x))) {
    std::ostringstream m;
    m << file << ": \"" << key << "\" is " << v.dump() << ", not " << (integer ? "a whole number" : "a number") << " in [" << lo
      << ", " << hi << "]";
    throw InteractiveError(m.str());
  }
  return x;
}

/// Whether SUMO's configuration sets the lane-change duration (the other lane-change model).
bool sets_lane_change_duration(const std::string& cfg) {
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_file(cfg.c_str());
  if (!r) throw InteractiveError(cfg + ": not a SUMO configuration: " + r.description() + " at byte " + std::to_string(r.offset));
  const pugi::xml_node root = doc.child("configuration");
  if (!root) throw InteractiveError(cfg + ": not a SUMO configuration: no <configuration>");
  return !root.select_node(".//lanechange.duration").node().empty();
}

}  // namespace

bool is_scenario_folder(const std::string& path) {
  std::error_code ec;
  return fs::is_directory(path, ec);
}

InteractiveScenario read_interactive(const std::string& dir) {
  InteractiveScenario s;
  s.dir = dir;
  s.name = fs::path(dir).lexically_normal().filename().string();
  if (s.name.empty()) s.name = fs::path(dir).lexically_normal().parent_path().filename().string();
  s.commonroad = one_file(dir, ".cr.xml");
  s.sumo_config = one_file(dir, ".sumo.cfg");
  const std::string settings = (fs::path(dir) / "simulation_config.json").string();
  std::ifstream in(settings);
  if (!in) throw InteractiveError(settings + ": missing (the benchmark's run settings: dt, presimulation_steps, ...)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InteractiveError(settings + ": not JSON: " + e.what());
  }
  if (!j.is_object()) throw InteractiveError(settings + ": not a JSON object");
  s.dt = number(j, settings, "dt", 1e-3, 10.0, false);
  s.presimulation_steps = static_cast<int>(number(j, settings, "presimulation_steps", 0, 1e6, true));
  s.simulation_steps = static_cast<int>(number(j, settings, "simulation_steps", 1, 1e6, true));
  s.seed = static_cast<int>(number(j, settings, "random_seed", 0, 2147483647.0, true));
  if (j.contains("protection_margin")) s.protection_margin = number(j, settings, "protection_margin", 0.0, 100.0, false);
  if (j.contains("lateral_resolution") && !sets_lane_change_duration(s.sumo_config))
    s.lateral_resolution = number(j, settings, "lateral_resolution", 0.0, 100.0, false);
  if (s.lateral_resolution && *s.lateral_resolution == 0.0) s.lateral_resolution.reset();  // 0: no sublane model
  return s;
}

}  // namespace rtplan::sumo
