#include "io/plan_io.hpp"

#include <cmath>
#include <cstdio>

namespace rtplan::host {

std::string trajectory_csv(const Trajectory& trajectory) {
  std::string out = "t,x,y,v,a,theta,kappa\n";
  char line[256];
  for (const TrajectoryPoint& p : trajectory) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", p.t, p.x, p.y, p.v, p.a,
                  p.theta, p.kappa);
    out += line;
  }
  return out;
}

nlohmann::json cost_json(const CostTerms& c) {
  nlohmann::json j = {{"ref", c.ref},           {"vel", c.vel},           {"lat_acc", c.lat_acc},
                      {"lon_acc", c.lon_acc},   {"lon_jerk", c.lon_jerk}, {"lat_jerk", c.lat_jerk},
                      {"prox", c.prox},         {"target", c.target},     {"goal", c.goal},
                      {"goal_missed", static_cast<double>(c.goal_missed)}, {"goal_hold", static_cast<double>(c.goal_hold)},
                      {"goal_left", static_cast<double>(c.goal_left)}};
  j["total"] = std::isfinite(c.total) ? nlohmann::json(c.total) : nlohmann::json(nullptr);
  return j;
}

nlohmann::json output_json(const PlannerOutput& out) {
  nlohmann::json j;
  j["status"] = to_string(out.status);
  char what[256];
  if (!is_outcome(out.status)) j["error"] = describe(out.error, what, sizeof what);
  j["selected"] = out.selected;
  j["candidate_count"] = out.candidate_count;
  j["feasible_count"] = out.feasible_count;
  j["cost"] = cost_json(out.cost);
  if (out.status != PlanStatus::Ok) j["fallback_decel"] = out.fallback_decel;
  nlohmann::json rej = nlohmann::json::object();
  for (std::size_t r = 1; r < kRejectReasonCount; ++r) rej[to_string(static_cast<RejectReason>(r))] = out.rejections[r];
  j["rejections"] = rej;
  nlohmann::json states = nlohmann::json::array();
  for (const TrajectoryPoint& p : out.trajectory)
    states.push_back({{"t", p.t}, {"x", p.x}, {"y", p.y}, {"v", p.v}, {"a", p.a}, {"theta", p.theta},
                      {"kappa", p.kappa}, {"s", p.s}, {"d", p.d}});
  j["trajectory"] = states;
  return j;
}

nlohmann::json candidates_json(const PlannerOutput& out) {
  nlohmann::json arr = nlohmann::json::array();
  for (std::size_t i = 0; i < out.candidates.size(); ++i) {
    const Candidate& c = out.candidates[i];
    arr.push_back({{"index", i},
                   {"tau", c.tau},
                   {"d_end", c.d_end},
                   {"v_end", c.v_end},
                   {"feasible", c.reason == RejectReason::None},
                   {"reason", to_string(c.reason)},
                   {"fail_step", c.fail_step},
                   {"selected", static_cast<std::int32_t>(i) == out.selected},
                   {"cost", cost_json(c.cost)}});
  }
  return {{"selected", out.selected}, {"candidates", arr}};
}

}  // namespace rtplan::host
