#pragma once
/// A multi-agent run's outputs: the agents table and the work in summary.json, agents.csv
/// (one row per agent) and agent_states.csv (every driven state), and the line `rtplan sim`
/// prints.
#include <string>
#include <nlohmann/json.hpp>

#include "sim/closed_loop.hpp"

namespace rtplan::sim {

/// summary.json's "agents" (one object per agent) and "throughput" of `r`, added to `row`
/// when `r` is a multi-agent run's.
void add_agents_json(const SimResult& r, nlohmann::json& row);
/// The agents and the work of a summary row read back (what the report needs).
void agents_from_json(const nlohmann::json& row, SimResult& r);
/// agents.csv: id, type, driven, outcome, message, steps, time to goal.
std::string agents_csv(const SimResult& r);
/// agent_states.csv: id, t, x, y, theta, v, a of every driven agent's every step.
std::string agent_states_csv(const SimResult& r);
/// "23 agents driven (19 goal_reached, 4 timeout), 2 not driven; 24 vehicles, 6,900
/// cycles, 1.9 M candidates/s, step median 3.1 ms, max 8.8 ms".
std::string agents_summary(const SimResult& r);

}  // namespace rtplan::sim
