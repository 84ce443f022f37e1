// libFuzzer target: the DDS adapter's decoders and cycles on arbitrary message contents.
// The bytes fill a reference path (the default road, or arbitrary points with NaN breaks
// and raw settings), an Odometry and acceleration, PredictedObjects (shapes, footprints,
// predicted paths of any step), a Goal and a primary Trajectory; NodeCore and SupervisorCore
// run cycles on them. Whatever the contents, nothing crashes, and a published trajectory
// has finite poses and speeds and at most kMaxPoints points. A violation aborts.
#include <limits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "dds/message_buffers.hpp"
#include "dds/node_core.hpp"
#include "sim/transport/wire_exchange.hpp"
#include "dds/supervisor_core.hpp"
#include "rtplan/default_scene.hpp"
#include "byte_reader.hpp"

namespace {

using namespace rtplan;
using namespace rtplan::dds;

using rtplan::fuzz::ByteReader;

void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz_dds invariant violated: %s\n", what);
    std::abort();
  }
}

void check_published(const TrajectoryMsg& t) {
  require(t.points._length <= kMaxPoints, "more than kMaxPoints points published");
  for (std::uint32_t i = 0; i < t.points._length; ++i) {
    const TrajectoryPointMsg& p = t.points._buffer[i];
    require(std::isfinite(p.pose.position.x) && std::isfinite(p.pose.position.y) && std::isfinite(p.pose.orientation.z) &&
                std::isfinite(p.pose.orientation.w) && std::isfinite(p.longitudinal_velocity_mps) &&
                std::isfinite(p.acceleration_mps2),
            "a published point is not finite");
  }
}

/// Everything the messages point to.
struct Messages {
  std::vector<PointMsg> centre, left, right;
  ReferencePathMsg reference{};
  InputMessages in;
  std::vector<ObjectMsg> objects;
  std::vector<std::vector<Point32Msg>> footprints;
  std::vector<std::vector<PredictedPathMsg>> paths;
  std::vector<std::vector<std::vector<PoseMsg>>> poses;
  std::vector<TrajectoryPointMsg> primary_points;
  TrajectoryMsg primary{};
};

PoseMsg pose(ByteReader& r, double span) {
  PoseMsg p{};
  p.position = {r.value(-span, span), r.value(-span, span), 0.0};
  p.orientation = (r.u8() & 7) == 0 ? QuaternionMsg{r.raw(), r.raw(), r.raw(), r.raw()} : yaw_to_quaternion(r.range(-4.0, 4.0));
  return p;
}

void fill_reference(ByteReader& r, Messages& m) {
  if ((r.u8() & 3) != 0) {  // mostly the default road, so that cycles get planned
    ReferenceBuffer buf;
    buf.fill(default_reference_path(), default_left_boundary(), default_right_boundary(), PlannerConfig{}, to_time(0.0));
    m.reference = buf.msg();
    for (const auto& p : default_reference_path()) m.centre.push_back({p.x, p.y, 0.0});
    for (const auto& p : default_left_boundary()) m.left.push_back({p.x, p.y, 0.0});
    for (const auto& p : default_right_boundary()) m.right.push_back({p.x, p.y, 0.0});
  } else {
    for (auto* v : {&m.centre, &m.left, &m.right}) {
      const std::size_t n = r.u8() % 40;
      for (std::size_t i = 0; i < n; ++i)
        v->push_back((r.u8() & 15) == 0 ? PointMsg{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(), 0.0} : PointMsg{r.value(-200.0, 200.0), r.value(-200.0, 200.0), 0.0});
    }
    m.reference.time_step_s = r.value(-1.0, 0.3);
    m.reference.resample_step_m = r.value(-1.0, 2.0);
    m.reference.smoothing_length_m = r.value(-1.0, 20.0);
    m.reference.projection_width_m = r.value(-1.0, 8.0);
    m.reference.kappa_max_rpm = r.value(-1.0, 0.5);
    m.reference.sampling_v_max_mps = r.value(-1.0, 40.0);
    m.reference.keep_curves = r.u8();
  }
  bind_sequence(m.reference.centre_line, m.centre.data(), m.centre.size(), m.centre.size());
  bind_sequence(m.reference.left_bound, m.left.data(), m.left.size(), m.left.size());
  bind_sequence(m.reference.right_bound, m.right.data(), m.right.size(), m.right.size());
}

void fill_objects(ByteReader& r, Messages& m) {
  const std::size_t n = r.u8() % (kMaxObstacles + 3);
  m.objects.assign(n, ObjectMsg{});
  m.footprints.assign(n, {});
  m.paths.assign(n, {});
  m.poses.assign(n, {});
  for (std::size_t k = 0; k < n; ++k) {
    ObjectMsg& o = m.objects[k];
    o.shape.type = r.u8() % 4;
    o.shape.dimensions = {r.value(0.0, 6.0), r.value(0.0, 3.0), 1.5};
    for (std::size_t i = 0, nv = r.u8() % (kMaxPolygonVertices + 3); i < nv; ++i)
      m.footprints[k].push_back({static_cast<float>(r.value(-3.0, 3.0)), static_cast<float>(r.value(-3.0, 3.0)), 0.0F});
    bind_sequence(o.shape.footprint.points, m.footprints[k].data(), m.footprints[k].size(), m.footprints[k].size());
    o.kinematics.initial_pose_with_covariance.pose = pose(r, 150.0);
    o.kinematics.initial_twist_with_covariance.twist.linear.x = r.value(-5.0, 30.0);
    const std::size_t np = r.u8() % 3;
    m.paths[k].assign(np, PredictedPathMsg{});
    m.poses[k].assign(np, {});
    for (std::size_t j = 0; j < np; ++j) {
      for (std::size_t i = 0, len = r.u8() % 40; i < len; ++i) m.poses[k][j].push_back(pose(r, 150.0));
      m.paths[k][j].time_step = {static_cast<std::int32_t>(r.u8() % 2), static_cast<std::uint32_t>(r.u8()) * 4000000u};
      m.paths[k][j].confidence = static_cast<float>(r.unit());
      bind_sequence(m.paths[k][j].path, m.poses[k][j].data(), m.poses[k][j].size(), m.poses[k][j].size());
    }
    bind_sequence(o.kinematics.predicted_paths, m.paths[k].data(), np, np);
  }
}

void fill_primary(ByteReader& r, Messages& m, const TrajectoryMsg* plan) {
  if (plan != nullptr && (r.u8() & 1) == 0) {  // rtplan's own plan, sometimes damaged
    m.primary_points.assign(plan->points._buffer, plan->points._buffer + plan->points._length);
    if (!m.primary_points.empty() && (r.u8() & 1) == 0) m.primary_points[r.u8() % m.primary_points.size()].pose = pose(r, 150.0);
  } else {
    for (std::size_t i = 0, n = r.u8() % 40; i < n; ++i) {
      TrajectoryPointMsg p{};
      p.time_from_start = to_duration(0.1 * static_cast<double>(i) + r.value(-0.05, 0.05));
      p.pose = pose(r, 150.0);
      p.longitudinal_velocity_mps = static_cast<float>(r.value(-1.0, 40.0));
      p.acceleration_mps2 = static_cast<float>(r.value(-15.0, 15.0));
      p.front_wheel_angle_rad = static_cast<float>(r.value(-1.5, 1.5));
      m.primary_points.push_back(p);
    }
  }
  bind_sequence(m.primary.points, m.primary_points.data(), m.primary_points.size(), m.primary_points.size());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ByteReader r{data, size};
  static NodeCore* node = new NodeCore(PlannerConfig{});  // big: built once, reused
  static SupervisorCore* supervisor = new SupervisorCore(PlannerConfig{}, SupervisorConfig{});
  Messages m;
  fill_reference(r, m);
  node->on_reference(m.reference);
  supervisor->on_reference(m.reference);
  for (int cycle = 0, cycles = 1 + r.u8() % 3; cycle < cycles; ++cycle) {
    PlannerInput in = default_planner_input();
    in.ego.x += r.value(-20.0, 20.0);
    in.ego.y += r.value(-5.0, 5.0);
    in.ego.theta = r.value(-4.0, 4.0);
    in.ego.v = r.value(-1.0, 40.0);
    in.ego.a = r.value(-12.0, 12.0);
    in.ego.kappa = r.value(-0.5, 0.5);
    in.desired_speed = r.value(-1.0, 40.0);
    in.lateral_target = r.value(-3.0, 3.0);
    in.target = LongitudinalTarget{r.value(-10.0, 200.0), r.value(0.0, 3.0), r.value(0.0, 6.0), r.value(0.0, 30.0)};
    m.in.fill(in, 1.0 + 0.1 * cycle, 0.1);
    m.in.odometry.twist.twist.angular.z = r.value(-2.0, 2.0);
    fill_objects(r, m);
    ObjectsMsg objs = m.in.objects.msg();
    bind_sequence(objs.objects, m.objects.data(), m.objects.size(), m.objects.size());
    const NodeInputs inputs{&m.in.odometry, &m.in.acceleration, (r.u8() & 3) == 0 ? nullptr : &objs, &m.in.goal};
    const bool planned = node->cycle(inputs);
    if (planned) check_published(node->trajectory());
    fill_primary(r, m, planned ? &node->trajectory() : nullptr);
    if (supervisor->cycle(inputs, (r.u8() & 7) == 0 ? nullptr : &m.primary, r.value(0.0, 0.5))) check_published(supervisor->active());
    Trajectory decoded;
    DecodeError err;
    if (decode_trajectory(m.primary, 2.5, decoded, err)) require(decoded.size() <= kMaxPoints, "decoded beyond capacity");
  }
  return 0;
}
