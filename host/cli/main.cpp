// rtplan: one CLI with subcommands.
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>

#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "rtplan/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"rtplan: a deterministic real-time Frenet trajectory planner"};
  app.set_version_flag("--version", "rtplan " RTPLAN_VERSION);
  app.require_subcommand(1);
  std::function<int()> run;
  rtplan::host::add_plan_command(app, run);
  rtplan::host::add_bench_command(app, run);
  rtplan::host::add_sim_command(app, run);
  rtplan::host::add_report_command(app, run);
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
  int code = rtplan::host::kExitInternal;
  try {
    code = run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rtplan: internal error: %s\n", e.what());
    return rtplan::host::kExitInternal;
  }
  // A report that did not reach stdout (a full disk, a closed pipe) is lost output, not
  // success: say so and exit with the output code.
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::fprintf(stderr, "rtplan: cannot write standard output: %s\n", std::strerror(errno));
    return code == rtplan::host::kExitOk ? rtplan::host::kExitOutput : code;
  }
  return code;
}
