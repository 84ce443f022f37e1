// How a vehicle's run tells its end: the collision (who, and on which side), the time-out
// (how far from the goal, what was unmet) and a goal out of reach or that needs a traffic
// rule broken.
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "commonroad/polyline.hpp"
#include "sim/goal.hpp"
#include "sim/rules_arrival.hpp"
#include "sim/vehicle_run.hpp"

namespace rtplan::sim {
namespace {

/// Half the chord over which the message of a turn too tight measures its radius [m]: a
/// lanelet's bound points lie a metre or more apart, a kink between two is no turn.
constexpr double kTurnChord = 1.0;

/// A turn of a polyline: its curvature [1/m], where, and how far along [m].
struct Turn {
  double kappa;
  Point2 at;
  double s;
};

/// The tightest turn of `pts`: the circle through the points a chord before and after each
/// metre (the sample the planner names is one of its last attempt, smoothed over tens of
/// metres, not a place on the map); nullopt for a straight or too short polyline.
std::optional<Turn> tightest_turn(const std::vector<Point2>& pts) {
  const double length = commonroad::polyline_length(pts);
  std::optional<Turn> best;
  for (double s = kTurnChord; s + kTurnChord <= length; s += 1.0) {
    const Point2 a = commonroad::point_at(pts, s - kTurnChord), b = commonroad::point_at(pts, s),
                 c = commonroad::point_at(pts, s + kTurnChord);
    const double cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    const double sides = std::hypot(b.x - a.x, b.y - a.y) * std::hypot(c.x - b.x, c.y - b.y) * std::hypot(a.x - c.x, a.y - c.y);
    const double k = sides > 0.0 ? 2.0 * std::fabs(cross) / sides : 0.0;
    if (k > 0.0 && (!best || k > best->kappa)) best = Turn{k, b, s};
  }
  return best;
}

}  // namespace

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

/// Why the planner takes no reference from the route: the planner's own reason, and for a
/// turn tighter than the init ladder's highest curvature bound, where on the map it lies (a
/// sample index means nothing to whoever has to mend the file).
std::string VehicleRun::reference_message(PlanStatus st, const commonroad::Route& route) const {
  char what[256];
  const std::string m = std::string("reference path: ") + to_string(st) + ": ";
  const std::string planner_says = describe(planner_->last_error(), what, sizeof what);
  const std::optional<Turn> turn = st == PlanStatus::PathCurvatureTooHigh ? tightest_turn(route.reference) : std::nullopt;
  if (!turn) return m + planner_says;
  std::string lanelet;
  for (const commonroad::LaneletId id : route.lanelets) {
    const auto it = sc_.lanelets.find(id);
    if (it != sc_.lanelets.end() && commonroad::point_in_polygon(turn->at, it->second.polygon())) {
      lanelet = " in lanelet " + std::to_string(id);
      break;
    }
  }
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "the route's centre line turns with a %.1f m radius at (%.2f, %.2f)%s, %.1f m along it; the planner "
                "follows a reference of at most %.2f 1/m (a %.1f m radius)",
                1.0 / turn->kappa, turn->at.x, turn->at.y, lanelet.c_str(), turn->s, cfg_.reference.kappa_max,
                1.0 / cfg_.reference.kappa_max);
  return m + buf + " (" + planner_says + ")";
}

/// Arc length of the goal's middle slice [m] (0 for a goal the path does not reach).
double VehicleRun::goal_middle_s() const {
  const std::size_t k = goal_slices_.slices.size() / 2;
  return goal_slices_.slices.empty() ? 0.0 : goal_slices_.s0 + static_cast<double>(k) * goal_slices_.ds;
}

std::string VehicleRun::timeout_message(int step) const {
  Projection p;
  const double s_now = planner_->reference_path().project(ego_.x, ego_.y, p) == PlanStatus::Ok ? p.s : -1.0;
  // A goal beyond the route window: how far along the whole route.
  const std::optional<double> to_goal = route_to_goal({ego_.x, ego_.y});
  const double ahead = to_goal ? *to_goal : goal_middle_s() - s_now;
  char buf[160];
  std::snprintf(buf, sizeof buf, "; %.1f m from the goal area (%.1f m along the route before its middle) at %.1f m/s; unmet:",
                goal_distance(sc_, pp_, ego_), ahead, ego_.v);
  return "the goal's time interval ended at step " + std::to_string(end_step_) + buf + goal_failures(sc_, pp_, step, ego_) +
         goal_conflict();
}

/// Why the goal could not be met in time, if the route says so: its speed interval lies
/// above the posted limit at its middle; or its area lies beyond where the car gets by the
/// end of its time interval at its own limits (out of reach), or only under the rules
/// (earliest_arrival, traffic aside; issue 40: the rule wins, and the message says which);
/// empty otherwise.
std::string VehicleRun::goal_conflict() const {
  if (goal_slices_.slices.empty()) return "";
  char buf[320];
  const commonroad::GoalState& g = pp_.goals[0];
  if (!rules_.limits().empty()) {
    const double at_goal = limit_at(TrafficRules{rules_.limits(), {}}, goal_middle_s(), 0.0);
    if (at_goal >= 0.0 && g.velocity && g.velocity->lo > at_goal) {
      std::snprintf(buf, sizeof buf, "; the goal needs a rule broken: its speed interval starts at %.2f m/s, above the posted %.2f m/s",
                    g.velocity->lo, at_goal);
      return buf;
    }
  }
  Projection start;
  if (!g.time || planner_->reference_path().project(pp_.initial.x, pp_.initial.y, start) != PlanStatus::Ok) return "";
  const ArrivalQuery q{start.s, pp_.initial.v, goal_slices_.s0 - 0.5 * goal_slices_.ds, pp_.initial.step, sc_.dt, 0.5 * cfg_.vehicle.length};
  const double window_end = (g.time->hi - pp_.initial.step) * sc_.dt;
  const Arrival free = earliest_arrival(q, cfg_.vehicle, {}, {}, sc_);
  if (free.t > window_end) {
    std::snprintf(buf, sizeof buf,
                  "; the goal is out of reach: at the car's own limits, traffic and rules aside, its area is reached %.1f s "
                  "after the start at the earliest, its time interval ends at %.1f s",
                  free.t, window_end);
    return buf;
  }
  if (rules_.empty()) return "";
  const Arrival limited = earliest_arrival(q, cfg_.vehicle, rules_.limits(), {}, sc_);
  if (limited.t > window_end) {
    std::snprintf(buf, sizeof buf,
                  "; the goal needs a rule broken: at the posted limits its area is reached %.1f s after the start at the earliest "
                  "(%.1f s above them), its time interval ends at %.1f s",
                  limited.t, free.t, window_end);
    return buf;
  }
  const Arrival ruled = earliest_arrival(q, cfg_.vehicle, rules_.limits(), rules_.lines(), sc_);
  if (ruled.t <= window_end) return "";
  if (ruled.rule == ArrivalRule::Light && std::isinf(ruled.t))
    std::snprintf(buf, sizeof buf, "; the goal needs a rule broken: the light at the stop line of lanelet %lld (%.1f m along the route) stays red",
                  static_cast<long long>(ruled.lanelet), ruled.s_line);
  else if (ruled.rule == ArrivalRule::Light)
    std::snprintf(buf, sizeof buf,
                  "; the goal needs a rule broken: the light at the stop line of lanelet %lld (%.1f m along the route) lets the "
                  "car's front across %.1f s after the start at the earliest, its area is then reached at %.1f s, its time "
                  "interval ends at %.1f s",
                  static_cast<long long>(ruled.lanelet), ruled.s_line, ruled.t_open, ruled.t, window_end);
  else
    std::snprintf(buf, sizeof buf,
                  "; the goal needs a rule broken: with the stand at the stop sign of lanelet %lld (%.1f m along the route) its "
                  "area is reached %.1f s after the start at the earliest, its time interval ends at %.1f s",
                  static_cast<long long>(ruled.lanelet), ruled.s_line, ruled.t, window_end);
  return buf;
}

}  // namespace rtplan::sim
