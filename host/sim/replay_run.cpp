#include "sim/replay_run.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "rtplan/feasibility.hpp"
#include "rtplan/reject_reason.hpp"

namespace rtplan::sim {
namespace {

/// The chosen candidate's cost terms, each times its weight (what it adds to the total).
std::vector<host::ReplaySeries> weighted_cost_terms(const std::vector<CycleTrace>& trace, const CostConfig& w) {
  struct Term {
    const char* name;
    double value;  ///< of the cycle's chosen candidate, set per cycle below
    double weight;
  };
  const auto terms_of = [&w](const CostTerms& c) {
    return std::array<Term, 12>{{{"ref", c.ref, w.w_ref},
                                 {"vel", c.vel, w.w_vel},
                                 {"lat_acc", c.lat_acc, w.w_lat_acc},
                                 {"lon_acc", c.lon_acc, w.w_lon_acc},
                                 {"lon_jerk", c.lon_jerk, w.w_lon_jerk},
                                 {"lat_jerk", c.lat_jerk, w.w_lat_jerk},
                                 {"prox", c.prox, w.w_prox},
                                 {"target", c.target, w.w_target},
                                 {"goal", c.goal, w.w_goal},
                                 {"goal_missed", static_cast<double>(c.goal_missed), w.w_goal_miss},
                                 {"goal_hold", static_cast<double>(c.goal_hold), w.w_goal_hold},
                                 {"goal_left", static_cast<double>(c.goal_left), w.w_goal_stay}}};
  };
  std::vector<host::ReplaySeries> out;
  for (const Term& t : terms_of(CostTerms{})) out.push_back({t.name, {}});
  for (const CycleTrace& c : trace) {
    const auto terms = terms_of(c.cost);
    for (std::size_t k = 0; k < terms.size(); ++k)
      out[k].values.push_back(c.selected >= 0 ? std::optional<double>(terms[k].weight * terms[k].value) : std::nullopt);
  }
  return out;
}

/// The first goal state of planning problem `id` (positions, speed and time window).
host::ReplayGoal goal_of(const commonroad::Scenario& sc, int id, int first_step) {
  host::ReplayGoal g;
  for (const commonroad::PlanningProblem& p : sc.problems) {
    if (p.id != id || p.goals.empty()) continue;
    const commonroad::GoalState& gs = p.goals.front();
    g.areas = commonroad::place_shapes(gs.shapes, 0.0, 0.0, 0.0);
    for (const commonroad::LaneletId l : gs.lanelets)
      if (const auto it = sc.lanelets.find(l); it != sc.lanelets.end()) g.areas.push_back(it->second.polygon());
    if (gs.velocity) g.speed = host::ReplayInterval{gs.velocity->lo, gs.velocity->hi};
    if (gs.time)
      g.time = host::ReplayInterval{(gs.time->lo - first_step) * sc.dt, (gs.time->hi - first_step) * sc.dt};
    break;
  }
  return g;
}

/// The name of a light's colour as CommonRoad spells it.
const char* colour_name(commonroad::LightColor c) {
  switch (c) {
    case commonroad::LightColor::Red: return "red";
    case commonroad::LightColor::RedYellow: return "redYellow";
    case commonroad::LightColor::Green: return "green";
    case commonroad::LightColor::Yellow: return "yellow";
    case commonroad::LightColor::Inactive: break;
  }
  return "inactive";
}

/// Each lanelet's lights at its stop line (its stopLine's middle, else its end's), with the
/// colour of the first of them at each of `steps` steps from `first_step`.
std::vector<host::ReplayLight> lights_of(const commonroad::Scenario& sc, int first_step, std::size_t steps) {
  std::vector<host::ReplayLight> out;
  for (const auto& [id, l] : sc.lanelets) {
    std::vector<int> ids = l.lights;
    if (l.stop_line) ids.insert(ids.end(), l.stop_line->lights.begin(), l.stop_line->lights.end());
    const auto light = std::find_if(ids.begin(), ids.end(), [&](int k) { return sc.lights.count(k) > 0; });
    if (light == ids.end()) continue;
    const bool own = l.stop_line && l.stop_line->points.size() == 2;
    const Point2 a = own ? l.stop_line->points[0] : l.left.back(), b = own ? l.stop_line->points[1] : l.right.back();
    host::ReplayLight r{0.5 * (a.x + b.x), 0.5 * (a.y + b.y), {}};
    for (std::size_t i = 0; i < steps; ++i)
      r.colours.push_back(colour_name(sc.lights.at(*light).color_at(first_step + static_cast<long long>(i))));
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace

host::ReplayRun replay_run(const SimResult& r, const commonroad::Scenario& sc, int first_step, const PlannerConfig& cfg) {
  host::ReplayRun run;
  run.title = sc.name + " (planning problem " + std::to_string(r.planning_problem) + ")";
  run.outcome = outcome_name(r.outcome);
  run.dt = sc.dt;
  run.length = cfg.vehicle.length;
  run.width = cfg.vehicle.width;
  run.first_step = first_step;
  for (const EgoSample& e : r.ego) run.ego.push_back({e.t, e.x, e.y, e.theta, e.v, e.a, e.kappa});
  for (const CycleTrace& t : r.trace) {
    run.speed_limit.push_back(t.speed_limit);
    run.v_des.push_back(t.v_des);
    run.status.push_back(to_string(static_cast<PlanStatus>(t.status)));
  }
  const FeasibilityLimits lim = FeasibilityLimits::from(cfg.vehicle, cfg.horizon.dt);
  run.limits = {lim.a_min, lim.a_max, lim.a_lat_max, lim.kappa_max};
  for (const auto& p : r.plans) {
    std::vector<Point2> pts;
    for (const TrajectoryPoint& t : p[0]) pts.push_back({t.x, t.y});
    run.plans.push_back(std::move(pts));
  }
  run.candidates = r.cycle_candidates;
  run.costs = r.cycle_costs;
  run.reasons = r.cycle_reasons;
  for (std::size_t i = 0; i < kRejectReasonCount; ++i) run.reason_names.push_back(to_string(static_cast<RejectReason>(i)));
  run.cost_terms = weighted_cost_terms(r.trace, cfg.cost);
  run.goal = goal_of(sc, r.planning_problem, first_step);
  for (const AgentResult& a : r.agents)
    if (a.driven) run.agents.push_back({a.id, a.first_step - first_step, a.plans});
  run.prediction_steps = static_cast<int>(std::lround(cfg.horizon.steps * cfg.horizon.dt / sc.dt));
  run.lights = lights_of(sc, first_step, r.ego.size());
  return run;
}

}  // namespace rtplan::sim
