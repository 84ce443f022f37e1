// How a vehicle's run tells its end: the collision (who, and on which side), the time-out
// (how far from the goal, what was unmet) and a goal that needs a traffic rule broken.
#include <cmath>
#include <cstdio>

#include "sim/goal.hpp"
#include "sim/vehicle_run.hpp"

namespace rtplan::sim {

/// "<name> footprint meets obstacle <id> at step <step>", and where the other was: ahead (a
/// rear-end collision this vehicle drove into), behind (it was hit from behind) or beside.
std::string VehicleRun::collision_message(int step, const Proximity& near) const {
  std::string m = std::string(role_.name) + " footprint meets ";
  if (!near.collided_with) return m + "an obstacle at step " + std::to_string(step);
  m += (*near.collided_with == role_.ego_obstacle ? std::string("the ego") : "obstacle " + std::to_string(*near.collided_with)) +
       " at step " + std::to_string(step);
  if (!near.other_centre) return m;
  // The other's centre in this vehicle's frame: its bearing says which side met.
  const double dx = near.other_centre->x - ego_.x, dy = near.other_centre->y - ego_.y;
  const double ahead = std::cos(ego_.theta) * dx + std::sin(ego_.theta) * dy;
  const double left = -std::sin(ego_.theta) * dx + std::cos(ego_.theta) * dy;
  const double bearing = std::atan2(left, ahead);
  constexpr double kQuarter = 0.7853981633974483;  // 45 degrees: front and rear sectors
  if (std::fabs(bearing) <= kQuarter) return m + " (it is ahead: a rear-end collision into it)";
  if (std::fabs(bearing) >= 3 * kQuarter) return m + " (it is behind: hit from behind)";
  return m + (left > 0 ? " (it is on the left: a side collision)" : " (it is on the right: a side collision)");
}

/// Arc length of the goal's middle slice [m] (0 for a goal the path does not reach).
double VehicleRun::goal_middle_s() const {
  const std::size_t k = goal_slices_.slices.size() / 2;
  return goal_slices_.slices.empty() ? 0.0 : goal_slices_.s0 + static_cast<double>(k) * goal_slices_.ds;
}

std::string VehicleRun::timeout_message(int step) const {
  Projection p;
  const double s_now = planner_->reference_path().project(ego_.x, ego_.y, p) == PlanStatus::Ok ? p.s : -1.0;
  char buf[160];
  std::snprintf(buf, sizeof buf, "; %.1f m from the goal area (%.1f m along the route before its middle) at %.1f m/s; unmet:",
                goal_distance(sc_, pp_, ego_), goal_middle_s() - s_now, ego_.v);
  return "the goal's time interval ended at step " + std::to_string(end_step_) + buf + goal_failures(sc_, pp_, step, ego_) +
         rule_conflict();
}

/// Why the goal needs a traffic rule broken, if it does (issue 40: the rule wins): its speed
/// interval lies above the posted limit at its middle, or even at the posted limits along the
/// route (from the start, at the vehicle's top speed where none applies, without the time to
/// speed up) it is reached only after its time interval; empty otherwise.
std::string VehicleRun::rule_conflict() const {
  if (rules_.limits().empty() || goal_slices_.slices.empty()) return "";
  const TrafficRules along{rules_.limits(), {}};
  char buf[200];
  const double at_goal = limit_at(along, goal_middle_s());
  const commonroad::GoalState& g = pp_.goals[0];
  if (at_goal >= 0.0 && g.velocity && g.velocity->lo > at_goal) {
    std::snprintf(buf, sizeof buf, "; the goal needs a rule broken: its speed interval starts at %.2f m/s, above the posted %.2f m/s",
                  g.velocity->lo, at_goal);
    return buf;
  }
  Projection start;
  if (!g.time || planner_->reference_path().project(pp_.initial.x, pp_.initial.y, start) != PlanStatus::Ok) return "";
  const double first = goal_slices_.s0 - 0.5 * goal_slices_.ds;
  double t = 0.0;
  for (double s = start.s; s < first; s += 1.0) {
    const double limit = limit_at(along, s);
    t += std::fmin(1.0, first - s) / (limit >= 0.0 ? std::fmin(limit, cfg_.vehicle.v_max) : cfg_.vehicle.v_max);
  }
  const double window_end = (g.time->hi - pp_.initial.step) * sc_.dt;
  if (t <= window_end) return "";
  std::snprintf(buf, sizeof buf,
                "; the goal needs a rule broken: at the posted limits its area is %.1f s away from the start, its time "
                "interval ends at %.1f s",
                t, window_end);
  return buf;
}

}  // namespace rtplan::sim
