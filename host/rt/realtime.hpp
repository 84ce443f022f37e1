#pragma once
/// Real-time execution on Linux for the planning cycle: SCHED_FIFO at a priority, mlockall,
/// CPU affinity, a pre-faulted stack, and a periodic loop on absolute clock_nanosleep
/// deadlines with overrun counting. Each setting is applied when the system permits it;
/// otherwise it is reported with a warning and the run goes on without it.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rtplan::host {

/// What to apply (all off: a normal thread).
struct RealtimeOptions {
  bool fifo = true;              ///< SCHED_FIFO for the calling thread
  int priority = 80;             ///< SCHED_FIFO priority [1, 99]
  bool lock_memory = true;       ///< mlockall(MCL_CURRENT | MCL_FUTURE)
  int cpu = 0;                   ///< pin the calling thread to this CPU; negative: no pinning
  std::size_t stack_prefault = 512 * 1024;  ///< bytes of stack touched once [B]
};

/// What was applied; `warnings` says what was not and why.
struct RealtimeReport {
  bool fifo = false;
  bool memory_locked = false;
  bool pinned = false;
  bool stack_prefaulted = false;
  std::vector<std::string> warnings;
};

/// Applies `options` to the calling thread (and the process's memory).
RealtimeReport apply_realtime(const RealtimeOptions& options);
/// Back to SCHED_OTHER, all CPUs and unlocked memory (what apply_realtime changed).
void restore_normal(const RealtimeReport& applied);
/// Touches every page of [data, data + bytes) once (planner memory before the first cycle).
void pretouch(void* data, std::size_t bytes);

/// One cycle of a periodic run.
struct CycleTiming {
  std::int64_t release_ns = 0;  ///< planned start, CLOCK_MONOTONIC [ns]
  std::int64_t latency_ns = 0;  ///< actual start - planned start [ns]
  std::int64_t exec_ns = 0;     ///< time in the cycle's work [ns]
  bool overrun = false;         ///< the work ended after the next release
};

/// Runs `work(i)` for i = 0..cycles-1, released every period_ns on absolute deadlines
/// (clock_nanosleep with TIMER_ABSTIME, so no drift). On an overrun (the work ends after
/// the next release) the missed releases are skipped: the next cycle starts at the first
/// release still ahead, never back to back to catch up, and the overrun is counted.
std::vector<CycleTiming> run_periodic(std::int64_t period_ns, std::size_t cycles, const std::function<void(std::size_t)>& work);

}  // namespace rtplan::host
