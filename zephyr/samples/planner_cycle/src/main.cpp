// rtplan on Zephyr: the scene runner that `make embedded` runs on bare metal (the built-in
// scene at 16 to 100 candidates, then three recorded cycles of a CommonRoad left turn; each
// plan followed by the supervisor's verification of it), here in a thread of fixed priority
// CONFIG_RTPLAN_THREAD_PRIORITY whose plans are released on an absolute schedule of period
// CONFIG_RTPLAN_CYCLE_PERIOD_MS. Every plan prints its status and trajectory hash (compared
// bit for bit with the host build) and, on a "cycles" line, its time in kernel hardware
// cycles. A cycle (plan, verification, printing) that ends after the next release missed its
// deadline: counted. The planner and its
// output are static (no heap).
#include <zephyr/kernel.h>
#include <zephyr/sys/printk.h>
#ifdef CONFIG_SEMIHOST
extern "C" {  // Zephyr 3.4's semihost.h declares C functions without a C++ guard
#include <zephyr/arch/common/semihost.h>
}
#endif

#include <cstdint>

#include "scene_runner.hpp"

namespace {

/// The absolute release schedule, in kernel ticks.
struct Schedule {
  std::int64_t period = 0;        ///< ticks per cycle
  std::int64_t next_release = 0;  ///< the next cycle's release = the current cycle's deadline
  std::uint32_t releases = 0;     ///< cycles released so far
  std::uint32_t misses = 0;       ///< cycles that ended after their deadline
};

Schedule g_schedule;

/// Waits for the next release on the absolute schedule (not "period after the last plan",
/// which would drift by each cycle's own length). When the release has passed already (set-up
/// between two scenes, a planner `init`, is not part of any cycle), the schedule restarts now.
void release() {
  const std::int64_t now = k_uptime_ticks();
  if (now > g_schedule.next_release) {
    g_schedule.next_release = now;
  } else {
    k_sleep(K_TIMEOUT_ABS_TICKS(g_schedule.next_release));
  }
  g_schedule.next_release += g_schedule.period;
  ++g_schedule.releases;
}

/// Counts the cycle just done as a miss when it ended after its deadline (the next release).
void complete() {
  if (k_uptime_ticks() <= g_schedule.next_release) return;
  ++g_schedule.misses;
  printk("zephyr cycle %u missed its deadline\n", static_cast<unsigned>(g_schedule.releases - 1));
}

/// Kernel hardware cycles, widened to 64 bits (a cycle is far shorter than a wrap).
std::uint64_t hw_cycles() {
  static std::uint64_t high = 0;
  static std::uint32_t last = 0;
  const std::uint32_t now = k_cycle_get_32();
  if (now < last) high += 1ull << 32;
  last = now;
  return high | now;
}

/// Ends the emulated run with the outcome as exit status (semihosting's SYS_EXIT: its
/// AArch32 form takes a stop reason, "application exit" meaning success).
void finish(bool ok) {
#ifdef CONFIG_SEMIHOST
  constexpr long kSysExit = 0x18;
  constexpr std::uintptr_t kApplicationExit = 0x20026;
  constexpr std::uintptr_t kRunTimeError = 0x20023;
  semihost_exec(static_cast<semihost_instr>(kSysExit),
                reinterpret_cast<void*>(ok ? kApplicationExit : kRunTimeError));
#else
  (void)ok;
#endif
}

void planning_thread(void*, void*, void*) {
  g_schedule.period = k_ms_to_ticks_ceil64(CONFIG_RTPLAN_CYCLE_PERIOD_MS);
  g_schedule.next_release = k_uptime_ticks();
  printk("zephyr board %s, %u hw cycles per second, period %d ms, priority %d\n", CONFIG_BOARD,
         static_cast<unsigned>(sys_clock_hw_cycles_per_sec()), CONFIG_RTPLAN_CYCLE_PERIOD_MS,
         CONFIG_RTPLAN_THREAD_PRIORITY);
  rtplan::embedded::Sink sink{[](const char* s) { printk("%s\n", s); }, hw_cycles};
  sink.release = release;
  sink.complete = complete;
  sink.counter_tag = "cycles";
  const int failures = rtplan::embedded::run_scenes(sink);
  size_t unused = 0;
  k_thread_stack_space_get(k_current_get(), &unused);
  printk("zephyr cycles %u, deadline misses %u, stack unused %u of %u bytes, failures %d\n",
         static_cast<unsigned>(g_schedule.releases), static_cast<unsigned>(g_schedule.misses),
         static_cast<unsigned>(unused), static_cast<unsigned>(CONFIG_RTPLAN_THREAD_STACK_SIZE), failures);
  finish(failures == 0);
}

// The thread uses the FPU's registers where the kernel switches them per thread.
#ifdef CONFIG_FPU_SHARING
constexpr std::uint32_t kThreadOptions = K_FP_REGS;
#else
constexpr std::uint32_t kThreadOptions = 0;
#endif

}  // namespace

K_THREAD_DEFINE(rtplan_planner, CONFIG_RTPLAN_THREAD_STACK_SIZE, planning_thread, nullptr, nullptr, nullptr,
                CONFIG_RTPLAN_THREAD_PRIORITY, kThreadOptions, 0);

int main() { return 0; }
