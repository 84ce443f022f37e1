// rtplan supervisor: checks a primary planner's trajectory and switches to rtplan's plan or
// a minimal-risk manoeuvre (DDS process; ROS 2 topics).
#include <atomic>
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/config_option.hpp"
#include "cli/exit_codes.hpp"
#include "cli/stop_flag.hpp"
#include "dds/dds_entities.hpp"
#include "dds/supervisor_runner.hpp"

namespace rtplan::host {
namespace {

struct SupervisorCommandOptions {
  std::string config;
  dds::SupervisorOptions run;
  double sync_wait_ms = 0.0;
};

int run_supervisor_command(SupervisorCommandOptions& opt) {
  const std::optional<PlannerConfig> loaded = load_config_option("supervisor", opt.config);
  if (!loaded) return kExitBadInput;
  opt.run.config = *loaded;
  opt.run.sync_wait_s = opt.sync_wait_ms * 1e-3;
  const std::atomic<bool>& stop = install_stop_flag();
  try {
    std::fprintf(stderr, "rtplan supervisor: domain %u, primary %s, control %s\n", dds::resolve_domain(opt.run.domain),
                 opt.run.primary_topic.c_str(), opt.run.control_topic.c_str());
    const dds::SupervisorStats st = dds::run_supervisor(opt.run, stop);
    std::fprintf(stderr, "rtplan supervisor: stopped after %llu cycles: %llu published, %llu switches, %llu primary failures\n",
                 static_cast<unsigned long long>(st.cycles), static_cast<unsigned long long>(st.published),
                 static_cast<unsigned long long>(st.switches), static_cast<unsigned long long>(st.primary_failures));
  } catch (const dds::DdsError& e) {
    std::fprintf(stderr, "rtplan supervisor: %s\n", e.what());
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

void add_supervisor_command(CLI::App& app, std::function<int()>& run) {
  auto opt = std::make_shared<SupervisorCommandOptions>();
  CLI::App* cmd = app.add_subcommand("supervisor", "Verify a primary planner's trajectory, fall back to rtplan (DDS process)");
  SupervisorConfig& s = opt->run.supervisor;
  cmd->add_option("--config", opt->config, "YAML planner configuration (limits and rtplan's own plan)");
  cmd->add_option("--domain", opt->run.domain, "DDS domain id (default: ROS_DOMAIN_ID, else 0)")->check(CLI::Range(0, 232));
  cmd->add_option("--primary-topic", opt->run.primary_topic, "ROS topic of the primary trajectory")->capture_default_str();
  cmd->add_option("--control-topic", opt->run.control_topic, "ROS topic of the active trajectory")->capture_default_str();
  cmd->add_option("--path-topic", opt->run.path_topic, "ROS topic of an autoware_planning_msgs/Path reference")->capture_default_str();
  cmd->add_option("--sync-wait-ms", opt->sync_wait_ms, "lockstep: wait for the inputs and the primary with the state's stamp [ms]")
      ->capture_default_str()->check(CLI::Range(0.0, 10000.0));
  cmd->add_option("--recover-cycles", s.recover_cycles, "passing primaries in a row before NORMAL again")
      ->capture_default_str()->check(CLI::Range(1, 1000));
  cmd->add_option("--fallback-timeout", s.fallback_timeout, "FALLBACK longer than this starts braking [s]")
      ->capture_default_str()->check(CLI::Range(0.0, 3600.0));
  cmd->add_option("--max-age", s.tolerances.max_age, "a primary older than this is stale [s]")->capture_default_str()->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--start-tolerance", s.tolerances.position, "primary point 0 within this of the ego [m]")
      ->capture_default_str()->check(CLI::Range(0.0, 100.0));
  cmd->add_flag("--verbose", opt->run.verbose, "report every switch on stderr");
  cmd->callback([opt, &run] { run = [opt] { return run_supervisor_command(*opt); }; });
}

}  // namespace rtplan::host
