#pragma once
/// The report of a campaign (issue 21): what `rtplan report OUT [BASE]` writes from the
/// summary rows of `rtplan sim`: the rate per outcome and per scenario family, the failures
/// with links to their replays, the distributions of the per-run figures, and beside a base
/// campaign what got better and what got worse per planning problem.
#include <optional>
#include <string>
#include <vector>

#include "sim/closed_loop.hpp"

namespace rtplan::sim {

/// The family of a CommonRoad benchmark id: its country and map ("DEU_Flensburg" of
/// "DEU_Flensburg-58_1_T-1", "C-DEU_B471" of "C-DEU_B471-1_3_T-1"); the whole name when it
/// has no map id.
std::string scenario_family(const std::string& name);

/// How one planning problem changed from a base campaign to this one.
enum class Change { Better, Worse, Other, Same, New, Gone };

/// One planning problem in both campaigns.
struct ProblemChange {
  std::string run;  ///< the run's name: its scenario, after its configuration's id and "/" in a campaign's grid
  int planning_problem = 0;
  std::optional<RunOutcome> base, now;  ///< none: not in that campaign
  Change change = Change::Same;
};

/// A row's name in a report: its scenario, after "<configuration>/" when it has one.
std::string run_name(const SimResult& r);

/// The planning problems of `base` and `now` matched by run name and problem id, in the
/// order of `now` then those only in `base`.
std::vector<ProblemChange> compare_campaigns(const std::vector<SimResult>& base, const std::vector<SimResult>& now);

/// report.md: the campaign `rows` (run folders relative to the report), and beside `base`
/// when given (`base_name` says which).
std::string report_markdown(const std::vector<SimResult>& rows, const std::vector<SimResult>* base,
                            const std::string& base_name);
/// report.html: the same, self-contained, with the histograms as inline SVG.
std::string report_html(const std::vector<SimResult>& rows, const std::vector<SimResult>* base,
                        const std::string& base_name);

}  // namespace rtplan::sim
