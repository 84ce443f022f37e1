// rtplan plan: one cycle on the built-in default scene; files and figures in --out.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/path_option.hpp"
#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "cli/config_option.hpp"
#include "io/atomic_file.hpp"
#include "io/plan_io.hpp"
#include "rtplan/default_scene.hpp"
#include "viz/candidates_plot.hpp"

namespace rtplan::host {
namespace {

struct PlanOptions {
  std::string config;
  std::string out = "out/plan";
};

int run_plan(const PlanOptions& opt) {
  std::optional<PlannerConfig> loaded = load_config_option("plan", opt.config);
  if (!loaded) return kExitBadInput;
  PlannerConfig config = *loaded;
  // Check every candidate for collisions, so the figure shows each one's verdict; the
  // selection is the same as with lazy checks (the cheapest collision-free candidate).
  config.collision.check_all = true;
  auto planner = std::make_unique<Planner>();
  if (planner->init(config, default_reference_path(), default_left_boundary(), default_right_boundary()) !=
      PlanStatus::Ok) {
    char what[256];
    std::fprintf(stderr, "rtplan plan: init failed: %s\n", describe(planner->last_error(), what, sizeof what));
    return kExitPlanError;
  }
  auto out = std::make_unique<PlannerOutput>();
  PlannerInput input = default_planner_input();
  input.obstacles = default_obstacles(config.horizon.steps, config.horizon.dt);
  const PlanStatus st = planner->plan(input, *out);
  if (!is_outcome(st)) {
    char what[256];
    std::fprintf(stderr, "rtplan plan: %s: %s\n", to_string(st), describe(out->error, what, sizeof what));
    return kExitPlanError;
  }
  try {
    write_file_atomic(opt.out + "/trajectory.json", output_json(*out).dump(2) + "\n");
    write_file_atomic(opt.out + "/trajectory.csv", trajectory_csv(out->trajectory));
    write_file_atomic(opt.out + "/candidates.json", candidates_json(*out).dump(2) + "\n");
    write_file_atomic(opt.out + "/candidates_sd.svg", candidates_sd_svg(*planner, *out));
    write_file_atomic(opt.out + "/candidates_xy.svg", candidates_xy_svg(*planner, *out, input.obstacles,
                                                                          default_left_boundary(), default_right_boundary()));
  } catch (const OutputError& e) {
    std::fprintf(stderr, "rtplan plan: %s\n", e.what());
    return kExitOutput;
  }
  std::printf("status %s, candidate %d of %u, %u feasible, cost %.4f; wrote %s/{trajectory.json,trajectory.csv,"
              "candidates.json,candidates_sd.svg,candidates_xy.svg}\n",
              to_string(st), out->selected, out->candidate_count, out->feasible_count, out->cost.total,
              opt.out.c_str());
  return kExitOk;
}

}  // namespace

void add_plan_command(CLI::App& app, std::function<int()>& run) {
  auto opt = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand("plan", "Plan one cycle on the built-in default scene and write the results");
  cmd->add_option("--config", opt->config, "YAML configuration file (defaults: BMW 320i, 64 candidates)");
  cmd->add_option("--out", opt->out, "output directory")->check(output_path())->capture_default_str();
  cmd->callback([opt, &run] { run = [opt] { return run_plan(*opt); }; });
}

}  // namespace rtplan::host
