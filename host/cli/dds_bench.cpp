#include "cli/dds_bench.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli/exit_codes.hpp"
#include "commonroad/loader.hpp"
#include "dds/dds_entities.hpp"
#include "dds/dds_exchange.hpp"
#include "io/atomic_file.hpp"
#include "sim/closed_loop.hpp"

extern char** environ;

namespace rtplan::host {
namespace {

/// Loopback-only Cyclone settings (inline XML) when the user set none.
constexpr const char* kLoopback =
    "<CycloneDDS><Domain Id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<MaxAutoParticipantIndex>30</MaxAutoParticipantIndex><Peers><Peer Address=\"127.0.0.1\"/></Peers>"
    "</Discovery></Domain></CycloneDDS>";

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

/// `rtplan node` on `domain` as a child process (this executable).
pid_t spawn_node(std::uint32_t domain) {
  std::string self = "/proc/self/exe", dom = std::to_string(domain);
  std::vector<char*> argv{self.data(), const_cast<char*>("node"), const_cast<char*>("--domain"), dom.data(),
                          const_cast<char*>("--sync-wait-ms"), const_cast<char*>("200"), nullptr};
  pid_t pid = -1;
  if (posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

}  // namespace

int run_dds_bench(const DdsBenchOptions& opt) {
  if (std::getenv("CYCLONEDDS_URI") == nullptr) {
    setenv("CYCLONEDDS_URI", kLoopback, 1);
    std::printf("CYCLONEDDS_URI not set: loopback only (127.0.0.1, unicast discovery)\n");
  }
  commonroad::Scenario sc;
  std::uint32_t domain = 0;
  try {
    sc = commonroad::load_scenario(opt.scenario);
    domain = dds::resolve_domain(opt.domain);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rtplan bench --dds: %s\n", e.what());
    return kExitBadInput;
  }
  const pid_t node = spawn_node(domain);
  if (node < 0) {
    std::fprintf(stderr, "rtplan bench --dds: cannot start rtplan node\n");
    return kExitInternal;
  }
  std::vector<double> rtt;
  int misses = 0, runs_ok = 0;
  try {
    for (int run = 0; run < opt.runs; ++run) {
      dds::DdsExchangeOptions d;
      d.domain = static_cast<int>(domain);
      dds::DdsExchange ex(d);
      sim::SimOptions so;
      so.exchange = &ex;
      const sim::SimResult r = sim::run_closed_loop(sc, 0, so);
      runs_ok += r.outcome == "goal_reached" ? 1 : 0;
      misses += r.deadline_misses;
      rtt.insert(rtt.end(), ex.round_trips_us().begin(), ex.round_trips_us().end());
      if (r.outcome == "error") std::fprintf(stderr, "rtplan bench --dds: run %d: %s\n", run, r.message.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rtplan bench --dds: %s\n", e.what());
  }
  kill(node, SIGTERM);
  waitpid(node, nullptr, 0);
  if (rtt.empty()) {
    std::fprintf(stderr, "rtplan bench --dds: no round trip measured\n");
    return kExitInternal;
  }
  std::printf("DDS round trip (ego state written -> trajectory taken), %s, %d runs, %zu cycles, domain %u:\n",
              sc.name.c_str(), opt.runs, rtt.size(), domain);
  std::printf("  median %.1f us   p99 %.1f us   max %.1f us   (goal reached in %d of %d runs, %d missed deadlines)\n",
              quantile(rtt, 0.5), quantile(rtt, 0.99), quantile(rtt, 1.0), runs_ok, opt.runs, misses);
  if (!opt.json.empty()) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "{\"cycles\": %zu, \"median_us\": %.3f, \"p99_us\": %.3f, \"max_us\": %.3f}\n", rtt.size(),
                  quantile(rtt, 0.5), quantile(rtt, 0.99), quantile(rtt, 1.0));
    try {
      write_file_atomic(opt.json, buf);
    } catch (const OutputError& e) {
      std::fprintf(stderr, "rtplan bench --dds: %s\n", e.what());
      return kExitOutput;
    }
  }
  return kExitOk;
}

}  // namespace rtplan::host
