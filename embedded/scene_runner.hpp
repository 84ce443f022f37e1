#pragma once
/// The test program shared by the Arm target and the host: plans the built-in default scene
/// for 16, 32, 64 and 100 candidates and the recorded CommonRoad cycles, and prints every
/// result as exact bit patterns (hex), so the two outputs compare byte for byte. Lines that
/// start with the sink's counter tag ("instr" by default) carry the target's counts and are
/// not compared.
#include <cstdint>

#include "rtplan/planner_config.hpp"

namespace rtplan::embedded {

/// Where the runner's output goes, and the platform's instruction counter.
struct Sink {
  void (*line)(const char* text);   ///< prints one line (without newline)
  std::uint64_t (*instructions)();  ///< the platform's counter (instructions, cycles) so far; nullptr: none
  /// Called before each plan: a real-time target waits there for the cycle's release time on
  /// its absolute schedule; nullptr: plans run back to back.
  void (*release)() = nullptr;
  /// Called when a cycle (plan, verification, printing) is done, before any set-up for the
  /// next one (a new `init`): where a real-time target checks the cycle's deadline.
  void (*complete)() = nullptr;
  /// First word of the lines with the counter's figures (not compared with the host's output).
  const char* counter_tag = "instr";
  /// The counter now, 0 without one.
  [[nodiscard]] std::uint64_t count() const { return instructions ? instructions() : 0; }
};

/// The work budget (BudgetConfig) with which the constructed worst case of the embedded
/// profile meets a 20 ms deadline on an 800 MHz Cortex-R52 at one instruction per clock
/// (docs/wcet.md: measured in QEMU, instructions).
inline constexpr BudgetConfig kDeadlineBudget{true, 1024, 128};

/// Runs everything; returns the number of plans that failed (an error status).
int run_scenes(const Sink& sink);

}  // namespace rtplan::embedded
