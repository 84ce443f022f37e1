#pragma once
/// What replay.html shows of a closed-loop run: the simulation's result as the page's plain
/// data (host::ReplayRun), with the goal of its planning problem and the chosen candidates'
/// weighted cost terms.
#include "commonroad/scenario.hpp"
#include "sim/closed_loop.hpp"
#include "viz/replay_html.hpp"

namespace rtplan::sim {

/// What replay.html shows of `r` (the run of the planning problem starting at `first_step`).
host::ReplayRun replay_run(const SimResult& r, const commonroad::Scenario& scenario, int first_step,
                           const PlannerConfig& config);

}  // namespace rtplan::sim
