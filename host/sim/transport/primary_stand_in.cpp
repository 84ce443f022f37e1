#include "sim/transport/primary_stand_in.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "rtplan/default_scene.hpp"

namespace rtplan::dds {

PrimaryStandIn::PrimaryStandIn(const std::string& mode, double fault_time, const PlannerConfig& node_config, std::size_t points)
    : mode_(mode), fault_time_(fault_time), node_(std::make_unique<NodeCore>(node_config)), points_(kMaxPoints),
      dense_count_(points), grid_(kMaxPoints), dense_points_(points), dense_(points) {
  if (points == 1 || points > kMaxPrimaryPoints)
    throw std::invalid_argument("--primary-points " + std::to_string(points) + ": 0 (the plan's own) or 2 to " +
                                std::to_string(kMaxPrimaryPoints));
  static const char* modes[] = {"ok", "stale", "infeasible", "collide", "garbage", "alternate"};
  bool known = false;
  for (const char* m : modes) known = known || mode == m;
  if (!known) throw std::invalid_argument("unknown --primary mode '" + mode + "' (ok, stale, infeasible, collide, garbage, alternate)");
}

const TrajectoryMsg* PrimaryStandIn::make(const InputMessages& in, double t) {
  if (!node_->cycle({&in.odometry, &in.acceleration, &in.objects.msg(), &in.goal})) return nullptr;
  const TrajectoryMsg& plan = node_->trajectory();
  msg_ = plan;
  std::copy(plan.points._buffer, plan.points._buffer + plan.points._length, points_.begin());
  bind_sequence(msg_.points, points_.data(), plan.points._length, points_.size());
  if (mode_ == "ok" || t < fault_time_) {
    densify();
    return &msg_;
  }
  const int k = faults_++;
  faulty_ = faulty_ || mode_ != "alternate" || k % 2 == 1;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (mode_ == "stale") return nullptr;
  if (mode_ == "infeasible") {
    const float a = static_cast<float>(2.0 * node_->planner().config().vehicle.a_max);
    for (std::uint32_t i = 1; i < msg_.points._length; ++i) points_[i].acceleration_mps2 = a;
  } else if (mode_ == "collide") {
    collide(in);
  } else if (mode_ == "garbage") {
    if (k % 2 == 0) points_[3].pose.position.x = nan;
    else msg_.points._length = 0;
  } else if (mode_ == "alternate" && k % 2 == 1) {
    points_[3].pose.position.x = nan;
  }
  densify();
  return &msg_;
}

void PrimaryStandIn::densify() {
  const std::uint32_t n = msg_.points._length;
  if (dense_count_ == 0 || n < 2) return;
  const double wheelbase = node_->planner().config().vehicle.wheelbase;
  convert_trajectory_points(msg_, wheelbase, grid_);
  spread_like_a_primary({grid_.data(), n}, dense_points_);
  for (std::size_t j = 0; j < dense_count_; ++j) encode_trajectory_point(dense_points_[j], wheelbase, dense_[j]);
  bind_sequence(msg_.points, dense_.data(), static_cast<std::uint32_t>(dense_count_), static_cast<std::uint32_t>(dense_count_));
}

/// Bends the plan into an obstacle where the two come closest: with obstacle k nearest to
/// point i of the plan (at the same step), point j <= i moves by (j / i) (o_k,i - p_i) and
/// later points ride on the obstacle's path. Speeds and headings are kept, so that the
/// collision check is what must see it.
void PrimaryStandIn::collide(const InputMessages& in) {
  const ObjectsMsg& objs = in.objects.msg();
  const std::uint32_t n = msg_.points._length;
  auto obstacle_at = [&](std::uint32_t k, std::uint32_t i) {
    const auto& paths = objs.objects._buffer[k].kinematics.predicted_paths;
    if (paths._length == 0 || paths._buffer[0].path._length == 0)
      return objs.objects._buffer[k].kinematics.initial_pose_with_covariance.pose.position;
    const auto& path = paths._buffer[0].path;
    return path._buffer[std::min<std::uint32_t>(i, path._length - 1)].position;
  };
  double best = std::numeric_limits<double>::infinity();
  std::uint32_t best_k = 0, best_i = 0;
  for (std::uint32_t k = 0; k < objs.objects._length; ++k)
    for (std::uint32_t i = 1; i < n; ++i) {
      const PointMsg o = obstacle_at(k, i);
      const double d = std::hypot(o.x - points_[i].pose.position.x, o.y - points_[i].pose.position.y);
      if (d < best) best = d, best_k = k, best_i = i;
    }
  if (best_i == 0) return;  // no obstacle: nothing to run into
  const PointMsg o = obstacle_at(best_k, best_i);
  const double ox = o.x - points_[best_i].pose.position.x, oy = o.y - points_[best_i].pose.position.y;
  for (std::uint32_t j = 1; j < n; ++j) {
    if (j <= best_i) {
      const double f = static_cast<double>(j) / static_cast<double>(best_i);
      points_[j].pose.position.x += f * ox;
      points_[j].pose.position.y += f * oy;
    } else {
      points_[j].pose.position = obstacle_at(best_k, j);
    }
  }
}
}  // namespace rtplan::dds
