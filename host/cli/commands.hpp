#pragma once
/// The subcommands of `rtplan`: each registers its options and returns its exit code.
#include <CLI/CLI.hpp>
#include <functional>

namespace rtplan::host {

/// Registers `rtplan plan`; `run` is set to its action.
void add_plan_command(CLI::App& app, std::function<int()>& run);
/// Registers `rtplan bench`; `run` is set to its action.
void add_bench_command(CLI::App& app, std::function<int()>& run);
/// Registers `rtplan sim`; `run` is set to its action.
void add_sim_command(CLI::App& app, std::function<int()>& run);
/// Registers `rtplan report`; `run` is set to its action.
void add_report_command(CLI::App& app, std::function<int()>& run);
/// Registers `rtplan node` (only in builds with DDS); `run` is set to its action.
void add_node_command(CLI::App& app, std::function<int()>& run);
/// Registers `rtplan supervisor` (only in builds with DDS); `run` is set to its action.
void add_supervisor_command(CLI::App& app, std::function<int()>& run);

}  // namespace rtplan::host
