#include "sim/goal.hpp"

#include <algorithm>
#include <cmath>

#include "commonroad/route.hpp"
#include "sim/goal_region.hpp"

namespace rtplan::sim {
namespace {

using commonroad::Scenario;

bool angle_in(double theta, const commonroad::Interval& iv) {
  // Orientations are not normalised: try theta + 2 pi k.
  for (int k = -3; k <= 3; ++k)
    if (iv.contains(theta + 2.0 * M_PI * k)) return true;
  return false;
}

/// The conditions of goal state g that `e` misses at `step`, as " time velocity(..) ..."; empty if none.
std::string unmet(const Scenario& sc, const commonroad::GoalState& g, int step, const EgoSample& e) {
  std::string f;
  if (g.time && !g.time->contains(step)) f += " time";
  if (g.velocity && !g.velocity->contains(e.v)) f += " velocity(" + std::to_string(e.v) + ")";
  if (g.orientation && !angle_in(e.theta, *g.orientation)) f += " orientation(" + std::to_string(e.theta) + ")";
  bool position = g.lanelets.empty() && g.shapes.empty();
  for (int id : g.lanelets) position |= commonroad::point_in_polygon({e.x, e.y}, sc.lanelets.at(id).polygon());
  for (const auto& poly : commonroad::place_shapes(g.shapes, 0.0, 0.0, 0.0))
    position |= commonroad::point_in_polygon({e.x, e.y}, poly);
  if (!position) f += " position";
  return f;
}

/// Distance from p to polygon poly [m]: 0 inside, else to its nearest edge.
double polygon_distance(Point2 p, const std::vector<Point2>& poly) {
  if (poly.size() >= 3 && commonroad::point_in_polygon(p, poly)) return 0.0;
  double best = INFINITY;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    best = std::min(best, commonroad::segment_distance(p, poly[j], poly[i]));
  return best;
}

}  // namespace

double goal_distance(const Scenario& sc, const commonroad::PlanningProblem& pp, const EgoSample& e) {
  double best = INFINITY;
  for (const commonroad::GoalState& g : pp.goals) {
    if (g.lanelets.empty() && g.shapes.empty()) return 0.0;  // anywhere
    for (int id : g.lanelets) best = std::min(best, polygon_distance({e.x, e.y}, sc.lanelets.at(id).polygon()));
    for (const auto& poly : commonroad::place_shapes(g.shapes, 0.0, 0.0, 0.0))
      best = std::min(best, polygon_distance({e.x, e.y}, poly));
  }
  return best;
}

GoalTarget goal_target(const Scenario& sc, const commonroad::PlanningProblem& pp, const ReferencePath& path,
                       const std::vector<int>& route, const GoalSlices& slices) {
  GoalTarget g;
  if (pp.goals.empty()) return g;
  const commonroad::GoalState& goal = pp.goals[0];
  if (goal.time) {
    g.t = (0.5 * (goal.time->lo + goal.time->hi) - pp.initial.step) * sc.dt;
    g.step_lo = goal.time->lo;
    g.step_hi = goal.time->hi;
  }
  if (goal.velocity) {
    g.v_lo = goal.velocity->lo;
    g.v_hi = goal.velocity->hi;
  }
  const std::optional<Point2> c = commonroad::goal_point(sc, pp, route);
  Projection p;
  if (c && path.project(c->x, c->y, p) == PlanStatus::Ok) {
    g.s = p.s;
    g.d = p.d;
  } else if (!slices.slices.empty()) {
    // The goal's middle is off the path's tube (a goal lanelet beside the route): the
    // middle of the part of the goal the path passes.
    const std::size_t k = slices.slices.size() / 2;
    g.s = slices.s0 + static_cast<double>(k) * slices.ds;
    g.d = 0.5 * (slices.slices[k].d_lo + slices.slices[k].d_hi);
  }
  return g;
}

double desired_speed(const GoalTarget& g, const ReferencePath& path, const EgoSample& e, double t, double fallback, double v_cap) {
  Projection p;
  if (g.s < 0.0 || path.project(e.x, e.y, p) != PlanStatus::Ok) return fallback;
  const double remaining_s = g.s - p.s;
  double v = fallback;
  // Re-evaluated every cycle, so this is a feedback law: late means faster, early slower.
  if (g.t > 0.0 && g.t - t > 0.5) v = std::max(0.0, remaining_s) / (g.t - t);
  // A goal that asks to be stopped: braked for, to stand at its middle (a speed asked for
  // only once near the goal comes too late to stop in it, and one that approaches the
  // interval's top from above reaches it only asymptotically, cycle after cycle).
  if (g.v_hi < kStoppedGoalSpeed)
    v = std::min(v, std::max(g.v_lo, std::sqrt(2.0 * kStopGoalDecel * std::max(0.0, remaining_s))));
  // Near the goal, inside its speed interval.
  else if (remaining_s < std::max(25.0, 2.5 * e.v))
    v = std::clamp(v, g.v_lo, std::min(g.v_hi, v_cap));
  return std::clamp(v, 0.0, v_cap);
}

std::string goal_failures(const Scenario& sc, const commonroad::PlanningProblem& pp, int step, const EgoSample& e) {
  std::string out;
  for (const commonroad::GoalState& g : pp.goals) {
    if (!out.empty()) out += ';';
    out += unmet(sc, g, step, e);
  }
  return out;
}

bool goal_reached(const Scenario& sc, const commonroad::PlanningProblem& pp, int step, const EgoSample& e) {
  for (const commonroad::GoalState& g : pp.goals)
    if (unmet(sc, g, step, e).empty()) return true;
  return false;
}

}  // namespace rtplan::sim
