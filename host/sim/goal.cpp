#include "sim/goal.hpp"

#include <limits>
#include <algorithm>
#include <cmath>

#include "commonroad/route.hpp"

namespace rtplan::sim {
namespace {

using commonroad::Scenario;

bool angle_in(double theta, const commonroad::Interval& iv) {
  // Orientations are not normalised: theta + 2 pi k for the k that puts it at or after lo.
  const commonroad::Interval n = commonroad::normalised_orientation(iv);
  double t = std::remainder(theta - n.lo, 2.0 * M_PI);  // in [-pi, pi]
  if (t < 0.0) t += 2.0 * M_PI;
  return n.lo + t <= n.hi || n.contains(theta);
}

/// The conditions of goal state g that `e` misses at `step`, as " time velocity(..) ..."; empty if none.
std::string unmet(const Scenario& sc, const commonroad::GoalState& g, int step, const EgoSample& e) {
  std::string f;
  if (g.time && !g.time->contains(step)) f += " time";
  if (g.velocity && !g.velocity->contains(e.v)) f += " velocity(" + std::to_string(e.v) + ")";
  if (g.orientation && !angle_in(e.theta, *g.orientation)) f += " orientation(" + std::to_string(e.theta) + ")";
  bool position = g.lanelets.empty() && g.shapes.empty();
  for (const commonroad::LaneletId id : g.lanelets) position |= commonroad::point_in_polygon({e.x, e.y}, sc.lanelets.at(id).polygon());
  for (const auto& poly : commonroad::place_shapes(g.shapes, 0.0, 0.0, 0.0))
    position |= commonroad::point_in_polygon({e.x, e.y}, poly);
  if (!position) f += " position";
  return f;
}

/// Distance from p to polygon poly [m]: 0 inside, else to its nearest edge.
double polygon_distance(Point2 p, const std::vector<Point2>& poly) {
  if (poly.size() >= 3 && commonroad::point_in_polygon(p, poly)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    best = std::min(best, commonroad::segment_distance(p, poly[j], poly[i]));
  return best;
}

}  // namespace

double goal_distance(const Scenario& sc, const commonroad::PlanningProblem& pp, const EgoSample& e) {
  double best = std::numeric_limits<double>::infinity();
  for (const commonroad::GoalState& g : pp.goals) {
    if (g.lanelets.empty() && g.shapes.empty()) return 0.0;  // anywhere
    for (const commonroad::LaneletId id : g.lanelets) best = std::min(best, polygon_distance({e.x, e.y}, sc.lanelets.at(id).polygon()));
    for (const auto& poly : commonroad::place_shapes(g.shapes, 0.0, 0.0, 0.0))
      best = std::min(best, polygon_distance({e.x, e.y}, poly));
  }
  return best;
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
