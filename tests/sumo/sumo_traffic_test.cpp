// SUMO's traffic in process (issue 41, sumo/sumo_traffic.hpp): frames, one simulation per
// process, vehicles that react to the ego, and a whole run among them (sumo/sumo_run.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "commonroad/loader.hpp"
#include "sim/polygon_judge.hpp"
#include "sumo/sumo_run.hpp"
#include "sumo/sumo_traffic.hpp"

namespace rtplan::sumo {
namespace {

const std::string kInteractive = RTPLAN_SHARED_INTERACTIVE;  // ../shared/scenarios-interactive

InteractiveScenario aachen() { return read_interactive(kInteractive + "/DEU_Aachen-2_1_I-1"); }

TEST(SumoFrames, CompassDegreesAndHeadings) {
  EXPECT_NEAR(heading_of_sumo_angle(0.0), 0.5 * std::numbers::pi, 1e-12);  // north
  EXPECT_NEAR(heading_of_sumo_angle(90.0), 0.0, 1e-12);                    // east
  EXPECT_NEAR(heading_of_sumo_angle(180.0), -0.5 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(std::fabs(heading_of_sumo_angle(270.0)), std::numbers::pi, 1e-12);
  for (const double theta : {-3.0, -1.0, 0.0, 0.7, 3.1})
    EXPECT_NEAR(heading_of_sumo_angle(sumo_angle_of_heading(theta)), theta, 1e-12) << theta;
  EXPECT_GE(sumo_angle_of_heading(-3.0), 0.0);
  EXPECT_LT(sumo_angle_of_heading(-3.0), 360.0);
}

TEST(SumoTraffic, OneSimulationPerProcess) {
  if (!std::filesystem::exists(kInteractive)) GTEST_SKIP() << "no shared interactive scenarios";
  const InteractiveScenario sc = aachen();
  SumoTraffic first(sc);
  EXPECT_THROW(SumoTraffic second(sc), SumoError);
}

TEST(SumoTraffic, ABadConfigurationIsSumosErrorNamingTheFile) {
  if (!std::filesystem::exists(kInteractive)) GTEST_SKIP() << "no shared interactive scenarios";
  InteractiveScenario sc = aachen();
  sc.sumo_config = "/nonexistent/x.sumo.cfg";
  try {
    SumoTraffic t(sc);
    FAIL() << "no error";
  } catch (const SumoError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.sumo.cfg: SUMO:"), std::string::npos) << e.what();
  }
  SumoTraffic again(aachen());  // the failed start left no simulation behind
  EXPECT_FALSE(again.vehicles().empty());
}

/// The vehicle nearest to (x, y), or nullptr.
const SumoVehicle* find(const std::vector<SumoVehicle>& all, const std::string& id) {
  for (const SumoVehicle& v : all)
    if (v.id == id) return &v;
  return nullptr;
}

TEST(SumoTraffic, AVehicleBrakesForAStandingEgoInItsLane) {
  if (!std::filesystem::exists(kInteractive)) GTEST_SKIP() << "no shared interactive scenarios";
  // A vehicle below 15 m/s that drives straight on for 40 m and more in 4 s without the
  // ego, again with the ego standing 40 m ahead of it on its way (room to stop at SUMO's
  // deceleration): it must drive less far and stay behind.
  const InteractiveScenario sc = aachen();
  std::string id;
  SumoVehicle start{};
  double free_run = 0.0;
  {
    SumoTraffic t(sc);
    const std::vector<SumoVehicle> before = t.vehicles();
    for (int k = 0; k < 40; ++k) t.step();
    const std::vector<SumoVehicle> after = t.vehicles();
    for (const SumoVehicle& v : before) {
      const SumoVehicle* end = find(after, v.id);
      if (end == nullptr) continue;
      const double run = std::hypot(end->x - v.x, end->y - v.y);
      const double turn = std::fabs(std::remainder(end->theta - v.theta, 2.0 * std::numbers::pi));
      if (v.v < 15.0 && turn < 0.05 && run > 40.0 && run > free_run) free_run = run, start = v, id = v.id;
    }
    ASSERT_FALSE(id.empty()) << "no vehicle drives straight on for 40 m";
  }
  SumoTraffic t(sc);
  const EgoPose ego{start.x + 40.0 * std::cos(start.theta), start.y + 40.0 * std::sin(start.theta), start.theta, 0.0};
  t.add_ego(ego, 4.5, 1.8);
  double gap = 1e9;
  const SumoVehicle* end = nullptr;
  std::vector<SumoVehicle> now;
  for (int k = 0; k < 40; ++k) {
    t.move_ego(ego);
    t.step();
    now = t.vehicles();
    end = find(now, id);
    ASSERT_NE(end, nullptr) << k;
    const auto a = sim::footprint_corners(ego.x, ego.y, ego.theta, 4.5, 1.8);
    const auto b = sim::footprint_corners(end->x, end->y, end->theta, end->length, end->width);
    gap = std::min(gap, sim::polygon_distance(a, b));
  }
  const double braked_run = std::hypot(end->x - start.x, end->y - start.y);
  EXPECT_LT(braked_run, free_run - 5.0) << "free " << free_run << " m, with the ego ahead " << braked_run << " m";
  EXPECT_GT(gap, 0.0);
}

TEST(SumoRun, ThePlannerDrivesAmongSumosVehiclesToTheGoal) {
  if (!std::filesystem::exists(kInteractive)) GTEST_SKIP() << "no shared interactive scenarios";
  const InteractiveScenario isc = read_interactive(kInteractive + "/DEU_Cologne-63_5_I-1");
  commonroad::Scenario sc = commonroad::load_scenario(isc.commonroad);
  sc.name = isc.name;
  const sim::MultiAgentRun m = run_among_sumo(isc, sc, 0, sim::SimOptions{});
  EXPECT_EQ(m.ego.outcome, sim::RunOutcome::GoalReached) << m.ego.message;
  ASSERT_TRUE(m.ego.traffic.has_value());
  const sim::TrafficReport& t = *m.ego.traffic;
  EXPECT_EQ(t.seed, 848);
  EXPECT_GT(t.vehicles, 20u);
  EXPECT_EQ(t.teleported.size(), 0u);
  EXPECT_EQ(t.ego_insertions, 1);
  // The scene holds SUMO's vehicles only, with ids above the file's, each driven from its
  // first step on without a gap; the ego's steps meet none of them.
  std::size_t dynamic = 0;
  for (const commonroad::Obstacle& o : m.scene.obstacles) {
    if (!o.dynamic) continue;
    ++dynamic;
    EXPECT_GT(o.id, sc.problems[0].id);
    for (std::size_t k = 0; k < o.trajectory.size(); ++k) EXPECT_EQ(o.trajectory[k].step, o.initial.step + 1 + static_cast<int>(k));
  }
  EXPECT_EQ(dynamic, t.vehicles);
  for (std::size_t k = 0; k < m.ego.ego.size(); ++k)
    for (const commonroad::Obstacle& o : m.scene.obstacles)
      for (const auto& poly : o.occupied_at(static_cast<int>(k))) {
        const sim::EgoSample& e = m.ego.ego[k];
        EXPECT_GT(sim::polygon_distance(sim::footprint_corners(e.x, e.y, e.theta, m.ego.config.vehicle.length, m.ego.config.vehicle.width), poly), 0.0)
            << "step " << k << " obstacle " << o.id;
      }
}

}  // namespace
}  // namespace rtplan::sumo
