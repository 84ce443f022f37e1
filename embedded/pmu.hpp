#pragma once
/// The Cortex-R PMU cycle counter, which counts executed instructions when QEMU runs with
/// -icount shift=0. Arm targets only.
#include <cstdint>

namespace rtplan::embedded {

/// Enables and resets the cycle counter.
inline void pmu_enable() {
  std::uint32_t pmcr = 1u | 4u;  // E: enable; C: reset the cycle counter
  asm volatile("mcr p15, 0, %0, c9, c12, 0" ::"r"(pmcr));
  const std::uint32_t cycle_counter = 1u << 31;
  asm volatile("mcr p15, 0, %0, c9, c12, 1" ::"r"(cycle_counter));  // PMCNTENSET
}

/// PMCCNTR widened to 64 bits (it wraps after 2^32; calls are far more frequent than that).
inline std::uint64_t pmu_instructions() {
  static std::uint64_t high = 0;
  static std::uint32_t last = 0;
  std::uint32_t now;
  asm volatile("mrc p15, 0, %0, c9, c13, 0" : "=r"(now));
  if (now < last) high += 1ull << 32;
  last = now;
  return high | now;
}

}  // namespace rtplan::embedded
