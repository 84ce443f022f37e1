// The simulation's obstacles and outputs at scale (issue 19 item 6): only obstacles that
// can matter in the horizon reach the planner, the plots leave out what lies outside their
// view, and a batch keeps each run's summary row, not its data.
#include <gtest/gtest.h>

#include <cmath>

#include "commonroad/loader.hpp"
#include "sim/closed_loop.hpp"
#include "sim/results.hpp"
#include "sim/scene_obstacles.hpp"
#include "sim/replay_run.hpp"
#include "viz/replay_html.hpp"

namespace rtplan::commonroad {
namespace {

const std::string kShipped = RTPLAN_SHIPPED_SCENARIOS;  // scenarios/ in the repository

/// A 4 x 2 m car at (x, y), standing, or recorded for 30 steps at speed v along +x.
Obstacle car(int id, double x, double y, double v = 0.0) {
  Obstacle o;
  o.id = id;
  o.dynamic = v != 0.0;
  o.shapes = {Shape{}};
  o.shapes[0].length = 4.0;
  o.shapes[0].width = 2.0;
  o.initial = {0, x, y, 0.0, v, 0.0, std::nullopt};
  if (o.dynamic)
    for (int k = 1; k <= 30; ++k) o.trajectory.push_back({k, x + v * 0.1 * k, y, 0.0, v, 0.0, std::nullopt});
  return o;
}

TEST(SceneObstacles, TheEgosOwnRecordingIsNoObstacleAlsoWhenItStartsEarlier) {
  // scenarios_lg_borregas_ave_59 records the ego as obstacle 999999 from step 0; its problem
  // starts at step 10, where the record is the initial state. It had been an obstacle, and
  // the ego stood inside it from the start.
  const Obstacle rec = car(999999, 0.0, 0.0, 5.0);  // at step 10: x = 5 m
  PlanningProblem pp;
  pp.initial = {10, 5.0, 0.0, 0.0, 5.0, 0.0, std::nullopt};
  EXPECT_TRUE(sim::is_ego_recording(rec, pp));
  pp.initial.step = 0;  // the problem starts at step 0 where the record is at x = 0
  pp.initial.x = 0.0;
  EXPECT_TRUE(sim::is_ego_recording(rec, pp));
  pp.initial.x = 0.5;  // half a metre from it: another vehicle
  EXPECT_FALSE(sim::is_ego_recording(rec, pp));
  pp.initial = {40, 5.0, 0.0, 0.0, 5.0, 0.0, std::nullopt};  // beyond its record
  EXPECT_FALSE(sim::is_ego_recording(rec, pp));
  const Obstacle parked = car(7, 5.0, 0.0);  // a static obstacle is never the ego
  pp.initial.step = 0;
  EXPECT_FALSE(sim::is_ego_recording(parked, pp));
}

TEST(SceneObstacles, AHeldObstacleStandsAtItsCurrentPoseInThePrediction) {
  // A car recorded along +x at 10 m/s; held (a multi-agent vehicle that yields), the
  // planner is told it stays where it is now, with no speed.
  Scenario s;
  s.obstacles = {car(7, 0.0, 10.0, 10.0), car(8, 0.0, -10.0, 10.0)};
  PlanningProblem pp;
  pp.initial.x = -100.0;
  sim::SceneObstacles scene(s, pp);
  scene.hold({7});
  const std::vector<rtplan::Obstacle> obs = scene.at(3, 6, {0.0, 0.0}, 100.0);
  ASSERT_EQ(obs.size(), 2u);
  for (const rtplan::Obstacle& o : obs) {
    ASSERT_EQ(o.prediction.size(), 6u) << o.id;
    const double expected_last = o.id == 7 ? 3.0 : 8.0;  // held: step 3's x at every point; else moving on
    EXPECT_NEAR(o.prediction[5].x, expected_last, 1e-12) << o.id;
    EXPECT_NEAR(o.prediction[0].x, 3.0, 1e-12) << o.id;
    EXPECT_EQ(o.speed, o.id == 7 ? 0.0 : 10.0) << o.id;
  }
  scene.hold({});
  EXPECT_NEAR(scene.at(3, 6, {0.0, 0.0}, 100.0)[0].prediction[5].x, 8.0, 1e-12);
}

TEST(SceneObstacles, BeyondItsRecordAnObstacleKeepsItsSpeed) {
  // Recorded at steps 0..5 along +x at 10 m/s; asked at step 3 for 6 poses: 3 recorded,
  // then 1, 2, 3 steps of 1 m beyond the last one (it left the recorded area, it did not stop).
  Scenario s;
  Obstacle o;
  o.id = 7;
  o.dynamic = true;
  o.shapes = {Shape{}};
  o.shapes[0].length = 4.0;
  o.shapes[0].width = 2.0;
  o.initial = {0, 0.0, 10.0, 0.0, 10.0, 0.0, std::nullopt};
  for (int k = 1; k <= 5; ++k) o.trajectory.push_back({k, static_cast<double>(k), 10.0, 0.0, 10.0, 0.0, std::nullopt});
  s.obstacles = {o};
  PlanningProblem pp;  // the ego far away, not this obstacle's recording
  pp.initial.x = -100.0;
  const std::vector<rtplan::Obstacle> obs = sim::SceneObstacles(s, pp).at(3, 6, {0.0, 0.0}, 100.0);
  ASSERT_EQ(obs.size(), 1u);
  ASSERT_EQ(obs[0].prediction.size(), 6u);
  const double expected_x[] = {3.0, 4.0, 5.0, 6.0, 7.0, 8.0};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(obs[0].prediction[i].x, expected_x[i], 1e-12) << i;
    EXPECT_NEAR(obs[0].prediction[i].y, 10.0, 1e-12) << i;
  }
  EXPECT_EQ(obs[0].id, 7);
}

TEST(SceneObstacles, OnlyObstaclesThatCanComeWithinReachInTheHorizonAreGiven) {
  Scenario s;
  s.dt = 0.1;
  // Reach 100 m over a 3 s horizon (31 poses), the ego at the origin; the car's radius is
  // hypot(2, 1) = 2.24 m.
  s.obstacles = {car(1, 101.0, 0.0),         // parked, 101 m away: its corner 98.8 m
                 car(2, 103.0, 0.0),         // parked, 100.8 m to its corner: out
                 car(3, 0.0, 160.0, -20.0),  // 160 m away, but 20 m/s x 3 s = 60 m nearer: in
                 car(4, 0.0, 170.0, 20.0),   // 170 m away and 60 m of reach: 107.8 m, out
                 car(5, 0.0, -160.0, 20.0)};  // as 3, but its record gives no velocity: in
  for (State& st : s.obstacles[4].trajectory) st.v = 0.0;
  s.obstacles[4].initial.v = 0.0;
  for (State& st : s.obstacles[4].trajectory) st.y = -160.0 + 20.0 * 0.1 * st.step;  // towards the ego
  PlanningProblem pp;
  pp.initial.x = -1000.0;  // no obstacle is the ego's recording
  const std::vector<rtplan::Obstacle> obs = sim::SceneObstacles(s, pp).at(0, 31, {0.0, 0.0}, 100.0);
  std::vector<int> ids;
  for (const rtplan::Obstacle& o : obs) ids.push_back(o.id);
  EXPECT_EQ(ids, (std::vector<int>{1, 3, 5}));
  // The judge's distance is exact: the nearest obstacle's footprint distance, whatever
  // the others.
  const sim::EgoSample ego{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  PlannerConfig cfg;
  const sim::Proximity near = sim::SceneObstacles(s, pp).proximity(0, ego, cfg);
  EXPECT_FALSE(near.collided);
  ASSERT_TRUE(near.distance.has_value());
  EXPECT_NEAR(*near.distance, 101.0 - 2.0 - cfg.vehicle.length / 2, 1e-9);
}

TEST(SceneOutputs, FarObstaclesLeaveThePlotsAsTheyWereAndTheRowKeepsTheSummary) {
  // The shipped scenario, and the same with 10,000 cars 300 m and more off the road, every
  // other one driving.
  const Scenario plain = load_scenario(kShipped + "/ZAM_Tjunction-1_42_T-1.xml");
  Scenario crowded = plain;
  for (int i = 0; i < 10000; ++i)
    crowded.obstacles.push_back(car(900000 + i, 300.0 + 3.0 * (i % 100), 300.0 + 3.0 * (i / 100), i % 2 ? 5.0 : 0.0));
  sim::SimResult a = sim::run_closed_loop(plain, 0, {});
  const sim::SimResult b = sim::run_closed_loop(crowded, 0, {});
  EXPECT_EQ(a.outcome, sim::RunOutcome::GoalReached);
  ASSERT_EQ(a.ego.size(), b.ego.size());
  for (std::size_t i = 0; i < a.ego.size(); ++i) EXPECT_EQ(a.ego[i].x, b.ego[i].x) << i;
  const PlannerConfig cfg;
  const int step = plain.problems[0].initial.step;
  const std::string page_a = host::replay_html(sim::replay_run(a, plain, step, cfg), plain);
  const std::string page_b = host::replay_html(sim::replay_run(b, crowded, step, cfg), crowded);
  // Drawn once or not at all: the page grows by its count of hidden obstacles, not by
  // 10,000 polygons a step (about 75 MB).
  EXPECT_LT(page_b.size(), page_a.size() + 100);
  EXPECT_NE(page_b.find("\"hidden\":10000"), std::string::npos);
  // What the page shows besides: each candidate's reason, the obstacles in view as tracks
  // (their predictions), the goal area and the chosen candidates' weighted cost terms.
  for (const char* key : {"\"reason_names\":[\"None\",\"OutsidePath\"", "\"reasons\":[[", "\"tracks\":[{\"id\":",
                          "\"goal\":{\"areas\":[[[", "\"cost_terms\":[{\"name\":\"ref\",\"values\":[",
                          "\"prediction_steps\":30"})
    EXPECT_NE(page_a.find(key), std::string::npos) << key;
  EXPECT_EQ(sim::snapshot_svg(a, plain, step, cfg).size(), sim::snapshot_svg(b, crowded, step, cfg).size());
  // A row without the run's data has the same summary.
  const std::string summary = sim::summary_json({a});
  sim::keep_summary_only(a);
  EXPECT_TRUE(a.ego.empty());
  EXPECT_TRUE(a.trace.empty());
  EXPECT_TRUE(a.cycle_candidates.empty());
  EXPECT_EQ(sim::summary_json({a}), summary);
  // Recorded inputs (--record-inputs) stay, with the path and bounds they ran on.
  sim::SimOptions rec;
  rec.record_cycles = 2;
  sim::SimResult c = sim::run_closed_loop(plain, 0, rec);
  const std::size_t path_points = c.reference.size();
  sim::keep_summary_only(c);
  EXPECT_EQ(c.recorded.size(), 2u);
  EXPECT_EQ(c.reference.size(), path_points);
  EXPECT_FALSE(c.left.empty());
  EXPECT_TRUE(c.ego.empty());
}

}  // namespace
}  // namespace rtplan::commonroad
