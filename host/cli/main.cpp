// rtplan: one CLI with subcommands.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <functional>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"

int main(int argc, char** argv) {
  CLI::App app{"rtplan: a deterministic real-time Frenet trajectory planner"};
  app.require_subcommand(1);
  std::function<int()> run;
  rtplan::host::add_plan_command(app, run);
  rtplan::host::add_bench_command(app, run);
  rtplan::host::add_sim_command(app, run);
#ifdef RTPLAN_HAVE_DDS
  rtplan::host::add_node_command(app, run);
  rtplan::host::add_supervisor_command(app, run);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? rtplan::host::kExitOk : rtplan::host::kExitBadInput;
  }
  try {
    return run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rtplan: internal error: %s\n", e.what());
    return rtplan::host::kExitInternal;
  }
}
