#include "dds/message_buffers.hpp"

#include <algorithm>
#include <cmath>

namespace rtplan::dds {
namespace {

std::vector<PointMsg> points_of(std::span<const Point2> pts) {
  std::vector<PointMsg> out;
  for (const Point2& p : pts) out.push_back({p.x, p.y, 0.0});
  return out;
}

PoseMsg pose_msg(const Pose& p) {
  PoseMsg m{};
  m.position = {p.x, p.y, 0.0};
  m.orientation = yaw_to_quaternion(p.theta);
  return m;
}

void encode_shape(const ObstacleShape& s, autoware_perception_msgs_msg_dds__Shape_& m, std::vector<Point32Msg>& footprint) {
  m = {};
  if (s.type == ShapeType::Rectangle) {
    m.type = kBoundingBox;
    m.dimensions = {s.length, s.width, 1.5};
  } else if (s.type == ShapeType::Circle) {
    m.type = kCylinder;
    m.dimensions = {2.0 * s.radius, 2.0 * s.radius, 1.5};
  } else {
    m.type = kPolygon;
    for (const Point2& v : s.vertices) footprint.push_back({static_cast<float>(v.x), static_cast<float>(v.y), 0.0F});
  }
}

}  // namespace

void ObjectsBuffer::fill(std::span<const Obstacle> obstacles, double dt, const TimeMsg& stamp) {
  const std::size_t n = obstacles.size();
  objects_.assign(n, ObjectMsg{});
  paths_.assign(n, PredictedPathMsg{});
  poses_.assign(n, {});
  footprints_.assign(n, {});
  for (std::size_t k = 0; k < n; ++k) {
    const Obstacle& o = obstacles[k];
    ObjectMsg& m = objects_[k];
    for (int b = 0; b < 4; ++b) m.object_id.uuid[b] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(o.id) >> (8 * b));
    m.existence_probability = 1.0F;
    m.kinematics.initial_pose_with_covariance.pose = pose_msg(o.current);
    m.kinematics.initial_twist_with_covariance.twist.linear = {o.speed, 0.0, 0.0};
    encode_shape(o.shape, m.shape, footprints_[k]);
    bind_sequence(m.shape.footprint.points, footprints_[k].data(), footprints_[k].size(), footprints_[k].size());
    for (std::size_t i = 0; i < o.prediction.size(); ++i) poses_[k].push_back(pose_msg(o.prediction[i]));
    if (!poses_[k].empty()) {
      paths_[k].time_step = to_duration(dt);
      paths_[k].confidence = 1.0F;
      bind_sequence(paths_[k].path, poses_[k].data(), poses_[k].size(), poses_[k].size());
      bind_sequence(m.kinematics.predicted_paths, &paths_[k], 1, 1);
    }
  }
  msg_.header.stamp = stamp;
  msg_.header.frame_id = const_cast<char*>("map");
  bind_sequence(msg_.objects, objects_.data(), n, n);
}

void ReferenceBuffer::fill(std::span<const Point2> centre, std::span<const Point2> left, std::span<const Point2> right,
                           const PlannerConfig& config, const TimeMsg& stamp) {
  centre_ = points_of(centre);
  left_ = points_of(left);
  right_ = points_of(right);
  msg_ = {};
  msg_.header.stamp = stamp;
  msg_.header.frame_id = const_cast<char*>("map");
  bind_sequence(msg_.centre_line, centre_.data(), centre_.size(), centre_.size());
  bind_sequence(msg_.left_bound, left_.data(), left_.size(), left_.size());
  bind_sequence(msg_.right_bound, right_.data(), right_.size(), right_.size());
  msg_.time_step_s = config.horizon.dt;
  msg_.sampling_v_max_mps = config.sampling.v_max;
  msg_.resample_step_m = config.reference.ds;
  msg_.smoothing_length_m = config.reference.smoothing_length;
  msg_.projection_width_m = config.reference.projection_width;
  msg_.kappa_max_rpm = config.reference.kappa_max;
  msg_.keep_curves = config.reference.keep_curves ? 1 : 0;
}

void PathBuffer::fill(std::span<const Point2> centre, std::span<const Point2> left, std::span<const Point2> right,
                      double speed, const TimeMsg& stamp) {
  points_.assign(centre.size(), PathPointMsg{});
  for (std::size_t i = 0; i < centre.size(); ++i) {
    const std::size_t a = i + 1 < centre.size() ? i : i - 1;  // the last point keeps the last segment's heading
    const double heading = centre.size() > 1 ? std::atan2(centre[a + 1].y - centre[a].y, centre[a + 1].x - centre[a].x) : 0.0;
    points_[i].pose = pose_msg({centre[i].x, centre[i].y, heading});
    points_[i].longitudinal_velocity_mps = static_cast<float>(speed);
    points_[i].is_final = i + 1 == centre.size();
  }
  left_ = points_of(left);
  right_ = points_of(right);
  msg_ = {};
  msg_.header.stamp = stamp;
  msg_.header.frame_id = const_cast<char*>("map");
  bind_sequence(msg_.points, points_.data(), points_.size(), points_.size());
  bind_sequence(msg_.left_bound, left_.data(), left_.size(), left_.size());
  bind_sequence(msg_.right_bound, right_.data(), right_.size(), right_.size());
}

TrajectoryBuffer::TrajectoryBuffer() : points(kMaxPoints) {
  bind_sequence(msg.points, points.data(), 0, points.size());
}

}  // namespace rtplan::dds
