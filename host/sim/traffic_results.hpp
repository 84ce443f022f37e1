#pragma once
/// A run among live traffic: its TrafficReport in summary.json ("traffic") and read back,
/// and the line `rtplan sim` prints for it.
#include <string>
#include <nlohmann/json.hpp>

#include "sim/closed_loop.hpp"

namespace rtplan::sim {

/// summary.json's "traffic" of `r`, added to `row` when `r` ran among live traffic.
void add_traffic_json(const SimResult& r, nlohmann::json& row);
/// The "traffic" of a summary row read back (none: recorded traffic); throws
/// std::runtime_error naming the key when it is there but not such an object.
void traffic_from_json(const nlohmann::json& row, SimResult& r);
/// "sumo seed 369: 52 vehicles (at most 41 at once), 3 arrived, 0 teleported; per step
/// traffic 0.21 ms median (0.9 max), planning 0.35 ms median (2.1 max)".
std::string traffic_summary(const TrafficReport& t);

}  // namespace rtplan::sim
