#include "cli/sim_sumo.hpp"

#include <algorithm>

#include "cli/child_process.hpp"
#include "cli/sim_records.hpp"
#include "commonroad/loader.hpp"
#include "io/atomic_file.hpp"
#include "sim/results.hpp"
#ifdef RTPLAN_HAVE_SUMO
#include "commonroad/driven_scenario.hpp"
#include "sumo/scenario_conversion.hpp"
#include "sumo/sumo_run.hpp"
#include "sumo/sumo_traffic.hpp"
#endif

namespace rtplan::host {
namespace {

/// The error row of folder `file` (its CommonRoad file where it has one).
sim::SimResult folder_error(const std::string& name, const std::string& message, const std::string& file) {
  sim::SimResult r;
  r.scenario = name;
  r.file = file;
  r.outcome = sim::RunOutcome::Error;
  r.message = message;
  return r;
}

}  // namespace

#ifdef RTPLAN_HAVE_SUMO
bool have_sumo() { return true; }

std::vector<sim::SimResult> run_interactive(const std::string& dir, const std::string& name, const sim::SimOptions& opt,
                                            const std::string& out) {
  // A folder is an interactive scenario; a CommonRoad file is converted for SUMO per problem.
  const bool folder = sumo::is_scenario_folder(dir);
  sumo::InteractiveScenario isc;
  commonroad::Scenario sc;
  try {
    if (folder) isc = sumo::read_interactive(dir);
    sc = commonroad::load_scenario(folder ? isc.commonroad : dir);
  } catch (const sumo::InteractiveError& e) {
    return {folder_error(name, e.what(), dir)};
  } catch (const commonroad::LoadError& e) {
    return {folder_error(name, e.what(), folder ? isc.commonroad : dir)};
  }
  sc.name = name;
  const std::string file = folder ? isc.commonroad : dir;
  if (sc.problems.empty()) return {folder_error(name, file + ": the scenario has no planning problem", file)};
  std::vector<sim::SimResult> rows;
  for (std::size_t i = 0; i < sc.problems.size(); ++i) {
    sim::MultiAgentRun m;
    try {
      if (!folder) isc = sumo::convert_for_sumo(sc, sc.problems[i], file, out + "/" + sim::run_dir(sc, i) + "/sumo");
      m = sumo::run_among_sumo(isc, sc, i, opt);
    } catch (const std::runtime_error& e) {  // InteractiveError, SumoError
      sim::SimResult r = folder_error(name, e.what(), file);
      r.planning_problem = sc.problems[i].id;
      rows.push_back(std::move(r));
      continue;
    }
    sim::SimResult& r = m.ego;
    r.file = file;  // the rows name the CommonRoad file, as a recorded run's do
    if (r.outcome == sim::RunOutcome::Interrupted) return {std::move(r)};
    sim::write_run_files(out, r, m.scene, i, opt.config, opt.plots);
    // SUMO's vehicles as they drove; the obstacles that stayed recorded as the file has them.
    std::vector<commonroad::Obstacle> driven;
    for (const commonroad::Obstacle& o : m.scene.obstacles)
      if (o.dynamic && std::find(isc.recorded.begin(), isc.recorded.end(), o.id) == isc.recorded.end()) driven.push_back(o);
    std::size_t left_out = 0;
    write_file_atomic(out + "/" + r.run_dir + "/driven.xml",
                      commonroad::driven_scenario_xml(file, sc.problems[i].id, driven, isc.recorded, left_out));
    sim::keep_summary_only(r);
    rows.push_back(std::move(r));
  }
  return rows;
}
#else
bool have_sumo() { return false; }

std::vector<sim::SimResult> run_interactive(const std::string& dir, const std::string& name, const sim::SimOptions&,
                                            const std::string&) {
  return {folder_error(name, "this rtplan was built without SUMO (libsumo not found when it was configured; make deps installs sumo)", dir)};
}
#endif

std::vector<sim::SimResult> run_folder(const std::string& dir, const std::string& name, const std::string& record,
                                       const std::string& digest, const sim::SimOptions& opt, const std::string& out,
                                       const std::atomic<bool>& stop, std::unique_lock<std::mutex>* busy) {
  constexpr int kChildOutputError = 3, kChildInterrupted = 4;
  const ChildEnd end = run_in_child(
      [&] {
        std::vector<sim::SimResult> rows;
        try {
          rows = run_interactive(dir, name, opt, out);
        } catch (const OutputError& e) {
          std::fprintf(stderr, "rtplan sim: %s\n", e.what());
          return kChildOutputError;
        }
        if (std::any_of(rows.begin(), rows.end(), [](const sim::SimResult& r) { return r.outcome == sim::RunOutcome::Interrupted; }))
          return kChildInterrupted;
        for (sim::SimResult& r : rows) r.inputs = digest;
        write_file_atomic(record, sim::summary_json(rows));
        return 0;
      },
      stop, busy);
  if (end.signal == 0 && end.exit_code == kChildInterrupted) return {};
  if (end.signal == 0 && end.exit_code == kChildOutputError) throw OutputError("the run of " + dir + " could not write its files");
  std::vector<sim::SimResult> rows;
  if (end.signal == 0 && end.exit_code == 0 && load_record(record, dir, digest, rows)) return rows;
  sim::SimResult r = error_row(name, "the run's process ended with " + end.describe() + " before it kept its result");
  r.file = dir;
  return {r};
}

}  // namespace rtplan::host
