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

PlannerInput to_input(const RecordedCycle& c, Obstacle* storage) {
  PlannerInput in;
  in.ego = {c.ego[0], c.ego[1], c.ego[2], c.ego[3], c.ego[4], c.ego[5]};
  if (c.has_desired_speed) in.desired_speed = c.desired_speed;
  in.lateral_target = c.lateral_target;
  if (c.has_target) in.target = LongitudinalTarget{c.target[0], c.target[1], c.target[2], c.target[3]};
  const std::size_t n = c.obstacle_count < kMaxObstacles ? c.obstacle_count : kMaxObstacles;
  for (std::size_t i = 0; i < n; ++i) to_obstacle(c.obstacles[i], storage[i]);
  in.obstacles = {storage, n};
  return in;
}

}  // namespace rtplan::embedded

#include "data/tjunction_cycles.inc"
