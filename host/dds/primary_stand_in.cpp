#include "dds/primary_stand_in.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace rtplan::dds {

PrimaryStandIn::PrimaryStandIn(const std::string& mode, double fault_time, const PlannerConfig& node_config)
    : mode_(mode), fault_time_(fault_time), node_(std::make_unique<NodeCore>(node_config)), points_(kMaxPoints) {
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
  if (mode_ == "ok" || t < fault_time_) return &msg_;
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
  return &msg_;
}

/// Bends points 1..N onto the straight line from point 0 to the nearest obstacle's last
/// predicted position (speeds and headings kept: only the collision check can see it).
void PrimaryStandIn::collide(const InputMessages& in) {
  const ObjectsMsg& objs = in.objects.msg();
  const PointMsg p0 = points_[0].pose.position;
  double best = std::numeric_limits<double>::infinity();
  PointMsg target = p0;
  for (std::uint32_t k = 0; k < objs.objects._length; ++k) {
    const auto& paths = objs.objects._buffer[k].kinematics.predicted_paths;
    const PointMsg end = paths._length > 0 && paths._buffer[0].path._length > 0
                             ? paths._buffer[0].path._buffer[paths._buffer[0].path._length - 1].position
                             : objs.objects._buffer[k].kinematics.initial_pose_with_covariance.pose.position;
    const double d = std::hypot(end.x - p0.x, end.y - p0.y);
    if (d < best) best = d, target = end;
  }
  const std::uint32_t n = msg_.points._length;
  for (std::uint32_t i = 1; i < n; ++i) {
    const double f = static_cast<double>(i) / static_cast<double>(n - 1);
    points_[i].pose.position.x = p0.x + f * (target.x - p0.x);
    points_[i].pose.position.y = p0.y + f * (target.y - p0.y);
  }
}

}  // namespace rtplan::dds
