// The message conversions of the DDS adapter: round trips and rejected inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "dds/message_buffers.hpp"
#include "dds/message_codec.hpp"
#include "rtplan/default_scene.hpp"

namespace rtplan::dds {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(MessageCodec, TimeKeepsNanoseconds) {
  const TimeMsg t = to_time(1734150000.25);
  EXPECT_EQ(t.sec, 1734150000);
  EXPECT_EQ(t.nanosec, 250000000u);
  EXPECT_DOUBLE_EQ(from_time(t), 1734150000.25);
  const TimeMsg almost = to_time(2.9999999999);  // rounds up into the next second
  EXPECT_EQ(almost.sec, 3);
  EXPECT_EQ(almost.nanosec, 0u);
  EXPECT_EQ(to_time(kNaN).sec, 0);  // saturating, never an undefined cast
  EXPECT_EQ(to_time(1e300).sec, 2147483647);
  EXPECT_EQ(to_time(-1e300).sec, -2147483647 - 1);
}

TEST(MessageCodec, YawQuaternionRoundTrip) {
  for (double theta : {0.0, 0.3, -1.2, 3.1, -3.1}) {
    const QuaternionMsg q = yaw_to_quaternion(theta);
    EXPECT_NEAR(q.z * q.z + q.w * q.w, 1.0, 1e-15);
    EXPECT_NEAR(quaternion_to_yaw(q), theta, 1e-14) << theta;
  }
  EXPECT_NEAR(quaternion_to_yaw({0.0, 0.0, 2.0, 0.0}), M_PI, 1e-12);  // not normalised
  EXPECT_TRUE(std::isnan(quaternion_to_yaw({0.0, 0.0, 0.0, 0.0})));
}

TEST(MessageCodec, StateRoundTripAndCurvatureFromYawRate) {
  const EgoState ego{3.0, -2.0, 0.4, 7.5, -1.25, 0.02};
  OdometryMsg odom{};
  AccelMsg accel{};
  encode_state(ego, to_time(10.0), odom, accel);
  EgoState back;
  DecodeError err;
  ASSERT_TRUE(decode_state(odom, &accel, back, err)) << err.what;
  EXPECT_EQ(back.x, ego.x);
  EXPECT_EQ(back.y, ego.y);
  EXPECT_NEAR(back.theta, ego.theta, 1e-15);
  EXPECT_EQ(back.v, ego.v);
  EXPECT_EQ(back.a, ego.a);
  EXPECT_NEAR(back.kappa, ego.kappa, 1e-17);
  // At a standstill the curvature is not observable: 0.
  encode_state({0.0, 0.0, 0.0, 0.0, 0.0, 0.05}, to_time(0.0), odom, accel);
  ASSERT_TRUE(decode_state(odom, nullptr, back, err));
  EXPECT_EQ(back.kappa, 0.0);
}

TEST(MessageCodec, StateRejectsNaNAndZeroQuaternion) {
  OdometryMsg odom{};
  AccelMsg accel{};
  encode_state({0.0, 0.0, 0.0, 5.0, 0.0, 0.0}, to_time(0.0), odom, accel);
  EgoState e;
  DecodeError err;
  odom.pose.pose.position.x = kNaN;
  EXPECT_FALSE(decode_state(odom, &accel, e, err));
  EXPECT_STREQ(err.what, "state.pose.pose is not finite");
  odom.pose.pose.position.x = 0.0;
  odom.pose.pose.orientation = {0.0, 0.0, 0.0, 0.0};
  EXPECT_FALSE(decode_state(odom, &accel, e, err));
  EXPECT_STREQ(err.what, "state.pose.pose.orientation is a zero quaternion");
  odom.pose.pose.orientation = yaw_to_quaternion(0.0);
  accel.accel.accel.linear.x = kNaN;
  EXPECT_FALSE(decode_state(odom, &accel, e, err));
  EXPECT_STREQ(err.what, "acceleration.accel.accel.linear.x is not finite");
}

TEST(MessageCodec, TrajectoryRoundTripRoundsToTheWireTypes) {
  Trajectory t;
  for (int i = 0; i <= 30; ++i) {
    TrajectoryPoint p;
    p.t = 0.1 * i;
    p.x = 1.0 + 0.7 * i;
    p.y = -0.01 * i * i;
    p.theta = -0.02 * i;
    p.v = 7.0 + 0.05 * i;
    p.a = 0.5;
    p.kappa = 0.01 - 0.001 * i;
    t.push_back(p);
  }
  TrajectoryBuffer buf;
  encode_trajectory(t, 2.5, to_time(5.0), buf.msg);
  ASSERT_EQ(buf.msg.points._length, 31u);
  EXPECT_STREQ(buf.msg.header.frame_id, "map");
  Trajectory back;
  DecodeError err;
  ASSERT_TRUE(decode_trajectory(buf.msg, 2.5, back, err)) << err.what;
  ASSERT_EQ(back.size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(back[i].x, t[i].x);  // float64 on the wire
    EXPECT_EQ(back[i].y, t[i].y);
    EXPECT_NEAR(back[i].t, t[i].t, 1e-9);
    EXPECT_NEAR(back[i].theta, t[i].theta, 1e-15);
    EXPECT_EQ(back[i].v, static_cast<double>(static_cast<float>(t[i].v)));  // float32 on the wire
    EXPECT_NEAR(back[i].kappa, t[i].kappa, 1e-7);  // through the float32 wheel angle
  }
}

TEST(MessageCodec, TrajectoryRejectsEmptyNaNAndTimeGoingBack) {
  Trajectory t;
  t.push_back({});
  t.push_back({});
  t[1].t = 0.1;
  TrajectoryBuffer buf;
  encode_trajectory(t, 2.5, to_time(0.0), buf.msg);
  Trajectory back;
  DecodeError err;
  buf.msg.points._buffer[1].time_from_start = to_duration(0.0);
  EXPECT_FALSE(decode_trajectory(buf.msg, 2.5, back, err));
  EXPECT_STREQ(err.what, "trajectory time_from_start is not increasing");
  EXPECT_EQ(err.index, 1);
  buf.msg.points._buffer[1].time_from_start = to_duration(0.1);
  buf.msg.points._buffer[1].longitudinal_velocity_mps = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(decode_trajectory(buf.msg, 2.5, back, err));
  EXPECT_STREQ(err.what, "trajectory point is not finite");
  buf.msg.points._length = 0;
  EXPECT_FALSE(decode_trajectory(buf.msg, 2.5, back, err));
  EXPECT_STREQ(err.what, "trajectory has no points");
}

TEST(MessageCodec, ObjectsRoundTripShapesAndPredictions) {
  const std::span<const Obstacle> scene = default_obstacles(30, 0.1);
  std::vector<Obstacle> obstacles(scene.begin(), scene.end());
  Obstacle circle;
  circle.id = 77;
  circle.shape.type = ShapeType::Circle;
  circle.shape.radius = 0.4;
  circle.current = {5.0, 1.0, 0.5};
  circle.speed = 1.5;  // no prediction: constant velocity at the receiver
  obstacles.push_back(circle);
  Obstacle poly = circle;
  poly.id = 78;
  poly.shape.type = ShapeType::Polygon;
  for (Point2 v : {Point2{-1.0, -0.5}, Point2{1.0, -0.5}, Point2{0.0, 0.75}}) poly.shape.vertices.push_back(v);
  obstacles.push_back(poly);
  ObjectsBuffer buf;
  buf.fill(obstacles, 0.1, to_time(1.0));
  std::vector<Obstacle> back(kMaxObstacles);
  std::size_t n = 0;
  DecodeError err;
  ASSERT_TRUE(decode_objects(buf.msg(), 0.1, 31, {0.0, 0.0}, back, n, err)) << err.what << " " << err.index;
  ASSERT_EQ(n, obstacles.size());
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_EQ(back[k].id, obstacles[k].id);
    EXPECT_EQ(back[k].shape.type, obstacles[k].shape.type);
    EXPECT_EQ(back[k].current.x, obstacles[k].current.x);
    EXPECT_EQ(back[k].speed, obstacles[k].speed);
    EXPECT_EQ(back[k].prediction.size(), obstacles[k].prediction.empty() ? 0u : 31u);
    for (std::size_t i = 0; i < obstacles[k].prediction.size() && i < 31; ++i)
      EXPECT_NEAR(back[k].prediction[i].theta, obstacles[k].prediction[i].theta, 1e-14);
  }
  EXPECT_EQ(back[n - 2].shape.radius, 0.4);
  EXPECT_EQ(back[n - 1].shape.vertices.size(), 3u);
  EXPECT_EQ(back[n - 1].shape.vertices[2].y, 0.75);
}

TEST(MessageCodec, ObjectsResampleAnotherTimeStep) {
  Obstacle o;
  o.id = 1;
  for (int i = 0; i < 11; ++i) o.prediction.push_back({1.0 * i, 0.0, 0.0});  // 1 m per 0.2 s
  ObjectsBuffer buf;
  const std::vector<Obstacle> one{o};
  buf.fill(one, 0.2, to_time(0.0));
  std::vector<Obstacle> back(kMaxObstacles);
  std::size_t n = 0;
  DecodeError err;
  ASSERT_TRUE(decode_objects(buf.msg(), 0.1, 31, {0.0, 0.0}, back, n, err));
  EXPECT_DOUBLE_EQ(back[0].prediction[3].x, 1.5);
  EXPECT_DOUBLE_EQ(back[0].prediction[30].x, 10.0);  // held beyond the path's end
}

TEST(MessageCodec, OfMoreObjectsThanFitTheNearestToTheEgoAreKept) {
  // kMaxObstacles + 3 objects on a line, 10 m apart, the ego at the first: the three at the
  // far end are left out, the rest kept in their order.
  std::vector<Obstacle> many(kMaxObstacles + 3);
  for (std::size_t k = 0; k < many.size(); ++k) {
    many[k].id = static_cast<int>(k);
    many[k].current = {10.0 * static_cast<double>(k), 0.0, 0.0};
  }
  ObjectsBuffer buf;
  buf.fill(many, 0.1, to_time(0.0));
  std::vector<Obstacle> back(kMaxObstacles);
  std::size_t n = 0;
  DecodeError err;
  ASSERT_TRUE(decode_objects(buf.msg(), 0.1, 31, {0.0, 0.0}, back, n, err)) << err.what;
  ASSERT_EQ(n, kMaxObstacles);
  for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(back[k].id, static_cast<int>(k));  // the 3 farthest out
  // Seen from the far end, the 3 nearest the start are the ones left out.
  const double far = 10.0 * static_cast<double>(many.size() - 1);
  ASSERT_TRUE(decode_objects(buf.msg(), 0.1, 31, {far, 0.0}, back, n, err));
  ASSERT_EQ(n, kMaxObstacles);
  EXPECT_EQ(back[0].id, 3);
  EXPECT_EQ(back[n - 1].id, static_cast<int>(many.size() - 1));
}

TEST(MessageCodec, ObjectsRejectShapesAndNaN) {
  ObjectsBuffer buf;
  std::vector<Obstacle> back(kMaxObstacles);
  std::size_t n = 0;
  DecodeError err;
  std::vector<Obstacle> one(1);
  one[0].shape.length = kNaN;
  buf.fill(one, 0.1, to_time(0.0));
  EXPECT_FALSE(decode_objects(buf.msg(), 0.1, 31, {0.0, 0.0}, back, n, err));
  EXPECT_STREQ(err.what, "objects[i].shape.dimensions of a box must be in (0, 1000) m");
  EXPECT_EQ(err.index, 0);
  one[0] = Obstacle{};
  one[0].prediction.push_back({kNaN, 0.0, 0.0});
  buf.fill(one, 0.1, to_time(0.0));
  EXPECT_FALSE(decode_objects(buf.msg(), 0.1, 31, {0.0, 0.0}, back, n, err));
  EXPECT_STREQ(err.what, "objects[i] predicted path pose is not finite");
}

TEST(MessageCodec, ReferenceAppliesSettingsAndRejectsBadPaths) {
  PlannerConfig cfg;
  cfg.horizon.dt = 0.04;
  cfg.reference.smoothing_length = 8.0;
  cfg.reference.keep_curves = false;
  ReferenceBuffer buf;
  const std::vector<Point2> line{{0.0, 0.0}, {50.0, 0.0}, {100.0, 0.0}};
  buf.fill(line, {}, {}, cfg, to_time(0.0));
  ReferenceInput in;
  DecodeError err;
  ASSERT_TRUE(decode_reference(buf.msg(), PlannerConfig{}, in, err)) << err.what;
  EXPECT_EQ(in.centre.size(), 3u);
  EXPECT_EQ(in.config.horizon.dt, 0.04);
  EXPECT_EQ(in.config.reference.smoothing_length, 8.0);
  EXPECT_FALSE(in.config.reference.keep_curves);
  ReferencePathMsg m = buf.msg();
  m.smoothing_length_m = -1.0;  // negative: the node's own value
  m.keep_curves = 255;
  ASSERT_TRUE(decode_reference(m, PlannerConfig{}, in, err));
  EXPECT_EQ(in.config.reference.smoothing_length, PlannerConfig{}.reference.smoothing_length);
  EXPECT_EQ(in.config.reference.keep_curves, PlannerConfig{}.reference.keep_curves);
  m.keep_curves = 2;  // neither a switch nor "the node's value"
  EXPECT_FALSE(decode_reference(m, PlannerConfig{}, in, err));
  EXPECT_NE(std::string(err.what).find("keep_curves must be 0, 1 or 255"), std::string::npos) << err.what;
  m.keep_curves = 255;
  // A boundary may have breaks (NaN in x and y), the centre line may not.
  std::vector<PointMsg> bound{{0.0, 2.0, 0.0}, {kNaN, kNaN, 0.0}, {60.0, 2.0, 0.0}, {100.0, 2.0, 0.0}};
  bind_sequence(m.left_bound, bound.data(), bound.size(), bound.size());
  ASSERT_TRUE(decode_reference(m, PlannerConfig{}, in, err)) << err.what;
  EXPECT_EQ(in.left.size(), 4u);
  bound[1].y = 0.0;
  EXPECT_FALSE(decode_reference(m, PlannerConfig{}, in, err));
  EXPECT_STREQ(err.what, "reference.left_bound point is infinite or half NaN (a break is NaN in x and y)");
  m.left_bound._length = 0;
  m.centre_line._length = 1;
  EXPECT_FALSE(decode_reference(m, PlannerConfig{}, in, err));
  EXPECT_STREQ(err.what, "reference.centre_line needs at least 2 points");
  m.centre_line._length = 3;
  m.centre_line._buffer[1].y = kNaN;
  EXPECT_FALSE(decode_reference(m, PlannerConfig{}, in, err));
  EXPECT_STREQ(err.what, "reference.centre_line point is not finite");
  EXPECT_EQ(err.index, 1);
}

}  // namespace
}  // namespace rtplan::dds
