#pragma once
/// The simulation's own judge of the traffic rules, beside ../shared/checker/rules.py: each
/// driven step's speed against the posted limit under the car's centre (commonroad::MapLimits),
/// and the front's crossings of the route's stop lines: on red or red-yellow of a light that
/// governs the route's turn, or past a stop sign without having stood (0.1 m/s or less with the
/// front 0 to 5 m before it). Counted per run in the summary row (`rules`).
#include <vector>

#include "commonroad/route_rules.hpp"
#include "rtplan/reference_path.hpp"
#include "sim/ego_sample.hpp"

namespace rtplan::sim {

/// What a run broke, in steps.
struct RuleCounts {
  int speed_steps = 0;       ///< steps above the limit (+ 0.05 m/s, the checker's tolerance)
  bool start_over = false;   ///< the initial state is above the limit already
  int red_crossings = 0;     ///< stop lines crossed on red or red-yellow
  int stop_sign_misses = 0;  ///< stop signs passed without standing
  [[nodiscard]] int total() const { return speed_steps + red_crossings + stop_sign_misses; }
};

/// The judge of one run.
class RulesJudge {
public:
  /// For a car whose front is half_length ahead of its centre, along `path` (the planner's).
  RulesJudge(const commonroad::Scenario& sc, const commonroad::RouteRules& rules, const ReferencePath& path,
             double half_length);
  /// The state reached at scenario step `step`; the first call is the initial state.
  void observe(int step, const EgoSample& e);
  [[nodiscard]] const RuleCounts& counts() const { return counts_; }
  /// The planner's path changed (a route window moved on): the stop lines are `rules`' now,
  /// along it, and the last state's front is found on it again; the counts stay.
  void rebase(const commonroad::RouteRules& rules);

private:
  const commonroad::Scenario& sc_;
  commonroad::MapLimits limits_;
  std::vector<commonroad::RouteStopLine> lines_;
  const ReferencePath& path_;
  double half_length_;
  std::vector<bool> stood_;
  bool first_ = true;
  double front_s_ = 0.0;  ///< the last state's front along the path [m]
  EgoSample last_{};      ///< the last state observed
  RuleCounts counts_{};
};

}  // namespace rtplan::sim
