// libFuzzer target: `rtplan sim`'s per-run path on a fuzzed scenario: load, route, a few
// closed-loop cycles of each of its first two planning problems, and every writer (the
// run's files into a temporary folder, the summary rows). A LoadError is the documented
// answer to a bad file; any other exception and any sanitizer finding is a defect (the
// CLI would turn an exception into an `error` row, but no input should cause one).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "commonroad/loader.hpp"
#include "sim/closed_loop.hpp"
#include "sim/results.hpp"

namespace {

/// One temporary folder per process, removed at exit (the name outlives the static
/// destructors, which run before the atexit handler registered while it was made).
const std::string& out_dir() {
  static const std::string* const dir = [] {
    auto* d = new std::string((std::filesystem::temp_directory_path() / "rtplan_fuzz_sim_XXXXXX").string());
    if (mkdtemp(d->data()) == nullptr) std::abort();
    std::atexit([] { std::filesystem::remove_all(out_dir()); });
    return d;
  }();
  return *dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rtplan;
  const std::string xml(reinterpret_cast<const char*>(data), size);
  commonroad::Scenario sc;
  try {
    sc = commonroad::parse_scenario(xml, "fuzz.xml");
  } catch (const commonroad::LoadError&) {
    return 0;
  }
  sc.name = "fuzz";
  sim::SimOptions opt;
  opt.max_steps = 4;  // a few cycles: the loop and its writers, not a whole drive
  std::vector<sim::SimResult> rows;
  for (std::size_t i = 0; i < sc.problems.size() && i < 2; ++i) {
    sim::SimResult r = sim::run_closed_loop(sc, i, opt);
    sim::write_run_files(out_dir(), r, sc, i, opt.config);
    sim::keep_summary_only(r);
    rows.push_back(std::move(r));
  }
  (void)sim::summary_json(rows);
  (void)sim::summary_csv(rows);
  return 0;
}
