// The cycle replay on the host: `rtplan_replay_host FILE...` replays each recorded run
// ("constructed" instead of a file: the constructed worst case, rtplan/worst_case_scene.hpp)
// (cycles.bin of `rtplan sim --record-every-cycle`) and prints what the Arm replay prints,
// without the instruction counts. Exit 1 if a record cannot be read or a cycle's plan is
// not the recording's.
#include <cstdio>

#include <cstring>

#include "cycle_replay.hpp"

namespace {

bool read_file(void* context, void* dst, std::size_t bytes) {
  return std::fread(dst, 1, bytes, static_cast<std::FILE*>(context)) == bytes;
}

}  // namespace

int main(int argc, char** argv) {
  const rtplan::embedded::Sink sink{[](const char* s) { std::printf("%s\n", s); }, nullptr};
  int bad = 0;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "constructed", 11) == 0) {
      // constructed, or constructed:E:C with a work budget of E evaluations and C checks.
      rtplan::BudgetConfig budget;
      budget.enabled = rtplan::embedded::parse_budget(argv[i] + 11, budget.evaluations, budget.checks);
      if (!rtplan::embedded::plan_constructed(sink, argv[i], budget)) bad = 1;
      continue;
    }
    std::FILE* f = std::fopen(argv[i], "rb");
    if (f == nullptr) {
      std::fprintf(stderr, "rtplan_replay_host: cannot open %s\n", argv[i]);
      bad = 1;
      continue;
    }
    const rtplan::embedded::ReplayCounts c = rtplan::embedded::replay_record({f, read_file}, sink);
    std::fclose(f);
    if (c.failed || c.mismatches > 0) bad = 1;
  }
  return bad;
}
