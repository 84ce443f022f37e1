#pragma once
/// How the closed loop gets a cycle's plan when it is not the in-process planner: the DDS
/// bridge to `rtplan node`, or the same message round trip in-process (dds/wire_exchange).
#include <span>
#include <string>

#include "rtplan/planner.hpp"

namespace rtplan::sim {

/// The plan of one cycle as the exchange delivered it.
struct ExchangeResult {
  PlanStatus status = PlanStatus::NotInitialized;  ///< the planner's status (from its diagnostics)
  bool missed = false;   ///< no trajectory arrived within the deadline
  std::string message;   ///< what went wrong, for errors and misses
  /// It arrived, but after the deadline: only the first cycle is waited for that long (the
  /// car has no plan to follow before it); a deadline miss all the same.
  bool late = false;
};

/// A planner reached through messages.
class PlanExchange {
public:
  virtual ~PlanExchange() = default;
  /// Once per run, after the simulation's own planner accepted `config` and the path:
  /// hands both to the remote planner. Returns an error message, or empty when ready.
  virtual std::string start(const PlannerConfig& config, std::span<const Point2> reference, std::span<const Point2> left,
                            std::span<const Point2> right) = 0;
  /// Plans the cycle at simulation time `t` [s] from `input` into `trajectory`.
  virtual ExchangeResult plan(const PlannerInput& input, double t, Trajectory& trajectory) = 0;
  /// What the exchange observed over the run, for the result (empty: nothing to say).
  [[nodiscard]] virtual std::string summary() const { return ""; }
};

}  // namespace rtplan::sim
