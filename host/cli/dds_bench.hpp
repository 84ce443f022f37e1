#pragma once
/// `rtplan bench --dds`: round-trip latency of the DDS bridge on loopback.
#include <cstddef>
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

/// `rtplan bench --supervisor`: SupervisorCore's cycle (rtplan's own plan, the primary's
/// verification, the choice) on the default scene with `candidates` candidates and
/// `obstacles` obstacles, the primary being rtplan's plan; prints median, p99, max and the
/// verification alone. Returns an exit code.
int run_supervisor_bench(std::size_t candidates, std::size_t obstacles, std::size_t cycles);

}  // namespace rtplan::host
