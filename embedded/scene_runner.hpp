#pragma once
/// The test program shared by the Arm target and the host: plans the built-in default scene
/// for 16, 32, 64 and 100 candidates and the recorded CommonRoad cycles, and prints every
/// result as exact bit patterns (hex), so the two outputs compare byte for byte. Lines that
/// start with the sink's counter tag ("instr" by default) carry the target's counts and are
/// not compared.
#include <cstdint>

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
};

/// Runs everything; returns the number of plans that failed (an error status).
int run_scenes(const Sink& sink);

}  // namespace rtplan::embedded
