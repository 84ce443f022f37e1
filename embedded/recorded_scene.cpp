#include "recorded_scene.hpp"

namespace rtplan::embedded {

void to_obstacle(const RecordedObstacle& r, Obstacle& o) {
  o = Obstacle{};
  o.id = r.id;
  o.shape.type = static_cast<ShapeType>(r.shape);
  o.shape.length = r.length;
  o.shape.width = r.width;
  o.shape.radius = r.radius;
  for (std::size_t i = 0; i < r.vertex_count && i < kMaxPolygonVertices; ++i)
    o.shape.vertices.push_back({r.vertices[2 * i], r.vertices[2 * i + 1]});
  for (std::size_t i = 0; i < r.prediction_count && i < kMaxPoints; ++i)
    o.prediction.push_back({r.prediction[3 * i], r.prediction[3 * i + 1], r.prediction[3 * i + 2]});
  o.current = {r.current[0], r.current[1], r.current[2]};
  o.speed = r.speed;
  o.first_step = r.first_step;
  o.last_step = r.last_step;
}

PlannerInput to_input(const RecordedCycle& c, CycleStorage& storage) {
  PlannerInput in;
  in.ego = {c.ego[0], c.ego[1], c.ego[2], c.ego[3], c.ego[4], c.ego[5]};
  if (c.has_desired_speed) in.desired_speed = c.desired_speed;
  in.lateral_target = c.lateral_target;
  if (c.has_target) in.target = LongitudinalTarget{c.target[0], c.target[1], c.target[2], c.target[3]};
  const std::size_t n = c.obstacle_count < kMaxObstacles ? c.obstacle_count : kMaxObstacles;
  for (std::size_t i = 0; i < n; ++i) to_obstacle(c.obstacles[i], storage.obstacles[i]);
  in.obstacles = {storage.obstacles, n};
  const std::size_t nl = c.limit_count < kMaxSpeedLimits ? c.limit_count : kMaxSpeedLimits;
  for (std::size_t i = 0; i < nl; ++i) {
    const double* l = c.limits + kLimitWords * i;
    storage.limits[i] = {l[0], l[1], l[2], l[3], l[4]};
  }
  const std::size_t ns = c.line_count < kMaxStopLines ? c.line_count : kMaxStopLines;
  for (std::size_t i = 0; i < ns; ++i) storage.lines[i] = {c.lines[3 * i], c.lines[3 * i + 1], c.lines[3 * i + 2]};
  in.rules = {{storage.limits, nl}, {storage.lines, ns}};
  if (c.has_goal) {
    const std::size_t ng = c.goal_slice_count < kMaxGoalSlices ? c.goal_slice_count : kMaxGoalSlices;
    for (std::size_t i = 0; i < ng; ++i) storage.goal_slices[i] = {c.goal_slices[2 * i], c.goal_slices[2 * i + 1]};
    GoalRegion& g = in.goal;
    g.slices = {storage.goal_slices, ng};
    g.s0 = c.goal[0], g.ds = c.goal[1], g.has_time = c.goal[2] != 0.0, g.t_lo = c.goal[3], g.t_hi = c.goal[4];
    g.v_lo = c.goal[5], g.v_hi = c.goal[6], g.has_heading = c.goal[7] != 0.0, g.heading = {c.goal[8], c.goal[9]};
  }
  return in;
}

}  // namespace rtplan::embedded
