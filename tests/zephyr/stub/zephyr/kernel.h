// Stand-in for <zephyr/kernel.h>: declarations (as documented for Zephyr 3.5) of the kernel
// API that rtplan's sample uses, so that its source compiles here without Zephyr.
#pragma once
#include <cstdint>

struct k_timeout_t {
  int64_t ticks;
};
extern "C" int64_t k_uptime_get(void);
extern "C" uint32_t k_cycle_get_32(void);
extern "C" int32_t k_sleep(k_timeout_t timeout);
#define K_MSEC(ms) (k_timeout_t{static_cast<int64_t>(ms)})
#define K_FP_REGS (1u << 1)
#define K_THREAD_DEFINE(name, stack_size, entry, p1, p2, p3, prio, options, delay)                 \
  [[maybe_unused]] static void (*const name##_entry)(void*, void*, void*) = entry;               \
  static_assert((stack_size) > 0 && (prio) >= -16 && ((options) | 0u) >= 0u && (delay) >= 0, #name)
