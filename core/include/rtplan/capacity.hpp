#pragma once
/// Compile-time capacities of rtplan::core. Every buffer of the planner is sized from
/// these constants; nothing grows at run time. Override with -D at build time (CMake
/// options RTPLAN_MAX_*), e.g. the embedded profile (core/capacity_profiles.cmake).
#include <cstddef>

#ifndef RTPLAN_MAX_PATH_POINTS
#define RTPLAN_MAX_PATH_POINTS 1024
#endif
#ifndef RTPLAN_MAX_REFERENCE_SAMPLES
#define RTPLAN_MAX_REFERENCE_SAMPLES 4096
#endif
#ifndef RTPLAN_MAX_STEPS
#define RTPLAN_MAX_STEPS 50
#endif
#ifndef RTPLAN_MAX_TIME_SAMPLES
#define RTPLAN_MAX_TIME_SAMPLES 16
#endif
#ifndef RTPLAN_MAX_LATERAL_SAMPLES
#define RTPLAN_MAX_LATERAL_SAMPLES 16
#endif
#ifndef RTPLAN_MAX_VELOCITY_SAMPLES
#define RTPLAN_MAX_VELOCITY_SAMPLES 16
#endif
#ifndef RTPLAN_MAX_LON_PROFILES
#define RTPLAN_MAX_LON_PROFILES 128
#endif
#ifndef RTPLAN_MAX_LAT_PROFILES
#define RTPLAN_MAX_LAT_PROFILES 128
#endif
#ifndef RTPLAN_MAX_CANDIDATES
#define RTPLAN_MAX_CANDIDATES 1024
#endif
#ifndef RTPLAN_MAX_OBSTACLES
#define RTPLAN_MAX_OBSTACLES 64
#endif
#ifndef RTPLAN_MAX_POLYGON_VERTICES
#define RTPLAN_MAX_POLYGON_VERTICES 8
#endif

#ifndef RTPLAN_MAX_GOAL_SLICES
#define RTPLAN_MAX_GOAL_SLICES 128
#endif

#ifndef RTPLAN_MAX_SPEED_LIMITS
#define RTPLAN_MAX_SPEED_LIMITS 32
#endif
#ifndef RTPLAN_MAX_STOP_LINES
#define RTPLAN_MAX_STOP_LINES 16
#endif

#ifndef RTPLAN_MAX_PRIMARY_POINTS
#define RTPLAN_MAX_PRIMARY_POINTS 1024
#endif
#ifndef RTPLAN_MAX_GRID_CELLS
#define RTPLAN_MAX_GRID_CELLS 4096
#endif

/// A mixed link fails to link. The capacities change struct layouts, so a translation unit
/// built with other capacities than the core it links would silently disagree on every
/// layout (ODR). Each profile has its own symbol, `rtplan_capacity_<the values>`, which only a
/// core built with those capacities defines (core/src/capacity.cpp), and every translation
/// unit that includes this header refers to it: a mismatch is "undefined reference to
/// rtplan_capacity_...". The overrides must be plain integer literals (they are pasted into
/// the name). ctest house.mixed_profile_fails_to_link checks it.
#define RTPLAN_PROFILE_PASTE(a, b, c, d, e, f, g, h, i, j, k, l, m, n, o, p) \
  rtplan_capacity_##a##_##b##_##c##_##d##_##e##_##f##_##g##_##h##_##i##_##j##_##k##_##l##_##m##_##n##_##o##_##p
#define RTPLAN_PROFILE_NAME(...) RTPLAN_PROFILE_PASTE(__VA_ARGS__)
#define RTPLAN_PROFILE_SYMBOL                                                                                          \
  RTPLAN_PROFILE_NAME(RTPLAN_MAX_PATH_POINTS, RTPLAN_MAX_REFERENCE_SAMPLES, RTPLAN_MAX_STEPS, RTPLAN_MAX_TIME_SAMPLES,   \
                      RTPLAN_MAX_LATERAL_SAMPLES, RTPLAN_MAX_VELOCITY_SAMPLES, RTPLAN_MAX_LON_PROFILES,                 \
                      RTPLAN_MAX_LAT_PROFILES, RTPLAN_MAX_CANDIDATES, RTPLAN_MAX_OBSTACLES, RTPLAN_MAX_POLYGON_VERTICES, \
                      RTPLAN_MAX_GOAL_SLICES, RTPLAN_MAX_PRIMARY_POINTS, RTPLAN_MAX_GRID_CELLS,     \
                      RTPLAN_MAX_SPEED_LIMITS, RTPLAN_MAX_STOP_LINES)
extern "C" const int RTPLAN_PROFILE_SYMBOL;
namespace rtplan::detail {
/// This translation unit's reference to its profile's symbol (kept by `used`).
[[gnu::used]] static const int* const kProfileCheck = &RTPLAN_PROFILE_SYMBOL;
}  // namespace rtplan::detail

namespace rtplan {

/// Most raw reference-path points accepted by `init`.
inline constexpr std::size_t kMaxPathPoints = RTPLAN_MAX_PATH_POINTS;
/// Most uniformly resampled reference samples (path length <= (kMax-1) * ds).
inline constexpr std::size_t kMaxReferenceSamples = RTPLAN_MAX_REFERENCE_SAMPLES;
/// Most time steps N of the output horizon; a trajectory has N + 1 points.
inline constexpr std::size_t kMaxSteps = RTPLAN_MAX_STEPS;
/// Most points of one trajectory.
inline constexpr std::size_t kMaxPoints = kMaxSteps + 1;
/// Most end-time samples.
inline constexpr std::size_t kMaxTimeSamples = RTPLAN_MAX_TIME_SAMPLES;
/// Most lateral-offset samples.
inline constexpr std::size_t kMaxLateralSamples = RTPLAN_MAX_LATERAL_SAMPLES;
/// Most end-velocity samples.
inline constexpr std::size_t kMaxVelocitySamples = RTPLAN_MAX_VELOCITY_SAMPLES;
/// Most longitudinal 1-D profiles (time samples x velocity samples).
inline constexpr std::size_t kMaxLonProfiles = RTPLAN_MAX_LON_PROFILES;
/// Longitudinal profiles a LongitudinalTarget adds (arrival at the window's first, middle
/// and last step); they share the capacity above.
inline constexpr std::size_t kMaxTargetProfiles = 3;
/// Most lateral 1-D profiles (time samples x lateral samples).
inline constexpr std::size_t kMaxLatProfiles = RTPLAN_MAX_LAT_PROFILES;
/// Most candidate trajectories per cycle.
inline constexpr std::size_t kMaxCandidates = RTPLAN_MAX_CANDIDATES;
/// Cells of the reference path's lookup grid (projection without a full scan).
inline constexpr std::size_t kMaxGridCells = RTPLAN_MAX_GRID_CELLS;
/// Most obstacles per cycle.
inline constexpr std::size_t kMaxObstacles = RTPLAN_MAX_OBSTACLES;
/// Most slices of a goal region along the reference path (GoalRegion::slices).
inline constexpr std::size_t kMaxGoalSlices = RTPLAN_MAX_GOAL_SLICES;
/// Most speed limits along the reference path in one cycle (TrafficRules::speed_limits).
inline constexpr std::size_t kMaxSpeedLimits = RTPLAN_MAX_SPEED_LIMITS;
/// Most stop lines (each with one closed window) in one cycle (TrafficRules::stop_lines).
inline constexpr std::size_t kMaxStopLines = RTPLAN_MAX_STOP_LINES;
/// Most points of a primary planner's trajectory a supervisor takes (Autoware sends 100 to
/// 200 at varying spacing); the core resamples any length onto its check grid, this bounds
/// the buffers a host decodes into.
inline constexpr std::size_t kMaxPrimaryPoints = RTPLAN_MAX_PRIMARY_POINTS;
/// Most vertices of a convex obstacle polygon.
inline constexpr std::size_t kMaxPolygonVertices = RTPLAN_MAX_POLYGON_VERTICES;

static_assert(kMaxSteps >= 1 && kMaxSteps <= 255, "a step index must fit in uint8_t");
static_assert(kMaxCandidates <= 65535, "a candidate index must fit in uint16_t");
static_assert(2 * kMaxPolygonVertices <= 16, "a swept polygon must fit kMaxConvexVertices");

}  // namespace rtplan
