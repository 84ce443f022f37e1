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
#include "sim/transport/dds_exchange.hpp"
#include "io/atomic_file.hpp"
#include "sim/closed_loop.hpp"
#include "bench/planner_bench.hpp"
#include "dds/supervisor_core.hpp"
#include "sim/transport/wire_exchange.hpp"
#include "rtplan/default_scene.hpp"
#include <chrono>

extern char** environ;

namespace rtplan::host {
namespace {

/// Loopback-only Cyclone settings (inline XML) when the user set none.
constexpr const char* kLoopback =
    "<CycloneDDS><Domain Id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<MaxAutoParticipantIndex>30</MaxAutoParticipantIndex><Peers><Peer Address=\"127.0.0.1\"/></Peers>"
    "</Discovery></Domain></CycloneDDS>";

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
      runs_ok += r.outcome == sim::RunOutcome::GoalReached ? 1 : 0;
      misses += r.deadline_misses;
      rtt.insert(rtt.end(), ex.round_trips_us().begin(), ex.round_trips_us().end());
      if (r.outcome == sim::RunOutcome::Error) std::fprintf(stderr, "rtplan bench --dds: run %d: %s\n", run, r.message.c_str());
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
              bench::quantile(rtt, 0.5), bench::quantile(rtt, 0.99), bench::quantile(rtt, 1.0), runs_ok, opt.runs, misses);
  if (!opt.json.empty()) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "{\"cycles\": %zu, \"median_us\": %.3f, \"p99_us\": %.3f, \"max_us\": %.3f}\n", rtt.size(),
                  bench::quantile(rtt, 0.5), bench::quantile(rtt, 0.99), bench::quantile(rtt, 1.0));
    try {
      write_file_atomic(opt.json, buf);
    } catch (const OutputError& e) {
      std::fprintf(stderr, "rtplan bench --dds: %s\n", e.what());
      return kExitOutput;
    }
  }
  return kExitOk;
}

int run_supervisor_bench(std::size_t candidates, std::size_t obstacles, std::size_t cycles) {
  PlannerConfig config;
  if (!bench::sampling_for(candidates, config.sampling)) {
    std::fprintf(stderr, "rtplan bench --supervisor: %zu candidates do not factor within the capacities\n", candidates);
    return kExitBadInput;
  }
  std::vector<Obstacle> obs(kMaxObstacles);
  obs.resize(spread_obstacles(obstacles, config.horizon.steps, config.horizon.dt, obs));
  dds::ReferenceBuffer reference;
  reference.fill(default_reference_path(), default_left_boundary(), default_right_boundary(), config, dds::to_time(0.0));
  dds::NodeCore primary(config);
  dds::SupervisorCore supervisor(config, SupervisorConfig{});
  if (!primary.on_reference(reference.msg()) || !supervisor.on_reference(reference.msg())) {
    std::fprintf(stderr, "rtplan bench --supervisor: the default scene did not initialise\n");
    return kExitInternal;
  }
  PlannerInput input = default_planner_input();
  input.obstacles = obs;
  dds::InputMessages msgs;
  std::vector<double> cycle_us, verify_us;
  std::size_t passed = 0;
  for (std::size_t c = 0; c < cycles; ++c) {
    msgs.fill(input, 1.0 + 0.1 * static_cast<double>(c), config.horizon.dt);
    const dds::NodeInputs in{&msgs.odometry, &msgs.acceleration, &msgs.objects.msg(), &msgs.goal};
    primary.cycle(in);
    const auto t0 = std::chrono::steady_clock::now();
    supervisor.cycle(in, &primary.trajectory(), 0.0);
    const auto t1 = std::chrono::steady_clock::now();
    const VerifyResult v = supervisor.node().planner().verify(primary.plan(), supervisor.node().cycle_input(), 0.0);
    const auto t2 = std::chrono::steady_clock::now();
    passed += v.ok() ? 1 : 0;
    cycle_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    verify_us.push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
  }
  std::printf("supervisor cycle (rtplan's plan + verification of the primary + choice), %zu candidates, %zu obstacles, "
              "road check on, %zu cycles:\n  median %.1f us   p99 %.1f us   max %.1f us; the verification alone: median %.1f us "
              "(primary passed in %zu of %zu cycles, final state %s)\n",
              candidates, obs.size(), cycles, bench::quantile(cycle_us, 0.5), bench::quantile(cycle_us, 0.99), bench::quantile(cycle_us, 1.0),
              bench::quantile(verify_us, 0.5), passed, cycles, to_string(supervisor.state()));
  return kExitOk;
}

}  // namespace rtplan::host
