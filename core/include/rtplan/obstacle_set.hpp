#pragma once
/// The obstacles of one cycle, prepared once per cycle for every candidate: per step i
/// the bounding circle of the shape swept over [t_{i-1}, t_i] for the broad phase and the
/// centre in the Frenet frame for the proximity cost. The swept shape itself (the oriented
/// box enclosing both poses' footprints, inflated by the bulge of a rotation between them;
/// a capsule for circles) is built on first use by the narrow phase and kept for the cycle.
/// Between two predicted poses an obstacle is assumed to move straight.
#include <cstddef>
#include <cstdint>
#include <span>

#include "rtplan/capacity.hpp"
#include "rtplan/oriented_box.hpp"
#include "rtplan/obstacle.hpp"
#include "rtplan/plan_status.hpp"
#include "rtplan/reference_path.hpp"

namespace rtplan {

/// A swept obstacle shape over one step: a box, or a capsule from (cx, cy) to (ux, uy)
/// with radius half_width.
struct SweptShape {
  OrientedBox box{};      ///< box, or capsule encoded as described above
  bool capsule = false;   ///< true for a capsule
};

/// Steps per chunk of the broad phase's first stage: a candidate's chunk of swept
/// footprints is tested against each obstacle's chunk circle, and only the obstacles it
/// meets are tested step by step.
inline constexpr std::size_t kBroadChunk = 8;
/// Chunks of a horizon.
inline constexpr std::size_t kMaxChunks = (kMaxPoints + kBroadChunk - 1) / kBroadChunk;

/// Frenet position used by the proximity cost when the obstacle is outside the frame.
inline constexpr double kFarAway = 1e9;

/// Obstacles of one cycle in the form the checks use.
struct ObstacleSet {
  std::size_t count = 0;   ///< obstacles
  std::size_t points = 0;  ///< steps + 1
  SweptShape swept[kMaxObstacles][kMaxPoints];  ///< [k][i]: over [t_{i-1}, t_i]; i = 0 static
  bool swept_ready[kMaxObstacles][kMaxPoints];  ///< swept[k][i] is built
  /// [k][i]: a circle holding swept[k][i] (the broad phase's step circle), structure of
  /// arrays so that a chunk of steps is tested at once [m]; r < 0: absent at step i.
  double step_x[kMaxObstacles][kMaxPoints];
  double step_y[kMaxObstacles][kMaxPoints];  ///< see step_x [m]
  double step_r[kMaxObstacles][kMaxPoints];  ///< see step_x [m]
  double cx[kMaxObstacles][kMaxPoints];         ///< centre x at step i [m]
  double cy[kMaxObstacles][kMaxPoints];         ///< centre y at step i [m]
  double s[kMaxObstacles][kMaxPoints];          ///< centre arc length [m] (kFarAway: outside)
  double d[kMaxObstacles][kMaxPoints];          ///< centre lateral offset [m]
  double radius[kMaxObstacles];                 ///< bounding radius of the shape [m]
  double half_length[kMaxObstacles];            ///< half extent along its heading (J_prox) [m]
  double half_width[kMaxObstacles];             ///< half extent across it [m]
  double s_lo[kMaxObstacles];                   ///< smallest s over the horizon [m]
  double s_hi[kMaxObstacles];                   ///< largest s over the horizon [m]
  /// [c][j]: a circle around the step circles of chunk c of the relevant obstacle
  /// relevant_index[j] [m]; r < 0: absent throughout the chunk. Chunk-major and over the
  /// relevant obstacles only: a chunk's test reads contiguous memory, vectorises, and skips
  /// the obstacles out of reach.
  double chunk_x[kMaxChunks][kMaxObstacles];
  double chunk_y[kMaxChunks][kMaxObstacles];  ///< see chunk_x [m]
  double chunk_r[kMaxChunks][kMaxObstacles];  ///< see chunk_x [m]
  /// [k][c]: the range of the centre's s and d over chunk c's steps inside the frame, for
  /// the proximity cost [m]; lo > hi: none inside the frame.
  double chunk_s_lo[kMaxObstacles][kMaxChunks];
  double chunk_s_hi[kMaxObstacles][kMaxChunks];  ///< see chunk_s_lo [m]
  double chunk_d_lo[kMaxObstacles][kMaxChunks];  ///< see chunk_s_lo [m]
  double chunk_d_hi[kMaxObstacles][kMaxChunks];  ///< see chunk_s_lo [m]
  bool relevant[kMaxObstacles];                 ///< false: out of every candidate's reach, skipped
  std::size_t relevant_count = 0;               ///< obstacles prepared
  std::uint16_t relevant_index[kMaxObstacles];  ///< [j]: the j-th relevant obstacle, ascending

  /// Validates `obstacles` (InvalidInput or Capacity with `detail` naming the index).
  PlanStatus validate(std::span<const Obstacle> obstacles, ErrorDetail& detail) const;
  /// Prepares the validated `obstacles` for `points` steps of dt. An obstacle that stays
  /// farther than `reach` [m] (plus its radius) from `ego` at every step cannot meet any
  /// candidate nor add proximity cost, and is skipped.
  void prepare(std::span<const Obstacle> obstacles, std::size_t points, double dt, const ReferencePath& path,
               Point2 ego, double reach);
  /// The swept shape of obstacle k over step i, built on first use (valid while the
  /// obstacles given to `prepare` are).
  const SweptShape& swept_shape(std::size_t k, std::size_t i);
  /// The shape obstacle k sweeps over step i relative to an ego that moves by (dx, dy) [m]
  /// in that step: from its pose at t_{i-1} shifted by the ego's motion to its pose at t_i.
  /// Both move during the same step: two cars a metre apart at 30 m/s, one behind the
  /// other, never meet, though each one's own swept shape reaches over the other's. Built
  /// per call (it depends on the candidate); swept_shape(k, i) when the obstacle does not
  /// exist at t_{i-1}.
  [[nodiscard]] SweptShape relative_swept_shape(std::size_t k, std::size_t i, double dx, double dy) const;
  /// The footprint of obstacle k at step i when it is a rectangle whose swept shape over
  /// step i is built (its axis is the heading at t_i); false otherwise.
  [[nodiscard]] bool rectangle_at(std::size_t k, std::size_t i, OrientedBox& out) const;
  /// The first step at which obstacle k exists [-].
  [[nodiscard]] std::size_t input_first_step(std::size_t k) const { return input_[k].first_step; }

private:
  /// The chunk circles of obstacle k, the j-th relevant one, from its step circles.
  void prepare_chunks(std::size_t k, std::size_t j);
  /// The radius about the midpoint of its centres at steps j and i (j = i - 1, or i where
  /// it starts) of a circle holding obstacle k's swept shape over that step [m];
  /// `half_move` is half the distance between the centres [m].
  [[nodiscard]] double step_circle_radius(const Obstacle& o, std::size_t k, std::size_t i, std::size_t j,
                                          double half_move) const;

  std::span<const Obstacle> input_{};
  double dt_ = 0.1;
  /// The current heading of obstacle k as a unit vector, for a constant-velocity prediction
  /// (set where there is no predicted path) [-].
  double heading_cos_[kMaxObstacles] = {};
  double heading_sin_[kMaxObstacles] = {};
};

}  // namespace rtplan
