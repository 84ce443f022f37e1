#include "sim/campaign_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

#include "io/output_text.hpp"
#include "viz/svg_plot.hpp"

namespace rtplan::sim {
namespace {

bool reached(const SimResult& r) { return r.outcome == RunOutcome::GoalReached; }

/// "12 of 20 (60.0 %)".
std::string rate(std::size_t k, std::size_t n) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%zu of %zu (%.1f %%)", k, n, n == 0 ? 0.0 : 100.0 * static_cast<double>(k) / static_cast<double>(n));
  return buf;
}

std::string number(double v, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

/// One per-run figure over the campaign: its name, unit and values (runs without it left out).
struct Figure {
  const char* name;
  const char* unit;
  std::vector<double> values;
};

std::vector<Figure> figures(const std::vector<SimResult>& rows) {
  std::vector<Figure> f{{"cycle time, median per run", "us", {}},
                        {"minimum distance to an obstacle", "m", {}},
                        {"peak lateral acceleration", "m/s^2", {}},
                        {"peak jerk", "m/s^3", {}}};
  for (const SimResult& r : rows) {
    if (r.outcome == RunOutcome::Error) continue;  // no drive, no figures
    f[0].values.push_back(r.cycle_time_us_median);
    if (r.min_obstacle_distance_m) f[1].values.push_back(*r.min_obstacle_distance_m);
    f[2].values.push_back(r.max_abs_lat_accel);
    f[3].values.push_back(r.max_abs_jerk);
  }
  for (Figure& x : f) std::sort(x.values.begin(), x.values.end());
  return f;
}

/// The q-quantile of sorted `v` (nearest rank).
double quantile(const std::vector<double>& v, double q) {
  const std::size_t i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[i == 0 ? 0 : i - 1];
}

const char* change_name(Change c) {
  switch (c) {
    case Change::Better: return "better";
    case Change::Worse: return "worse";
    case Change::Other: return "another failure";
    case Change::Same: return "same";
    case Change::New: return "new";
    case Change::Gone: return "gone";
  }
  return "?";
}

std::string outcome_or_dash(const std::optional<RunOutcome>& o) { return o ? outcome_name(*o) : "-"; }

/// The agents of a campaign's multi-agent runs: their outcomes and rate, those not driven,
/// and the work ("" when no run had agents).
std::string agents_section(const std::vector<SimResult>& rows) {
  std::size_t runs = 0, driven = 0, reached_n = 0, recorded = 0, vehicles = 0, cycles = 0;
  std::uint64_t candidates = 0;
  double plan_s = 0.0, worst_step = 0.0;
  std::map<std::string, std::size_t> by_outcome;
  for (const SimResult& r : rows) {
    if (!r.throughput) continue;
    ++runs;
    vehicles = std::max(vehicles, r.throughput->vehicles);
    cycles += r.throughput->vehicle_cycles;
    candidates += r.throughput->candidates;
    plan_s += r.throughput->plan_s;
    worst_step = std::max(worst_step, r.throughput->step_ms_max);
    for (const AgentResult& a : r.agents) {
      if (!a.driven) {
        ++recorded;
        continue;
      }
      ++driven;
      reached_n += a.outcome == RunOutcome::GoalReached ? 1 : 0;
      ++by_outcome[outcome_name(a.outcome)];
    }
  }
  if (runs == 0) return "";
  std::string s = "\n## Agents\n\n" + std::to_string(runs) + " runs with agents: " + std::to_string(driven) +
                  " agents driven, goal reached by " + rate(reached_n, driven) + "; " + std::to_string(recorded) +
                  " not driven (their type, shape, record or route). Up to " + std::to_string(vehicles) + " vehicles in a run, " +
                  std::to_string(cycles) + " planner cycles, " +
                  number(plan_s > 0 ? static_cast<double>(candidates) / plan_s * 1e-6 : 0.0, 2) +
                  " M candidates per second of the steps, the slowest step " + number(worst_step, 1) + " ms.\n\n"
                  "| agent outcome | agents |\n|---|---:|\n";
  for (const auto& [o, n] : by_outcome) s += "| " + o + " | " + std::to_string(n) + " |\n";
  return s;
}

/// A campaign's configurations in the order of their first row, each with its settings and
/// goal rate ("" when the rows have none, as `rtplan sim`'s).
std::string configurations(const std::vector<SimResult>& rows, const std::function<std::string(const std::string&)>& text) {
  std::vector<const RunConfig*> order;
  std::map<std::string, std::pair<std::size_t, std::size_t>> by_id;  // goal reached, runs
  for (const SimResult& r : rows) {
    if (!r.campaign_config) continue;
    auto [it, fresh] = by_id.try_emplace(r.campaign_config->id);
    if (fresh) order.push_back(&*r.campaign_config);
    it->second.first += reached(r) ? 1 : 0;
    ++it->second.second;
  }
  if (order.empty()) return "";
  std::string s = "\n## Configurations\n\n| configuration | settings | goal reached |\n|---|---|---:|\n";
  for (const RunConfig* c : order) {
    std::string settings;
    for (const auto& [key, literal] : c->values) settings += (settings.empty() ? "" : ", ") + key + " = " + literal;
    const auto& [k, n] = by_id[c->id];
    s += "| " + text(c->id) + " | " + (settings.empty() ? "(the base configuration)" : text(settings)) + " | " + rate(k, n) + " |\n";
  }
  return s;
}

/// The report's content as Markdown tables; `link` writes a run's replay link.
std::string body(const std::vector<SimResult>& rows, const std::vector<SimResult>* base, const std::string& base_name,
                 const std::function<std::string(const SimResult&)>& link,
                 const std::function<std::string(const std::string&)>& text) {
  std::string s;
  const std::size_t solved = static_cast<std::size_t>(std::count_if(rows.begin(), rows.end(), reached));
  const std::size_t errors =
      static_cast<std::size_t>(std::count_if(rows.begin(), rows.end(), [](const SimResult& r) { return r.outcome == RunOutcome::Error; }));
  s += "Goal reached in " + rate(solved, rows.size()) + " runs; " + rate(solved, rows.size() - errors) +
       " of those that ran (" + std::to_string(errors) + " errors: no planning problem, goal or route, or a bad file).\n\n"
       "## Outcomes\n\n| outcome | runs |\n|---|---:|\n";
  std::map<std::string, std::size_t> by_outcome;
  for (const SimResult& r : rows) ++by_outcome[outcome_name(r.outcome)];
  for (const auto& [o, n] : by_outcome) s += "| " + o + " | " + std::to_string(n) + " |\n";
  s += configurations(rows, text);
  s += agents_section(rows);
  s += "\n## Scenario families\n\n| family | goal reached |\n|---|---:|\n";
  std::map<std::string, std::pair<std::size_t, std::size_t>> by_family;
  for (const SimResult& r : rows) {
    auto& [k, n] = by_family[scenario_family(r.scenario)];
    k += reached(r) ? 1 : 0;
    ++n;
  }
  for (const auto& [f, kn] : by_family) s += "| " + text(f) + " | " + rate(kn.first, kn.second) + " |\n";
  s += "\n## Failures\n\n";
  bool any = false;
  for (const SimResult& r : rows) {
    if (reached(r)) continue;
    if (!any) s += "| run | problem | outcome | message |\n|---|---:|---|---|\n";
    any = true;
    s += "| " + link(r) + " | " + std::to_string(r.planning_problem) + " | " + outcome_name(r.outcome) + " | " +
         text(r.message) + " |\n";
  }
  if (!any) s += "None.\n";
  s += "\n## Figures per run\n\n| figure | runs | median | 90th percentile | max |\n|---|---:|---:|---:|---:|\n";
  for (const Figure& f : figures(rows)) {
    if (f.values.empty()) continue;
    const int d = std::string(f.unit) == "us" ? 0 : 2;
    s += std::string("| ") + f.name + " [" + f.unit + "] | " + std::to_string(f.values.size()) + " | " +
         number(quantile(f.values, 0.5), d) + " | " + number(quantile(f.values, 0.9), d) + " | " + number(f.values.back(), d) +
         " |\n";
  }
  if (base == nullptr) return s;
  const std::size_t base_solved = static_cast<std::size_t>(std::count_if(base->begin(), base->end(), reached));
  s += "\n## Compared with " + base_name + "\n\nGoal reached there in " + rate(base_solved, base->size()) + " runs.\n\n";
  std::map<Change, std::size_t> count;
  const std::vector<ProblemChange> changes = compare_campaigns(*base, rows);
  for (const ProblemChange& c : changes) ++count[c.change];
  s += "| change | planning problems |\n|---|---:|\n";
  for (const Change c : {Change::Better, Change::Worse, Change::Other, Change::Same, Change::New, Change::Gone})
    s += std::string("| ") + change_name(c) + " | " + std::to_string(count[c]) + " |\n";
  any = false;
  for (const ProblemChange& c : changes) {
    if (c.change == Change::Same) continue;
    if (!any) s += "\n| run | problem | before | now | change |\n|---|---:|---|---|---|\n";
    any = true;
    s += "| " + text(c.run) + " | " + std::to_string(c.planning_problem) + " | " + outcome_or_dash(c.base) +
         " | " + outcome_or_dash(c.now) + " | " + change_name(c.change) + " |\n";
  }
  return s;
}

/// `text` as one Markdown table cell: valid UTF-8, no line breaks, "|" escaped.
std::string cell_text(const std::string& text) {
  std::string o;
  for (const char c : host::valid_utf8(text)) {
    if (c == '|') o += "\\|";
    else if (c == '\n' || c == '\r') o += ' ';
    else o += c;
  }
  return o;
}

std::string escape_html(const std::string& text) {
  std::string o;
  for (const char c : host::valid_utf8(text)) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

/// Markdown tables (as `body` writes them) as HTML; other lines as paragraphs and headings.
std::string markdown_to_html(const std::string& md) {
  std::string html;
  bool in_table = false, header = false;
  std::size_t at = 0;
  while (at < md.size()) {
    std::size_t end = md.find('\n', at);
    if (end == std::string::npos) end = md.size();
    const std::string line = md.substr(at, end - at);
    at = end + 1;
    if (line.rfind("|", 0) == 0) {
      if (line.rfind("|---", 0) == 0) continue;
      if (!in_table) html += "<table>";
      header = !in_table;
      in_table = true;
      html += "<tr>";
      std::size_t p = 1;
      while (p < line.size()) {
        const std::size_t q = line.find(" |", p);
        if (q == std::string::npos) break;
        std::string cell = line.substr(p, q - p);
        if (!cell.empty() && cell[0] == ' ') cell.erase(0, 1);
        html += header ? "<th>" : "<td>";
        html += cell;  // cells are escaped (or links) when written
        html += header ? "</th>" : "</td>";
        p = q + 2;
      }
      html += "</tr>";
      continue;
    }
    if (in_table) html += "</table>\n";
    in_table = false;
    if (line.rfind("## ", 0) == 0) html += "<h2>" + line.substr(3) + "</h2>\n";
    else if (!line.empty()) html += "<p>" + line + "</p>\n";
  }
  if (in_table) html += "</table>\n";
  return html;
}

/// A histogram of `f` as inline SVG.
std::string histogram(const Figure& f) {
  const std::size_t bins = 20;
  const double lo = f.values.front(), hi = f.values.back(), width = hi > lo ? (hi - lo) / bins : 1.0;
  std::vector<std::size_t> count(bins, 0);
  for (const double v : f.values) ++count[std::min(bins - 1, static_cast<std::size_t>((v - lo) / width))];
  host::SvgPlot plot(std::string(f.name) + " (" + std::to_string(f.values.size()) + " runs)", std::string("[") + f.unit + "]",
                     "runs", false);
  for (std::size_t b = 0; b < bins; ++b) {
    const double x0 = lo + width * static_cast<double>(b), x1 = x0 + width, y = static_cast<double>(count[b]);
    plot.add_polygon({x0, x1, x1, x0}, {0.0, 0.0, y, y}, "#4a7fb5", "#2d5a87");
  }
  std::string svg = plot.render();
  const std::size_t start = svg.find("<svg");
  return start == std::string::npos ? svg : svg.substr(start);
}

}  // namespace

std::string scenario_family(const std::string& name) {
  const std::size_t underscore = name.find('_');
  if (underscore == std::string::npos) return name;
  const std::size_t dash = name.find('-', underscore);
  return dash == std::string::npos ? name : name.substr(0, dash);
}

std::string run_name(const SimResult& r) { return r.campaign_config ? r.campaign_config->id + "/" + r.scenario : r.scenario; }

std::vector<ProblemChange> compare_campaigns(const std::vector<SimResult>& base, const std::vector<SimResult>& now) {
  std::map<std::pair<std::string, int>, RunOutcome> before;
  for (const SimResult& r : base) before[{run_name(r), r.planning_problem}] = r.outcome;
  std::vector<ProblemChange> out;
  std::map<std::pair<std::string, int>, bool> seen;
  for (const SimResult& r : now) {
    ProblemChange c{run_name(r), r.planning_problem, std::nullopt, r.outcome, Change::New};
    const auto it = before.find({run_name(r), r.planning_problem});
    seen[{run_name(r), r.planning_problem}] = true;
    if (it != before.end()) {
      c.base = it->second;
      const bool was = it->second == RunOutcome::GoalReached, is = r.outcome == RunOutcome::GoalReached;
      c.change = was == is ? (it->second == r.outcome ? Change::Same : Change::Other) : is ? Change::Better : Change::Worse;
    }
    out.push_back(c);
  }
  for (const SimResult& r : base)
    if (!seen.count({run_name(r), r.planning_problem})) out.push_back({run_name(r), r.planning_problem, r.outcome, std::nullopt, Change::Gone});
  return out;
}

std::string report_markdown(const std::vector<SimResult>& rows, const std::vector<SimResult>* base,
                            const std::string& base_name) {
  return "# Campaign report\n\n" + body(rows, base, cell_text(base_name), [](const SimResult& r) {
           const std::string name = cell_text(run_name(r));
           return r.run_dir.empty() ? name : "[" + name + "](" + r.run_dir + "/replay.html)";
         }, cell_text);
}

std::string report_html(const std::vector<SimResult>& rows, const std::vector<SimResult>* base,
                        const std::string& base_name) {
  const std::string md = body(rows, base, escape_html(base_name), [](const SimResult& r) {
    const std::string name = escape_html(run_name(r));
    return r.run_dir.empty() ? name : "<a href=\"" + escape_html(r.run_dir) + "/replay.html\">" + name + "</a>";
  }, [](const std::string& t) { return escape_html(cell_text(t)); });
  std::string html =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Campaign report</title><style>"
      "body{font-family:sans-serif;margin:2em;max-width:70em}table{border-collapse:collapse;margin:1em 0}"
      "td,th{border:1px solid #ccc;padding:0.2em 0.6em;text-align:left}svg{max-width:32em;height:auto}"
      "</style></head><body><h1>Campaign report</h1>\n" + markdown_to_html(md) + "<h2>Histograms</h2>\n";
  for (const Figure& f : figures(rows))
    if (!f.values.empty()) html += histogram(f) + "\n";
  return html + "</body></html>\n";
}

}  // namespace rtplan::sim
