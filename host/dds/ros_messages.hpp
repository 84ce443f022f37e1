#pragma once
/// The ROS 2 message types of rtplan's topics, as Cyclone's idlc generates them from
/// idl/*.idl (C structs named <pkg>_msg_dds__<Type>_), and the topic names.
#include <cstddef>
#include <cstdint>

#include "autoware_perception_msgs.h"
#include "autoware_planning_msgs.h"
#include "diagnostic_msgs.h"
#include "nav_msgs.h"
#include "rtplan_msgs.h"

namespace rtplan::dds {

using TimeMsg = builtin_interfaces_msg_dds__Time_;
using DurationMsg = builtin_interfaces_msg_dds__Duration_;
using PointMsg = geometry_msgs_msg_dds__Point_;
using Point32Msg = geometry_msgs_msg_dds__Point32_;
using QuaternionMsg = geometry_msgs_msg_dds__Quaternion_;
using PoseMsg = geometry_msgs_msg_dds__Pose_;
using OdometryMsg = nav_msgs_msg_dds__Odometry_;
using AccelMsg = geometry_msgs_msg_dds__AccelWithCovarianceStamped_;
using TrajectoryMsg = autoware_planning_msgs_msg_dds__Trajectory_;
using TrajectoryPointMsg = autoware_planning_msgs_msg_dds__TrajectoryPoint_;
using PathMsg = autoware_planning_msgs_msg_dds__Path_;
using PathPointMsg = autoware_planning_msgs_msg_dds__PathPoint_;
using ObjectsMsg = autoware_perception_msgs_msg_dds__PredictedObjects_;
using ObjectMsg = autoware_perception_msgs_msg_dds__PredictedObject_;
using PredictedPathMsg = autoware_perception_msgs_msg_dds__PredictedPath_;
using ClassificationMsg = autoware_perception_msgs_msg_dds__ObjectClassification_;
using ReferencePathMsg = rtplan_msgs_msg_dds__ReferencePath_;
using GoalMsg = rtplan_msgs_msg_dds__Goal_;
using GoalSliceMsg = rtplan_msgs_msg_dds__GoalSlice_;
using SpeedLimitMsg = rtplan_msgs_msg_dds__SpeedLimit_;
using StopLineMsg = rtplan_msgs_msg_dds__StopLine_;
using DiagnosticsMsg = rtplan_msgs_msg_dds__Diagnostics_;
using SupervisorStatusMsg = rtplan_msgs_msg_dds__SupervisorStatus_;
using DiagnosticArrayMsg = diagnostic_msgs_msg_dds__DiagnosticArray_;
using DiagnosticStatusMsg = diagnostic_msgs_msg_dds__DiagnosticStatus_;
using KeyValueMsg = diagnostic_msgs_msg_dds__KeyValue_;

/// Shape.type values of autoware_perception_msgs/msg/Shape.
enum ShapeKind : std::uint8_t { kBoundingBox = 0, kCylinder = 1, kPolygon = 2 };

/// The ROS topic names (DDS topic = "rt" + name) a node uses; each is configurable.
struct TopicNames {
  const char* state = "/localization/kinematic_state";         ///< nav_msgs/msg/Odometry
  const char* acceleration = "/localization/acceleration";      ///< geometry_msgs/msg/AccelWithCovarianceStamped
  const char* objects = "/perception/object_recognition/objects";  ///< autoware_perception_msgs/msg/PredictedObjects
  const char* reference = "/planning/rtplan/reference_path";    ///< rtplan_msgs/msg/ReferencePath
  /// autoware_planning_msgs/msg/Path, the reference Autoware's motion planners take
  const char* path = "/planning/scenario_planning/lane_driving/behavior_planning/path";
  const char* goal = "/planning/rtplan/goal";                   ///< rtplan_msgs/msg/Goal
  const char* trajectory = "/planning/trajectory";              ///< autoware_planning_msgs/msg/Trajectory
  const char* diagnostics = "/planning/rtplan/diagnostics";     ///< rtplan_msgs/msg/Diagnostics
  const char* primary = "/planning/primary/trajectory";         ///< the supervised planner's Trajectory
  const char* control = "/control/trajectory";                  ///< the supervisor's active Trajectory
  const char* supervisor = "/supervisor/status";                ///< rtplan_msgs/msg/SupervisorStatus
  const char* ros_diagnostics = "/diagnostics";                 ///< diagnostic_msgs/msg/DiagnosticArray
};

/// Binds a generated sequence to caller-owned storage (no allocation; DDS will not free it).
template <class Seq, class T>
void bind_sequence(Seq& seq, T* data, std::size_t length, std::size_t capacity) {
  seq._buffer = data;
  seq._length = static_cast<std::uint32_t>(length);
  seq._maximum = static_cast<std::uint32_t>(capacity);
  seq._release = false;
}

}  // namespace rtplan::dds
