#pragma once
/// The right of way along one route's reference path, from the signs of its lanelets: a
/// lanelet with a give-way or stop sign (205, 206, R1-2, R1-1), a priority-road sign (306,
/// 301) or right-before-left (102) hands that to the junction at its end. Vehicles of a
/// multi-agent run whose plans meet at a junction go in this order (higher right of way
/// first; between two right-before-left approaches the one from the right); where the signs
/// do not decide, the first to reach the meeting goes first (sim::AgentSelection::right_of_way).
#include <optional>
#include <vector>

#include "commonroad/route.hpp"
#include "commonroad/scenario.hpp"
#include "rtplan/reference_path.hpp"

namespace rtplan::commonroad {

/// The right of way of an approach: what its sign says, or unsigned (a road without signs
/// gives way to a priority road and goes before a give-way, as a right-before-left one).
enum class ApproachRank { Yield = 0, RightBeforeLeft = 1, Unsigned = 2, Priority = 3 };

/// The signed junction approaches along a route.
class RoutePriorities {
public:
  RoutePriorities() = default;
  /// From the signs of `route`'s lanelets (and their stop lines'), at the lanelets' ends
  /// projected onto `path` (the planner's reference on the route).
  RoutePriorities(const Scenario& sc, const Route& route, const ReferencePath& path);
  /// The rank of the approach to a meeting at arc length s [m]: the sign whose lanelet ends
  /// at most `reach` before s (or up to `reach` after it: the meeting may lie just before the
  /// stop line's end of the lanelet); Unsigned where none does.
  [[nodiscard]] ApproachRank at(double s, double reach = 30.0) const;
  [[nodiscard]] bool empty() const { return signs_.empty(); }

private:
  struct Signed {
    double s = 0.0;  ///< the end of the signed lanelet on the path [m]
    ApproachRank rank = ApproachRank::Unsigned;
  };
  std::vector<Signed> signs_;  ///< sorted by s
};

/// Whether vehicle A goes before vehicle B where their plans meet: by rank (Yield, then
/// RightBeforeLeft and Unsigned alike, then Priority), then (both right-before-left) the one
/// from the other's right, else nullopt (the signs do not decide).
/// Headings at the meeting [rad].
std::optional<bool> goes_first(ApproachRank a, double theta_a, ApproachRank b, double theta_b);

}  // namespace rtplan::commonroad
