#pragma once
/// Replays recorded runs (embedded/cycle_record.hpp) cycle by cycle: initialises the planner
/// on the run, plans every cycle, and prints per cycle what it planned, what that cost in
/// the platform's counter, and whether the plan is the one the recording made. The same
/// program on the Arm target (semihosting reads the files) and on the host. Freestanding.
#include <cstddef>
#include <cstdint>

#include "rtplan/planner_config.hpp"
#include "scene_runner.hpp"

namespace rtplan::embedded {

/// Where a record's bytes come from.
struct ReplaySource {
  void* context;
  /// Reads exactly `bytes` bytes into `dst`; false at the end or on an error.
  bool (*read)(void* context, void* dst, std::size_t bytes);
};

/// What a replay of one record found.
struct ReplayCounts {
  std::size_t cycles = 0;      ///< cycles planned
  std::size_t mismatches = 0;  ///< cycles whose plan is not the recording's
  bool failed = false;         ///< the record could not be read or the planner not initialised
};

/// Replays the record `src`: a line naming the run, a line per cycle to `sink`, and a
/// counter line per cycle (`sink.counter_tag`) where the sink has a counter.
ReplayCounts replay_record(const ReplaySource& src, const Sink& sink);

/// ":E:C" as a budget of E evaluations and C checks: true; anything else: false.
bool parse_budget(const char* text, std::uint32_t& evaluations, std::uint32_t& checks);

/// Plans the constructed worst case (rtplan/worst_case_scene.hpp) at worst_case_config()
/// with `budget`, printed as `label` like a replayed cycle; false on an error.
bool plan_constructed(const Sink& sink, const char* label, const BudgetConfig& budget);

}  // namespace rtplan::embedded
