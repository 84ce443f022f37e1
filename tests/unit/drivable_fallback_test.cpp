// The fallback and emergency plans are trajectories the car can drive: every step within
// the friction circle (as a judge measures it between two states), the steering angle and
// the steering rate, at highway speed with obstacles appearing close ahead and beside.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <span>

#include "rtplan/planner.hpp"
#include "rtplan/portable_math.hpp"
#include "rtplan/steered_stop.hpp"
#include "rtplan/trajectory_verifier.hpp"
#include "support/test_paths.hpp"

namespace rtplan {
namespace {

/// Checks every step of `t` against the limits of `vehicle` on a grid of dt [s].
void expect_drivable(const Trajectory& t, const VehicleParams& vehicle, double dt) {
  const FeasibilityLimits lim = FeasibilityLimits::from(vehicle, dt);
  ASSERT_GE(t.size(), 2u);
  for (std::size_t i = 1; i < t.size(); ++i) {
    EXPECT_LE(step_acceleration(t[i - 1], t[i]), vehicle.friction_max * (1.0 + 1e-9)) << "step " << i;
    EXPECT_LE(std::fabs(t[i].kappa), lim.kappa_max * (1.0 + 1e-9)) << "step " << i;
    EXPECT_GE(t[i].v, 0.0) << "step " << i;
    // The steering rate from step 2 on (step 0 is the measured state, it carries its own).
    if (i >= 2) {
      EXPECT_LE(std::fabs(t[i].kappa - t[i - 1].kappa), lim.kappa_step_max * (1.0 + 1e-9)) << "step " << i;
    }
  }
}

Obstacle box(double x, double y, double speed, double length = 4.5, double width = 1.8) {
  Obstacle o;
  o.current = {x, y, 0.0};
  o.speed = speed;
  o.shape.length = length;
  o.shape.width = width;
  return o;
}

struct Highway : ::testing::Test {
  std::unique_ptr<Planner> planner = std::make_unique<Planner>();
  std::unique_ptr<PlannerOutput> out = std::make_unique<PlannerOutput>();
  PlannerConfig config{};
  void SetUp() override { ASSERT_EQ(planner->init(config, test::straight_path(600.0)), PlanStatus::Ok); }
  /// One cycle at 30 m/s in the middle lane among `obs`.
  PlanStatus plan_at_30(std::span<const Obstacle> obs) {
    PlannerInput in;
    in.ego = {30.0, 0.0, 0.0, 30.0, 0.0, 0.0};
    in.desired_speed = 30.0;
    in.obstacles = obs;
    return planner->plan(in, *out);
  }
};

TEST_F(Highway, AStoppedCarCloseAheadAndOneBesideGiveADrivablePlan) {
  // 30 m/s; a stopped car 20 m ahead (braking takes 39 m), cars alongside on both sides
  // keeping pace: no plan avoids it, and none may ask more of the tyres than they have.
  const Obstacle obs[3] = {box(52.0, 0.0, 0.0), box(30.0, 3.5, 30.0), box(30.0, -3.5, 30.0)};
  const PlanStatus st = plan_at_30(obs);
  EXPECT_EQ(st, PlanStatus::Emergency) << to_string(st);
  EXPECT_GE(out->collision_step, 0);  // the collision that happens is reported
  expect_drivable(out->trajectory, config.vehicle, config.horizon.dt);
  // It brakes: the friction circle goes to slowing down, not to a swerve that cannot be driven.
  EXPECT_LT(out->trajectory.back().v, 30.0);
}

TEST_F(Highway, AStoppedCarFartherAheadWithBothSidesBlockedGivesADrivablePlan) {
  // Stopped car 45 m ahead: braking hard stops in time; beside, cars keeping pace block
  // both lanes. Whatever stops the car (a candidate or the fallback) stays within the
  // friction circle.
  const Obstacle obs[3] = {box(80.0, 0.0, 0.0), box(30.0, 3.5, 30.0), box(30.0, -3.5, 30.0)};
  const PlanStatus st = plan_at_30(obs);
  ASSERT_TRUE(is_outcome(st)) << to_string(st);
  EXPECT_EQ(out->collision_step, -1);
  expect_drivable(out->trajectory, config.vehicle, config.horizon.dt);
}

TEST(SteeredFallback, WhenNoBrakingProfileIsDrivableTheSteeredStopIs) {
  // At 30 m/s, 0.5 m off the path and heading 0.08 rad away from it, with the lateral
  // motion asked to settle within 0.3 s: every braking profile's lateral settling needs
  // more than the steering rate and the friction circle give; the steered stop, which
  // steers back at the rate limit, is drivable by construction.
  PlannerConfig config;
  config.fallback.settle_time = 0.3;
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  ASSERT_EQ(planner->init(config, test::straight_path(600.0)), PlanStatus::Ok);
  PlannerInput in;
  const double v = 30.0;
  in.ego = {30.0, 0.5, 0.08, v, 0.0, 0.0};
  in.desired_speed = v;
  const PlanStatus st = planner->brake(in, *out);
  EXPECT_EQ(st, PlanStatus::Fallback) << to_string(st);
  EXPECT_TRUE(out->fallback_steered);
  expect_drivable(out->trajectory, config.vehicle, config.horizon.dt);
  EXPECT_LT(out->trajectory.back().v, v);
  // Turning back towards the path, not away from it.
  EXPECT_LT(out->trajectory.back().theta, in.ego.theta);
}

TEST(SteeredStop, TracksTheCurveWithinTheFrictionCircleAndStops) {
  // A 60 m radius curve entered straight at 15 m/s: the curvature ramps up at the rate
  // limit, the braking takes what the friction circle leaves, the car stops near the lane.
  ReferencePath path;
  ErrorDetail e;
  ASSERT_EQ(path.init(test::circle_path(60.0, 2.0), ReferenceConfig{}, e), PlanStatus::Ok);
  VehicleParams vehicle;
  const FeasibilityLimits lim = FeasibilityLimits::from(vehicle, 0.1);
  SteeredStopSpec spec;
  spec.decel = 11.5;
  spec.settle_time = 3.0;
  spec.min_preview = vehicle.wheelbase;
  spec.dt = 0.1;
  spec.points = 31;
  spec.s_start = 5.0;
  const RefPoint r = path.eval(5.0);
  const CartesianState ego{r.x, r.y, r.theta, 15.0, 0.0, 0.0};
  Trajectory t;
  CandidateGeometry g;
  double d_abs[kMaxPoints];
  build_steered_stop(ego, path, lim, spec, t, g, d_abs);
  ASSERT_EQ(t.size(), 31u);
  expect_drivable(t, vehicle, 0.1);
  EXPECT_EQ(t.back().v, 0.0);
  EXPECT_LT(std::fabs(t.back().d), 0.5);
  EXPECT_GT(t[1].kappa, 0.0);  // steering into the curve
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_DOUBLE_EQ(g.x[i], t[i].x);
    EXPECT_DOUBLE_EQ(d_abs[i], std::fabs(t[i].d));
    EXPECT_NEAR(g.rel_cos[i] * g.rel_cos[i] + g.rel_sin[i] * g.rel_sin[i], 1.0, 1e-9);
  }
}

TEST(StepAcceleration, IsTheSpeedChangeAndTheTurnRateTimesTheMeanSpeedCombined) {
  const TrajectoryPoint a{0.0, 0.0, 0.0, 0.0, 20.0, 0.0, 0.0};
  TrajectoryPoint b{0.1, 2.0, 0.0, 0.03, 19.4, 0.0, 0.0};
  // a_lon = -6, a_lat = 19.7 * 0.3 = 5.91: 8.42 m/s^2.
  EXPECT_NEAR(step_acceleration(a, b), std::hypot(6.0, 19.7 * 0.3), 1e-9);
  b.t = 0.0;
  EXPECT_EQ(step_acceleration(a, b), 0.0);
}

}  // namespace
}  // namespace rtplan

#include <random>

#include "rtplan/default_scene.hpp"

namespace rtplan {
namespace {

TEST(DrivableCandidate, SeededASelectedPlanIsWithinTheFrictionCircleBetweenItsPointsToo) {
  // In and around the default road's 60 m curve near the grip's limit (15 to 30 m/s, asked
  // for 30), from measured states a little off the path's heading and curvature: the
  // selected candidate's points are within the circle, and so must be every step between
  // them, as the simulation's judge and the supervisor measure it (about 1 in 60 of these
  // selected plans was not, the first step most often).
  auto planner = std::make_unique<Planner>();
  auto out = std::make_unique<PlannerOutput>();
  PlannerConfig config{};
  config.sampling.v_max = 30.0;
  ASSERT_EQ(planner->init(config, default_reference_path()), PlanStatus::Ok);
  const double cap = config.vehicle.friction_max * (1.0 + VerifyTolerances{}.friction);
  std::mt19937 rng(2027);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int selected = 0, beyond = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    PlannerInput in = default_planner_input();
    const Pose p = default_road_pose(40.0 + 80.0 * u(rng), -1.0 + 2.0 * u(rng));
    in.ego = {p.x, p.y, p.theta + 0.1 * (u(rng) - 0.5), 15.0 + 15.0 * u(rng), -4.0 + 8.0 * u(rng), (u(rng) - 0.3) / 30.0};
    in.desired_speed = 30.0;
    if (planner->plan(in, *out) != PlanStatus::Ok) continue;
    ++selected;
    for (std::size_t i = 1; i < out->trajectory.size(); ++i) {
      if (step_acceleration(out->trajectory[i - 1], out->trajectory[i]) <= cap) continue;
      if (beyond++ == 0) ADD_FAILURE() << "trial " << trial << ", step " << i << ": beyond the friction circle";
    }
  }
  EXPECT_EQ(beyond, 0);
  EXPECT_GT(selected, 300);
}

}  // namespace
}  // namespace rtplan
