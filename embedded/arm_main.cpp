// The scene runner on the Arm target (bare metal, picolibc, semihosting). The PMU cycle
// counter counts executed instructions when QEMU runs with -icount shift=0.
#include <cstdint>
#include <cstdio>

#include "scene_runner.hpp"

namespace {

void pmu_enable() {
  std::uint32_t pmcr = 1u | 4u;  // E: enable; C: reset the cycle counter
  asm volatile("mcr p15, 0, %0, c9, c12, 0" ::"r"(pmcr));
  const std::uint32_t cycle_counter = 1u << 31;
  asm volatile("mcr p15, 0, %0, c9, c12, 1" ::"r"(cycle_counter));  // PMCNTENSET
}

/// PMCCNTR widened to 64 bits (it wraps after 2^32; calls are far more frequent than that).
std::uint64_t instructions() {
  static std::uint64_t high = 0;
  static std::uint32_t last = 0;
  std::uint32_t now;
  asm volatile("mrc p15, 0, %0, c9, c13, 0" : "=r"(now));
  if (now < last) high += 1ull << 32;
  last = now;
  return high | now;
}

// The stack region of picolibc's linker script: [__stack - __stack_size, __stack).
extern "C" char __stack[];
extern "C" char __stack_size[];

constexpr std::uint32_t kPaint = 0xa5a5a5a5u;

/// Paints the unused stack below the current frame, so that its high-water mark can be read.
void paint_stack() {
  volatile std::uint32_t* p = reinterpret_cast<std::uint32_t*>(__stack - reinterpret_cast<std::uintptr_t>(__stack_size));
  const auto* sp = reinterpret_cast<volatile std::uint32_t*>(__builtin_frame_address(0)) - 64;
  while (p < sp) *p++ = kPaint;
}

/// Bytes of stack ever used: from the top down to the lowest overwritten word.
std::uint32_t stack_used() {
  const auto* p = reinterpret_cast<const volatile std::uint32_t*>(__stack - reinterpret_cast<std::uintptr_t>(__stack_size));
  while (*p == kPaint) ++p;
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(__stack) - reinterpret_cast<std::uintptr_t>(p));
}

}  // namespace

int main() {
  paint_stack();
  pmu_enable();
  const rtplan::embedded::Sink sink{[](const char* s) { std::printf("%s\n", s); }, instructions};
  const int failures = rtplan::embedded::run_scenes(sink);
  std::printf("target stack_used_bytes %lu of %lu\n", static_cast<unsigned long>(stack_used()),
              static_cast<unsigned long>(reinterpret_cast<std::uintptr_t>(__stack_size)));
  return failures == 0 ? 0 : 1;
}
