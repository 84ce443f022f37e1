#include "cli/sim_records.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "sim/results.hpp"

namespace rtplan::host {

namespace {

/// The name a file or folder stands for: its stem ("a/b.xml": b), a folder's name with or
/// without a trailing slash ("dir/DEU_X-1_I-1/": DEU_X-1_I-1).
std::string stem_of(std::string f) {
  while (f.size() > 1 && f.back() == '/') f.pop_back();
  return std::filesystem::is_directory(f) ? std::filesystem::path(f).filename().string() : std::filesystem::path(f).stem().string();
}

/// Whether a row whose file is `row_file` belongs to the argument `arg`: the same file, or
/// a file in the folder `arg` (an interactive scenario's rows name its CommonRoad file).
bool row_of(const std::string& row_file, std::string arg) {
  if (row_file == arg) return true;
  while (arg.size() > 1 && arg.back() == '/') arg.pop_back();
  return std::filesystem::is_directory(arg) && row_file.rfind(arg + "/", 0) == 0;
}

}  // namespace

std::vector<std::string> run_names(const std::vector<std::string>& files) {
  std::map<std::string, int> uses;
  for (const std::string& f : files) ++uses[stem_of(f)];
  std::vector<std::string> names;
  for (const std::string& f : files) {
    const std::string stem = stem_of(f);
    if (uses[stem] == 1) {
      names.push_back(stem);
      continue;
    }
    std::uint32_t h = 2166136261u;  // FNV-1a: stable across runs and machines
    for (const unsigned char c : f) h = (h ^ c) * 16777619u;
    char tag[16];
    std::snprintf(tag, sizeof tag, "%08x", static_cast<unsigned>(h));
    names.push_back(stem + "." + tag);
  }
  return names;
}

/// Where the rows of one scenario file are kept as soon as it finishes.
std::string run_record(const std::string& out, const std::string& name) { return out + "/runs/" + name + ".json"; }

/// The rows a previous (interrupted) run kept for `file`, if any, readable and of this
/// very file (a record of another file of the same name is run again, not reused).
bool load_record(const std::string& path, const std::string& file, std::vector<sim::SimResult>& rows) {
  std::ifstream in(path);
  if (!in) return false;
  std::stringstream text;
  text << in.rdbuf();
  try {
    rows = sim::summary_from_json(text.str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rtplan sim: %s: %s; running it again\n", path.c_str(), e.what());
    return false;
  }
  const bool same = !rows.empty() && std::all_of(rows.begin(), rows.end(), [&](const sim::SimResult& r) { return row_of(r.file, file); });
  if (!rows.empty() && !same)
    std::fprintf(stderr, "rtplan sim: %s holds the results of another file; running %s again\n", path.c_str(), file.c_str());
  return same;
}

sim::SimResult error_row(const std::string& name, const std::string& message) {
  sim::SimResult r;
  r.scenario = name;
  r.outcome = sim::RunOutcome::Error;
  r.message = message;
  return r;
}

}  // namespace rtplan::host
