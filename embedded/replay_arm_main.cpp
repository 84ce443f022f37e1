// The cycle replay on the Arm target (bare metal, picolibc, semihosting): the files named
// after "--" on the semihosting command line (QEMU's -append "-- FILE..."; QEMU puts the
// kernel's name before it) are read from the host through semihosting; the PMU cycle counter counts executed instructions with -icount shift=0.
#include <fcntl.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>

#include <cstring>

#include "cycle_replay.hpp"
#include "pmu.hpp"

namespace {

bool read_fd(void* context, void* dst, std::size_t bytes) {
  const int fd = *static_cast<int*>(context);
  auto* p = static_cast<char*>(dst);
  while (bytes > 0) {
    const ssize_t n = read(fd, p, bytes);
    if (n <= 0) return false;
    p += n;
    bytes -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  rtplan::embedded::pmu_enable();
  const rtplan::embedded::Sink sink{[](const char* s) { std::printf("%s\n", s); }, rtplan::embedded::pmu_instructions};
  int bad = 0;
  int first = argc;
  for (int i = 0; i < argc && first == argc; ++i)
    if (argv[i][0] == '-' && argv[i][1] == '-' && argv[i][2] == '\0') first = i + 1;
  if (first == argc) {
    std::printf("usage: -append \"-- FILE...\" (the recorded runs to replay)\n");
    return 2;
  }
  for (int i = first; i < argc; ++i) {
    if (std::strncmp(argv[i], "constructed", 11) == 0) {
      // constructed, or constructed:E:C with a work budget of E evaluations and C checks.
      rtplan::BudgetConfig budget;
      budget.enabled = rtplan::embedded::parse_budget(argv[i] + 11, budget.evaluations, budget.checks);
      if (!rtplan::embedded::plan_constructed(sink, argv[i], budget)) bad = 1;
      continue;
    }
    int fd = open(argv[i], O_RDONLY);
    if (fd < 0) {
      std::printf("run error cannot open %s\n", argv[i]);
      bad = 1;
      continue;
    }
    const rtplan::embedded::ReplayCounts c = rtplan::embedded::replay_record({&fd, read_fd}, sink);
    close(fd);
    if (c.failed || c.mismatches > 0) bad = 1;
  }
  return bad;
}
