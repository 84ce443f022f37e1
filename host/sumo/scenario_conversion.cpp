#include "sumo/scenario_conversion.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <pugixml.hpp>

#include "sumo/plain_network.hpp"
#include "sumo/recorded_routes.hpp"

extern char** environ;

namespace rtplan::sumo {
namespace {

namespace fs = std::filesystem;

/// Lanes' speed in the converted net: above any vehicle's, whose own top speed bounds it [m/s].
constexpr double kLaneSpeed = 70.0;
/// A vehicle whose footprint overlaps the ego's start is taken out (the record had none
/// there; a distance this small is an overlap in the float noise) [m].
constexpr double kOverlapMargin = 0.01;

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
  if (!out) throw InteractiveError(p.string() + ": cannot write: " + std::strerror(errno));
}

/// The last `n` lines of a file.
std::string tail(const fs::path& p, std::size_t n) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::string out;
  for (std::size_t i = lines.size() > n ? lines.size() - n : 0; i < lines.size(); ++i) out += (out.empty() ? "" : " | ") + lines[i];
  return out;
}

/// Runs netconvert on the plain files in `dir`; throws InteractiveError with its log's end.
void run_netconvert(const fs::path& dir, const std::string& file) {
  const std::string log = (dir / "netconvert.log").string();
  std::vector<std::string> args{"netconvert", "--node-files", (dir / "net.nod.xml").string(), "--edge-files",
                                (dir / "net.edg.xml").string(), "--connection-files", (dir / "net.con.xml").string(),
                                "--output-file", (dir / "net.net.xml").string(), "--offset.disable-normalization", "true",
                                "--no-turnarounds", "true", "--geometry.remove", "false", "--junctions.join", "false",
                                "--no-warnings", "true", "--xml-validation", "never"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int err = posix_spawnp(&pid, "netconvert", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) throw InteractiveError(file + ": cannot run netconvert (Debian: apt-get install sumo): " + std::strerror(err));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw InteractiveError(file + ": netconvert could not build a SUMO net of the map: " + tail(log, 3));
}

/// The edges of the built net.
std::set<std::string> net_edges(const fs::path& net, const std::string& file) {
  pugi::xml_document doc;
  if (!doc.load_file(net.c_str())) throw InteractiveError(file + ": netconvert wrote no readable net");
  std::set<std::string> out;
  for (const pugi::xml_node e : doc.child("net").children("edge"))
    if (std::string(e.attribute("function").value()) != "internal") out.insert(e.attribute("id").value());
  if (out.empty()) throw InteractiveError(file + ": the SUMO net of the map has no edge");
  return out;
}

/// A seed from the name: the same file runs the same traffic everywhere (FNV-1a).
int seed_of(const std::string& name) {
  std::uint32_t h = 2166136261u;
  for (const unsigned char c : name) h = (h ^ c) * 16777619u;
  return static_cast<int>(h & 0x7fffffffu);
}

}  // namespace

InteractiveScenario convert_for_sumo(const commonroad::Scenario& sc, const commonroad::PlanningProblem& pp,
                                     const std::string& file, const std::string& dir) {
  const fs::path d(dir);
  std::error_code ec;
  fs::create_directories(d, ec);
  if (ec) throw InteractiveError(dir + ": cannot create the folder: " + ec.message());
  // 1. The net.
  const PlainNetwork net = plain_network(sc, kLaneSpeed);
  write(d / "net.nod.xml", net.nodes);
  write(d / "net.edg.xml", net.edges);
  write(d / "net.con.xml", net.connections);
  run_netconvert(d, file);
  // 2. The vehicles, from the problem's first step on.
  const RecordedRoutes routes = recorded_routes(sc, pp, net_edges(d / "net.net.xml", file), pp.initial.step);
  write(d / "routes.rou.xml", routes.routes);
  // 3. The configuration: SUMO judges no collision (the simulation does), teleports nobody.
  write(d / "sumo.cfg",
        "<configuration>\n  <input>\n    <net-file value=\"net.net.xml\"/>\n    <route-files value=\"routes.rou.xml\"/>\n"
        "  </input>\n  <time>\n    <begin value=\"0\"/>\n  </time>\n  <processing>\n"
        "    <time-to-teleport value=\"-1\"/>\n    <collision.action value=\"none\"/>\n"
        "    <collision.check-junctions value=\"false\"/>\n  </processing>\n</configuration>\n");
  InteractiveScenario s;
  s.dir = dir;
  s.name = sc.name;
  s.commonroad = file;
  s.sumo_config = (d / "sumo.cfg").string();
  s.dt = sc.dt;
  s.presimulation_steps = 0;  // the run inserts the vehicles of the first step and steps once
  s.simulation_steps = 0;
  for (const auto& g : pp.goals) s.simulation_steps = std::max(s.simulation_steps, g.time ? static_cast<int>(g.time->hi) - pp.initial.step : 300);
  s.seed = seed_of(sc.benchmark_id.empty() ? sc.name : sc.benchmark_id);
  s.protection_margin = kOverlapMargin;
  for (const auto& [id, why] : routes.recorded) s.recorded.push_back(id);
  s.insertions = routes.insertions;
  return s;
}

}  // namespace rtplan::sumo
