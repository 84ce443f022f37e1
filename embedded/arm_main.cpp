// The scene runner on the Arm target (bare metal, picolibc, semihosting).
#include <cstdint>
#include <cstdio>

#include "pmu.hpp"
#include "scene_runner.hpp"

namespace {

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
  rtplan::embedded::pmu_enable();
  const rtplan::embedded::Sink sink{[](const char* s) { std::printf("%s\n", s); }, rtplan::embedded::pmu_instructions};
  const int failures = rtplan::embedded::run_scenes(sink);
  std::printf("target stack_used_bytes %lu of %lu\n", static_cast<unsigned long>(stack_used()),
              static_cast<unsigned long>(reinterpret_cast<std::uintptr_t>(__stack_size)));
  return failures == 0 ? 0 : 1;
}
