#pragma once
/// Why a candidate trajectory was rejected; the first violated constraint is recorded.
#include <cstddef>
#include <cstdint>

namespace rtplan {

/// First violated constraint of a candidate (None: feasible).
enum class RejectReason : std::uint8_t {
  None = 0,       ///< feasible
  OutsidePath,    ///< s beyond the reference path, or 1 - kappa_r d <= 0 (singular frame)
  Velocity,       ///< v < 0 (reversing) or v > v_max
  Acceleration,   ///< a < a_min or a > a_max(v) (power limit above v_switch)
  /// |kappa| > tan(delta_max) / L, |kappa| v^2 > a_lat_max, or the acceleration beyond the
  /// friction circle: a^2 + (kappa v^2)^2 > friction_max^2
  Curvature,
  CurvatureRate,  ///< |kappa_dot| > kappa_dot_max
  YawRate,        ///< |psi_dot| > kappa_max v
  Collision,      ///< the swept footprint meets a predicted obstacle
  OffRoad,        ///< a footprint corner leaves the road limits
  SpeedLimit,     ///< faster than a posted limit (TrafficRules), and not coming down from above it
  StopLine,       ///< the front passes a closed stop line, or could no longer stand before one
  Pruned,         ///< not evaluated: the lower bound of its cost exceeds the selected candidate's cost
  OverBudget,     ///< not evaluated or not checked: the cycle's work budget (BudgetConfig) was spent first
  Count
};

/// Number of RejectReason values, for per-reason counters.
inline constexpr std::size_t kRejectReasonCount = static_cast<std::size_t>(RejectReason::Count);

/// Stable name of a reason, e.g. "CurvatureRate".
const char* to_string(RejectReason r);

}  // namespace rtplan
