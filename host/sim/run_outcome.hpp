#pragma once
/// How a closed-loop run ended: SimResult::outcome, the "outcome" of summary.json.
#include <optional>
#include <string_view>

namespace rtplan::sim {

/// The end of one run.
enum class RunOutcome {
  GoalReached,  ///< every goal condition met at one step
  Collision,    ///< the footprint met an obstacle
  OffRoad,      ///< the footprint left the lanelets by more than the tolerance
  InvalidPlan,  ///< a step moved the car farther than its speeds drive (a jump)
  Timeout,      ///< the goal's time ran out, or max_steps
  Error,        ///< the run could not be set up or the planner returned an error
  Interrupted,  ///< stopped by a signal; neither kept nor counted (--resume runs it again)
};

/// The outcome's name in summary.json, summary.csv and on the terminal ("goal_reached", ...).
const char* outcome_name(RunOutcome outcome);
/// The outcome `name` stands for; none for a name that is not one of outcome_name's.
std::optional<RunOutcome> parse_outcome(std::string_view name);

}  // namespace rtplan::sim
