#pragma once
/// Every cycle of a closed-loop run, as `rtplan sim --record-every-cycle` writes it into a
/// run's `cycles.bin`, read back without a heap (the replay on the Arm target and on the
/// host; docs/wcet.md). Freestanding.
///
/// The file is a sequence of frames, each a count n of 8-byte words and then n words. A
/// word is a little-endian IEEE double; counts, ids, steps and flags are doubles with
/// integral values (all below 2^53). Frame 0 is the run, every further frame one cycle:
///
///     run:   magic kMagic, version kVersion, name bytes, ceil(bytes / 8) words of the name,
///            sizeof(PlannerConfig), its bytes in ceil(size / 8) words (the struct holds
///            only doubles, uint32 and bools: its layout is the same on x86-64 and AAPCS),
///            path count, x y per point, left count, x y..., right count, x y...
///     cycle: step, ego x y theta v a kappa, has desired speed, desired speed, lateral
///            target, has target, target s t_lo t_hi v, obstacle count, per obstacle (id,
///            shape, length, width, radius, vertex count, x y per vertex, prediction count,
///            x y theta per pose, current x y theta, speed, first step, last step), limit
///            count, s_lo s_hi v each, stop line count, s t_lo t_hi each, has goal, goal
///            s0 ds has_time t_lo t_hi v_lo v_hi has_heading heading lo hi, slice count,
///            d_lo d_hi each; then what the simulation's own plan of this cycle gave: status,
///            selected, the bits of cost.total, points, the last point's x y v, its cycle
///            time [us] on the recording machine (not compared: a measurement).
#include <cstddef>
#include <cstdint>

#include "recorded_scene.hpp"
#include "rtplan/planner.hpp"

namespace rtplan::embedded {

/// "RTPCYC01" read as a little-endian word's bits.
inline constexpr std::uint64_t kCycleRecordMagic = 0x3130435943505452ull;
inline constexpr double kCycleRecordVersion = 2.0;  // 2: a speed limit has its band (d_lo, d_hi)

/// What the recording's own plan of a cycle gave, to compare a replay with.
struct RecordedOutcome {
  std::int32_t status = 0;        ///< PlanStatus
  std::int32_t selected = -1;     ///< PlannerOutput::selected
  std::uint64_t cost_bits = 0;    ///< bits of cost.total
  std::uint32_t points = 0;       ///< trajectory points
  double last[3] = {0, 0, 0};     ///< the last point's x, y, v
  double cycle_us = 0.0;          ///< the recording's cycle time [us]
};

/// The run frame decoded (its points copied into the caller's pool).
struct RecordedRun {
  const char* name = "";  ///< not terminated: name_length bytes
  std::size_t name_length = 0;
  PlannerConfig config{};
  const Point2* path = nullptr;
  std::size_t path_count = 0;
  const Point2* left = nullptr;
  std::size_t left_count = 0;
  const Point2* right = nullptr;
  std::size_t right_count = 0;
};

/// Where a decoded cycle keeps its obstacles (the doubles they point to stay in the frame).
struct RecordedCycleStorage {
  RecordedObstacle obstacles[kMaxObstacles];
};

/// Decodes a run frame of `n` words, its path and bounds into `pool` (`pool_size` points);
/// nullptr on success, else what is wrong.
const char* decode_run(const double* words, std::size_t n, RecordedRun& run, Point2* pool, std::size_t pool_size);
/// Decodes a cycle frame of `n` words into `cycle` (its obstacles in `storage`), its step
/// and the recording's outcome; nullptr on success, else what is wrong.
const char* decode_cycle(const double* words, std::size_t n, RecordedCycle& cycle, RecordedCycleStorage& storage,
                         std::int32_t& step, RecordedOutcome& outcome);

}  // namespace rtplan::embedded
