#include "sim/agent_results.hpp"

#include <cstdio>
#include <map>

#include "io/output_text.hpp"

namespace rtplan::sim {

void add_agents_json(const SimResult& r, nlohmann::json& row) {
  if (!r.throughput) return;
  nlohmann::json agents = nlohmann::json::array();
  for (const AgentResult& a : r.agents)
    agents.push_back({{"id", a.id},
                      {"type", a.type},
                      {"driven", a.driven},
                      {"outcome", a.driven ? nlohmann::json(outcome_name(a.outcome)) : nlohmann::json(nullptr)},
                      {"message", host::valid_utf8(a.message)},
                      {"steps", a.steps},
                      {"time_to_goal_s", a.time_to_goal_s ? nlohmann::json(*a.time_to_goal_s) : nlohmann::json(nullptr)}});
  row["agents"] = agents;
  const AgentThroughput& t = *r.throughput;
  row["throughput"] = {{"vehicles", t.vehicles},     {"vehicle_cycles", t.vehicle_cycles}, {"candidates", t.candidates},
                       {"plan_s", t.plan_s},          {"step_ms_median", t.step_ms_median}, {"step_ms_max", t.step_ms_max}};
}

void agents_from_json(const nlohmann::json& row, SimResult& r) {
  if (!row.contains("throughput") || !row["throughput"].is_object()) return;
  const nlohmann::json& t = row["throughput"];
  AgentThroughput w;
  w.vehicles = t.value("vehicles", std::size_t{0});
  w.vehicle_cycles = t.value("vehicle_cycles", std::size_t{0});
  w.candidates = t.value("candidates", std::uint64_t{0});
  w.plan_s = t.value("plan_s", 0.0);
  w.step_ms_median = t.value("step_ms_median", 0.0);
  w.step_ms_max = t.value("step_ms_max", 0.0);
  r.throughput = w;
  if (!row.contains("agents") || !row["agents"].is_array()) return;
  for (const nlohmann::json& j : row["agents"]) {
    if (!j.is_object()) continue;
    AgentResult a;
    a.id = j.value("id", 0);
    a.type = j.value("type", std::string());
    a.driven = j.value("driven", false);
    const std::string o = j.contains("outcome") && j["outcome"].is_string() ? j["outcome"].get<std::string>() : "";
    if (const std::optional<RunOutcome> parsed = parse_outcome(o)) a.outcome = *parsed;
    else a.driven = false;
    a.message = j.value("message", std::string());
    a.steps = j.value("steps", 0);
    r.agents.push_back(std::move(a));
  }
}

std::string agents_csv(const SimResult& r) {
  std::string out = "id,type,driven,outcome,message,steps,time_to_goal_s\n";
  char line[128];
  for (const AgentResult& a : r.agents) {
    std::snprintf(line, sizeof line, "%d,", a.id);
    out += line + host::csv_quoted(a.type) + (a.driven ? ",true," : ",false,") + (a.driven ? outcome_name(a.outcome) : "") + "," +
           host::csv_quoted(a.message);
    std::snprintf(line, sizeof line, ",%d,", a.steps);
    out += line;
    if (a.time_to_goal_s) {
      std::snprintf(line, sizeof line, "%.10g", *a.time_to_goal_s);  // steps x dt, rounded to the nanosecond
      out += line;
    }
    out += "\n";
  }
  return out;
}

std::string agent_states_csv(const SimResult& r) {
  std::string out = "id,t,x,y,theta,v,a\n";
  char line[256];
  for (const AgentResult& a : r.agents)
    for (const EgoSample& e : a.states) {
      std::snprintf(line, sizeof line, "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", a.id, e.t, e.x, e.y, e.theta, e.v, e.a);
      out += line;
    }
  return out;
}

std::string agents_summary(const SimResult& r) {
  std::map<std::string, std::size_t> by_outcome;
  std::size_t driven = 0;
  for (const AgentResult& a : r.agents)
    if (a.driven) {
      ++driven;
      ++by_outcome[outcome_name(a.outcome)];
    }
  std::string s = std::to_string(driven) + " agents driven (";
  bool first = true;
  for (const auto& [o, n] : by_outcome) {
    s += (first ? "" : ", ") + std::to_string(n) + " " + o;
    first = false;
  }
  s += "), " + std::to_string(r.agents.size() - driven) + " not driven";
  if (!r.throughput) return s;
  const AgentThroughput& t = *r.throughput;
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "; %zu vehicles, %zu cycles, %.2f M candidates/s, step median %.2f ms, max %.2f ms; right of way by sign in %zu pair-cycles",
                t.vehicles, t.vehicle_cycles, t.plan_s > 0 ? static_cast<double>(t.candidates) / t.plan_s * 1e-6 : 0.0,
                t.step_ms_median, t.step_ms_max, t.yields_by_sign);
  return s + buf;
}

}  // namespace rtplan::sim
