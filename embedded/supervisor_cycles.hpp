#pragma once
/// Supervisor cycles for the scene runner: the core's Supervisor (rtplan/supervisor.hpp) on
/// the default scene with its two obstacles, first with a good primary, then with each fault
/// mode, the primary sent as a real one is (200 points at varying spacing).
#include "rtplan/planner.hpp"
#include "scene_runner.hpp"

namespace rtplan::embedded {

/// Runs and prints every mode's cycles with `planner` (re-initialised on the default scene)
/// and `own` as rtplan's own plan; returns the number of cycles that did not end as expected.
int run_supervisor_cycles(const Sink& sink, Planner& planner, PlannerOutput& own);

}  // namespace rtplan::embedded
