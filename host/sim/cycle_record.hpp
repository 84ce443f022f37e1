#pragma once
/// `rtplan sim --record-every-cycle`: a run and each of its cycles' planner inputs, with
/// what the plan gave, as frames of the cycle record (the format: embedded/cycle_record.hpp,
/// which reads it on the target; docs/wcet.md).
#include <span>
#include <string>

#include "rtplan/planner.hpp"

namespace rtplan::sim {

/// Appends the run frame: the run's name, configuration, reference path and bounds.
void append_run_frame(std::string& out, const std::string& name, const PlannerConfig& config, std::span<const Point2> path,
                      std::span<const Point2> left, std::span<const Point2> right);

/// Appends the frame of the cycle at `step`: its input, and what `output` (its plan) gave in
/// `cycle_us` [us].
void append_cycle_frame(std::string& out, int step, const PlannerInput& input, const PlannerOutput& output, double cycle_us);

}  // namespace rtplan::sim
