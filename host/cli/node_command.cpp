// rtplan node: the planner as a DDS process (ROS 2 wire-compatible topics).
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/config_option.hpp"
#include "cli/exit_codes.hpp"
#include "cli/stop_flag.hpp"
#include "dds/dds_entities.hpp"
#include "dds/node_runner.hpp"

namespace rtplan::host {
namespace {

struct NodeCommandOptions {
  std::string config;
  dds::NodeOptions node;
  double stale_timeout_ms = 500.0;
  double sync_wait_ms = 0.0;
  std::string clock = "stamps";
  double stamp_tolerance_ms = 500.0;
  double max_input_age_ms = 1000.0;
};

double wall_clock_s() { return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count(); }

int run_node_command(NodeCommandOptions& opt) {
  const std::optional<PlannerConfig> loaded = load_config_option("node", opt.config);
  if (!loaded) return kExitBadInput;
  opt.node.config = *loaded;
  opt.node.stale_timeout_s = opt.stale_timeout_ms * 1e-3;
  opt.node.sync_wait_s = opt.sync_wait_ms * 1e-3;
  opt.node.stamps = {opt.stamp_tolerance_ms * 1e-3, opt.max_input_age_ms * 1e-3, opt.clock == "wall" ? wall_clock_s : nullptr};
  const std::atomic<bool>& stop = install_stop_flag();
  try {
    std::fprintf(stderr, "rtplan node: domain %u, trajectory on %s\n", dds::resolve_domain(opt.node.domain),
                 opt.node.trajectory_topic.c_str());
    const dds::NodeStats st = dds::run_node(opt.node, stop);
    std::fprintf(stderr, "rtplan node: stopped after %llu cycles: %llu plans, %llu stale fallbacks, %llu rejected inputs, %llu path inits\n",
                 static_cast<unsigned long long>(st.cycles), static_cast<unsigned long long>(st.plans),
                 static_cast<unsigned long long>(st.stale_fallbacks), static_cast<unsigned long long>(st.rejected),
                 static_cast<unsigned long long>(st.reference_inits));
  } catch (const dds::DdsError& e) {
    std::fprintf(stderr, "rtplan node: %s\n", e.what());
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

void add_node_command(CLI::App& app, std::function<int()>& run) {
  auto opt = std::make_shared<NodeCommandOptions>();
  CLI::App* cmd = app.add_subcommand("node", "Run the planner as a DDS node (ROS 2 topics; stops on SIGINT/SIGTERM)");
  cmd->add_option("--config", opt->config, "YAML planner configuration");
  cmd->add_option("--domain", opt->node.domain, "DDS domain id (default: ROS_DOMAIN_ID, else 0)")->check(CLI::Range(0, 232));
  cmd->add_option("--stale-timeout-ms", opt->stale_timeout_ms, "no ego state for this long: publish the braking fallback [ms]")
      ->capture_default_str()->check(CLI::Range(1.0, 60000.0));
  cmd->add_option("--clock", opt->clock,
                  "what judges the state's stamp: wall (the system clock: a state from the future or older than "
                  "--max-input-age-ms is rejected) or stamps (simulated time: only the companions against the state)")
      ->capture_default_str()->check(CLI::IsMember({"stamps", "wall"}));
  cmd->add_option("--stamp-tolerance-ms", opt->stamp_tolerance_ms, "a stamp this far after its reference time is from the future [ms]")
      ->capture_default_str()->check(CLI::Range(0.0, 60000.0));
  cmd->add_option("--max-input-age-ms", opt->max_input_age_ms,
                  "acceleration, objects or goal this much older than the state (with --clock wall: the state than now) is stale [ms]")
      ->capture_default_str()->check(CLI::Range(1.0, 600000.0));
  cmd->add_option("--sync-wait-ms", opt->sync_wait_ms,
                  "wait up to this long for obstacles, goal and acceleration with the state's stamp (lockstep) [ms]")
      ->capture_default_str()->check(CLI::Range(0.0, 10000.0));
  cmd->add_option("--trajectory-topic", opt->node.trajectory_topic, "ROS topic of the output trajectory")->capture_default_str();
  cmd->add_option("--path-topic", opt->node.path_topic,
                  "ROS topic of an autoware_planning_msgs/Path reference (the other source: rtplan_msgs/ReferencePath)")
      ->capture_default_str();
  cmd->add_flag("--verbose", opt->node.verbose, "report every rejected input and fallback on stderr");
  cmd->callback([opt, &run] { run = [opt] { return run_node_command(*opt); }; });
}

}  // namespace rtplan::host
