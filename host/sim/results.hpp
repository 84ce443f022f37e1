#pragma once
/// Result files of `rtplan sim`: summary.json and summary.csv for a batch, and per
/// scenario ego.csv, trace.csv, solution.xml (CommonRoad solution format) and snapshot.svg.
#include <string>
#include <vector>

#include "sim/closed_loop.hpp"

namespace rtplan::sim {

/// summary.json: one object per run with the documented keys.
std::string summary_json(const std::vector<SimResult>& results);
/// The summary rows of summary_json text (the driven states are not in it); throws
/// std::runtime_error saying what is wrong when the text is not such a summary.
std::vector<SimResult> summary_from_json(const std::string& text);
/// summary.csv: the same columns.
std::string summary_csv(const std::vector<SimResult>& results);

/// Frees what only the run's own files need (driven states, traces, plans, candidates),
/// keeping the summary's fields and any recorded inputs with their path and bounds: a
/// batch holds its rows, not its runs (a file with 50 planning problems had every run's
/// data in memory to the end).
void keep_summary_only(SimResult& r);
/// ego.csv: t,x,y,theta,v,a per driven step (vehicle centre).
std::string ego_csv(const SimResult& r);
/// trace.csv: per cycle the planner's input (desired speed, lateral and arrival target),
/// the selected candidate's samples and cost terms, and the rejections per reason.
std::string trace_csv(const SimResult& r);
/// A CommonRoad solution file with the driven trajectory (KS2 vehicle model, SM1 cost).
/// `version` is the scenario file's CommonRoad version (2018b or 2020a; anything else: 2020a).
std::string solution_xml(const SimResult& r, const std::string& benchmark_id, int initial_step,
                         const std::string& version = "2020a");
/// The scene at the first cycle: road, reference, obstacles, ego and its candidates.
std::string snapshot_svg(const SimResult& r, const commonroad::Scenario& scenario, int step, const PlannerConfig& config);
/// Writes every file of run `index` (planning problem `index` of `scenario`) below
/// dir/<r.run_dir>/ (atomically): ego.csv, trace.csv, solution.xml, and with `plots`
/// snapshot.svg and replay.html.
void write_run_files(const std::string& dir, const SimResult& r, const commonroad::Scenario& scenario, std::size_t index,
                     const PlannerConfig& config, bool plots = true);

}  // namespace rtplan::sim
