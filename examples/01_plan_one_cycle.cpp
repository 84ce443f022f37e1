// Example 1: plan one cycle on your own reference path with the core alone.
// Build: part of `make` (build/bin/example_01_plan_one_cycle).
#include <cstdio>

#include "rtplan/planner.hpp"

static rtplan::Planner planner;  // all planner memory, static: no heap anywhere
static rtplan::PlannerOutput output;

int main() {
  // A gentle left curve: 50 points, 2 m apart.
  rtplan::Point2 path[50];
  for (int i = 0; i < 50; ++i) path[i] = {2.0 * i, 0.002 * i * i * 2.0 * 2.0};
  rtplan::PlannerConfig config;  // defaults: BMW 320i, 30 steps x 0.1 s, 64 candidates
  if (planner.init(config, path) != rtplan::PlanStatus::Ok) {
    std::printf("init failed: %s (index %d)\n", planner.last_error().what, planner.last_error().index);
    return 1;
  }
  rtplan::PlannerInput input;
  input.ego = {10.0, 0.5, 0.0, 10.0, 0.0, 0.0};  // x, y [m], theta [rad], v [m/s], a [m/s^2], kappa [1/m]
  const rtplan::PlanStatus st = planner.plan(input, output);
  // Pruned candidates were not evaluated: their cost's lower bound exceeds the selected one's.
  const std::uint32_t pruned = output.rejections[static_cast<std::size_t>(rtplan::RejectReason::Pruned)];
  std::printf("status %s: candidate %d of %u, %u feasible of %u evaluated (%u pruned), cost %.3f\n",
              rtplan::to_string(st), output.selected, output.candidate_count, output.feasible_count,
              output.candidate_count - pruned, pruned, output.cost.total);
  for (std::size_t r = 1; r < rtplan::kRejectReasonCount; ++r)
    if (output.rejections[r] > 0 && r != static_cast<std::size_t>(rtplan::RejectReason::Pruned))
      std::printf("  rejected for %s: %u\n", rtplan::to_string(static_cast<rtplan::RejectReason>(r)), output.rejections[r]);
  const rtplan::TrajectoryPoint& end = output.trajectory.back();
  std::printf("after %.1f s: x %.2f m, y %.2f m, v %.2f m/s\n", end.t, end.x, end.y, end.v);
  return rtplan::is_outcome(st) ? 0 : 1;
}
