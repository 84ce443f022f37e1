// The planner's own time step in scenarios of a finer one (highD's 0.04 s): the plan is
// sampled between its points, the recorded obstacles between their steps, and the
// horizon stays the configured one.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "commonroad/drivable_bounds.hpp"
#include "commonroad/loader.hpp"
#include "commonroad/polyline.hpp"
#include "rtplan/trajectory_verifier.hpp"
#include "sim/closed_loop.hpp"
#include "sim/plan_sample.hpp"
#include "sim/scene_obstacles.hpp"

namespace rtplan::commonroad {
namespace {

const std::string kShipped = RTPLAN_SHIPPED_SCENARIOS;  // scenarios/ in the repository

/// A plan along a circle of radius r at speed v from (0, -r), heading +x, points dt apart.
Trajectory arc(double r, double v, double dt, std::size_t points) {
  Trajectory t;
  for (std::size_t i = 0; i < points; ++i) {
    const double time = static_cast<double>(i) * dt, phi = v * time / r;
    TrajectoryPoint p;
    p.t = time;
    p.x = r * std::sin(phi);
    p.y = -r * std::cos(phi);
    p.theta = std::remainder(phi, 2.0 * std::numbers::pi);
    p.v = v;
    p.kappa = 1.0 / r;
    t.push_back(p);
  }
  return t;
}

TEST(PlanSample, AtAPointItIsThatPointAndBeyondTheEndTheLast) {
  const Trajectory t = arc(20.0, 10.0, 0.1, 31);
  const TrajectoryPoint p = sim::plan_at(t, t[3].t);
  EXPECT_EQ(p.x, t[3].x);
  EXPECT_EQ(p.y, t[3].y);
  EXPECT_EQ(sim::plan_at(t, -1.0).x, t[0].x);
  EXPECT_EQ(sim::plan_at(t, 99.0).x, t[30].x);
}

TEST(PlanSample, BetweenPointsItFollowsTheCurveTheSpeedsDrive) {
  // On a 20 m circle at 10 m/s (5 m/s^2 sideways): at any time between the 0.1 s points
  // the sample lies on the circle within a millimetre, at the arc's own angle; a linear
  // blend of the points would cut the chord, 6 mm inside.
  const double r = 20.0, v = 10.0;
  const Trajectory t = arc(r, v, 0.1, 31);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> when(0.0, 3.0);
  for (int k = 0; k < 500; ++k) {
    const double time = when(rng);
    const TrajectoryPoint p = sim::plan_at(t, time);
    const double phi = v * time / r;
    EXPECT_NEAR(p.x, r * std::sin(phi), 1e-3) << time;
    EXPECT_NEAR(p.y, -r * std::cos(phi), 1e-3) << time;
    EXPECT_NEAR(std::remainder(p.theta - phi, 2.0 * std::numbers::pi), 0.0, 1e-9) << time;
    EXPECT_NEAR(p.v, v, 1e-12);
    EXPECT_NEAR(p.t, time, 1e-15);
  }
}

TEST(PlanSample, TheHeadingTurnsTheShortWayAcrossPi) {
  Trajectory t;
  TrajectoryPoint a, b;
  a.theta = std::numbers::pi - 0.1;
  b.t = 0.1;
  b.theta = -std::numbers::pi + 0.1;
  t.push_back(a);
  t.push_back(b);
  const double mid = sim::plan_at(t, 0.05).theta;
  EXPECT_NEAR(std::fabs(mid), std::numbers::pi, 1e-12);  // through pi, not through 0
}

TEST(PlanningStep, TheConfiguredStepWhereTheScenariosIsFinerElseTheScenarios) {
  EXPECT_EQ(sim::planning_step(0.04, 0.1), 0.1);
  EXPECT_EQ(sim::planning_step(0.1, 0.1), 0.1);
  EXPECT_EQ(sim::planning_step(0.2, 0.1), 0.2);
}

TEST(SceneObstacles, PredictedEveryPlanningStepTheRecordIsInterpolatedBetweenItsSteps) {
  // Recorded every 0.04 s for 10 steps along +x at 10 m/s (0.4 m a step); predicted every
  // 0.1 s from step 2: x = 0.8 + 1.0 i while recorded (to 3.6 m at step 9), then on at 10 m/s.
  Scenario s;
  s.dt = 0.04;
  Obstacle o;
  o.id = 3;
  o.dynamic = true;
  o.shapes = {Shape{}};
  o.shapes[0].length = 4.0;
  o.shapes[0].width = 2.0;
  o.initial = {0, 0.0, 5.0, 0.0, 10.0, 0.0, std::nullopt};
  for (int k = 1; k <= 9; ++k) o.trajectory.push_back({k, 0.4 * k, 5.0, 0.0, 10.0, 0.0, std::nullopt});
  s.obstacles = {o};
  PlanningProblem pp;
  pp.initial.x = -100.0;
  sim::SceneObstacles scene(s, pp);
  scene.predict_every(0.1);
  const std::vector<rtplan::Obstacle> obs = scene.at(2, 6, {0.0, 0.0}, 100.0);
  ASSERT_EQ(obs.size(), 1u);
  ASSERT_EQ(obs[0].prediction.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(obs[0].prediction[i].x, 0.8 + 1.0 * static_cast<double>(i), 1e-9) << i;
    EXPECT_NEAR(obs[0].prediction[i].y, 5.0, 1e-12) << i;
  }
}

/// `sc` recorded at a step of `dt` instead: every recorded trajectory sampled there (on the
/// line between its states), the goals' times and the problems' first steps moved with it.
Scenario at_step(const Scenario& sc, double dt) {
  Scenario out = sc;
  const double k = sc.dt / dt;
  out.dt = dt;
  for (Obstacle& o : out.obstacles) {
    if (o.trajectory.empty()) continue;
    std::vector<State> all = {o.initial};
    all.insert(all.end(), o.trajectory.begin(), o.trajectory.end());
    o.initial.step = static_cast<int>(std::lround(o.initial.step * k));
    o.trajectory.clear();
    const int last = static_cast<int>(std::floor(all.back().step * k + 1e-9));
    std::size_t j = 0;
    for (int step = o.initial.step + 1; step <= last; ++step) {
      const double old = step / k;
      while (j + 2 < all.size() && all[j + 1].step < old) ++j;
      const State &a = all[j], &b = all[j + 1];
      const double u = (old - a.step) / (b.step - a.step);
      o.trajectory.push_back({step, a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), a.theta + u * (b.theta - a.theta),
                              a.v + u * (b.v - a.v), a.a + u * (b.a - a.a), std::nullopt});
    }
  }
  for (PlanningProblem& p : out.problems) {
    p.initial.step = static_cast<int>(std::lround(p.initial.step * k));
    for (GoalState& g : p.goals)
      if (g.time) g.time = Interval{std::round(g.time->lo * k), std::round(g.time->hi * k)};
  }
  return out;
}

TEST(ClosedLoop, AtAFinerScenarioStepThePlannerStillSeesItsHorizonAhead) {
  // The shipped follower file recorded at 0.04 s: the planner plans at its configured
  // 0.1 s, 3 s ahead (at the scenario's step, 30 steps would see 1.2 s), and the car moves
  // 0.04 s along each plan, as its speeds drive it.
  const Scenario fine = at_step(load_scenario(kShipped + "/ZAM_Follower-1_1_T-1.xml"), 0.04);
  const sim::SimResult r = sim::run_closed_loop(fine, 0, {});
  EXPECT_EQ(r.outcome, sim::RunOutcome::GoalReached) << r.message;
  EXPECT_EQ(r.config.horizon.dt, 0.1);
  ASSERT_FALSE(r.plans.empty());
  ASSERT_FALSE(r.plans[0].empty());
  EXPECT_NEAR(r.plans[0][0][r.plans[0][0].size() - 1].t, 3.0, 1e-9);
  ASSERT_GT(r.ego.size(), 100u);
  for (std::size_t i = 1; i < r.ego.size(); ++i) {
    const auto& a = r.ego[i - 1];
    const auto& b = r.ego[i];
    EXPECT_NEAR(b.t - a.t, 0.04, 1e-9);
    EXPECT_LT(motion_excess({a.t, a.x, a.y, a.theta, a.v, a.a, a.kappa}, {b.t, b.x, b.y, b.theta, b.v, b.a, b.kappa}), 0.0) << i;
  }
}

}  // namespace
}  // namespace rtplan::commonroad

namespace rtplan::commonroad {
namespace {

TEST(Polyline, SimplifiedKeepsTheEndsAndEveryPointWithinTheTolerance) {
  // A gentle sine (a 125 m wave) drawn every 0.1 m: simplified within 1 cm, far fewer points, none of the
  // originals farther than 1 cm from the result, its ends the same.
  std::vector<Point2> pts;
  for (int i = 0; i <= 2000; ++i) pts.push_back({0.1 * i, 3.0 * std::sin(0.005 * i)});
  const std::vector<Point2> s = simplified(pts, 0.01);
  EXPECT_LT(s.size(), pts.size() / 5);
  EXPECT_EQ(s.front().x, pts.front().x);
  EXPECT_EQ(s.back().x, pts.back().x);
  for (const Point2& p : pts) EXPECT_LE(polyline_distance(p, s), 0.01 + 1e-12) << p.x;
  const std::vector<Point2> line{{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  EXPECT_EQ(simplified(line, 0.0).size(), 2u);  // a straight run needs its ends only
}

TEST(DrivableBounds, ABoundBeyondTheCapacityIsSimplifiedPieceByPieceAndOneWithinItIsKept) {
  // Two pieces, broken by a NaN point, 1,500 points in all on gentle curves: fitted to 200,
  // the break stays between them and no point moves farther than the largest tolerance.
  std::vector<Point2> bound;
  for (int i = 0; i < 700; ++i) bound.push_back({0.5 * i, 2.0 * std::sin(0.01 * i)});
  bound.push_back({std::nan(""), std::nan("")});
  for (int i = 0; i < 799; ++i) bound.push_back({400.0 + 0.5 * i, 1.0 + std::cos(0.02 * i)});
  std::vector<Point2> fitted = bound;
  fit_bound_to_capacity(fitted, 200);
  ASSERT_LE(fitted.size(), 200u);
  std::size_t breaks = 0, at = 0;
  for (std::size_t i = 0; i < fitted.size(); ++i)
    if (std::isnan(fitted[i].x)) ++breaks, at = i;
  ASSERT_EQ(breaks, 1u);
  const std::vector<Point2> first(fitted.begin(), fitted.begin() + static_cast<long>(at));
  const std::vector<Point2> second(fitted.begin() + static_cast<long>(at) + 1, fitted.end());
  for (int i = 0; i < 700; ++i) EXPECT_LE(polyline_distance(bound[static_cast<std::size_t>(i)], first), kMaxBoundTolerance) << i;
  for (std::size_t i = 701; i < bound.size(); ++i) EXPECT_LE(polyline_distance(bound[i], second), kMaxBoundTolerance) << i;
  std::vector<Point2> small(bound.begin(), bound.begin() + 100);
  const std::vector<Point2> before = small;
  fit_bound_to_capacity(small, 200);
  EXPECT_EQ(small.size(), before.size());  // within the capacity: as it was
}

}  // namespace
}  // namespace rtplan::commonroad
