#pragma once
/// replay.html: a self-contained page (data and script inline, no network) with a time
/// slider and a play button showing the scene over time: lanelets, obstacles, the ego and
/// its footprint, the chosen and the candidate trajectories. Opened with "#selftest" it
/// steps the slider by itself and reports in <body data-selftest> whether it drew.
#include <string>

#include "commonroad/scenario.hpp"
#include "rtplan/planner_config.hpp"
#include "sim/closed_loop.hpp"

namespace rtplan::host {

/// The replay page of one closed-loop run.
std::string replay_html(const sim::SimResult& result, const commonroad::Scenario& scenario, const PlannerConfig& config);

}  // namespace rtplan::host
