// The prediction model of one's own (issue 41, sim/lane_prediction.hpp): along the lane at
// the vehicle's offset and speed, braking to a stop, a hypothesis per branch at the first
// fork, a straight line off the lanes; and SceneObstacles handing it to the planner.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "box_obstacle.hpp"
#include "sim/lane_prediction.hpp"
#include "sim/scene_obstacles.hpp"

namespace rtplan::sim {
namespace {

using commonroad::Lanelet;
using commonroad::Scenario;
using commonroad::State;

/// A lanelet of width 3.5 m whose centre line is `centre`.
Lanelet lane(int id, std::vector<Point2> centre, std::vector<commonroad::LaneletId> successors = {}) {
  Lanelet l;
  l.id = id;
  for (std::size_t i = 0; i < centre.size(); ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i == 0 ? 1 : i;
    const double dx = centre[b].x - centre[a].x, dy = centre[b].y - centre[a].y, n = std::hypot(dx, dy);
    l.left.push_back({centre[i].x - 1.75 * dy / n, centre[i].y + 1.75 * dx / n});
    l.right.push_back({centre[i].x + 1.75 * dy / n, centre[i].y - 1.75 * dx / n});
  }
  l.center = std::move(centre);
  l.successors = std::move(successors);
  return l;
}

/// A quarter circle of radius r from (x0, 0) heading +x, turning left (sign +1) or right (-1).
std::vector<Point2> arc(double x0, double r, int sign) {
  std::vector<Point2> pts;
  for (int k = 0; k <= 20; ++k) {
    const double phi = 0.5 * std::numbers::pi * k / 20.0;
    pts.push_back({x0 + r * std::sin(phi), sign * r * (1.0 - std::cos(phi))});
  }
  return pts;
}

Scenario straight_road() {
  Scenario s;
  s.dt = 0.1;
  s.lanelets[1] = lane(1, {{0.0, 0.0}, {50.0, 0.0}}, {2});
  s.lanelets[2] = lane(2, {{50.0, 0.0}, {100.0, 0.0}});
  return s;
}

TEST(PredictedDistance, ConstantSpeedOrBrakingToAStandstill) {
  EXPECT_DOUBLE_EQ(predicted_distance(10.0, 0.0, 2.0), 20.0);
  EXPECT_DOUBLE_EQ(predicted_distance(10.0, 3.0, 2.0), 20.0);  // speeding up is not assumed to go on
  EXPECT_DOUBLE_EQ(predicted_distance(10.0, -5.0, 1.0), 7.5);
  EXPECT_DOUBLE_EQ(predicted_distance(10.0, -5.0, 5.0), 10.0);  // stopped after 2 s: v^2 / 2|a|
  EXPECT_DOUBLE_EQ(predicted_distance(0.0, -5.0, 5.0), 0.0);
}

TEST(LanePredictor, AlongTheLaneAtItsOffsetAcrossLaneletJoints) {
  const Scenario s = straight_road();
  const LanePredictor p(s);
  // 1 m left of the centre line, heading a little off the lane (0.2 rad), 10 m/s: it goes
  // on along the lane at its offset, into the successor.
  const auto futures = p.predict(State{0, 45.0, 1.0, 0.2, 10.0, 0.0, std::nullopt}, 31, 0.1);
  ASSERT_EQ(futures.size(), 1u);
  ASSERT_EQ(futures[0].size(), 31u);
  EXPECT_DOUBLE_EQ(futures[0][0].x, 45.0);  // the first pose is the state itself
  EXPECT_DOUBLE_EQ(futures[0][0].theta, 0.2);
  EXPECT_NEAR(futures[0][30].x, 75.0, 1e-9);
  EXPECT_NEAR(futures[0][30].y, 1.0, 1e-9);
  EXPECT_NEAR(futures[0][30].theta, 0.0, 1e-12);
}

TEST(LanePredictor, FollowsACurvedLane) {
  Scenario s;
  s.lanelets[1] = lane(1, arc(0.0, 20.0, +1));
  const LanePredictor p(s);
  // On the centre line at the start, 5 m/s for 2 s: 10 m along the arc (phi = 0.5 rad).
  const auto f = p.predict(State{0, 0.0, 0.0, 0.0, 5.0, 0.0, std::nullopt}, 21, 0.1);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NEAR(f[0][20].x, 20.0 * std::sin(0.5), 0.05);
  EXPECT_NEAR(f[0][20].y, 20.0 * (1.0 - std::cos(0.5)), 0.05);
  EXPECT_NEAR(f[0][20].theta, 0.5, 0.05);
}

TEST(LanePredictor, AForkAheadGivesOneHypothesisPerBranch) {
  Scenario s;
  s.lanelets[1] = lane(1, {{0.0, 0.0}, {20.0, 0.0}}, {3, 2});
  std::vector<Point2> left = arc(20.0, 15.0, +1), right = arc(20.0, 15.0, -1);
  s.lanelets[2] = lane(2, left);
  s.lanelets[3] = lane(3, right);
  const LanePredictor p(s);
  const auto f = p.predict(State{0, 10.0, 0.0, 0.0, 10.0, 0.0, std::nullopt}, 31, 0.1);
  ASSERT_EQ(f.size(), 2u);
  // In successor id order: 2 turns left, 3 right.
  EXPECT_GT(f[0][30].y, 5.0);
  EXPECT_LT(f[1][30].y, -5.0);
  // One hypothesis only where the settings allow one.
  PredictionSettings one;
  one.max_hypotheses = 1;
  EXPECT_EQ(LanePredictor(s, one).predict(State{0, 10.0, 0.0, 0.0, 10.0, 0.0, std::nullopt}, 31, 0.1).size(), 1u);
}

TEST(LanePredictor, AVehicleSpeedingUpAlsoGetsAFutureThatKeepsSpeedingUp) {
  // A follower closing in at 10 m/s and 2 m/s^2: at its speed (20 m in 2 s) and, as a second
  // hypothesis, still accelerating (24 m); one below speeding_accel gets the first only.
  const Scenario s = straight_road();
  const LanePredictor p(s);
  const auto f = p.predict(State{0, 10.0, 0.0, 0.0, 10.0, 2.0, std::nullopt}, 21, 0.1);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_NEAR(f[0][20].x, 30.0, 1e-9);
  EXPECT_NEAR(f[1][20].x, 34.0, 1e-9);
  EXPECT_EQ(p.predict(State{0, 10.0, 0.0, 0.0, 10.0, 0.3, std::nullopt}, 21, 0.1).size(), 1u);
}

TEST(LanePredictor, BrakingStopsStandingStaysAndOffTheLanesItGoesStraight) {
  const Scenario s = straight_road();
  const LanePredictor p(s);
  const auto braking = p.predict(State{0, 10.0, 0.0, 0.0, 10.0, -5.0, std::nullopt}, 31, 0.1);
  EXPECT_NEAR(braking[0][30].x, 20.0, 1e-9);  // 10 m to a standstill
  EXPECT_NEAR(braking[0][25].x, 20.0, 1e-9);
  const auto standing = p.predict(State{0, 10.0, 0.0, 0.0, 0.05, 0.0, std::nullopt}, 11, 0.1);
  EXPECT_DOUBLE_EQ(standing[0][10].x, 10.0);
  // Heading across the lane (90 degrees off it): no lane in its direction, straight on.
  const auto across = p.predict(State{0, 10.0, 0.0, 0.5 * std::numbers::pi, 4.0, 0.0, std::nullopt}, 11, 0.1);
  ASSERT_EQ(across.size(), 1u);
  EXPECT_NEAR(across[0][10].x, 10.0, 1e-12);
  EXPECT_NEAR(across[0][10].y, 4.0, 1e-12);
  // Against the lane's direction: the same.
  const auto wrong_way = p.predict(State{0, 10.0, 0.0, std::numbers::pi, 4.0, 0.0, std::nullopt}, 11, 0.1);
  EXPECT_NEAR(wrong_way[0][10].x, 6.0, 1e-12);
}

TEST(LanePredictor, SceneObstaclesHandThePlannerTheModelInsteadOfTheRecord) {
  // Recorded turning off the road (+y) at step 1; the model knows only step 0's state on
  // the lane and predicts it along the lane.
  Scenario s = straight_road();
  commonroad::Obstacle o = test::box_obstacle(9, "car", 4.0, 2.0, {0, 10.0, 0.0, 0.0, 10.0, 0.0, std::nullopt});
  for (int k = 1; k <= 10; ++k) o.trajectory.push_back({k, 10.0, 1.0 * k, 0.5 * std::numbers::pi, 10.0, 0.0, std::nullopt});
  s.obstacles = {o};
  commonroad::PlanningProblem pp;
  pp.initial.x = -50.0;
  SceneObstacles scene(s, pp);
  EXPECT_NEAR(scene.at(0, 11, {0.0, 0.0}, 200.0)[0].prediction[10].y, 10.0, 1e-12);  // the record
  const LanePredictor model(s);
  scene.predict_with(&model);
  const std::vector<rtplan::Obstacle> seen = scene.at(0, 11, {0.0, 0.0}, 200.0);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].id, 9);
  EXPECT_NEAR(seen[0].prediction[10].x, 20.0, 1e-9);
  EXPECT_NEAR(seen[0].prediction[10].y, 0.0, 1e-9);
}

}  // namespace
}  // namespace rtplan::sim
