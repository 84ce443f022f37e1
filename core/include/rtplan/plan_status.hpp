#pragma once
/// Result of `Planner::init` and `Planner::plan`: >= 0 an outcome, < 0 an error.
#include <cstddef>
#include <cstdint>

namespace rtplan {

/// Outcome (>= 0) or error (< 0) of a planner call.
enum class PlanStatus : std::int8_t {
  Ok = 0,            ///< the lowest-cost feasible candidate was selected
  Fallback = 1,      ///< no candidate was feasible; the braking fallback passes every check
  Emergency = 2,     ///< no candidate was feasible and the fallback violates a check too (see Planner::plan)
  /// The work budget (BudgetConfig) ran out: the cheapest free candidate among those it
  /// reached, not necessarily the cheapest of all (none reached: Fallback or Emergency,
  /// with PlannerOutput::budget_exhausted)
  BudgetExhausted = 3,
  InvalidInput = -1,             ///< a planner input is not finite or out of its range
  NotInitialized = -2,           ///< `plan` before a successful `init`
  InvalidConfig = -3,            ///< a configuration value is not finite or out of range
  PathTooShort = -4,             ///< fewer than 2 distinct reference points
  PathNotFinite = -5,            ///< a reference point is NaN or infinite
  PathSelfIntersecting = -6,     ///< the reference polyline crosses or nears itself
  PathCurvatureTooHigh = -7,     ///< |kappa_r| exceeds the configured bound after smoothing
  PathCapacity = -8,             ///< too many points, or too long for the sample capacity
  OutsideProjectionDomain = -9,  ///< the ego state has no unique projection on the path
  Capacity = -10,                ///< the sampling configuration exceeds a capacity
};

/// True for the outcomes (a trajectory was written), false for errors.
constexpr bool is_outcome(PlanStatus s) { return static_cast<std::int8_t>(s) >= 0; }

/// Stable name of a status, e.g. "OutsideProjectionDomain".
const char* to_string(PlanStatus s);

/// What was wrong: a static description of the field and the offending index (or -1).
struct ErrorDetail {
  const char* what = "";   ///< e.g. "reference_path point is NaN" (static storage)
  std::int32_t index = -1;  ///< element index the error refers to, -1 when none
};

/// `e.what`, followed by " (index N)" when it names an element, written into `buf` of
/// `size` bytes (cut to fit, always terminated); returns `buf`. Every surface that reports
/// an ErrorDetail (CLI, simulation, DDS diagnostics, Python) says it the same way.
char* describe(const ErrorDetail& e, char* buf, std::size_t size);

}  // namespace rtplan
