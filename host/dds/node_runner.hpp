#pragma once
/// `rtplan node`: the planner as a DDS process. Set-up once (participant, readers, writers);
/// the planner initialises when a reference path arrives and again when it changes. Each
/// ego state triggers a cycle: the latest acceleration, obstacles and goal, plan, publish
/// the trajectory and the diagnostics. Without a new state for `stale_timeout_s` it
/// publishes the braking fallback from the last state and says so.
#include <atomic>
#include <cstdint>
#include <string>

#include "dds/ros_messages.hpp"
#include "dds/stamp_check.hpp"
#include "rtplan/planner_config.hpp"

namespace rtplan::dds {

/// Options of the node (the CLI's flags).
struct NodeOptions {
  PlannerConfig config{};
  int domain = -1;               ///< -1: ROS_DOMAIN_ID, else 0
  double stale_timeout_s = 0.5;  ///< no state for this long: braking fallback [s]
  /// Wait up to this long for acceleration, obstacles and goal with the state's stamp
  /// (lockstep with a simulation); 0: take the latest, whatever its stamp [s].
  double sync_wait_s = 0.0;
  std::string trajectory_topic = "/planning/trajectory";
  std::string path_topic = TopicNames{}.path;  ///< the Autoware Path reference source
  StampPolicy stamps{};  ///< how the inputs' stamps are judged
  bool verbose = false;
};

/// Counters of a node's run (printed on exit).
struct NodeStats {
  std::uint64_t cycles = 0, plans = 0, stale_fallbacks = 0, rejected = 0, reference_inits = 0;
};

/// Runs until `stop` becomes true; throws DdsError when the DDS set-up fails.
NodeStats run_node(const NodeOptions& options, const std::atomic<bool>& stop);

}  // namespace rtplan::dds
