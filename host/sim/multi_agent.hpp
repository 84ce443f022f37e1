#pragma once
/// Multi-agent closed loop (issue 24): the chosen dynamic obstacles (cars, trucks, buses,
/// motorcycles) are driven by planners of their own, each along the route under its record,
/// at its recorded speeds, to the end of its record (position and time within
/// AgentSelection's tolerances). Every step all vehicles plan from one snapshot of the scene,
/// in which each sees the others' driven states and last plans (and the recorded futures of
/// the rest), then all advance and the snapshot is updated: the result depends on neither
/// the order nor the thread count. An agent that reaches its goal or runs out of its goal's
/// time leaves the scene (as its record does); one whose run ends otherwise (a collision,
/// off the road, an error) stands where it ended.
#include "commonroad/scenario.hpp"
#include "sim/closed_loop.hpp"

namespace rtplan::sim {

/// The ego's result of a multi-agent run (with its agents and the work) and the scene as
/// it happened: the driven agents' obstacles follow their driven states (for the run's files).
struct MultiAgentRun {
  SimResult ego;
  commonroad::Scenario scene;
};

/// Runs planning problem `index` of `sc` with `options.agents` driven (all of them
/// recorded when it is none: the same as run_closed_loop).
MultiAgentRun run_multi_agent(const commonroad::Scenario& sc, std::size_t index, const SimOptions& options);

/// Why obstacle `o` cannot be an agent (stays recorded), or empty when it can.
std::string agent_refusal(const commonroad::Obstacle& o, const AgentSelection& selection);

}  // namespace rtplan::sim
