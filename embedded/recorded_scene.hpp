#pragma once
/// A scene recorded by the host (`rtplan sim --record-inputs`): the configuration, reference
/// path and road of a CommonRoad run and the planner inputs of its first cycles, compiled in
/// as data so that the target plans exactly what the host planned. Freestanding.
#include <cstddef>
#include <cstdint>
#include <span>

#include "rtplan/planner.hpp"

namespace rtplan::embedded {

/// Words per recorded speed limit: s_lo, s_hi, v, d_lo, d_hi.
inline constexpr std::size_t kLimitWords = 5;

/// One obstacle of a recorded cycle (plain data; to_obstacle builds the planner's type).
struct RecordedObstacle {
  std::int32_t id;
  std::uint8_t shape;            ///< ShapeType
  double length, width, radius;  ///< [m]
  std::uint8_t vertex_count;
  double vertices[2 * kMaxPolygonVertices];  ///< x0, y0, x1, y1, ... [m]
  std::uint16_t prediction_count;
  const double* prediction;  ///< x, y, theta per step [m, m, rad]
  double current[3];         ///< x, y, theta [m, m, rad]
  double speed;              ///< [m/s]
  std::uint8_t first_step, last_step;
};

/// The planner input of one recorded cycle.
struct RecordedCycle {
  double ego[6];           ///< x, y, theta, v, a, kappa
  bool has_desired_speed;  ///< false: the configuration's
  double desired_speed;    ///< [m/s]
  double lateral_target;   ///< [m]
  bool has_target;         ///< false: no arrival target
  double target[4];        ///< LongitudinalTarget s, t_lo, t_hi, v
  std::uint16_t obstacle_count;
  const RecordedObstacle* obstacles;
  std::uint16_t limit_count;  ///< the cycle's traffic rules: speed limits ...
  const double* limits;       ///< s_lo, s_hi, v, d_lo, d_hi per limit [m, m, m/s, m, m]
  std::uint16_t line_count;   ///< ... and stop lines
  const double* lines;        ///< s, t_lo, t_hi per line [m, s, s]
  /// The goal region, where its window meets the horizon (else none, and the cycle carries
  /// what pursuit derived from it: desired speed, lateral target, arrival target).
  bool has_goal;
  /// s0, ds, has_time (0 / 1), t_lo, t_hi, v_lo, v_hi, has_heading (0 / 1), heading lo, hi
  double goal[10];
  std::uint16_t goal_slice_count;
  const double* goal_slices;  ///< d_lo, d_hi per slice [m]
};

/// A recorded scene.
struct RecordedScene {
  const char* name;
  void (*configure)(PlannerConfig& config);  ///< sets every configuration field
  const Point2* path;
  std::size_t path_count;
  const Point2* left;  ///< may hold NaN breaks
  std::size_t left_count;
  const Point2* right;
  std::size_t right_count;
  const RecordedCycle* cycles;
  std::size_t cycle_count;
};

/// The planner's obstacle for a recorded one (predictions beyond kMaxPoints are cut).
void to_obstacle(const RecordedObstacle& r, Obstacle& out);
/// Where to_input writes a cycle's obstacles and rules.
struct CycleStorage {
  Obstacle obstacles[kMaxObstacles];
  SpeedLimit limits[kMaxSpeedLimits];
  StopLine lines[kMaxStopLines];
  GoalSlice goal_slices[kMaxGoalSlices];
};

/// The planner input of cycle c; its obstacles and rules are written to `storage`.
PlannerInput to_input(const RecordedCycle& c, CycleStorage& storage);

/// The left-turn scenario ZAM_Tjunction-1_42_T-1 (embedded/data/tjunction_cycles.inc).
const RecordedScene& tjunction_scene();
/// The hand-made scenario ZAM_RedLight-1_1_T-1, its light's stop line closed ahead
/// (embedded/data/redlight_cycles.inc).
const RecordedScene& redlight_scene();
/// The runs of the ten most expensive cycles `make bench-wcet` recorded, each from its first
/// to its last such cycle (embedded/data/worst_cycles.inc, bench/record_worst.sh).
std::span<const RecordedScene* const> worst_scenes();

}  // namespace rtplan::embedded
