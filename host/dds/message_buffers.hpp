#pragma once
/// Owning messages for the sending side of the simulation (allocates; not for the node).
#include <span>
#include <vector>

#include "dds/message_codec.hpp"

namespace rtplan::dds {

/// PredictedObjects for a list of obstacles: one object per obstacle, its prediction as one
/// path with the horizon step (the decoder holds the last pose beyond its end). Existence windows (first_step/last_step) have no field in the message and are
/// not sent: such an obstacle is present over the whole horizon at the receiver.
class ObjectsBuffer {
public:
  void fill(std::span<const Obstacle> obstacles, double dt, const TimeMsg& stamp);
  [[nodiscard]] const ObjectsMsg& msg() const { return msg_; }

private:
  ObjectsMsg msg_{};
  std::vector<ObjectMsg> objects_;
  std::vector<PredictedPathMsg> paths_;
  std::vector<std::vector<PoseMsg>> poses_;
  std::vector<std::vector<Point32Msg>> footprints_;
};

/// rtplan_msgs/ReferencePath with the settings of `config` that the simulation chose.
class ReferenceBuffer {
public:
  void fill(std::span<const Point2> centre, std::span<const Point2> left, std::span<const Point2> right,
            const PlannerConfig& config, const TimeMsg& stamp);
  [[nodiscard]] const ReferencePathMsg& msg() const { return msg_; }

private:
  ReferencePathMsg msg_{};
  std::vector<PointMsg> centre_, left_, right_;
};

/// autoware_planning_msgs/Path along `centre` (headings along its segments), every point at
/// `speed` [m/s], with the road's bounds: the reference as Autoware's behaviour planner sends it.
class PathBuffer {
public:
  void fill(std::span<const Point2> centre, std::span<const Point2> left, std::span<const Point2> right, double speed,
            const TimeMsg& stamp);
  [[nodiscard]] const PathMsg& msg() const { return msg_; }

private:
  PathMsg msg_{};
  std::vector<PathPointMsg> points_;
  std::vector<PointMsg> left_, right_;
};

/// A Trajectory message with its own storage for kMaxPoints points.
struct TrajectoryBuffer {
  TrajectoryBuffer();
  TrajectoryBuffer(const TrajectoryBuffer&) = delete;
  TrajectoryBuffer& operator=(const TrajectoryBuffer&) = delete;
  std::vector<TrajectoryPointMsg> points;
  TrajectoryMsg msg{};
};

}  // namespace rtplan::dds
