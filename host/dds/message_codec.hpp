#pragma once
/// Conversions between rtplan's types and the ROS 2 messages of its topics. Decoders check
/// every field they use (finite, within capacity) and say what and where on failure; the
/// node-side ones (decode_state, decode_objects, decode_goal, decode_reference and
/// encode_trajectory) neither allocate nor throw.
#include <cstdint>
#include <optional>
#include <span>

#include "dds/ros_messages.hpp"
#include "rtplan/fixed_vector.hpp"
#include "rtplan/obstacle.hpp"
#include "rtplan/planner_config.hpp"
#include "rtplan/planner_input.hpp"
#include "rtplan/trajectory.hpp"

namespace rtplan::dds {

/// What a decoder rejected: a static description and the element index (-1: none).
struct DecodeError {
  const char* what = "";
  std::int32_t index = -1;
};

/// Seconds since the epoch (or any origin) as builtin_interfaces Time, to the nanosecond;
/// saturating (NaN: 0; beyond the int32 seconds: the nearest end).
TimeMsg to_time(double t);
/// Back to seconds.
double from_time(const TimeMsg& t);
/// A duration [s] as builtin_interfaces Duration (nanoseconds rounded to nearest).
DurationMsg to_duration(double t);
double from_duration(const DurationMsg& d);
/// A heading [rad] as a quaternion about z.
QuaternionMsg yaw_to_quaternion(double theta);
/// The heading of a quaternion [rad], in (-pi, pi]; NaN for a zero quaternion.
double quaternion_to_yaw(const QuaternionMsg& q);

/// The ego state from Odometry (pose; twist.linear.x = v, twist.angular.z = v kappa) and,
/// when given, the acceleration message (accel.linear.x = a).
bool decode_state(const OdometryMsg& odom, const AccelMsg* accel, EgoState& ego, DecodeError& err);

/// The per-cycle goal of rtplan_msgs/Goal into `in`: desired speed, lateral and arrival
/// target, and the goal region, whose slices are written to `slices` (kMaxGoalSlices).
bool decode_goal(const GoalMsg& goal, std::span<GoalSlice> slices, PlannerInput& in, DecodeError& err);
/// The traffic rules of rtplan_msgs/Goal into in.rules, written to `limits` and `lines`
/// (kMaxSpeedLimits, kMaxStopLines); the core's own check says what is wrong.
bool decode_rules(const GoalMsg& goal, std::span<SpeedLimit> limits, std::span<StopLine> lines, PlannerInput& in,
                  DecodeError& err);

/// Obstacles from PredictedObjects: shape from Shape (box, cylinder, polygon footprint),
/// current pose and speed from the initial kinematics, the prediction from the most
/// confident predicted path, resampled to the horizon step `dt` over `points` points. Of
/// more objects than `out` holds, the nearest to `ego` by initial position (NearestObstacles).
bool decode_objects(const ObjectsMsg& msg, double dt, std::size_t points, Point2 ego, std::span<Obstacle> out,
                    std::size_t& count, DecodeError& err);

/// The reference path message: its points and `config` with the message's settings applied.
struct ReferenceInput {
  FixedVector<Point2, kMaxPathPoints> centre{}, left{}, right{};
  /// Speed at each centre point [m/s] (an Autoware Path's velocities), empty: no speed cap.
  FixedVector<double, kMaxPathPoints> speeds{};
  PlannerConfig config{};
};
bool decode_reference(const ReferencePathMsg& msg, const PlannerConfig& base, ReferenceInput& out, DecodeError& err);
/// An autoware_planning_msgs/Path as the reference: the points' positions as the centre line,
/// their longitudinal velocities as speeds, left_bound and right_bound as the road (empty:
/// no road check); `base` unchanged (the message carries no planner settings).
bool decode_autoware_path(const PathMsg& msg, const PlannerConfig& base, ReferenceInput& out, DecodeError& err);
/// A digest of the decoded path (FNV-1a over the bits of its centre and bound points, never
/// 0): Diagnostics.reference_id, by which a sender sees whether the node plans on its path.
std::uint64_t reference_digest(const ReferenceInput& r);

/// Writes `trajectory` into `msg`, whose points sequence is bound to storage of at least
/// kMaxPoints (see bind_sequence). front_wheel_angle = atan(kappa L) with L = `wheelbase`.
void encode_trajectory(const Trajectory& trajectory, double wheelbase, const TimeMsg& stamp, TrajectoryMsg& msg);
/// One state as an Autoware trajectory point (as encode_trajectory writes each).
void encode_trajectory_point(const TrajectoryPoint& p, double wheelbase, TrajectoryPointMsg& m);

/// The trajectory of a message (time, pose, speed, acceleration, curvature from the wheel
/// angle; s and d are not on the wire and stay 0).
bool decode_trajectory(const TrajectoryMsg& msg, double wheelbase, Trajectory& out, DecodeError& err);
/// The points of a message as they are (any length and spacing, nothing checked: the
/// supervisor's resampling rejects what cannot be checked, with the point's index) into
/// `out`; returns how many, or std::nullopt when there are more than `out` holds.
std::optional<std::size_t> convert_trajectory_points(const TrajectoryMsg& msg, double wheelbase, std::span<TrajectoryPoint> out);

/// The ego state as Odometry and acceleration messages with `stamp` (frame "map").
void encode_state(const EgoState& ego, const TimeMsg& stamp, OdometryMsg& odom, AccelMsg& accel);
/// The goal fields of `in` as rtplan_msgs/Goal; the goal region's slices go to `slices`
/// (the message refers to it; at most its size are sent).
void encode_goal(const PlannerInput& in, const TimeMsg& stamp, std::span<GoalSliceMsg> slices, GoalMsg& goal);
/// in.rules into the Goal message's speed_limits and stop_lines, stored in `limits` and
/// `lines` (the message refers to them; at most their sizes are sent). encode_goal sends none.
void encode_rules(const TrafficRules& rules, std::span<SpeedLimitMsg> limits, std::span<StopLineMsg> lines, GoalMsg& goal);

}  // namespace rtplan::dds
