#pragma once
/// `rtplan supervisor`: SupervisorCore as a DDS process. Inputs as `rtplan node` plus the
/// primary planner's trajectory; each ego state triggers a cycle that publishes the active
/// trajectory for control and the supervisor's status (with the reason for every switch).
#include <atomic>
#include <cstdint>
#include <string>

#include "dds/supervisor_core.hpp"

namespace rtplan::dds {

/// Options of the supervisor process (the CLI's flags).
struct SupervisorOptions {
  PlannerConfig config{};
  SupervisorConfig supervisor{};
  int domain = -1;            ///< -1: ROS_DOMAIN_ID, else 0
  double sync_wait_s = 0.0;   ///< lockstep wait for the other inputs and the primary (see NodeOptions) [s]
  std::string primary_topic = "/planning/primary/trajectory";
  std::string control_topic = "/control/trajectory";
  std::string path_topic = TopicNames{}.path;  ///< the Autoware Path reference source
  bool verbose = false;
};

/// Counters of a run (printed on exit).
struct SupervisorStats {
  std::uint64_t cycles = 0, published = 0, switches = 0, primary_failures = 0;
};

/// Runs until `stop`; throws DdsError when the DDS set-up fails.
SupervisorStats run_supervisor(const SupervisorOptions& options, const std::atomic<bool>& stop);

}  // namespace rtplan::dds
