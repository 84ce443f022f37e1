#include "rt/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

namespace rtplan::host {
namespace {

std::int64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

void sleep_until(std::int64_t t_ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t_ns / 1000000000);
  ts.tv_nsec = static_cast<long>(t_ns % 1000000000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

/// Touches `bytes` of stack below this frame, so that the cycle never faults a stack page.
[[gnu::noinline]] void prefault_stack(std::size_t bytes) {
  volatile unsigned char buffer[64 * 1024];
  for (std::size_t i = 0; i < sizeof buffer; i += 4096) buffer[i] = 0;
  if (bytes > sizeof buffer) prefault_stack(bytes - sizeof buffer);
}

std::string why(const char* what, int err) { return std::string(what) + ": " + std::strerror(err); }

}  // namespace

RealtimeReport apply_realtime(const RealtimeOptions& o) {
  RealtimeReport r;
  if (o.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0)
      r.memory_locked = true;
    else
      r.warnings.push_back(why("mlockall not permitted, memory may page", errno));
  }
  if (o.stack_prefault > 0) {
    prefault_stack(o.stack_prefault);
    r.stack_prefaulted = true;
  }
  if (o.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(o.cpu, &set);
    const int err = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
    if (err == 0)
      r.pinned = true;
    else
      r.warnings.push_back(why(("CPU " + std::to_string(o.cpu) + " affinity not applied").c_str(), err));
  }
  if (o.fifo) {
    sched_param p{};
    p.sched_priority = o.priority;
    const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
    if (err == 0)
      r.fifo = true;
    else
      r.warnings.push_back(why(("SCHED_FIFO priority " + std::to_string(o.priority) + " not permitted").c_str(), err));
  }
  return r;
}

void restore_normal(const RealtimeReport& applied) {
  if (applied.fifo) {
    sched_param p{};
    p.sched_priority = 0;
    pthread_setschedparam(pthread_self(), SCHED_OTHER, &p);
  }
  if (applied.pinned) {
    cpu_set_t set;
    CPU_ZERO(&set);
    const long n = sysconf(_SC_NPROCESSORS_ONLN);
    for (long i = 0; i < n; ++i) CPU_SET(static_cast<int>(i), &set);
    pthread_setaffinity_np(pthread_self(), sizeof set, &set);
  }
  if (applied.memory_locked) munlockall();
}

void pretouch(void* data, std::size_t bytes) {
  auto* p = static_cast<volatile unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; i += 4096) p[i] = p[i];
}

std::vector<CycleTiming> run_periodic(std::int64_t period_ns, std::size_t cycles,
                                      const std::function<void(std::size_t)>& work) {
  std::vector<CycleTiming> out(cycles);  // allocated before the loop
  std::int64_t release = now_ns() + period_ns;
  for (std::size_t i = 0; i < cycles; ++i) {
    sleep_until(release);
    const std::int64_t start = now_ns();
    work(i);
    const std::int64_t end = now_ns();
    CycleTiming& c = out[i];
    c.release_ns = release;
    c.latency_ns = start - release;
    c.exec_ns = end - start;
    release += period_ns;
    c.overrun = end > release;
    while (release <= end) release += period_ns;  // skip missed releases, no catch-up burst
  }
  return out;
}

}  // namespace rtplan::host
