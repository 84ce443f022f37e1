#pragma once
/// An obstacle of the planner's input: a shape in its own frame and a prediction on the
/// planner's time grid, or only a current state (constant-velocity prediction). Beyond its
/// prediction an obstacle keeps its last pose. A static obstacle is one that does not move.
#include <cstdint>

#include "rtplan/capacity.hpp"
#include "rtplan/fixed_vector.hpp"
#include "rtplan/reference_path.hpp"

namespace rtplan {

/// A planar pose.
struct Pose {
  double x = 0.0;      ///< [m]
  double y = 0.0;      ///< [m]
  double theta = 0.0;  ///< [rad]
};

/// Kind of obstacle shape.
enum class ShapeType : std::uint8_t {
  Rectangle,  ///< length x width, centred on the pose
  Circle,     ///< radius, centred on the pose
  Polygon,    ///< convex polygon in the obstacle frame
};

/// Obstacle shape in the obstacle's own frame (x forward).
struct ObstacleShape {
  ShapeType type = ShapeType::Rectangle;
  double length = 4.5;  ///< rectangle length [m]
  double width = 1.8;   ///< rectangle width [m]
  double radius = 0.5;  ///< circle radius [m]
  FixedVector<Point2, kMaxPolygonVertices> vertices{};  ///< convex polygon [m]
};

/// One obstacle of a cycle.
struct Obstacle {
  std::int32_t id = 0;       ///< caller's identifier (reported in diagnostics)
  ObstacleShape shape{};
  /// Predicted poses at t_i = i dt, i = 0, 1, ...; empty: constant velocity from `current`.
  FixedVector<Pose, kMaxPoints> prediction{};
  Pose current{};            ///< pose now (used when there is no prediction)
  double speed = 0.0;        ///< speed along `current.theta` [m/s] (constant-velocity prediction)
  /// The obstacle exists only at steps first_step..last_step of the horizon (for example one
  /// entry of a set-based prediction); outside them it is not checked and adds no cost.
  std::uint8_t first_step = 0;
  std::uint8_t last_step = 255;  ///< see first_step
};

}  // namespace rtplan
