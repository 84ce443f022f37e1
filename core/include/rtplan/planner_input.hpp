#pragma once
/// Input of one planning cycle.
#include <optional>
#include <span>

#include "rtplan/frenet.hpp"
#include "rtplan/goal_region.hpp"
#include "rtplan/longitudinal_target.hpp"
#include "rtplan/obstacle.hpp"
#include "rtplan/traffic_rules.hpp"

namespace rtplan {

/// The ego state x_t = (x, y, v, a, theta) plus the current curvature, at the vehicle
/// centre (the CommonRoad convention, so no conversion is needed at that edge).
using EgoState = CartesianState;

/// Everything `plan` needs for one cycle.
struct PlannerInput {
  EgoState ego{};               ///< current ego state
  std::optional<double> desired_speed{};  ///< v_des [m/s]; none: CostConfig::desired_speed
  double lateral_target = 0.0;  ///< d_target of J_ref = sum (d_i - d_target)^2, always sampled [m]
  std::optional<LongitudinalTarget> target{};  ///< arrival target, if any
  GoalRegion goal{};            ///< optional goal region (J_goal); its slices are owned by the caller
  std::span<const Obstacle> obstacles{};  ///< at most kMaxObstacles, owned by the caller
  TrafficRules rules{};         ///< speed limits and stop lines along the path (none: no rules)
};

}  // namespace rtplan
