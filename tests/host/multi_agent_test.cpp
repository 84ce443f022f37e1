#include "sim/multi_agent.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "commonroad/loader.hpp"
#include "sim/agent_results.hpp"
#include "sim/results.hpp"

namespace rtplan::sim {
namespace {

namespace fs = std::filesystem;
const std::string kTjunction = std::string(RTPLAN_SHIPPED_SCENARIOS) + "/ZAM_Tjunction-1_42_T-1.xml";

SimOptions with_agents(AgentSelection sel = {}) {
  SimOptions o;
  o.agents = sel;
  return o;
}

void expect_same_states(const std::vector<EgoSample>& a, const std::vector<EgoSample>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x) << what << " " << i;
    EXPECT_EQ(a[i].y, b[i].y) << what << " " << i;
    EXPECT_EQ(a[i].v, b[i].v) << what << " " << i;
  }
}

TEST(MultiAgent, EveryCarOfTheTjunctionDrivesToItsGoalAndTheRunRepeatsBitForBit) {
  const commonroad::Scenario sc = commonroad::load_scenario(kTjunction);
  const MultiAgentRun a = run_multi_agent(sc, 0, with_agents());
  EXPECT_EQ(a.ego.outcome, RunOutcome::GoalReached) << a.ego.message;
  ASSERT_EQ(a.ego.agents.size(), 5u);  // the file's five cars
  for (const AgentResult& x : a.ego.agents) {
    EXPECT_TRUE(x.driven) << x.id << ": " << x.message;
    EXPECT_EQ(x.outcome, RunOutcome::GoalReached) << x.id << ": " << x.message;
    EXPECT_EQ(x.states.size(), static_cast<std::size_t>(x.steps) + 1) << x.id;
  }
  ASSERT_TRUE(a.ego.throughput.has_value());
  EXPECT_EQ(a.ego.throughput->vehicles, 6u);
  EXPECT_GT(a.ego.throughput->candidates, a.ego.throughput->vehicle_cycles);
  // The scene as it happened: each agent's obstacle follows its driven states.
  for (const AgentResult& x : a.ego.agents) {
    const auto it = std::find_if(a.scene.obstacles.begin(), a.scene.obstacles.end(), [&](const auto& o) { return o.id == x.id; });
    ASSERT_NE(it, a.scene.obstacles.end());
    const auto last = it->at(x.first_step + x.steps);
    ASSERT_TRUE(last.has_value()) << x.id;
    EXPECT_EQ(last->x, x.states.back().x) << x.id;
  }
  EXPECT_EQ(a.scene.obstacles.size(), sc.obstacles.size());  // the ego's stand-in is gone again
  const MultiAgentRun b = run_multi_agent(sc, 0, with_agents());
  expect_same_states(a.ego.ego, b.ego.ego, "ego");
  for (std::size_t i = 0; i < a.ego.agents.size(); ++i)
    expect_same_states(a.ego.agents[i].states, b.ego.agents[i].states, "agent " + std::to_string(a.ego.agents[i].id));
}

TEST(MultiAgent, WithoutADrivenAgentTheEgoDrivesAsWithRecordedTraffic) {
  const commonroad::Scenario sc = commonroad::load_scenario(kTjunction);
  AgentSelection none;
  none.kind = AgentSelection::Kind::Ids;
  none.ids = {424242};  // no such obstacle: every obstacle stays recorded
  const MultiAgentRun m = run_multi_agent(sc, 0, with_agents(none));
  const SimResult recorded = run_closed_loop(sc, 0, {});
  expect_same_states(m.ego.ego, recorded.ego, "ego");
  EXPECT_EQ(m.ego.outcome, recorded.outcome);
  ASSERT_EQ(m.ego.agents.size(), 1u);
  EXPECT_FALSE(m.ego.agents[0].driven);
  EXPECT_EQ(m.ego.agents[0].message, "no dynamic obstacle with this id");
}

TEST(MultiAgent, TheNearestAreChosenAndOnlyVehiclesWithOneBoxAndARecordDrive) {
  const commonroad::Scenario sc = commonroad::load_scenario(kTjunction);
  AgentSelection two;
  two.kind = AgentSelection::Kind::Nearest;
  two.count = 2;
  const MultiAgentRun m = run_multi_agent(sc, 0, with_agents(two));
  ASSERT_EQ(m.ego.agents.size(), 2u);
  const auto& pp = sc.problems[0].initial;
  std::vector<double> d;
  for (const auto& o : sc.obstacles)
    if (o.dynamic) d.push_back(std::hypot(o.initial.x - pp.x, o.initial.y - pp.y));
  std::sort(d.begin(), d.end());
  for (const AgentResult& a : m.ego.agents) {
    const auto& o = *std::find_if(sc.obstacles.begin(), sc.obstacles.end(), [&](const auto& x) { return x.id == a.id; });
    EXPECT_LE(std::hypot(o.initial.x - pp.x, o.initial.y - pp.y), d[1]) << a.id;
  }
  commonroad::Obstacle o = sc.obstacles[0];
  const AgentSelection sel;
  EXPECT_EQ(agent_refusal(o, sel), "");
  o.type = "pedestrian";
  EXPECT_EQ(agent_refusal(o, sel), "a pedestrian, not a car, truck, bus or motorcycle");
  o.type = "truck";
  o.shapes.push_back(o.shapes[0]);
  EXPECT_EQ(agent_refusal(o, sel), "its shape is not one rectangle about its position");
  o.shapes.pop_back();
  o.trajectory.resize(3);
  EXPECT_EQ(agent_refusal(o, sel), "its record has 3 steps, fewer than 10");
}

TEST(MultiAgent, TheFirstToWhereTwoPlansCrossGoesFirstAndNobodyStalls) {
  // DEU_Muc-18_1 (scenarios-large): with every vehicle yielding to every other's plan the ego
  // waits until its time is up, two of the fifteen agents do too and two collide; with the
  // first to the crossing going first, all sixteen get there. (DEU_Muc-7_1 showed it until
  // the samples' near ties were settled by their order, not by rounding: issue 42 item 9.)
  const std::string file = std::string(RTPLAN_SHARED_LARGE_SCENARIOS) + "/DEU_Muc-18_1_T-1.xml";
  if (!fs::exists(file)) GTEST_SKIP() << "no shared scenarios-large";
  const commonroad::Scenario sc = commonroad::load_scenario(file);
  auto count = [](const SimResult& r, RunOutcome outcome) {
    return std::count_if(r.agents.begin(), r.agents.end(), [&](const AgentResult& a) { return a.outcome == outcome; });
  };
  // Without the map's rules (issue 40's limits would slow every vehicle; the test is about
  // yielding).
  SimOptions first_opt = with_agents();
  first_opt.traffic_rules = false;
  const SimResult first = run_multi_agent(sc, 0, first_opt).ego;
  EXPECT_EQ(first.outcome, RunOutcome::GoalReached) << first.message;
  EXPECT_EQ(count(first, RunOutcome::GoalReached), 15);
  AgentSelection all_plans;
  all_plans.right_of_way = false;
  SimOptions stall_opt = with_agents(all_plans);
  stall_opt.traffic_rules = false;
  const SimResult stall = run_multi_agent(sc, 0, stall_opt).ego;
  EXPECT_EQ(stall.outcome, RunOutcome::Timeout) << stall.message;
  EXPECT_EQ(count(stall, RunOutcome::GoalReached), 11);
  EXPECT_EQ(count(stall, RunOutcome::Collision), 2);
}

/// The first time (s) at which `rows` (one vehicle's states, 0.1 s apart) meet `pred`.
template <class Pred>
std::optional<double> first_time(const std::vector<EgoSample>& rows, Pred pred) {
  for (const EgoSample& r : rows)
    if (pred(r)) return r.t;
  return std::nullopt;
}

TEST(MultiAgent, AtASignedJunctionThePriorityRoadGoesFirst) {
  // ZAM_Intersection-1_1 (../shared/scenarios): the ego comes from the south on a give-way
  // approach (205), agent 38 from the west on the priority road (306). The first to the
  // crossing is the ego (it goes first without the map's rules); by the signs it waits.
  const std::string file = std::string(RTPLAN_SHARED_SCENARIOS) + "/ZAM_Intersection-1_1_T-1.xml";
  if (!fs::exists(file)) GTEST_SKIP() << "no shared scenarios";
  const commonroad::Scenario sc = commonroad::load_scenario(file);
  const auto order = [&](bool rules, std::size_t& by_sign) {
    SimOptions opt = with_agents();
    opt.traffic_rules = rules;
    const SimResult r = run_multi_agent(sc, 0, opt).ego;
    EXPECT_EQ(r.outcome, RunOutcome::GoalReached) << r.message;
    by_sign = r.throughput ? r.throughput->yields_by_sign : 0;
    const auto agent = std::find_if(r.agents.begin(), r.agents.end(), [](const AgentResult& a) { return a.id == 38; });
    EXPECT_NE(agent, r.agents.end());
    if (agent == r.agents.end()) return 0.0;
    const std::optional<double> ego_in = first_time(r.ego, [](const EgoSample& e) { return e.y > 0.0; });
    const std::optional<double> car_in = first_time(agent->states, [](const EgoSample& e) { return e.x > 44.5; });
    EXPECT_TRUE(ego_in && car_in);
    return ego_in && car_in ? *ego_in - *car_in : 0.0;  // > 0: the car crossed the ego's lane first
  };
  std::size_t by_sign = 0;
  EXPECT_LT(order(false, by_sign), 0.0);
  EXPECT_EQ(by_sign, 0u);
  EXPECT_GT(order(true, by_sign), 0.0);
  EXPECT_GT(by_sign, 0u);
}

TEST(MultiAgent, ACollisionSaysWhomAndWhere) {
  commonroad::Scenario sc = commonroad::load_scenario(kTjunction);
  const commonroad::State start = sc.problems[0].initial;
  const double c = std::cos(start.theta), s = std::sin(start.theta);
  // A parked car 3 m ahead, behind or to the left of the ego's start: it overlaps the ego.
  const struct {
    double ahead, left;
    const char* says;
  } cases[] = {{3.0, 0.0, "(it is ahead: a rear-end collision into it)"},
               {-3.0, 0.0, "(it is behind: hit from behind)"},
               {0.0, 1.5, "(it is on the left: a side collision)"}};
  for (const auto& k : cases) {
    commonroad::Scenario one = sc;
    commonroad::Obstacle o;
    o.id = 777;
    o.shapes = {commonroad::Shape{}};
    o.shapes[0].length = 4.0;
    o.shapes[0].width = 1.8;
    o.initial = {0, start.x + c * k.ahead - s * k.left, start.y + s * k.ahead + c * k.left, start.theta, 0.0, 0.0, std::nullopt};
    one.obstacles.push_back(o);
    const SimResult r = run_closed_loop(one, 0, {});
    EXPECT_EQ(r.outcome, RunOutcome::Collision);
    EXPECT_EQ(r.message, std::string("ego footprint meets obstacle 777 at step 0 ") + k.says);
  }
}

TEST(MultiAgent, TheSummaryKeepsTheAgentsTableAndTheWork) {
  const commonroad::Scenario sc = commonroad::load_scenario(kTjunction);
  SimResult r = run_multi_agent(sc, 0, with_agents()).ego;
  EXPECT_NE(agents_csv(r).find("\n1,\"car\",true,goal_reached,\"\","), std::string::npos) << agents_csv(r);
  EXPECT_EQ(agent_states_csv(r).rfind("id,t,x,y,theta,v,a\n", 0), 0u);
  EXPECT_NE(agents_summary(r).find("5 agents driven (5 goal_reached), 0 not driven; 6 vehicles"), std::string::npos)
      << agents_summary(r);
  keep_summary_only(r);
  const std::vector<SimResult> back = summary_from_json(summary_json({r}));
  ASSERT_EQ(back.size(), 1u);
  ASSERT_EQ(back[0].agents.size(), 5u);
  EXPECT_TRUE(back[0].agents[0].driven);
  EXPECT_EQ(back[0].agents[0].outcome, RunOutcome::GoalReached);
  ASSERT_TRUE(back[0].throughput.has_value());
  EXPECT_EQ(back[0].throughput->vehicle_cycles, r.throughput->vehicle_cycles);
  EXPECT_EQ(summary_json({run_closed_loop(sc, 0, {})}).find("agents"), std::string::npos);  // recorded traffic: no table
}

}  // namespace
}  // namespace rtplan::sim
