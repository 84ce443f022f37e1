#pragma once
/// `rtplan bench --dds`: round-trip latency of the DDS bridge on loopback.
#include <string>

namespace rtplan::host {

/// Options of the DDS benchmark.
struct DdsBenchOptions {
  std::string scenario = "scenarios/ZAM_Tjunction-1_42_T-1.xml";  ///< closed loop it drives
  int runs = 3;            ///< closed-loop runs of the scenario
  int domain = -1;         ///< -1: ROS_DOMAIN_ID, else 0
  std::string json;        ///< also write the figures here
};

/// Starts `rtplan node` as a child process, drives the scenario's closed loop through it
/// `runs` times and prints the round trip (state written -> trajectory taken): median,
/// p99, max. Returns an exit code.
int run_dds_bench(const DdsBenchOptions& options);

}  // namespace rtplan::host
