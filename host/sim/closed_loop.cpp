#include "sim/closed_loop.hpp"

#include "sim/init_ladder.hpp"
#include "sim/vehicle_run.hpp"

namespace rtplan::sim {

PlanStatus init_planner(Planner& planner, PlannerConfig& cfg, const commonroad::Route& route) {
  return init_with_ladder(planner, cfg, route.reference, route.left, route.right);
}

using commonroad::Scenario;

std::string run_dir(const Scenario& sc, std::size_t index) {
  if (sc.problems.size() <= 1 || index >= sc.problems.size()) return sc.name;
  return sc.name + "/pp" + std::to_string(sc.problems[index].id);
}

SimResult run_closed_loop(const Scenario& sc, std::size_t index, const SimOptions& opt) {
  VehicleRun run(sc, sc.problems.at(index), run_dir(sc, index), opt);
  if (run.start()) {
    for (int step = sc.problems[index].initial.step;; ++step) {
      if (!run.prepare(step) || !run.plan(step)) break;
      run.advance(step);
      if (!run.judge(step)) break;
    }
  }
  return run.result();
}

}  // namespace rtplan::sim
