// rtplan bench: cycle times per candidate count on the default scene (a benchmark).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/config_option.hpp"
#include "io/atomic_file.hpp"
#include "planner_bench.hpp"

namespace rtplan::host {
namespace {

struct BenchOptions {
  std::vector<std::size_t> trajectories{16, 32, 64, 100, 1000};
  std::size_t cycles = 500;
  std::string json;
  std::string config;
  std::size_t obstacles = 0;
  bool road = false;
};

int run_bench_command(const BenchOptions& opt) {
  std::optional<PlannerConfig> loaded = load_config_option("bench", opt.config);
  if (!loaded) return kExitBadInput;
  PlannerConfig config = *loaded;
  std::vector<bench::BenchResult> results;
  try {
    results = bench::run_bench(opt.trajectories, opt.cycles, config, {opt.obstacles, opt.road || opt.obstacles > 0});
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
  cmd->add_option("--json", opt->json, "also write the results as JSON to this file");
  cmd->add_option("--obstacles", opt->obstacles, "obstacles with predictions spread along the road (enables --road)")
      ->check(CLI::Range(0, 64));
  cmd->add_flag("--road", opt->road, "check the footprint against the road boundaries");
  cmd->add_option("--config", opt->config, "YAML configuration (sampling counts are set per candidate count)");
  cmd->callback([opt, &run] { run = [opt] { return run_bench_command(*opt); }; });
}

}  // namespace rtplan::host
