#include "sim/traffic_results.hpp"

#include <cstdio>
#include <stdexcept>

namespace rtplan::sim {

void add_traffic_json(const SimResult& r, nlohmann::json& row) {
  if (!r.traffic) return;
  const TrafficReport& t = *r.traffic;
  row["traffic"] = {{"simulator", t.simulator},
                    {"seed", t.seed},
                    {"vehicles", t.vehicles},
                    {"most_vehicles", t.most_vehicles},
                    {"arrived", t.arrived},
                    {"teleported", t.teleported},
                    {"removed_at_start", t.removed_at_start},
                    {"recorded", t.recorded},
                    {"ego_insertions", t.ego_insertions},
                    {"traffic_ms_median", t.traffic_ms_median},
                    {"traffic_ms_max", t.traffic_ms_max},
                    {"plan_ms_median", t.plan_ms_median},
                    {"plan_ms_max", t.plan_ms_max}};
}

void traffic_from_json(const nlohmann::json& row, SimResult& r) {
  if (!row.contains("traffic") || row["traffic"].is_null()) return;
  const nlohmann::json& j = row["traffic"];
  if (!j.is_object()) throw std::runtime_error("\"traffic\" is not an object");
  TrafficReport t;
  try {
    t.simulator = j.value("simulator", std::string("sumo"));
    t.seed = j.value("seed", 0);
    t.vehicles = j.value("vehicles", std::size_t{0});
    t.most_vehicles = j.value("most_vehicles", std::size_t{0});
    t.arrived = j.value("arrived", std::size_t{0});
    t.teleported = j.value("teleported", std::vector<std::string>{});
    t.removed_at_start = j.value("removed_at_start", std::vector<std::string>{});
    t.recorded = j.value("recorded", std::size_t{0});
    t.ego_insertions = j.value("ego_insertions", 0);
    t.traffic_ms_median = j.value("traffic_ms_median", 0.0);
    t.traffic_ms_max = j.value("traffic_ms_max", 0.0);
    t.plan_ms_median = j.value("plan_ms_median", 0.0);
    t.plan_ms_max = j.value("plan_ms_max", 0.0);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("\"traffic\": ") + e.what());
  }
  r.traffic = t;
}

std::string traffic_summary(const TrafficReport& t) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "%s seed %d: %zu vehicles (at most %zu at once), %zu arrived, %zu teleported; per step traffic %.2f ms "
                "median (%.2f max), planning %.2f ms median (%.2f max)",
                t.simulator.c_str(), t.seed, t.vehicles, t.most_vehicles, t.arrived, t.teleported.size(), t.traffic_ms_median,
                t.traffic_ms_max, t.plan_ms_median, t.plan_ms_max);
  std::string s = buf;
  if (t.recorded > 0) s += "; " + std::to_string(t.recorded) + " of the file's obstacles stay recorded";
  if (!t.removed_at_start.empty()) s += "; " + std::to_string(t.removed_at_start.size()) + " taken out at the ego's start";
  if (t.ego_insertions > 1) s += "; the ego inserted " + std::to_string(t.ego_insertions) + " times";
  return s;
}

}  // namespace rtplan::sim
