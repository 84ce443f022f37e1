#include "sim/run_outcome.hpp"

#include <array>
#include <utility>

namespace rtplan::sim {
namespace {

constexpr std::array<std::pair<RunOutcome, const char*>, 7> kNames{{
    {RunOutcome::GoalReached, "goal_reached"},
    {RunOutcome::Collision, "collision"},
    {RunOutcome::OffRoad, "off_road"},
    {RunOutcome::InvalidPlan, "invalid_plan"},
    {RunOutcome::Timeout, "timeout"},
    {RunOutcome::Error, "error"},
    {RunOutcome::Interrupted, "interrupted"},
}};

}  // namespace

const char* outcome_name(RunOutcome outcome) {
  for (const auto& [o, name] : kNames)
    if (o == outcome) return name;
  return "unknown";  // not reached: every enumerator is in the table
}

std::optional<RunOutcome> parse_outcome(std::string_view name) {
  for (const auto& [o, n] : kNames)
    if (name == n) return o;
  return std::nullopt;
}

}  // namespace rtplan::sim
