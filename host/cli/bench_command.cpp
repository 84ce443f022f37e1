// rtplan bench: cycle times per candidate count on the default scene (a benchmark).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/path_option.hpp"
#include "cli/commands.hpp"
#ifdef RTPLAN_HAVE_DDS
#include "cli/dds_bench.hpp"
#endif
#include "cli/exit_codes.hpp"
#include "cli/config_option.hpp"
#include "io/atomic_file.hpp"
#include "bench/paper_bench.hpp"
#include "bench/planner_bench.hpp"

namespace rtplan::host {
namespace {

struct BenchOptions {
  std::vector<std::size_t> trajectories{16, 32, 64, 100, 1000};
  std::size_t cycles = 500;
  std::string json;
  std::string config;
  std::size_t obstacles = 0;
  bool road = false;
  bool wall = false;
  bool paper = false;
  std::string out = "out/bench_paper";
  std::size_t runs = 4;
  double period_ms = 2.0;
  int priority = 80;
  int cpu = 0;
  bool instructions = true;
  bool dds = false;
  bool supervisor = false;
  bool obstacles_set = false;
  std::string scenario = "scenarios/ZAM_Tjunction-1_42_T-1.xml";
};

/// Instructions per cycle for n candidates, counted by callgrind (bench/instructions.sh):
/// this machine's hardware counters are not available to perf. -1 when it cannot run.
long long callgrind_instructions(std::size_t n) {
  const std::string exe = std::filesystem::read_symlink("/proc/self/exe").string();
  std::string script = "bench/instructions.sh";
  if (!std::filesystem::exists(script))
    script = (std::filesystem::path(exe).parent_path() / "../../bench/instructions.sh").string();
  if (!std::filesystem::exists(script) || std::system("command -v valgrind >/dev/null 2>&1") != 0) return -1;
  const std::string cmd = "RTPLAN_BIN='" + exe + "' bash '" + script + "' " + std::to_string(n) + " 20 60 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return -1;
  char line[256];
  long long per_cycle = -1;
  while (std::fgets(line, sizeof line, p) != nullptr) std::sscanf(line, "instructions per cycle: %lld", &per_cycle);
  pclose(p);
  return per_cycle;
}

int run_paper(const BenchOptions& opt, const PlannerConfig& config) {
  bench::PaperOptions po;
  po.counts = opt.trajectories;
  po.runs = opt.runs;
  po.cycles = opt.cycles;
  po.period_ns = static_cast<std::int64_t>(opt.period_ms * 1e6);
  po.priority = opt.priority;
  po.cpu = opt.cpu;
  bench::PaperResult r;
  try {
    r = bench::run_paper_bench(po, config);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "rtplan bench: %s\n", e.what());
    return kExitBadInput;
  }
  for (const std::string& w : r.warnings) std::fprintf(stderr, "rtplan bench: warning: %s\n", w.c_str());
  std::string md = "# rtplan timing evaluation (the paper's Table I layout)\n\nDefault scene without obstacles, " +
                   std::to_string(config.horizon.steps) + " steps x " + std::to_string(config.horizon.dt) + " s, " +
                   std::to_string(po.runs) + " runs x " + std::to_string(po.cycles) + " cycles per count, period " +
                   std::to_string(opt.period_ms) + " ms. Jitter J = max |T_i - T_avg|, in % of T_avg.\n" +
                   bench::paper_markdown(r);
  if (opt.instructions) {
    md += "\n**Executed instructions** (callgrind; perf has no hardware counters on this machine)\n\n"
          "| trajectories | per cycle | per trajectory |\n|---:|---:|---:|\n";
    for (const std::size_t n : po.counts) {
      const long long c = callgrind_instructions(n);
      md += "| " + std::to_string(n) + " | " + (c < 0 ? std::string("n/a") : std::to_string(c)) + " | " +
            (c < 0 ? std::string("n/a") : std::to_string(c / static_cast<long long>(n))) + " |\n";
    }
  }
  std::fputs(md.c_str(), stdout);
  try {
    write_file_atomic(opt.out + "/table.md", md);
    write_file_atomic(opt.out + "/samples.csv", bench::paper_csv(r));
    for (const std::size_t n : po.counts) {
      write_file_atomic(opt.out + "/runtime_" + std::to_string(n) + ".svg", bench::plot_runtime_over_cycles(r, n));
      write_file_atomic(opt.out + "/runs_" + std::to_string(n) + ".svg", bench::plot_run_boxes(r, n));
    }
    write_file_atomic(opt.out + "/generation_evaluation.svg", bench::plot_generation_evaluation(r));
  } catch (const OutputError& e) {
    std::fprintf(stderr, "rtplan bench: %s\n", e.what());
    return kExitOutput;
  }
  return kExitOk;
}

int run_bench_command(const BenchOptions& opt) {
  if (opt.supervisor) {
#ifdef RTPLAN_HAVE_DDS
    return run_supervisor_bench(opt.trajectories.empty() ? 100 : opt.trajectories[0], opt.obstacles_set ? opt.obstacles : 20, opt.cycles);
#else
    std::fprintf(stderr, "rtplan bench: this build has no DDS (RTPLAN_DDS=OFF)\n");
    return kExitBadInput;
#endif
  }
  if (opt.dds) {
#ifdef RTPLAN_HAVE_DDS
    DdsBenchOptions d;
    d.scenario = opt.scenario;
    d.runs = static_cast<int>(opt.runs);
    d.json = opt.json;
    return run_dds_bench(d);
#else
    std::fprintf(stderr, "rtplan bench: this build has no DDS (RTPLAN_DDS=OFF)\n");
    return kExitBadInput;
#endif
  }
  std::optional<PlannerConfig> loaded = load_config_option("bench", opt.config);
  if (!loaded) return kExitBadInput;
  PlannerConfig config = *loaded;
  if (opt.paper) return run_paper(opt, config);
  std::vector<bench::BenchResult> results;
  try {
    results = bench::run_bench(opt.trajectories, opt.cycles, config, {opt.obstacles, opt.road || opt.obstacles > 0 || opt.wall, opt.wall});
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "rtplan bench: %s\n", e.what());
    return kExitBadInput;
  }
  std::fputs(bench::format_table(results).c_str(), stdout);
  if (!opt.json.empty()) {
    try {
      write_file_atomic(opt.json, bench::format_json(results));
    } catch (const OutputError& e) {
      std::fprintf(stderr, "rtplan bench: %s\n", e.what());
      return kExitOutput;
    }
  }
  return kExitOk;
}

}  // namespace

void add_bench_command(CLI::App& app, std::function<int()>& run) {
  auto opt = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "Time K planning cycles per candidate count on the default scene");
  cmd->add_option("--trajectories", opt->trajectories, "candidate counts, comma separated")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--cycles", opt->cycles, "cycles per candidate count")->capture_default_str()->check(CLI::Range(1, 10000000));
  cmd->add_option("--json", opt->json, "also write the results as JSON to this file")->check(output_path());
  cmd->add_option("--obstacles", opt->obstacles, "obstacles with predictions spread along the road (enables --road)")
      ->check(CLI::Range(0, 64));
  cmd->add_flag("--road", opt->road, "check the footprint against the road boundaries");
  cmd->add_flag("--wall", opt->wall,
                "a wall of standing obstacles across the road: no candidate is free (enables --road)");
  cmd->add_flag("--paper", opt->paper,
                "the paper's evaluation: 4 conditions (idle/load x real-time off/on), --runs x --cycles per count");
  cmd->add_option("--out", opt->out, "output directory of --paper")->check(output_path())->capture_default_str();
  cmd->add_option("--runs", opt->runs, "runs per count with --paper")->capture_default_str()->check(CLI::Range(1, 100));
  cmd->add_option("--period-ms", opt->period_ms, "cycle period with --paper [ms]")->capture_default_str()->check(CLI::Range(0.05, 1000.0));
  cmd->add_option("--rt-priority", opt->priority, "SCHED_FIFO priority with real-time on")->capture_default_str()->check(CLI::Range(1, 99));
  cmd->add_option("--cpu", opt->cpu, "CPU of the planning thread with real-time on")->capture_default_str()->check(CLI::Range(0, 1023));
  cmd->add_flag("!--no-instructions", opt->instructions, "skip the callgrind instruction counts of --paper");
  cmd->add_option("--config", opt->config, "YAML configuration (sampling counts are set per candidate count)");
  cmd->add_flag("--dds", opt->dds, "round-trip latency of the DDS bridge: starts rtplan node, drives --scenario --runs times");
  cmd->add_option("--scenario", opt->scenario, "scenario of --dds")->capture_default_str();
  cmd->add_flag("--supervisor", opt->supervisor,
                "the supervisor's cycle time: first --trajectories count (default 100), --obstacles (default 20), --cycles");
  cmd->callback([opt, &run, cmd] {
    opt->obstacles_set = cmd->count("--obstacles") > 0;
    if (opt->supervisor && cmd->count("--trajectories") == 0) opt->trajectories = {100};
    run = [opt] { return run_bench_command(*opt); };
  });
}

}  // namespace rtplan::host
