#include "cli/sim_records.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "sim/results.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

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
std::string input_digest(const std::string& file, const std::string& settings) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a: stable across runs and machines
  const auto add = [&h](const char* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(p[i])) * 1099511628211ull;
  };
  const auto add_file = [&](const std::filesystem::path& f) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(f, ec)) return false;  // a FIFO would block here
    std::ifstream in(f, std::ios::binary);
    if (!in) return false;
    char buf[65536];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) add(buf, static_cast<std::size_t>(in.gcount()));
    return true;
  };
  add(settings.data(), settings.size());
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(file, ec))
      if (e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      const std::string n = f.filename().string();
      add(n.data(), n.size() + 1);
      if (!add_file(f)) return "";
    }
  } else if (!add_file(file)) {
    return "";
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

bool load_record(const std::string& path, const std::string& file, const std::string& digest, std::vector<sim::SimResult>& rows) {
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
  if (!rows.empty() && !same) {
    std::fprintf(stderr, "rtplan sim: %s holds the results of another file; running %s again\n", path.c_str(), file.c_str());
    return false;
  }
  const bool current = std::all_of(rows.begin(), rows.end(), [&](const sim::SimResult& r) { return !digest.empty() && r.inputs == digest; });
  if (!current)
    std::fprintf(stderr,
                 "rtplan sim: %s was made with another configuration, other options or another version of %s; "
                 "running it again\n",
                 path.c_str(), file.c_str());
  return same && current;
}

bool lock_output(const std::string& out, std::string& error) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  const std::string path = out + "/.lock";
  // A folder that cannot hold the lock cannot hold the results either: their writes say why.
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return true;
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const bool held = errno == EWOULDBLOCK;
    ::close(fd);
    if (!held) return true;
    error = out + " is being written by another rtplan sim (" + path + " is locked): wait for it or give another --out";
    return false;
  }
  return true;  // fd stays open: the lock is the process's until it ends
}

sim::SimResult error_row(const std::string& name, const std::string& message) {
  sim::SimResult r;
  r.scenario = name;
  r.outcome = sim::RunOutcome::Error;
  r.message = message;
  return r;
}

}  // namespace rtplan::host
