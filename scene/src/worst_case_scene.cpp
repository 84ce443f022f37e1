#include "rtplan/worst_case_scene.hpp"

#include <array>
#include <cmath>

namespace rtplan {
namespace {

// Static storage: the scene is a view of these (freestanding, no heap).
std::array<Point2, kMaxPathPoints> g_path{}, g_left{}, g_right{};
std::array<Obstacle, kMaxObstacles> g_obstacles{};
std::array<GoalSlice, kMaxGoalSlices> g_slices{};
std::array<SpeedLimit, 1> g_limits{};
std::array<StopLine, kMaxStopLines> g_lines{};

constexpr double kEgoS = 30.0;          ///< where the ego starts along the path [m]
constexpr double kRoadMargin = 0.7;     ///< road beyond the widest candidate's footprint [m]
constexpr double kSideGap = 0.05;       ///< the side obstacles' gap to the road edge [m]
constexpr double kSideWidth = 1.0;      ///< the side obstacles' width [m]
constexpr double kParkedOffset = 40.0;  ///< the covering obstacle's lateral offset before its last step [m]
/// The ego's speed as a share of the sampled top speed: at the default configuration the
/// one that leaves the most candidates drivable, hence checked (a sweep over 0 to 20 m/s in
/// steps of 1: 1,124 checks at 13 m/s, 1,100 at 10, 438 standing, 382 at 20).
constexpr double kEgoSpeedShare = 0.65;
/// The ego's offset beyond the widest lateral sample: its footprints reach out of the band
/// in which the road's quick check settles them whole, so they are tested corner by corner
/// (PlannerOutput::road_projections). Swept at 13 m/s: offsets 0, 1.5, 2.5, 2.9, 3.2, 3.6 m
/// give 1,514, 1,605, 4,279, 17,376, 20,016, 20,725 such footprints and 2.16 M down to 1.76 M
/// narrow tests; 3.2 m (0.2 beyond 3) costs the most.
constexpr double kEgoBeyondSamples = 0.2;

/// An obstacle standing at (x, y) along the path (the x axis) for every point of the horizon.
Obstacle standing(std::int32_t id, double x, double y, double length, double width, std::size_t points) {
  Obstacle o;
  o.id = id;
  o.shape.length = length;
  o.shape.width = width;
  for (std::size_t i = 0; i < points; ++i) o.prediction.push_back({x, y, 0.0});
  o.current = o.prediction[0];
  return o;
}

}  // namespace

WorstCaseScene worst_case_scene(const PlannerConfig& config) {
  const SamplingConfig& s = config.sampling;
  const std::size_t points = config.horizon.steps + 1 < kMaxPoints ? config.horizon.steps + 1 : kMaxPoints;
  const double horizon = config.horizon.dt * static_cast<double>(config.horizon.steps);
  // 1. The longest path the capacities hold: straight along x, kMaxPathPoints points.
  const double length = 0.9 * static_cast<double>(kMaxReferenceSamples - 1) * config.reference.ds;
  const double half_width = std::fmax(std::fabs(s.d_min), std::fabs(s.d_max)) + 0.5 * config.vehicle.width + kRoadMargin;
  for (std::size_t i = 0; i < kMaxPathPoints; ++i) {
    const double x = length * static_cast<double>(i) / static_cast<double>(kMaxPathPoints - 1);
    g_path[i] = {x, 0.0};
    g_left[i] = {x, half_width};
    g_right[i] = {x, -half_width};
  }
  WorstCaseScene scene{g_path, g_left, g_right, {}};
  // 2. The ego beside the path, asked for the top speed.
  PlannerInput& in = scene.input;
  in.ego = {kEgoS, s.d_max + kEgoBeyondSamples, 0.0, kEgoSpeedShare * s.v_max, 0.0, 0.0};
  in.desired_speed = s.v_max;
  const double reach = s.v_max * horizon;  // the fastest candidate's travel
  in.target = LongitudinalTarget{kEgoS + 0.5 * reach, 0.5 * horizon, horizon, 0.25 * s.v_max};
  // 3. A goal of kMaxGoalSlices slices across the road, within reach, in the horizon.
  for (GoalSlice& g : g_slices) g = {-half_width, half_width};
  in.goal.slices = g_slices;
  in.goal.s0 = kEgoS + 0.25 * reach;
  in.goal.ds = config.reference.ds;
  in.goal.t_lo = 0.0;
  in.goal.t_hi = horizon;
  // 4. Rules: a limit below the top end speed (it rejects the fastest samples, so the
  // pass that may break it runs), and every stop line the capacity holds, beyond reach.
  g_limits[0] = {0.0, length, 0.75 * s.v_max};
  for (std::size_t k = 0; k < kMaxStopLines; ++k) g_lines[k] = {kEgoS + 2.0 * reach + 1.0 + static_cast<double>(k), 0.0, 100.0};
  in.rules = {g_limits, g_lines};
  // 5. The obstacles: 0 covers the road at the last step only (parked far to the side
  // before); the rest stand beside the road, on both sides, along the whole reach.
  const double centre = kEgoS + 0.5 * reach;
  const double cover = 2.0 * reach + 20.0;
  g_obstacles[0] = standing(0, centre, kParkedOffset, cover, 2.0 * half_width + 2.0, points);
  g_obstacles[0].prediction[points - 1] = {centre, 0.0, 0.0};
  const double side = half_width + kSideGap + 0.5 * kSideWidth;
  for (std::size_t k = 1; k < kMaxObstacles; ++k)
    g_obstacles[k] = standing(static_cast<std::int32_t>(k), centre, k % 2 == 0 ? side : -side, cover, kSideWidth, points);
  in.obstacles = g_obstacles;
  return scene;
}

}  // namespace rtplan
