// `rtplan report OUT [BASE]`: report.md and report.html of a campaign from its summary.json.
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/path_option.hpp"
#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "io/atomic_file.hpp"
#include "sim/campaign_report.hpp"
#include "sim/results.hpp"

namespace rtplan::host {
namespace {

struct ReportOptions {
  std::string campaign;  ///< the output folder of `rtplan sim` (or its summary.json)
  std::string base;      ///< optional: a campaign to compare with
  std::string out;       ///< where report.md and report.html go (default: the campaign's folder)
};

/// The summary.json of `where` (a folder, or the file itself).
std::filesystem::path summary_of(const std::string& where) {
  const std::filesystem::path p(where);
  return std::filesystem::is_directory(p) || p.extension() != ".json" ? p / "summary.json" : p;
}

/// The rows of the campaign at `where`; throws std::runtime_error naming the file.
std::vector<sim::SimResult> load_rows(const std::string& where) {
  const std::filesystem::path file = summary_of(where);
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open (run `rtplan sim --out` there first)");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return sim::summary_from_json(text.str());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

int run_report(const ReportOptions& opt) {
  std::vector<sim::SimResult> rows, base;
  try {
    rows = load_rows(opt.campaign);
    if (!opt.base.empty()) base = load_rows(opt.base);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "rtplan report: %s\n", e.what());
    return kExitBadInput;
  }
  const std::filesystem::path dir =
      !opt.out.empty() ? std::filesystem::path(opt.out) : summary_of(opt.campaign).parent_path();
  const std::vector<sim::SimResult>* b = opt.base.empty() ? nullptr : &base;
  try {
    if (!opt.out.empty()) std::filesystem::create_directories(dir);
    write_file_atomic((dir / "report.md").string(), sim::report_markdown(rows, b, opt.base));
    write_file_atomic((dir / "report.html").string(), sim::report_html(rows, b, opt.base));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rtplan report: %s\n", e.what());
    return kExitOutput;
  }
  std::size_t solved = 0;
  for (const sim::SimResult& r : rows) solved += r.outcome == sim::RunOutcome::GoalReached ? 1 : 0;
  std::printf("%s: goal reached in %zu of %zu runs; wrote %s and %s\n", opt.campaign.c_str(), solved, rows.size(),
              (dir / "report.md").string().c_str(), (dir / "report.html").string().c_str());
  return kExitOk;
}

}  // namespace

void add_report_command(CLI::App& app, std::function<int()>& run) {
  auto opt = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand("report", "Report of a campaign: success per outcome and family, failures, figures; beside BASE what got better or worse");
  cmd->add_option("campaign", opt->campaign, "output folder of `rtplan sim` (or its summary.json)")->required();
  cmd->add_option("base", opt->base, "a campaign to compare with (folder or summary.json)");
  cmd->add_option("--out", opt->out, "folder for report.md and report.html (default: the campaign's)")->check(output_path());
  cmd->callback([opt, &run] { run = [opt] { return run_report(*opt); }; });
}

}  // namespace rtplan::host
