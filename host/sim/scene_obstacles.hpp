#pragma once
/// The scenario's obstacles as the planner sees them (shapes and recorded futures) and as
/// the simulation judges them (footprint distance and collision at one step).
#include <cstddef>
#include <optional>
#include <vector>

#include "commonroad/scenario.hpp"
#include "rtplan/planner_config.hpp"
#include "rtplan/obstacle.hpp"
#include "rtplan/reference_path.hpp"
#include "sim/ego_sample.hpp"
#include "sim/lane_prediction.hpp"

namespace rtplan::sim {

/// How near the obstacles come to the ego footprint at one step.
struct Proximity {
  std::optional<double> distance{};  ///< smallest distance [m]; none without an obstacle at the step
  bool collided = false;             ///< the footprint meets an obstacle
  std::optional<int> collided_with{};   ///< the CommonRoad id of the first obstacle it meets
  std::optional<Point2> other_centre{};  ///< that obstacle's position at the step [m]
};

/// How near the planning problem's initial position a recorded state must lie to be the ego's
/// own [m].
inline constexpr double kSameAsEgo = 0.05;

/// True for a dynamic obstacle that is the ego's own recording (its recorded state at the
/// planning problem's first step is the initial state), which some files contain; it is
/// not an obstacle of the ego.
bool is_ego_recording(const commonroad::Obstacle& o, const commonroad::PlanningProblem& pp);

/// The scenario's obstacles for one planning problem (without the ego's own recording),
/// with what bounds how far each can reach: prepared once per run, so that a scene of
/// 100,000 parked cars far off the road costs per step one distance test each.
class SceneObstacles {
public:
  SceneObstacles(const commonroad::Scenario& sc, const commonroad::PlanningProblem& pp);

  /// The rtplan obstacles of step `step` with `points` predicted poses each, predict_every() apart (the record,
  /// then its last pose), the nearest kMaxObstacles to `ego` when there are more. Left
  /// out: those that cannot come within `reach` [m] of `ego` in the horizon (their
  /// distance less their shape's radius and their top recorded speed times the horizon).
  [[nodiscard]] std::vector<rtplan::Obstacle> at(int step, std::size_t points, Point2 ego, double reach) const;

  /// How near the obstacles come to the ego footprint at `step` (sim/polygon_judge). Exact:
  /// an obstacle whose bounding circle is farther than the nearest so far is skipped.
  [[nodiscard]] Proximity proximity(int step, const EgoSample& e, const PlannerConfig& cfg) const;

  /// Obstacle `id` may move at up to `v` [m/s], whatever its record says (a live vehicle).
  void assume_speed(int id, double v);

  /// The obstacles predicted to hold their position from now on (at() gives them their
  /// current pose at every point and no speed): in a multi-agent step, the vehicles that
  /// yield to this one. Replaces the previous set.
  void hold(std::vector<int> ids) { held_ = std::move(ids); }

  /// The predicted poses at() gives lie `dt` apart [s] (the planner's step where it is not
  /// the scenario's: the record is interpolated between its steps); default: the scenario's step.
  void predict_every(double dt) { predict_dt_ = dt; }

  /// Predict the dynamic obstacles with `p` from their present state instead of handing
  /// the planner their recorded future (not owned; nullptr: the record).
  void predict_with(const LanePredictor* p) { predictor_ = p; }

  /// How many obstacles the scene has for this problem.
  [[nodiscard]] std::size_t size() const { return obstacles_.size(); }

private:
  const commonroad::Scenario& sc_;
  std::vector<const commonroad::Obstacle*> obstacles_;
  std::vector<double> radius_;     ///< of each obstacle's shapes about its position [m]
  std::vector<double> max_speed_;  ///< top speed of its record [m/s]
  std::vector<int> held_;          ///< ids predicted to hold their position (hold())
  const LanePredictor* predictor_ = nullptr;  ///< predict_with()
  std::optional<double> predict_dt_{};        ///< predict_every() [s]
};

}  // namespace rtplan::sim
