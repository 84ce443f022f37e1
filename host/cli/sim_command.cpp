// rtplan sim: closed-loop CommonRoad simulation of one or many scenarios.
#include <algorithm>
#include <atomic>
#include <csignal>
#include <fstream>
#include <map>
#include <sstream>
#include <filesystem>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include "cli/path_option.hpp"
#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "commonroad/loader.hpp"
#include "cli/child_process.hpp"
#include "cli/config_option.hpp"
#include "cli/sim_records.hpp"
#include "config/config_loader.hpp"
#include "cli/sim_sumo.hpp"
#include "io/atomic_file.hpp"
#include "io/batch_progress.hpp"
#include "sim/agent_results.hpp"
#include "sim/multi_agent.hpp"
#include "sim/recorded_source.hpp"
#include "sim/results.hpp"
#include "sim/traffic_results.hpp"
#ifdef RTPLAN_HAVE_DDS
#include "dds/dds_entities.hpp"
#include "sim/transport/dds_exchange.hpp"
#include "sim/transport/wire_exchange.hpp"
#endif

namespace rtplan::host {
namespace {

struct SimCommandOptions {
  std::vector<std::string> scenarios;
  std::string out = "out/sim";
  std::string config;
  unsigned jobs = 1;
  bool resume = false;
  std::string record_inputs;  ///< write the first cycles' inputs of the first run as C++ source
  std::string record_name = "recorded_scene";
  int record_cycles = 3;
  int record_from = 0;  ///< the scenario step the recorded cycles start at
  std::optional<int> record_problem;  ///< the planning problem whose run is recorded (none: the first)
  bool record_every_cycle = false;  ///< every run's every cycle into its cycles.bin
  bool dds = false;   ///< plan through `rtplan node` over DDS
  bool wire = false;  ///< plan through the same messages in-process (the reference for --dds)
  int domain = -1;
  double deadline_ms = 500.0;
  double node_wait_s = 20.0;
  double pace_ms = 0.0;
  std::string primary;   ///< --dds with a supervisor and a stand-in primary in this mode
  double fault_at = 3.0;
  std::size_t primary_points = 0;  ///< --primary-points
  std::string reference_source = "rtplan";  ///< --reference-source
  bool quiet = false;  ///< --quiet: no progress on stderr
  std::optional<std::string> agents;  ///< --agents: all, a count or ids (none: recorded traffic)
  unsigned agent_threads = 1;         ///< --agent-threads
  bool no_right_of_way = false;       ///< --no-right-of-way
  bool ignore_rules = false;          ///< --ignore-rules
  bool no_plots = false;              ///< --no-plots
  std::string prediction = "recorded";  ///< --prediction
  std::string traffic = "recorded";     ///< --traffic
  bool prediction_given = false;        ///< --prediction was on the command line
};

/// --agents TEXT as a selection: "all", a count N (the N nearest to the ego's start) or
/// obstacle ids "12,30"; an error message in `error` when it is none of them.
std::optional<sim::AgentSelection> parse_agents(const std::string& text, std::string& error) {
  sim::AgentSelection sel;
  if (text == "all") return sel;
  const bool list = text.find(',') != std::string::npos;
  std::vector<long> values;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t end = std::min(text.find(',', at), text.size());
    const std::string item = text.substr(at, end - at);
    if (item.empty() && list && end == text.size()) break;  // "12," names one id
    char* stop = nullptr;
    const long v = std::strtol(item.c_str(), &stop, 10);
    if (item.empty() || *stop != '\0' || v < 0 || v > 1000000000) {
      error = "--agents " + text + ": '" + item + "' is not all, a count or an obstacle id";
      return std::nullopt;
    }
    values.push_back(v);
    at = end + 1;
  }
  if (list) {
    sel.kind = sim::AgentSelection::Kind::Ids;
    for (const long v : values) sel.ids.push_back(static_cast<int>(v));
  } else {
    sel.kind = sim::AgentSelection::Kind::Nearest;
    sel.count = static_cast<std::size_t>(values[0]);
  }
  return sel;
}

/// The exchange of one run for --dds / --wire (nullptr: in-process).
std::unique_ptr<sim::PlanExchange> make_exchange(const SimCommandOptions& opt, const PlannerConfig& config) {
#ifdef RTPLAN_HAVE_DDS
  if (opt.wire) return std::make_unique<dds::WireExchange>(config);
  if (opt.dds) {
    dds::DdsExchangeOptions d;
    d.domain = opt.domain;
    d.deadline_s = opt.deadline_ms * 1e-3;
    d.node_wait_s = opt.node_wait_s;
    d.pace_s = opt.pace_ms * 1e-3;
    d.primary_mode = opt.primary;
    d.fault_time_s = opt.fault_at;
    d.primary_points = opt.primary_points;
    d.autoware_path = opt.reference_source == "autoware-path";
    return std::make_unique<dds::DdsExchange>(d);
  }
#else
  (void)config;
  if (opt.wire || opt.dds) throw std::runtime_error("this rtplan was built without DDS (RTPLAN_DDS=OFF)");
#endif
  return nullptr;
}

/// Set by SIGINT/SIGTERM: no further scenario file is started, and the runs under way end
/// within a step (as `interrupted`: neither kept nor counted as finished). The handler
/// restores the default action, so a second signal stops at once.
std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int sig) {
  g_stop = true;
  std::signal(sig, SIG_DFL);
}

/// Runs every planning problem of one file (an error outcome when the file is bad).
std::vector<sim::SimResult> run_problems(const std::string& file, const std::string& name, sim::SimOptions opt,
                                         const SimCommandOptions& cmd) {
  // A signal while the file is read takes effect once it is read (about 0.5 s for 30 MB):
  // neither its route nor a run is started then.
  auto stopped = [&](const char* where) -> std::optional<sim::SimResult> {
    if (opt.stop == nullptr || !opt.stop->load()) return std::nullopt;
    sim::SimResult r = error_row(name, std::string("stopped ") + where);
    r.outcome = sim::RunOutcome::Interrupted;
    return r;
  };
  commonroad::Scenario sc;
  try {
    sc = commonroad::load_scenario(file);
  } catch (const commonroad::LoadError& e) {
    return {error_row(name, e.what())};
  }
  if (auto r = stopped("after loading")) return {std::move(*r)};
  sc.name = name;
  if (sc.problems.empty()) {
    sim::SimResult r = error_row(sc.name, "the scenario has no planning problem");
    r.benchmark_id = sc.benchmark_id;
    return {r};
  }
  std::vector<sim::SimResult> results;
  for (std::size_t i = 0; i < sc.problems.size(); ++i) {
    if (auto r = stopped("before a planning problem")) return {std::move(*r)};
    std::unique_ptr<sim::PlanExchange> exchange;
    try {
      exchange = make_exchange(cmd, opt.config);
    } catch (const std::exception& e) {
      sim::SimResult r = error_row(sc.name, std::string("exchange: ") + e.what());
      r.planning_problem = sc.problems[i].id;
      results.push_back(std::move(r));
      continue;
    }
    opt.exchange = exchange.get();
    sim::SimResult r;
    if (opt.agents) {
      // The files draw the scene as it happened: the agents where they drove.
      sim::MultiAgentRun m = sim::run_multi_agent(sc, i, opt);
      r = std::move(m.ego);
      if (r.outcome == sim::RunOutcome::Interrupted) return {std::move(r)};
      sim::write_run_files(cmd.out, r, m.scene, i, opt.config, opt.plots);
    } else {
      r = sim::run_closed_loop(sc, i, opt);
      if (r.outcome == sim::RunOutcome::Interrupted) return {std::move(r)};  // the file runs again on --resume
      sim::write_run_files(cmd.out, r, sc, i, opt.config, opt.plots);
    }
    sim::keep_summary_only(r);
    results.push_back(std::move(r));
  }
  return results;
}

/// run_problems, where anything a run throws (other than an output error, which the batch
/// reports as such) becomes this file's error row: one bad file never ends the batch.
std::vector<sim::SimResult> run_file(const std::string& file, const std::string& name, const sim::SimOptions& opt,
                                     const SimCommandOptions& cmd) {
  std::vector<sim::SimResult> rows;
  try {
    rows = run_problems(file, name, opt, cmd);
  } catch (const OutputError&) {
    throw;
  } catch (const std::exception& e) {
    rows = {error_row(name, std::string("internal error in this run: ") + e.what())};
  }
  for (sim::SimResult& r : rows) r.file = file;
  return rows;
}

/// The options that do not go together; an error message, or empty.
std::string option_conflict(const SimCommandOptions& opt) {
  if (opt.traffic == "sumo" && (opt.agents || opt.dds || opt.wire || !opt.record_inputs.empty()))
    return "--traffic sumo drives the ego in-process among SUMO's vehicles: no --agents, --dds, --wire or --record-inputs";
  if (opt.traffic == "sumo" && !host::have_sumo())
    return "--traffic sumo: this rtplan was built without SUMO (libsumo was not found when it was configured; make deps installs sumo)";
  if (opt.traffic == "sumo" && opt.prediction == "recorded" && opt.prediction_given)
    return "--traffic sumo: live traffic has no recorded future (--prediction model is what it gets)";
  if (!opt.primary.empty() && !opt.dds) return "--primary needs --dds (and a running rtplan supervisor)";
  if (opt.primary_points == 1) return "--primary-points: 0 (the plan's own grid) or at least 2";
  if (opt.primary_points > 0 && opt.primary.empty()) return "--primary-points needs --primary";
  if (opt.reference_source != "rtplan" && !opt.dds) return "--reference-source needs --dds";
  if (opt.record_every_cycle && (opt.traffic == "sumo" || opt.dds || opt.wire))
    return "--record-every-cycle records the planner the simulation runs in-process: no --traffic sumo, --dds or --wire";
  if (opt.agents && (opt.dds || opt.wire)) return "--agents drives the agents in-process: no --dds or --wire";
  if (opt.dds && (opt.wire || opt.jobs > 1)) return "--dds runs one scenario at a time against one node (no --jobs, no --wire)";
  return "";
}

/// The rows of every scenario file (empty: not finished), run on opt.jobs threads until
/// done or SIGINT/SIGTERM; each finished file's rows kept in OUT/runs/ at once.
struct Batch {
  std::vector<std::vector<sim::SimResult>> per_file;
  bool output_failed = false;  ///< a file could not be written
};

/// What the rows of a batch depend on besides the files: the configuration and the options
/// that change a drive (input_digest's settings).
std::string run_settings(const SimCommandOptions& opt, const sim::SimOptions& so) {
  std::string s = dump_config(so.config);
  s += "\ntraffic=" + opt.traffic + " prediction=" + opt.prediction + " ignore_rules=" + (opt.ignore_rules ? "1" : "0");
  s += " agents=" + opt.agents.value_or("") + " right_of_way=" + (opt.no_right_of_way ? "0" : "1");
  s += " dds=" + std::to_string(opt.dds) + " wire=" + std::to_string(opt.wire) + " primary=" + opt.primary;
  s += " reference_source=" + opt.reference_source + " record_cycles=" + std::to_string(so.record_cycles) +
       " record_from=" + std::to_string(so.record_from);
  if (so.record_every_cycle) s += " record_every_cycle=1";
  if (!so.plots) s += " plots=0";  // a resumed run keeps the files it wrote: the same ones
  return s;
}

Batch run_batch(const SimCommandOptions& opt, const sim::SimOptions& so) {
  const std::string settings = run_settings(opt, so);
  const std::vector<std::string> names = run_names(opt.scenarios);
  Batch b;
  b.per_file.resize(opt.scenarios.size());
  std::atomic<std::size_t> next{0};
  std::mutex print;
  // A line per finished file when there are several; on a terminal a status line under them.
  const host::ProgressStyle style = opt.quiet || opt.scenarios.size() < 2 ? host::ProgressStyle::Quiet
                                    : isatty(fileno(stderr)) != 0       ? host::ProgressStyle::Terminal
                                                                        : host::ProgressStyle::Lines;
  host::BatchProgress progress(opt.scenarios.size(), style, stderr);
  // Among SUMO's traffic each run forks a child: a worker holds `fork_guard` whenever it
  // may allocate (all but its wait for its child), so that no fork copies another thread
  // inside the allocator (under ASan such a child waited forever on its lock).
  const bool forks = opt.traffic == "sumo";
  std::mutex fork_guard;
  std::atomic<unsigned> started{0};
  auto worker = [&] {
    ++started;
    std::unique_lock<std::mutex> busy(fork_guard, std::defer_lock);
    if (forks) busy.lock();
    for (std::size_t i = next++; i < opt.scenarios.size() && !g_stop; i = next++) {
      std::vector<sim::SimResult>& rows = b.per_file[i];
      const std::string record = run_record(opt.out, names[i]);
      const std::string digest = input_digest(opt.scenarios[i], settings);
      try {
        if (opt.traffic == "sumo" && !(opt.resume && load_record(record, opt.scenarios[i], digest, rows))) {
          rows = host::run_folder(opt.scenarios[i], names[i], record, digest, so, opt.out, g_stop, &busy);
        } else if (!(opt.resume && load_record(record, opt.scenarios[i], digest, rows))) {
          rows = run_file(opt.scenarios[i], names[i], so, opt);
          for (sim::SimResult& r : rows) r.inputs = digest;
          const bool interrupted =
              std::any_of(rows.begin(), rows.end(), [](const sim::SimResult& r) { return r.outcome == sim::RunOutcome::Interrupted; });
          if (interrupted) rows.clear();
          else write_file_atomic(record, sim::summary_json(rows));
        }
      } catch (const OutputError& e) {
        std::lock_guard<std::mutex> lock(print);
        std::fprintf(stderr, "rtplan sim: %s\n", e.what());
        b.output_failed = true;
      }
      std::lock_guard<std::mutex> lock(print);
      const bool reached = !rows.empty() && std::all_of(rows.begin(), rows.end(), [](const sim::SimResult& r) {
        return r.outcome == sim::RunOutcome::GoalReached;
      });
      progress.finished(opt.scenarios[i], rows.empty() ? "?" : sim::outcome_name(rows[0].outcome), reached);
    }
  };
  g_stop = false;
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  std::vector<std::thread> pool;
  const unsigned jobs = std::max(1u, opt.jobs);
  pool.reserve(jobs);
  {
    // The threads are made (and started: a new thread's set-up allocates too) before any
    // worker may fork.
    std::unique_lock<std::mutex> making(fork_guard, std::defer_lock);
    if (forks) making.lock();
    for (unsigned j = 0; j < jobs; ++j) pool.emplace_back(worker);
    while (started.load() < jobs) std::this_thread::yield();
  }
  for (auto& t : pool) t.join();
  progress.close();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  return b;
}

/// --record-inputs: the first run's first cycles as C++ source; the exit code it asks for.
int write_recorded_inputs(const SimCommandOptions& opt, const Batch& b) {
  if (opt.record_inputs.empty() || b.per_file.empty() || b.per_file[0].empty()) return kExitOk;
  const sim::SimResult* run = &b.per_file[0][0];
  if (opt.record_problem) {
    run = nullptr;
    for (const sim::SimResult& r : b.per_file[0])
      if (r.planning_problem == *opt.record_problem) run = &r;
  }
  try {
    if (run == nullptr) throw std::runtime_error("the file has no planning problem " + std::to_string(*opt.record_problem));
    if (run->recorded.empty())
      throw std::runtime_error("no cycle was planned from step " + std::to_string(opt.record_from) + " on (" + run->message + ")");
    write_file_atomic(opt.record_inputs, sim::recorded_scene_source(*run, opt.record_name,
                                                                        {RTPLAN_SMALL_MAX_OBSTACLES, RTPLAN_SMALL_MAX_SPEED_LIMITS,
                                                                         RTPLAN_SMALL_MAX_STOP_LINES, RTPLAN_SMALL_MAX_GOAL_SLICES},
                                                                        opt.record_from));
  } catch (const OutputError& e) {
    std::fprintf(stderr, "rtplan sim: %s\n", e.what());
    return kExitOutput;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "rtplan sim: --record-inputs: %s\n", e.what());
    return kExitBadInput;
  }
  return kExitOk;
}

/// `value` in `format`, or "-" for none.
std::string figure(const std::optional<double>& value, const char* format) {
  if (!value) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, *value);
  return buf;
}

/// The table of rows on stdout and its last line, the goals reached.
void print_rows(const SimCommandOptions& opt, const std::vector<sim::SimResult>& all) {
  std::printf("%-40s %-8s %-13s %6s %8s %8s  %s\n", "scenario", "problem", "outcome", "steps", "t_goal", "min_d", "message");
  std::size_t reached = 0, with_goal = 0;
  for (const sim::SimResult& r : all) {
    std::printf("%-40s %-8d %-13s %6d %8s %8s  %s\n", r.scenario.c_str(), r.planning_problem, sim::outcome_name(r.outcome),
                r.steps, figure(r.time_to_goal_s, "%.1f").c_str(), figure(r.min_obstacle_distance_m, "%.2f").c_str(),
                r.message.c_str());
    with_goal += r.outcome != sim::RunOutcome::Error ? 1 : 0;
    reached += r.outcome == sim::RunOutcome::GoalReached ? 1 : 0;
    if (opt.dds) std::printf("  %s: %d deadline misses\n", r.scenario.c_str(), r.deadline_misses);
    if (!r.exchange_summary.empty()) std::printf("  %s: %s\n", r.scenario.c_str(), r.exchange_summary.c_str());
    if (r.throughput) std::printf("  %s: %s\n", r.scenario.c_str(), sim::agents_summary(r).c_str());
    if (r.traffic) std::printf("  %s: %s\n", r.scenario.c_str(), sim::traffic_summary(*r.traffic).c_str());
  }
  std::printf("goal reached in %zu of %zu runs with a planning problem and a route (%zu runs in all)\n", reached, with_goal,
              all.size());
}

/// The scenario arguments, each file once: one given again (the same path, or the same file
/// as ./x.xml and by its absolute path) runs once, with a line on stderr (it ran and counted
/// two or three times).
std::vector<std::string> each_once(const std::vector<std::string>& files) {
  std::vector<std::string> out;
  std::map<std::string, std::string> seen;  // canonical path -> as given first
  for (const std::string& f : files) {
    std::error_code ec;
    std::string key = std::filesystem::weakly_canonical(f, ec).string();
    if (ec) key = f;
    while (key.size() > 1 && key.back() == '/') key.pop_back();
    const auto [it, fresh] = seen.emplace(key, f);
    if (fresh) out.push_back(f);
    else std::fprintf(stderr, "rtplan sim: %s is %s again: it runs once\n", f.c_str(), it->second.c_str());
  }
  return out;
}

int run_sim(SimCommandOptions opt) {
  opt.scenarios = each_once(opt.scenarios);
  // 1. Configuration and options.
  sim::SimOptions so;
  so.stop = &g_stop;
  const std::optional<PlannerConfig> loaded = load_config_option("sim", opt.config);
  if (!loaded) return kExitBadInput;
  so.config = *loaded;
  if (!opt.record_inputs.empty()) so.record_cycles = opt.record_cycles;
  if (!opt.record_inputs.empty()) so.record_from = opt.record_from;
  so.record_every_cycle = opt.record_every_cycle;
  so.plots = !opt.no_plots;
  if (const std::string conflict = option_conflict(opt); !conflict.empty()) {
    std::fprintf(stderr, "rtplan sim: %s\n", conflict.c_str());
    return kExitBadInput;
  }
  so.agent_threads = opt.agent_threads;
  so.traffic_rules = !opt.ignore_rules;
  so.prediction = opt.prediction == "model" || opt.traffic == "sumo" ? sim::PredictionSource::Model : sim::PredictionSource::Recorded;
  if (opt.agents) {
    std::string error;
    so.agents = parse_agents(*opt.agents, error);
    if (!so.agents) {
      std::fprintf(stderr, "rtplan sim: %s\n", error.c_str());
      return kExitBadInput;
    }
    so.agents->right_of_way = !opt.no_right_of_way;
  }
  // 2. The batch (alone in its output folder), then what it recorded.
  if (std::string error; !lock_output(opt.out, error)) {
    std::fprintf(stderr, "rtplan sim: %s\n", error.c_str());
    return kExitBadInput;
  }
  Batch b = run_batch(opt, so);
  const int recorded = write_recorded_inputs(opt, b);
  // 3. The rows: printed and in summary.json / summary.csv.
  std::vector<sim::SimResult> all;
  std::size_t finished = 0;
  for (auto& v : b.per_file) {
    finished += v.empty() ? 0 : 1;
    for (auto& r : v) all.push_back(std::move(r));
  }
  print_rows(opt, all);
  try {
    write_file_atomic(opt.out + "/summary.json", sim::summary_json(all));
    write_file_atomic(opt.out + "/summary.csv", sim::summary_csv(all));
  } catch (const OutputError& e) {
    std::fprintf(stderr, "rtplan sim: %s\n", e.what());
    return kExitOutput;
  }
  // 4. The exit code: output errors, a refused recording, an interruption, all errors.
  if (b.output_failed || recorded == kExitOutput) return kExitOutput;
  if (recorded != kExitOk) return recorded;
  if (finished < opt.scenarios.size()) {
    std::fprintf(stderr,
                 "rtplan sim: interrupted: %zu of %zu scenario files finished (kept in %s/runs/); the same command "
                 "with --resume runs the rest\n",
                 finished, opt.scenarios.size(), opt.out.c_str());
    return kExitInterrupted;
  }
  const bool all_errors = std::all_of(all.begin(), all.end(), [](const sim::SimResult& r) { return r.outcome == sim::RunOutcome::Error; });
  return all_errors && !all.empty() ? kExitBadInput : kExitOk;
}

}  // namespace

void add_sim_command(CLI::App& app, std::function<int()>& run) {
  auto opt = std::make_shared<SimCommandOptions>();
  CLI::App* cmd = app.add_subcommand("sim", "Closed-loop CommonRoad simulation of one or many scenarios");
  cmd->add_option("scenarios", opt->scenarios, "CommonRoad scenario files (--traffic sumo: interactive scenario folders)")->required();
  cmd->add_option("--out", opt->out, "output directory")->check(output_path())->capture_default_str();
  cmd->add_option("--config", opt->config, "YAML planner configuration");
  cmd->add_option("--jobs", opt->jobs, "scenarios run in parallel")->capture_default_str()->check(CLI::Range(1, 64));
  cmd->add_option("--record-inputs", opt->record_inputs,
                  "write the planner inputs of the first run's first cycles as C++ source (embedded/data)")
      ->check(output_path());
  cmd->add_option("--record-name", opt->record_name, "function name in that source")
      ->check(cpp_identifier())
      ->capture_default_str();
  cmd->add_option("--record-cycles", opt->record_cycles, "cycles recorded")->capture_default_str()->check(CLI::Range(1, 50));
  cmd->add_option("--record-problem", opt->record_problem, "the planning problem whose run is recorded (default: the first)");
  cmd->add_option("--record-from", opt->record_from, "the scenario step the recorded cycles start at")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  cmd->add_flag("--record-every-cycle", opt->record_every_cycle,
               "write every cycle's planner inputs and plan into each run's cycles.bin (the replay of bench/wcet.sh)");
  cmd->add_flag("--dds", opt->dds, "plan through `rtplan node` over DDS (ROS_DOMAIN_ID or --domain; CYCLONEDDS_URI)");
  cmd->add_flag("--wire", opt->wire, "plan in-process through the same messages as --dds (its reference run)");
  cmd->add_option("--domain", opt->domain, "DDS domain id (default: ROS_DOMAIN_ID, else 0)")->check(CLI::Range(0, 232));
  cmd->add_option("--deadline-ms", opt->deadline_ms, "--dds: a trajectory later than this is a missed deadline [ms]")
      ->capture_default_str()->check(CLI::Range(1.0, 60000.0));
  cmd->add_option("--node-wait", opt->node_wait_s, "--dds: how long to wait for the node at the start of a run [s]")
      ->capture_default_str()->check(CLI::Range(0.1, 600.0));
  cmd->add_option("--pace-ms", opt->pace_ms, "--dds: start cycles at least this far apart in wall time (100: real time at 0.1 s steps) [ms]")
      ->capture_default_str()->check(CLI::Range(0.0, 10000.0));
  cmd->add_option("--primary", opt->primary,
                  "--dds with `rtplan supervisor`: a stand-in primary planner that is ok, stale, infeasible, collide, "
                  "garbage or alternate from --fault-at on")
      ->check(CLI::IsMember({"ok", "stale", "infeasible", "collide", "garbage", "alternate"}));
  cmd->add_option("--reference-source", opt->reference_source,
                  "--dds: send the route as rtplan_msgs/ReferencePath (rtplan, with the run's planner settings) or as "
                  "autoware_planning_msgs/Path (autoware-path, the node's own settings)")
      ->capture_default_str()->check(CLI::IsMember({"rtplan", "autoware-path"}));
  cmd->add_option("--primary-points", opt->primary_points,
                  "--primary: points per trajectory at varying spacing, as Autoware sends (0: its plan's 0.1 s grid)")
      ->capture_default_str()->check(CLI::Range(std::size_t{0}, kMaxPrimaryPoints));
  cmd->add_option("--fault-at", opt->fault_at, "--primary: simulated time the fault starts [s]")->capture_default_str()->check(CLI::Range(0.0, 1e6));
  cmd->add_flag("--quiet", opt->quiet, "no progress on stderr (a line per finished file; on a terminal also a status line)");
  cmd->add_option("--agents", opt->agents,
                  "drive dynamic obstacles by planners of their own: all, N (the N nearest to the ego's start) or ids "
                  "12,30 (cars, trucks, buses, motorcycles; the rest stay recorded)");
  cmd->add_option("--agent-threads", opt->agent_threads,
                  "--agents: threads each step plans and judges the vehicles on (the same result for any number)")
      ->capture_default_str()->check(CLI::Range(1, 64));
  cmd->add_flag("--no-plots", opt->no_plots,
                "write no snapshot.svg and replay.html per run (a campaign of thousands of runs: the replays take 10-40 MB each)");
  cmd->add_flag("--ignore-rules", opt->ignore_rules,
                "drive as if the map had no speed limits, traffic lights or stop signs (for comparison)");
  cmd->add_option("--prediction", opt->prediction,
                  "the obstacles' future the planner gets: recorded (the file's) or model (predicted along their "
                  "lanelets from their present state, as live traffic gets)")
      ->capture_default_str()->check(CLI::IsMember({"recorded", "model"}))
      ->each([opt](const std::string&) { opt->prediction_given = true; });
  cmd->add_option("--traffic", opt->traffic,
                  "the other vehicles: recorded (the files' records) or sumo (SUMO's, reacting to the ego; the "
                  "arguments are CommonRoad interactive scenario folders)")
      ->capture_default_str()->check(CLI::IsMember({"recorded", "sumo"}));
  cmd->add_flag("--no-right-of-way", opt->no_right_of_way,
                 "--agents: every vehicle sees every other's plan (no first-come right of way where plans cross)");
  cmd->add_flag("--resume", opt->resume, "reuse the results a previous run kept in OUT/runs/ and run only the rest");
  cmd->callback([opt, &run] { run = [opt] { return run_sim(*opt); }; });
}

}  // namespace rtplan::host
