// Test tool for the DDS tests: listens to the node's outputs and prints one line per
// sample, or publishes malformed inputs. Usage:
//   rtplan_dds_probe listen SECONDS          trajectory and diagnostics lines until SECONDS passed or SIGTERM
//   rtplan_dds_probe flood SECONDS RATE [objects|mixed]
//                                            RATE ego states per second, stamps without companions
//                                            (and as many obstacle lists of kMaxObstacles / 2;
//                                            mixed: valid and malformed inputs, primaries too)
//   rtplan_dds_probe bad-state|too-many-objects|many-paths|empty-path|line-path|good-state X
//     many-paths: one object with 20 predicted paths of 300 poses (beyond the old bounds of
//     10 and 100, which made a bounded reader drop the whole message)
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "dds/dds_entities.hpp"
#include "dds/message_buffers.hpp"
#include "dds/message_codec.hpp"

using namespace rtplan;
using namespace rtplan::dds;

namespace {

/// The line the Fast DDS peer prints too: stamp, count and every point's values.
void print_trajectory(const TrajectoryMsg& t) {
  std::printf("trajectory %d.%09u %u", t.header.stamp.sec, t.header.stamp.nanosec, t.points._length);
  for (std::uint32_t i = 0; i < t.points._length; ++i) {
    const TrajectoryPointMsg& p = t.points._buffer[i];
    std::printf(" %.17g %.17g %.17g %.17g %.9g %.9g %.9g", p.pose.position.x, p.pose.position.y, p.pose.orientation.z,
                p.pose.orientation.w, static_cast<double>(p.longitudinal_velocity_mps),
                static_cast<double>(p.acceleration_mps2), static_cast<double>(p.front_wheel_angle_rad));
  }
  std::printf("\n");
}

volatile std::sig_atomic_t g_stop = 0;
void on_stop(int) { g_stop = 1; }

int listen(double seconds) {
  // A caller that knows when the inputs are done stops the listener with SIGTERM (a fixed
  // window is too short on a loaded machine); what was read is printed completely.
  std::signal(SIGTERM, on_stop);
  Participant pp(resolve_domain(-1));
  const TopicNames names;
  const dds_entity_t traj = pp.reader(pp.topic(autoware_planning_msgs_msg_dds__Trajectory__desc, names.trajectory), {64, false});
  const dds_entity_t diag = pp.reader(pp.topic(rtplan_msgs_msg_dds__Diagnostics__desc, names.diagnostics), {64, false});
  const dds_entity_t ros_diag = pp.reader(pp.topic(diagnostic_msgs_msg_dds__DiagnosticArray__desc, names.ros_diagnostics), {64, false});
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (g_stop == 0 && std::chrono::steady_clock::now() < until) {
    // Every sample taken is printed: a take returns several at once when the listener was
    // descheduled, and printing only the newest lost a "rejected input" event that came just
    // before a "stale ego state" one (CI's dds.node_faults, twice).
    for (;;) {
      const Loan<TrajectoryMsg> t(traj, true);
      if (t.count() <= 0) break;
      for (int i = 0; i < t.count(); ++i)
        if (const TrajectoryMsg* m = t.at(i)) print_trajectory(*m);
    }
    for (;;) {
      const Loan<DiagnosticsMsg> d(diag, true);
      if (d.count() <= 0) break;
      for (int i = 0; i < d.count(); ++i)
        if (const DiagnosticsMsg* m = d.at(i))
          std::printf("diagnostics %d.%09u %s stale=%d rejected_inputs=%u message=%s\n", m->header.stamp.sec,
                      m->header.stamp.nanosec, m->status_name, m->stale_state ? 1 : 0, m->rejected_inputs, m->message);
    }
    for (;;) {
      const Loan<DiagnosticArrayMsg> d(ros_diag, true);
      if (d.count() <= 0) break;
      for (int i = 0; i < d.count(); ++i)
        if (const DiagnosticArrayMsg* m = d.at(i); m != nullptr && m->status._length > 0)
          std::printf("ros_diagnostics %d.%09u level=%u name=%s message=%s\n", m->header.stamp.sec, m->header.stamp.nanosec,
                      static_cast<unsigned>(m->status._buffer[0].level), m->status._buffer[0].name, m->status._buffer[0].message);
    }
    std::fflush(stdout);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return 0;
}

/// Publishes one malformed (or good) input once a node listens.
int publish(const std::string& what) {
  Participant pp(resolve_domain(-1));
  const TopicNames names;
  const dds_entity_t state = pp.writer(pp.topic(nav_msgs_msg_dds__Odometry__desc, names.state), {1, false});
  const dds_entity_t objects = pp.writer(pp.topic(autoware_perception_msgs_msg_dds__PredictedObjects__desc, names.objects), {1, false});
  const dds_entity_t ref = pp.writer(pp.topic(rtplan_msgs_msg_dds__ReferencePath__desc, names.reference), {1, true});
  // A coherent publisher: the state's acceleration and goal with its stamp (the node checks
  // that the companions of a state are not from another time).
  const dds_entity_t acceleration = pp.writer(pp.topic(geometry_msgs_msg_dds__AccelWithCovarianceStamped__desc, names.acceleration), {1, false});
  const dds_entity_t goal = pp.writer(pp.topic(rtplan_msgs_msg_dds__Goal__desc, names.goal), {1, false});
  for (int i = 0; i < 500 && (matched_readers(state) == 0 || matched_readers(objects) == 0 || matched_readers(ref) == 0 ||
                              matched_readers(acceleration) == 0 || matched_readers(goal) == 0); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  OdometryMsg odom{};
  AccelMsg accel{};
  encode_state({0.0, 0.0, 0.0, 5.0, 0.0, 0.0}, to_time(42.0), odom, accel);
  GoalMsg goal_msg{};
  std::vector<GoalSliceMsg> slices(1);
  encode_goal(PlannerInput{}, to_time(42.0), slices, goal_msg);
  dds_write(acceleration, &accel);
  dds_write(goal, &goal_msg);
  if (what == "bad-state") odom.pose.pose.position.x = std::nan("");
  if (what == "too-many-objects") {
    ObjectsBuffer buf;
    std::vector<Obstacle> many(kMaxObstacles + 1);  // parked cars along a far-away line
    for (std::size_t k = 0; k < many.size(); ++k) {
      many[k].id = static_cast<int>(k);
      many[k].shape.length = 4.0;
      many[k].shape.width = 2.0;
      many[k].current = {500.0 + 10.0 * static_cast<double>(k), 500.0, 0.0};
    }
    buf.fill(many, 0.1, to_time(42.0));
    dds_write(objects, &buf.msg());
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (what == "many-paths") {
    ObjectsBuffer buf;
    Obstacle car;
    car.id = 7;
    car.shape.length = 4.0;
    car.shape.width = 2.0;
    car.current = {500.0, 500.0, 0.0};
    buf.fill({&car, 1}, 0.1, to_time(42.0));
    ObjectsMsg msg = buf.msg();
    std::vector<PoseMsg> poses(300);
    for (std::size_t i = 0; i < poses.size(); ++i) poses[i] = buf.msg().objects._buffer[0].kinematics.initial_pose_with_covariance.pose;
    std::vector<PredictedPathMsg> paths(20);
    for (std::size_t k = 0; k < paths.size(); ++k) {
      paths[k].time_step = to_duration(0.1);
      paths[k].confidence = static_cast<float>(k) / 20.0F;
      bind_sequence(paths[k].path, poses.data(), poses.size(), poses.size());
    }
    ObjectMsg object = msg.objects._buffer[0];
    bind_sequence(object.kinematics.predicted_paths, paths.data(), paths.size(), paths.size());
    bind_sequence(msg.objects, &object, 1, 1);
    dds_write(objects, &msg);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (what == "empty-path" || what == "line-path") {
    ReferenceBuffer buf;
    std::vector<Point2> line;  // line-path: 200 m along x from the origin
    for (int i = 0; what == "line-path" && i <= 200; ++i) line.push_back({static_cast<double>(i), 0.0});
    buf.fill(line, {}, {}, PlannerConfig{}, to_time(41.0));
    dds_write(ref, &buf.msg());
  } else {
    // Three times: the topics are delivered in no order between them, and on a loaded
    // machine a state could arrive before the objects written 100 ms earlier, so the one
    // cycle planned on it paired it with the objects before (the same stamp); a state after
    // them is planned on with them.
    for (int i = 0; i < 3; ++i) {
      dds_write(state, &odom);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // let reliable delivery finish
  return 0;
}

/// Floods the node for `seconds` with ego states at `rate` per second whose stamps no
/// other input carries (a lockstep node waits for companions that never come), with
/// `objects_too` as many obstacle lists of other stamps, after one reference path; with
/// `mixed`, every other state malformed in turn (NaN, zero stamp, nanoseconds of 1e9), as
/// many obstacle lists with the state's stamp (every other one with a NaN pose) and primary
/// trajectories for a supervisor (200 points, every other one with a NaN); prints how many
/// states it sent.
int flood(double seconds, double rate, bool objects_too, bool mixed) {
  Participant pp(resolve_domain(-1));
  const TopicNames names;
  const dds_entity_t state = pp.writer(pp.topic(nav_msgs_msg_dds__Odometry__desc, names.state), {1, false});
  const dds_entity_t objects = pp.writer(pp.topic(autoware_perception_msgs_msg_dds__PredictedObjects__desc, names.objects), {1, false});
  const dds_entity_t primary = pp.writer(pp.topic(autoware_planning_msgs_msg_dds__Trajectory__desc, names.primary), {1, false});
  ObjectsBuffer obstacles;
  std::vector<Obstacle> some(kMaxObstacles / 2);
  for (std::size_t k = 0; k < some.size(); ++k) some[k].current = {30.0 + 5.0 * static_cast<double>(k), 4.0, 0.0};
  std::vector<TrajectoryPointMsg> dense(200);
  TrajectoryMsg primary_msg{};
  const dds_entity_t ref = pp.writer(pp.topic(rtplan_msgs_msg_dds__ReferencePath__desc, names.reference), {1, true});
  for (int i = 0; i < 500 && (matched_readers(state) == 0 || matched_readers(ref) == 0); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ReferenceBuffer path;
  std::vector<Point2> line;
  for (int i = 0; i <= 200; ++i) line.push_back({static_cast<double>(i), 0.0});
  path.fill(line, {}, {}, PlannerConfig{}, to_time(1.0));
  dds_write(ref, &path.msg());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  OdometryMsg odom{};
  AccelMsg accel{};
  const auto start = std::chrono::steady_clock::now();
  const auto period = std::chrono::duration<double>(1.0 / rate);
  long sent = 0;
  for (auto next = start; std::chrono::steady_clock::now() - start < std::chrono::duration<double>(seconds); next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period)) {
    const TimeMsg stamp = to_time(100.0 + 1e-4 * static_cast<double>(sent));
    encode_state({10.0, 0.0, 0.0, 5.0, 0.0, 0.0}, stamp, odom, accel);
    if (mixed && sent % 2 == 1) {  // malformed in turn
      const long k = (sent / 2) % 3;
      if (k == 0) odom.pose.pose.position.x = std::nan("");
      if (k == 1) odom.header.stamp = {0, 0};
      if (k == 2) odom.header.stamp.nanosec = 1000000000u;
    }
    dds_write(state, &odom);
    if (objects_too || mixed) {
      obstacles.fill(some, 0.1, mixed ? stamp : to_time(200.0 + 1e-4 * static_cast<double>(sent)));
      ObjectsMsg m = obstacles.msg();
      std::vector<ObjectMsg> bad;
      if (mixed && sent % 4 == 3) {  // a NaN pose in every other list
        bad.assign(m.objects._buffer, m.objects._buffer + m.objects._length);
        bad[0].kinematics.initial_pose_with_covariance.pose.position.y = std::nan("");
        bind_sequence(m.objects, bad.data(), bad.size(), bad.size());
      }
      dds_write(objects, &m);
    }
    if (mixed) {  // the supervisor's primary: 200 points, every other one with a NaN
      for (std::size_t j = 0; j < dense.size(); ++j)
        encode_trajectory_point({0.015 * static_cast<double>(j), 10.0 + 0.075 * static_cast<double>(j), 0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0},
                                2.7, dense[j]);
      if (sent % 2 == 1) dense[57].pose.position.x = std::nan("");
      primary_msg.header.stamp = stamp;
      bind_sequence(primary_msg.points, dense.data(), dense.size(), dense.size());
      dds_write(primary, &primary_msg);
    }
    ++sent;
    std::this_thread::sleep_until(next);
  }
  std::printf("flood: %ld states in %.1f s\n", sent, seconds);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: rtplan_dds_probe listen SECONDS | flood SECONDS RATE [objects|mixed] | bad-state | too-many-objects | many-paths | empty-path | line-path | good-state\n");
    return 2;
  }
  try {
    if (std::strcmp(argv[1], "listen") == 0) return listen(argc > 2 ? std::atof(argv[2]) : 5.0);
    if (std::strcmp(argv[1], "flood") == 0 && argc > 3)
      return flood(std::atof(argv[2]), std::atof(argv[3]), argc > 4 && std::strcmp(argv[4], "objects") == 0,
                   argc > 4 && std::strcmp(argv[4], "mixed") == 0);
    return publish(argv[1]);
  } catch (const DdsError& e) {
    std::fprintf(stderr, "rtplan_dds_probe: %s\n", e.what());
    return 1;
  }
}
