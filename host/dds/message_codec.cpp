#include "dds/message_codec.hpp"

#include <cstring>

#include <algorithm>
#include <cmath>

#include "rtplan/capacity.hpp"
#include "rtplan/goal_cost.hpp"
#include "rtplan/nearest_obstacles.hpp"

namespace rtplan::dds {
namespace {

constexpr char kFrame[] = "map";
/// The messages have no optional fields (ROS 2's cannot say "absent"): a negative value
/// says "none" (Goal's desired speed, arrival target) or "the node's value" (ReferencePath's
/// settings), and ReferencePath.keep_curves says the latter with 255. Decoding turns them
/// into optionals and the node's values; nothing past the codec sees them.
constexpr double kWireNone = -1.0;
constexpr std::uint8_t kWireKeepNodeValue = 255;

bool finite(double v) { return std::isfinite(v); }
bool finite(const PoseMsg& p) {
  return finite(p.position.x) && finite(p.position.y) && finite(p.orientation.x) && finite(p.orientation.y) &&
         finite(p.orientation.z) && finite(p.orientation.w);
}

bool reject(DecodeError& err, const char* what, std::int32_t index = -1) {
  err = {what, index};
  return false;
}

Pose pose_of(const PoseMsg& p) { return {p.position.x, p.position.y, quaternion_to_yaw(p.orientation)}; }

PoseMsg pose_msg(double x, double y, double theta) {
  PoseMsg p{};
  p.position = {x, y, 0.0};
  p.orientation = yaw_to_quaternion(theta);
  return p;
}

void set_header(std_msgs_msg_dds__Header_& h, const TimeMsg& stamp) {
  h.stamp = stamp;
  h.frame_id = const_cast<char*>(kFrame);  // never freed: the message does not own it
}

/// The shape of one object; false (with err) for an unusable one.
bool decode_shape(const autoware_perception_msgs_msg_dds__Shape_& s, std::int32_t i, ObstacleShape& out, DecodeError& err) {
  if (s.type == kBoundingBox) {
    if (!(s.dimensions.x > 0.0 && s.dimensions.y > 0.0 && s.dimensions.x < 1e3 && s.dimensions.y < 1e3))
      return reject(err, "objects[i].shape.dimensions of a box must be in (0, 1000) m", i);
    out.type = ShapeType::Rectangle;
    out.length = s.dimensions.x;
    out.width = s.dimensions.y;
    return true;
  }
  if (s.type == kCylinder) {
    if (!(s.dimensions.x > 0.0 && s.dimensions.x < 1e3))
      return reject(err, "objects[i].shape.dimensions.x (diameter) must be in (0, 1000) m", i);
    out.type = ShapeType::Circle;
    out.radius = 0.5 * s.dimensions.x;
    return true;
  }
  if (s.type != kPolygon) return reject(err, "objects[i].shape.type is not BOUNDING_BOX, CYLINDER or POLYGON", i);
  if (s.footprint.points._length > kMaxPolygonVertices || s.footprint.points._length < 3)
    return reject(err, "objects[i].shape.footprint needs 3 to kMaxPolygonVertices points", i);
  out.type = ShapeType::Polygon;
  out.vertices.clear();
  for (std::uint32_t k = 0; k < s.footprint.points._length; ++k) {
    const Point32Msg& p = s.footprint.points._buffer[k];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return reject(err, "objects[i].shape.footprint point is not finite", i);
    out.vertices.push_back({static_cast<double>(p.x), static_cast<double>(p.y)});
  }
  return true;
}

/// The most confident predicted path of `o`, or nullptr.
const PredictedPathMsg* best_path(const ObjectMsg& o) {
  const auto& paths = o.kinematics.predicted_paths;
  const PredictedPathMsg* best = nullptr;
  for (std::uint32_t k = 0; k < paths._length; ++k)
    if (paths._buffer[k].path._length > 0 && (best == nullptr || paths._buffer[k].confidence > best->confidence))
      best = &paths._buffer[k];
  return best;
}

/// The prediction at t_i = i dt from a path with step `step`: the poses themselves when the
/// steps agree (to 1 us), else linear interpolation; beyond its end the last pose.
bool resample_path(const PredictedPathMsg& p, double dt, std::size_t points, std::int32_t i, Obstacle& out, DecodeError& err) {
  const double step = from_duration(p.time_step);
  for (std::uint32_t k = 0; k < p.path._length; ++k)
    if (!finite(p.path._buffer[k])) return reject(err, "objects[i] predicted path pose is not finite", i);
  const bool same = std::fabs(step - dt) < 1e-6;
  if (!same && !(step > 0.0)) return reject(err, "objects[i] predicted path time_step must be positive", i);
  const std::size_t n = p.path._length;
  for (std::size_t j = 0; j < points; ++j) {
    if (same) {
      out.prediction.push_back(pose_of(p.path._buffer[std::min(j, n - 1)]));
      continue;
    }
    const double u = static_cast<double>(j) * dt / step;
    const std::size_t k = std::min(static_cast<std::size_t>(u), n - 1);
    const Pose a = pose_of(p.path._buffer[k]);
    if (k + 1 >= n) {
      out.prediction.push_back(a);
      continue;
    }
    const Pose b = pose_of(p.path._buffer[k + 1]);
    const double f = u - static_cast<double>(k);
    const double dtheta = std::remainder(b.theta - a.theta, 2.0 * M_PI);
    out.prediction.push_back({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.theta + f * dtheta});
  }
  return true;
}

}  // namespace

TimeMsg to_time(double t) {
  // Saturating: NaN is 0, beyond the int32 seconds of the ROS type the nearest end (found
  // by the DDS fuzzer: the cast of an out-of-range double is undefined).
  if (!std::isfinite(t)) return {0, 0};
  t = std::clamp(t, -2147483648.0, 2147483647.0);
  const double sec = std::floor(t);
  auto ns = static_cast<std::int64_t>(std::llround((t - sec) * 1e9));
  auto s = static_cast<std::int64_t>(sec);
  if (ns >= 1000000000) {
    ns = s < 2147483647 ? ns - 1000000000 : 999999999;
    s = std::min<std::int64_t>(s + 1, 2147483647);
  }
  return {static_cast<std::int32_t>(s), static_cast<std::uint32_t>(ns)};
}

double from_time(const TimeMsg& t) { return static_cast<double>(t.sec) + 1e-9 * static_cast<double>(t.nanosec); }

DurationMsg to_duration(double t) {
  const TimeMsg m = to_time(t);
  return {m.sec, m.nanosec};
}

double from_duration(const DurationMsg& d) { return static_cast<double>(d.sec) + 1e-9 * static_cast<double>(d.nanosec); }

QuaternionMsg yaw_to_quaternion(double theta) { return {0.0, 0.0, std::sin(0.5 * theta), std::cos(0.5 * theta)}; }

double quaternion_to_yaw(const QuaternionMsg& q) {
  const double n = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  if (!(n > 0.0)) return std::nan("");
  // Valid for quaternions of any norm: the yaw of the rotated x axis.
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), q.w * q.w + q.x * q.x - q.y * q.y - q.z * q.z);
}

bool decode_state(const OdometryMsg& odom, const AccelMsg* accel, EgoState& ego, DecodeError& err) {
  const PoseMsg& p = odom.pose.pose;
  if (!finite(p)) return reject(err, "state.pose.pose is not finite");
  const double theta = quaternion_to_yaw(p.orientation);
  if (!finite(theta)) return reject(err, "state.pose.pose.orientation is a zero quaternion");
  const double v = odom.twist.twist.linear.x, omega = odom.twist.twist.angular.z;
  if (!finite(v) || !finite(omega)) return reject(err, "state.twist.twist is not finite");
  ego.x = p.position.x;
  ego.y = p.position.y;
  ego.theta = theta;
  ego.v = v;
  // The curvature is the yaw rate over the speed; at a standstill it is unobservable (0).
  ego.kappa = std::fabs(v) > 1e-6 ? omega / v : 0.0;
  ego.a = 0.0;
  if (accel != nullptr) {
    if (!finite(accel->accel.accel.linear.x)) return reject(err, "acceleration.accel.accel.linear.x is not finite");
    ego.a = accel->accel.accel.linear.x;
  }
  return true;
}

bool decode_goal(const GoalMsg& g, std::span<GoalSlice> slices, PlannerInput& in, DecodeError& err) {
  if (!finite(g.desired_speed_mps) || !finite(g.lateral_target_m) || !finite(g.target_s_m) || !finite(g.target_t_lo_s) ||
      !finite(g.target_t_hi_s) || !finite(g.target_v_mps))
    return reject(err, "goal field is not finite");
  // The wire has no optional fields: negative says "none" there and ends here.
  in.desired_speed.reset();
  if (g.desired_speed_mps >= 0.0) in.desired_speed = g.desired_speed_mps;
  in.lateral_target = g.lateral_target_m;
  in.target.reset();
  if (g.target_s_m >= 0.0) in.target = LongitudinalTarget{g.target_s_m, g.target_t_lo_s, g.target_t_hi_s, g.target_v_mps};
  in.goal = {};
  const std::size_t n = g.goal_slices._length;
  if (n == 0) return true;
  if (n > slices.size() || n > kMaxGoalSlices) return reject(err, "goal: more than kMaxGoalSlices goal_slices");
  for (std::size_t k = 0; k < n; ++k) {
    const auto& m = g.goal_slices._buffer[k];
    if (!finite(m.d_lo_m) || !finite(m.d_hi_m) || m.d_hi_m < m.d_lo_m)
      return reject(err, "goal.goal_slices[i]: d_lo_m/d_hi_m is not a finite interval", static_cast<std::int32_t>(k));
    slices[k] = {m.d_lo_m, m.d_hi_m};
  }
  GoalRegion& r = in.goal;
  r.slices = slices.first(n);
  r.s0 = g.goal_s0_m;
  r.ds = g.goal_ds_m;
  r.has_time = g.goal_has_time;
  r.t_lo = g.goal_t_lo_s;
  r.t_hi = g.goal_t_hi_s;
  r.v_lo = g.goal_v_lo_mps;
  r.v_hi = g.goal_v_hi_mps;
  r.has_heading = g.goal_has_heading;
  r.heading = {g.goal_heading_lo_rad, g.goal_heading_hi_rad};
  // The core's own check says what is wrong (ds <= 0, an empty window, ...).
  if (const char* bad = goal_error(r)) return reject(err, bad);
  return true;
}

bool decode_rules(const GoalMsg& g, std::span<SpeedLimit> limits, std::span<StopLine> lines, PlannerInput& in,
                  DecodeError& err) {
  in.rules = {};
  const std::size_t nl = g.speed_limits._length, ns = g.stop_lines._length;
  if (nl > limits.size()) return reject(err, "goal: more than kMaxSpeedLimits speed_limits");
  if (ns > lines.size()) return reject(err, "goal: more than kMaxStopLines stop_lines");
  for (std::size_t k = 0; k < nl; ++k) {
    const auto& m = g.speed_limits._buffer[k];
    limits[k] = {m.s_lo_m, m.s_hi_m, m.v_mps, m.d_lo_m, m.d_hi_m};
  }
  for (std::size_t k = 0; k < ns; ++k) {
    const auto& m = g.stop_lines._buffer[k];
    lines[k] = {m.s_m, m.t_lo_s, m.t_hi_s};
  }
  in.rules = {limits.first(nl), lines.first(ns)};
  if (const char* bad = rules_error(in.rules)) return reject(err, bad);
  return true;
}

bool decode_objects(const ObjectsMsg& msg, double dt, std::size_t points, Point2 ego, std::span<Obstacle> out,
                    std::size_t& count, DecodeError& err) {
  count = 0;
  // More objects than fit: the nearest to the ego (the core's policy, by initial position).
  NearestObstacles nearest(ego, out.size());
  for (std::uint32_t k = 0; k < msg.objects._length; ++k) {
    const PoseMsg& p = msg.objects._buffer[k].kinematics.initial_pose_with_covariance.pose;
    if (!finite(p)) return reject(err, "objects[i].kinematics initial pose or twist is not finite", static_cast<std::int32_t>(k));
    nearest.offer(k, {p.position.x, p.position.y});
  }
  for (const std::size_t k : nearest.kept()) {
    const ObjectMsg& o = msg.objects._buffer[k];
    const auto i = static_cast<std::int32_t>(k);
    Obstacle& r = out[count++];
    r = Obstacle{};
    std::int32_t id = 0;
    for (int b = 0; b < 4; ++b) id |= static_cast<std::int32_t>(o.object_id.uuid[b]) << (8 * b);
    r.id = id;
    if (!decode_shape(o.shape, i, r.shape, err)) return false;
    const PoseMsg& p = o.kinematics.initial_pose_with_covariance.pose;
    if (!finite(p) || !finite(o.kinematics.initial_twist_with_covariance.twist.linear.x))
      return reject(err, "objects[i].kinematics initial pose or twist is not finite", i);
    r.current = pose_of(p);
    if (!finite(r.current.theta)) return reject(err, "objects[i] initial orientation is a zero quaternion", i);
    r.speed = o.kinematics.initial_twist_with_covariance.twist.linear.x;
    if (const PredictedPathMsg* path = best_path(o); path != nullptr && !resample_path(*path, dt, points, i, r, err))
      return false;
  }
  return true;
}

namespace {

/// `breaks`: a point with NaN x and y separates pieces of a road boundary (as in the core).
bool decode_points(const dds_sequence_geometry_msgs_msg_dds__Point_& seq, const char* what_capacity, const char* what_nan,
                   bool breaks, FixedVector<Point2, kMaxPathPoints>& out, DecodeError& err) {
  out.clear();
  if (seq._length > kMaxPathPoints) return reject(err, what_capacity);
  for (std::uint32_t k = 0; k < seq._length; ++k) {
    const bool is_break = breaks && std::isnan(seq._buffer[k].x) && std::isnan(seq._buffer[k].y);
    if (!is_break && (!finite(seq._buffer[k].x) || !finite(seq._buffer[k].y)))
      return reject(err, what_nan, static_cast<std::int32_t>(k));
    out.push_back({seq._buffer[k].x, seq._buffer[k].y});
  }
  return true;
}

/// `value` replaces `field` unless negative (keep the node's value).
bool apply_setting(double value, double& field, const char* what, DecodeError& err) {
  if (!finite(value)) return reject(err, what);
  if (value >= 0.0) field = value;
  return true;
}

}  // namespace


bool decode_reference(const ReferencePathMsg& msg, const PlannerConfig& base, ReferenceInput& out, DecodeError& err) {
  if (!decode_points(msg.centre_line, "reference.centre_line: more than kMaxPathPoints points",
                     "reference.centre_line point is not finite", false, out.centre, err) ||
      !decode_points(msg.left_bound, "reference.left_bound: more than kMaxPathPoints points",
                     "reference.left_bound point is infinite or half NaN (a break is NaN in x and y)", true, out.left, err) ||
      !decode_points(msg.right_bound, "reference.right_bound: more than kMaxPathPoints points",
                     "reference.right_bound point is infinite or half NaN (a break is NaN in x and y)", true, out.right, err))
    return false;
  if (out.centre.size() < 2) return reject(err, "reference.centre_line needs at least 2 points");
  out.config = base;
  ReferenceConfig& r = out.config.reference;
  if (!apply_setting(msg.time_step_s, out.config.horizon.dt, "reference.time_step_s is not finite", err) ||
      !apply_setting(msg.sampling_v_max_mps, out.config.sampling.v_max, "reference.sampling_v_max_mps is not finite", err) ||
      !apply_setting(msg.resample_step_m, r.ds, "reference.resample_step_m is not finite", err) ||
      !apply_setting(msg.smoothing_length_m, r.smoothing_length, "reference.smoothing_length_m is not finite", err) ||
      !apply_setting(msg.projection_width_m, r.projection_width, "reference.projection_width_m is not finite", err) ||
      !apply_setting(msg.kappa_max_rpm, r.kappa_max, "reference.kappa_max_rpm is not finite", err))
    return false;
  // The wire has no optional field (ROS 2 messages cannot say "absent"), so 255 says "the
  // node's value"; it ends here, as the config's switch or unchanged.
  if (msg.keep_curves != kWireKeepNodeValue) {
    if (msg.keep_curves > 1) return reject(err, "reference.keep_curves must be 0, 1 or 255 (the node's value)");
    r.keep_curves = msg.keep_curves == 1;
  }
  out.speeds.clear();
  return true;
}

bool decode_autoware_path(const PathMsg& msg, const PlannerConfig& base, ReferenceInput& out, DecodeError& err) {
  out.centre.clear();
  out.speeds.clear();
  if (msg.points._length > kMaxPathPoints) return reject(err, "path.points: more than kMaxPathPoints points");
  for (std::uint32_t k = 0; k < msg.points._length; ++k) {
    const PathPointMsg& p = msg.points._buffer[k];
    const auto i = static_cast<std::int32_t>(k);
    if (!finite(p.pose.position.x) || !finite(p.pose.position.y)) return reject(err, "path.points[i] position is not finite", i);
    const double v = static_cast<double>(p.longitudinal_velocity_mps);
    if (!finite(v) || v < 0.0) return reject(err, "path.points[i].longitudinal_velocity_mps is not finite and >= 0", i);
    out.centre.push_back({p.pose.position.x, p.pose.position.y});
    out.speeds.push_back(v);
  }
  if (out.centre.size() < 2) return reject(err, "path.points needs at least 2 points");
  if (!decode_points(msg.left_bound, "path.left_bound: more than kMaxPathPoints points",
                     "path.left_bound point is infinite or half NaN (a break is NaN in x and y)", true, out.left, err) ||
      !decode_points(msg.right_bound, "path.right_bound: more than kMaxPathPoints points",
                     "path.right_bound point is infinite or half NaN (a break is NaN in x and y)", true, out.right, err))
    return false;
  out.config = base;
  return true;
}

void encode_trajectory_point(const TrajectoryPoint& p, double wheelbase, TrajectoryPointMsg& m) {
  m.time_from_start = to_duration(p.t);
  m.pose = pose_msg(p.x, p.y, p.theta);
  m.longitudinal_velocity_mps = static_cast<float>(p.v);
  m.lateral_velocity_mps = 0.0F;
  m.acceleration_mps2 = static_cast<float>(p.a);
  m.heading_rate_rps = static_cast<float>(p.kappa * p.v);
  m.front_wheel_angle_rad = static_cast<float>(std::atan(p.kappa * wheelbase));
  m.rear_wheel_angle_rad = 0.0F;
}

void encode_trajectory(const Trajectory& trajectory, double wheelbase, const TimeMsg& stamp, TrajectoryMsg& msg) {
  set_header(msg.header, stamp);
  msg.points._length = static_cast<std::uint32_t>(std::min<std::size_t>(trajectory.size(), msg.points._maximum));
  for (std::uint32_t i = 0; i < msg.points._length; ++i) encode_trajectory_point(trajectory[i], wheelbase, msg.points._buffer[i]);
}

bool decode_trajectory(const TrajectoryMsg& msg, double wheelbase, Trajectory& out, DecodeError& err) {
  out.clear();
  if (msg.points._length == 0) return reject(err, "trajectory has no points");
  if (!convert_trajectory_points(msg, wheelbase, {out.data(), kMaxPoints})) return reject(err, "trajectory: more than kMaxPoints points");
  out.resize(msg.points._length);
  for (std::uint32_t i = 0; i < msg.points._length; ++i) {
    const TrajectoryPoint& p = out[i];
    if (!finite(msg.points._buffer[i].pose) || !finite(p.theta) || !finite(p.v) || !finite(p.a) || !finite(p.kappa))
      return reject(err, "trajectory point is not finite", static_cast<std::int32_t>(i));
    if (i > 0 && !(p.t > out[i - 1].t)) return reject(err, "trajectory time_from_start is not increasing", static_cast<std::int32_t>(i));
  }
  return true;
}

std::optional<std::size_t> convert_trajectory_points(const TrajectoryMsg& msg, double wheelbase, std::span<TrajectoryPoint> out) {
  if (msg.points._length > out.size()) return std::nullopt;
  for (std::uint32_t i = 0; i < msg.points._length; ++i) {
    const TrajectoryPointMsg& m = msg.points._buffer[i];
    TrajectoryPoint& p = out[i];
    p = TrajectoryPoint{};
    p.t = from_duration(m.time_from_start);
    p.x = m.pose.position.x;
    p.y = m.pose.position.y;
    p.theta = quaternion_to_yaw(m.pose.orientation);
    p.v = static_cast<double>(m.longitudinal_velocity_mps);
    p.a = static_cast<double>(m.acceleration_mps2);
    p.kappa = std::tan(static_cast<double>(m.front_wheel_angle_rad)) / wheelbase;
  }
  return msg.points._length;
}

void encode_state(const EgoState& ego, const TimeMsg& stamp, OdometryMsg& odom, AccelMsg& accel) {
  set_header(odom.header, stamp);
  odom.child_frame_id = const_cast<char*>("base_link");
  odom.pose.pose = pose_msg(ego.x, ego.y, ego.theta);
  odom.twist.twist.linear = {ego.v, 0.0, 0.0};
  odom.twist.twist.angular = {0.0, 0.0, ego.kappa * ego.v};
  set_header(accel.header, stamp);
  accel.accel.accel.linear = {ego.a, 0.0, 0.0};
}

void encode_goal(const PlannerInput& in, const TimeMsg& stamp, std::span<GoalSliceMsg> slices, GoalMsg& goal) {
  set_header(goal.header, stamp);
  goal.desired_speed_mps = in.desired_speed.value_or(kWireNone);
  goal.lateral_target_m = in.lateral_target;
  const LongitudinalTarget t = in.target.value_or(LongitudinalTarget{kWireNone, 0.0, 0.0, 0.0});
  goal.target_s_m = t.s;
  goal.target_t_lo_s = t.t_lo;
  goal.target_t_hi_s = t.t_hi;
  goal.target_v_mps = t.v;
  const GoalRegion& r = in.goal;
  const std::size_t n = std::min(r.slices.size(), slices.size());
  for (std::size_t k = 0; k < n; ++k) slices[k] = {r.slices[k].d_lo, r.slices[k].d_hi};
  goal.goal_slices._buffer = slices.data();
  goal.goal_slices._length = goal.goal_slices._maximum = static_cast<std::uint32_t>(n);
  goal.goal_slices._release = false;
  goal.goal_s0_m = r.s0;
  goal.goal_ds_m = r.ds;
  goal.goal_has_time = r.has_time;
  goal.goal_t_lo_s = r.t_lo;
  goal.goal_t_hi_s = r.t_hi;
  goal.goal_v_lo_mps = r.v_lo;
  goal.goal_v_hi_mps = r.v_hi;
  goal.goal_has_heading = r.has_heading;
  goal.goal_heading_lo_rad = r.heading.lo;
  goal.goal_heading_hi_rad = r.heading.hi;
  encode_rules({}, {}, {}, goal);
}

void encode_rules(const TrafficRules& rules, std::span<SpeedLimitMsg> limits, std::span<StopLineMsg> lines, GoalMsg& goal) {
  const std::size_t nl = std::min(rules.speed_limits.size(), limits.size());
  const std::size_t ns = std::min(rules.stop_lines.size(), lines.size());
  for (std::size_t k = 0; k < nl; ++k) {
    const SpeedLimit& l = rules.speed_limits[k];
    limits[k] = {l.s_lo, l.s_hi, l.v, l.d_lo, l.d_hi};
  }
  for (std::size_t k = 0; k < ns; ++k) {
    const StopLine& l = rules.stop_lines[k];
    lines[k] = {l.s, l.t_lo, l.t_hi};
  }
  goal.speed_limits._buffer = nl > 0 ? limits.data() : nullptr;
  goal.speed_limits._length = goal.speed_limits._maximum = static_cast<std::uint32_t>(nl);
  goal.speed_limits._release = false;
  goal.stop_lines._buffer = ns > 0 ? lines.data() : nullptr;
  goal.stop_lines._length = goal.stop_lines._maximum = static_cast<std::uint32_t>(ns);
  goal.stop_lines._release = false;
}

std::uint64_t reference_digest(const ReferenceInput& r) {
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&h](double v) {
    std::uint64_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    for (int k = 0; k < 8; ++k, b >>= 8) h = (h ^ (b & 0xffu)) * 1099511628211ull;
  };
  for (const auto* side : {&r.centre, &r.left, &r.right}) {
    mix(static_cast<double>(side->size()));
    for (const Point2& p : *side) mix(p.x), mix(p.y);
  }
  return h != 0 ? h : 1;
}

}  // namespace rtplan::dds
