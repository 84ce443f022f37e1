#pragma once
/// The test program shared by the Arm target and the host: plans the built-in default scene
/// for 16, 32, 64 and 100 candidates and the recorded CommonRoad cycles, and prints every
/// result as exact bit patterns (hex), so the two outputs compare byte for byte. Lines that
/// start with "instr" carry the target's instruction counts and are not compared.
#include <cstdint>

namespace rtplan::embedded {

/// Where the runner's output goes, and the platform's instruction counter.
struct Sink {
  void (*line)(const char* text);   ///< prints one line (without newline)
  std::uint64_t (*instructions)();  ///< executed instructions so far; nullptr: none
};

/// Runs everything; returns the number of plans that failed (an error status).
int run_scenes(const Sink& sink);

}  // namespace rtplan::embedded
