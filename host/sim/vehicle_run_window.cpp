// A run on a window of its route (sim/route_window.hpp): opened at the start, moved on as the
// car nears its end, with what hangs on the planner's path.
#include <algorithm>

#include "sim/init_ladder.hpp"
#include "sim/vehicle_run.hpp"

namespace rtplan::sim {

bool VehicleRun::open_route_window(const PlannerConfig& base, commonroad::Route& route) {
  // Through DDS the node keeps the one reference it was sent at the start.
  if (opt_.exchange != nullptr) return false;
  auto window = std::make_unique<RouteWindow>(sc_, route);
  PlannerConfig cfg;
  commonroad::Route part;
  // None: the whole route again, as the ladder prepared it.
  const auto whole_route = [&] {
    window_.reset();
    goal_route_arc_.reset();
    cfg_ = base;
    (void)init_planner(*planner_, cfg_, route);
    return false;
  };
  if (!window->place({pp_.initial.x, pp_.initial.y}, base, *planner_, cfg, part)) return whole_route();
  // Where the goal lies along the whole route beyond the window, for route_to_goal (on a ring
  // the goal can lie just behind the start too).
  if (const auto g = commonroad::goal_point(sc_, pp_, route.lanelets); g && !window->at_end())
    goal_route_arc_ = window->arc_beyond(*g, window->end_arc());
  window_ = std::move(window);
  window_base_ = base;
  // The sampled speeds reach 5 m/s beyond the speed the goal's deadline asks for, as beyond
  // the goal's cruise (setup): the windows are prepared for them.
  const double v_deadline = deadline_speed(pp_.initial.step, {pp_.initial.x, pp_.initial.y});
  if (v_deadline + kCruiseHeadroom > window_base_.sampling.v_max) {
    window_base_.sampling.v_max = std::min(window_base_.vehicle.v_max, v_deadline + kCruiseHeadroom);
    if (!window_->place({pp_.initial.x, pp_.initial.y}, window_base_, *planner_, cfg, part)) return whole_route();
  }
  window_route_ = part;
  cfg_ = cfg;
  route = std::move(part);
  return true;
}

std::optional<double> VehicleRun::route_to_goal(Point2 p) const {
  if (!window_ || !goal_route_arc_ || !goal_slices_.slices.empty()) return std::nullopt;
  Projection here{};
  if (planner_->reference_path().project(p.x, p.y, here) != PlanStatus::Ok) return std::nullopt;
  return *goal_route_arc_ - (window_->start_arc() + here.s);
}

double VehicleRun::deadline_speed(int step, Point2 p) const {
  const std::optional<double> left = route_to_goal(p);
  const commonroad::GoalState& g = pp_.goals[0];
  if (!left || !(*left > 0.0) || !g.time) return 0.0;
  const double time_left = kDeadlineShare * (g.time->hi - step) * sc_.dt;
  return time_left > 0.0 ? std::min(*left / time_left, window_base_.vehicle.v_max) : window_base_.vehicle.v_max;
}

void VehicleRun::follow_route_window() {
  if (!window_ || window_->at_end()) return;
  const ReferencePath& path = planner_->reference_path();
  Projection here{};
  // Moved on while the window still reaches as far as a candidate gets over the horizon at
  // the top sampled speed; a try that found none is repeated a window step later.
  const double ahead = cfg_.sampling.v_max * cfg_.horizon.dt * static_cast<double>(cfg_.horizon.steps);
  const bool on = path.project(ego_.x, ego_.y, here) == PlanStatus::Ok;
  if (on && (path.length() - here.s > ahead || here.s < window_tried_at_ + kWindowStep)) return;
  if (!window_->place({ego_.x, ego_.y}, window_base_, *planner_, cfg_, window_route_, window_->next_min_last())) {
    window_tried_at_ = on ? here.s : path.length();
    return;
  }
  window_moved_ = true;
  window_tried_at_ = -kWindowStep;
  (void)path.project(ego_.x, ego_.y, here);
  goal_slices_ = goal_slices(sc_, pp_.goals[0], path, here.s);
  const commonroad::RouteRules rules(sc_, window_route_, path);
  if (opt_.traffic_rules) {
    rules_ = rules;
    priorities_ = commonroad::RoutePriorities(sc_, window_route_, path);
  }
  rules_judge_->rebase(rules);
}

}  // namespace rtplan::sim
