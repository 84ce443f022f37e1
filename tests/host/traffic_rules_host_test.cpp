// The map's traffic rules in the host: the reader (signs, lights, stop lines, 2018b limits,
// incomings), their semantics (max speed, stop sign, a light's colour and direction), the
// rules along a route (limit stretches, stop lines and their closed windows), and the
// closed loop on the hand-made scenarios of scenarios/ (a limit that drops, a light that
// turns red, a yellow too late to stop for, a stop sign): goal reached, no rule broken.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "commonroad/loader.hpp"
#include "commonroad/route.hpp"
#include "commonroad/route_rules.hpp"
#include "sim/closed_loop.hpp"

namespace rtplan::commonroad {
namespace {

const std::string kShipped = RTPLAN_SHIPPED_SCENARIOS;  // scenarios/ in the repository

/// A one-lanelet map with the elements given.
std::string map_with(const std::string& lanelet_extra, const std::string& elements) {
  return "<commonRoad commonRoadVersion=\"2020a\" timeStepSize=\"0.1\"><lanelet id=\"1\">"
         "<leftBound><point><x>0</x><y>1.75</y></point><point><x>100</x><y>1.75</y></point></leftBound>"
         "<rightBound><point><x>0</x><y>-1.75</y></point><point><x>100</x><y>-1.75</y></point></rightBound>" +
         lanelet_extra + "</lanelet>" + elements + "</commonRoad>";
}

TEST(RulesReader, ReadsSignsLightsStopLinesAndIncomings) {
  const std::string signs =
      "<trafficSign id=\"5\"><trafficSignElement><trafficSignID>274.1</trafficSignID><additionalValue>8.33</additionalValue>"
      "</trafficSignElement><trafficSignElement><trafficSignID>274</trafficSignID><additionalValue>13.9</additionalValue>"
      "</trafficSignElement></trafficSign>"
      "<trafficSign id=\"6\"><trafficSignElement><trafficSignID>R1-1</trafficSignID></trafficSignElement></trafficSign>"
      "<trafficSign id=\"7\"><trafficSignElement><trafficSignID>1020-30</trafficSignID><additionalValue>x</additionalValue>"
      "</trafficSignElement></trafficSign>"
      "<trafficLight id=\"9\"><cycle><cycleElement><duration>3</duration><color>red</color></cycleElement>"
      "<cycleElement><duration>2</duration><color>green</color></cycleElement><timeOffset>1</timeOffset></cycle>"
      "<direction>leftStraight</direction></trafficLight>"
      "<intersection id=\"20\"><incoming id=\"21\"><incomingLanelet ref=\"1\"/><successorsLeft ref=\"1\"/></incoming>"
      "</intersection>";
  const Scenario s = parse_scenario(
      map_with("<stopLine><point><x>99</x><y>1.75</y></point><point><x>99</x><y>-1.75</y></point>"
               "<trafficLightRef ref=\"9\"/></stopLine><trafficSignRef ref=\"5\"/><speedLimit>12.5</speedLimit>",
               signs),
      "rules.xml");
  ASSERT_EQ(s.signs.size(), 3u);
  EXPECT_EQ(s.signs.at(5).max_speed(), 8.33);  // the smaller of its two max-speed elements
  EXPECT_FALSE(s.signs.at(5).is_stop());
  EXPECT_TRUE(s.signs.at(6).is_stop());
  EXPECT_FALSE(s.signs.at(7).max_speed().has_value());  // unknown: kept, not guessed
  EXPECT_EQ(s.signs.at(7).elements.at(0).id, "1020-30");
  const Lanelet& l = s.lanelets.at(1);
  EXPECT_EQ(l.signs, std::vector<int>{5});
  EXPECT_EQ(l.speed_limit, 12.5);
  ASSERT_TRUE(l.stop_line.has_value());
  EXPECT_EQ(l.stop_line->points.size(), 2u);
  EXPECT_EQ(l.stop_line->lights, std::vector<int>{9});
  const TrafficLight& light = s.lights.at(9);
  // The cycle runs from step 1: red at 1, 2, 3, green at 4, 5, red again at 6; step 0 is
  // the end of the previous cycle.
  EXPECT_EQ(light.color_at(0), LightColor::Green);
  EXPECT_EQ(light.color_at(1), LightColor::Red);
  EXPECT_EQ(light.color_at(4), LightColor::Green);
  EXPECT_EQ(light.color_at(6), LightColor::Red);
  EXPECT_TRUE(light.governs("left"));
  EXPECT_FALSE(light.governs("right"));
  EXPECT_TRUE(light.governs(""));  // the turn unknown: it governs
  ASSERT_EQ(s.incomings.size(), 1u);
  EXPECT_EQ(s.incomings[0].left, std::vector<LaneletId>{1});
}

TEST(RulesReader, ABadLightIsAnErrorThatNamesIt) {
  auto error = [](const std::string& light) -> std::string {
    try {
      (void)parse_scenario(map_with("", light), "bad.xml");
    } catch (const LoadError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error("<trafficLight id=\"4\"><cycle><cycleElement><duration>2.5</duration><color>red</color>"
                  "</cycleElement></cycle></trafficLight>"),
            "bad.xml: <cycleElement>: <duration> is not a whole number of steps >= 1: '2.5'");
  EXPECT_EQ(error("<trafficLight id=\"4\"><cycle><cycleElement><duration>2</duration><color>blue</color>"
                  "</cycleElement></cycle></trafficLight>"),
            "bad.xml: <cycleElement>: unknown light colour 'blue' (red, redYellow, green, yellow, inactive)");
  EXPECT_EQ(error("<trafficLight id=\"4\"><active>true</active></trafficLight>"),
            "bad.xml: <trafficLight id=\"4\">: an active light without a <cycle> of <cycleElement>s");
  EXPECT_EQ(error("<trafficLight id=\"4\"><active>false</active></trafficLight>"), "");  // inactive: no cycle needed
}

/// The planner's reference path on the route of problem 0 of a shipped scenario.
struct ShippedRoute {
  Scenario sc;
  Route route;
  ReferencePath path;
  explicit ShippedRoute(const std::string& name) : sc(load_scenario(kShipped + "/" + name)) {
    route = find_route(sc, sc.problems.at(0));
    ErrorDetail detail;
    EXPECT_EQ(path.init(route.reference, ReferenceConfig{}, detail), PlanStatus::Ok);
  }
  [[nodiscard]] double s_of(double x) const {
    Projection p;
    EXPECT_EQ(path.project(x, 0.0, p), PlanStatus::Ok);
    return p.s;
  }
};

TEST(RouteRules, TheLimitsAreStretchesThatStartNoLaterThanTheirLanelet) {
  const ShippedRoute r("ZAM_SpeedLimit-1_1_T-1.xml");
  const RouteRules rules(r.sc, r.route, r.path);
  ASSERT_FALSE(rules.limits().empty());
  const TrafficRules all{rules.limits(), {}};
  EXPECT_NEAR(limit_at(all, r.s_of(50.0), 0.0), 13.89, 1e-12);
  EXPECT_NEAR(limit_at(all, r.s_of(200.0), 0.0), 8.33, 1e-12);
  // The lower limit holds from at most 1.5 m before the lanelet's start on.
  EXPECT_NEAR(limit_at(all, r.s_of(100.0), 0.0), 8.33, 1e-12);
  EXPECT_NEAR(limit_at(all, r.s_of(98.4), 0.0), 13.89, 1e-12);
  EXPECT_TRUE(rules.lines().empty());
}

TEST(RouteRules, ALimitOfTheLaneBesideThePathOrTheCarHoldsThere) {
  // Two lanes side by side, the limit on the left one only; the path runs along the right one.
  const Scenario sc = parse_scenario(
      "<commonRoad commonRoadVersion=\"2020a\" timeStepSize=\"0.1\">"
      "<lanelet id=\"1\"><leftBound><point><x>0</x><y>1.75</y></point><point><x>100</x><y>1.75</y></point></leftBound>"
      "<rightBound><point><x>0</x><y>-1.75</y></point><point><x>100</x><y>-1.75</y></point></rightBound>"
      "<adjacentLeft ref=\"2\" drivingDir=\"same\"/></lanelet>"
      "<lanelet id=\"2\"><leftBound><point><x>0</x><y>5.25</y></point><point><x>100</x><y>5.25</y></point></leftBound>"
      "<rightBound><point><x>0</x><y>1.75</y></point><point><x>100</x><y>1.75</y></point></rightBound>"
      "<adjacentRight ref=\"1\" drivingDir=\"same\"/><trafficSignRef ref=\"5\"/></lanelet>"
      "<trafficSign id=\"5\"><trafficSignElement><trafficSignID>274</trafficSignID><additionalValue>8</additionalValue>"
      "</trafficSignElement></trafficSign></commonRoad>",
      "two_lanes.xml");
  // A path 0.25 m from the left lane (within RulesReach::lateral, 0.5 m): its own limit is
  // the left lane's; one in the middle of the right lane, 1.75 m from it, has none.
  const auto limits_with_path_at = [&](double y, RulesReach reach) {
    Route route;
    route.lanelets = {1};
    route.reference = {{0.0, y}, {100.0, y}};
    ReferencePath path;
    ErrorDetail detail;
    EXPECT_EQ(path.init(route.reference, ReferenceConfig{}, detail), PlanStatus::Ok);
    return RouteRules(sc, route, path, reach).limits();
  };
  const std::vector<SpeedLimit> near_edge = limits_with_path_at(1.5, {});
  EXPECT_NEAR(limit_at(TrafficRules{near_edge, {}}, 50.0, 0.0), 8.0, 1e-12);
  EXPECT_TRUE(limits_with_path_at(0.0, {}).empty());
  // A cycle's limits lie on bands across the path: the left lane's from half a look before
  // its edge on, nothing on the path's own lane nor on the other side.
  Route route;
  route.lanelets = {1};
  route.reference = {{0.0, 0.0}, {100.0, 0.0}};
  ReferencePath path;
  ErrorDetail detail;
  ASSERT_EQ(path.init(route.reference, ReferenceConfig{}, detail), PlanStatus::Ok);
  const RouteRules rules(sc, route, path);
  CycleRules c;
  rules.cycle(0, 0.1, 50.0, 2.25, c);
  ASSERT_EQ(rules_error(c.view()), nullptr);
  EXPECT_NEAR(limit_at(c.view(), 50.0, 2.5), 8.0, 1e-12);
  EXPECT_NEAR(limit_at(c.view(), 95.0, 5.0), 8.0, 1e-12);
  EXPECT_NEAR(limit_at(c.view(), 50.0, 1.25), 8.0, 1e-12);
  EXPECT_LT(limit_at(c.view(), 50.0, 1.0), 0.0);
  EXPECT_LT(limit_at(c.view(), 50.0, 0.0), 0.0);
  EXPECT_LT(limit_at(c.view(), 50.0, -2.5), 0.0);  // beside on the other side: no lane there
  rules.cycle(0, 0.1, 115.0, 2.25, c);  // the stretch ends more than RulesReach::behind back
  EXPECT_TRUE(c.limits.empty());
  RulesReach on_path_only;
  on_path_only.lateral = 0.0;
  EXPECT_TRUE(limits_with_path_at(1.5, on_path_only).empty());
}

TEST(RouteRules, ALightsLineIsClosedWhileItIsRed) {
  const ShippedRoute r("ZAM_RedLight-1_1_T-1.xml");
  const RouteRules rules(r.sc, r.route, r.path);
  ASSERT_EQ(rules.lines().size(), 1u);
  EXPECT_NEAR(rules.lines()[0].s, r.s_of(100.0), 1e-6);  // the lanelet's end: no stopLine points
  CycleRules c;
  // Green 20 steps, yellow 30, red 100, red-yellow 20: from step 10 the line is closed from
  // 4 s (step 50) to 15.9 s (step 169), widened by a quarter step.
  rules.cycle(10, 0.1, r.s_of(20.0), 2.25, c);
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_NEAR(c.lines[0].t_lo, 4.0 - 0.025, 1e-9);
  EXPECT_NEAR(c.lines[0].t_hi, 15.9 + 0.025, 1e-9);
  // Past the line, it is not given any more.
  rules.cycle(10, 0.1, r.s_of(120.0), 2.25, c);
  EXPECT_TRUE(c.lines.empty());
}

TEST(RouteRules, ASlantedLineIsHeldWhereItsNearerEndLiesAlongThePath) {
  // DEU_Nuremberg-29_9: a line 8.6 degrees off the path's normal, held at its middle; the
  // car's front beside the path crossed it while the planner's was still before it. Here
  // the line runs from (88, 1.75) to (90, -1.75): held at x = 88, not at its middle, 89.
  const std::string problem =
      "<planningProblem id=\"1\"><initialState><position><point><x>10</x><y>0</y></point></position>"
      "<orientation><exact>0</exact></orientation><time><exact>0</exact></time><velocity><exact>8</exact></velocity>"
      "</initialState><goalState><position><lanelet ref=\"1\"/></position></goalState></planningProblem>";
  const std::string light =
      "<trafficLight id=\"9\"><cycle><cycleElement><duration>100</duration><color>red</color></cycleElement></cycle>"
      "</trafficLight>";
  const Scenario sc = parse_scenario(
      map_with("<stopLine><point><x>88</x><y>1.75</y></point><point><x>90</x><y>-1.75</y></point>"
               "<trafficLightRef ref=\"9\"/></stopLine>",
               light + problem),
      "slanted.xml");
  const Route route = find_route(sc, sc.problems.at(0));
  ReferencePath path;
  ErrorDetail detail;
  ASSERT_EQ(path.init(route.reference, ReferenceConfig{}, detail), PlanStatus::Ok);
  const RouteRules rules(sc, route, path);
  ASSERT_EQ(rules.lines().size(), 1u);
  Projection at;
  ASSERT_EQ(path.project(88.0, 0.0, at), PlanStatus::Ok);
  EXPECT_NEAR(rules.lines()[0].s, at.s, 1e-6);
}

TEST(RouteRules, AStopSignIsClosedUntilTheCarHasStoodBeforeIt) {
  const ShippedRoute r("ZAM_StopSign-1_1_T-1.xml");
  RouteRules rules(r.sc, r.route, r.path);
  ASSERT_EQ(rules.lines().size(), 1u);
  EXPECT_TRUE(rules.lines()[0].stop_sign);
  CycleRules c;
  rules.cycle(0, 0.1, r.s_of(20.0), 2.25, c);
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_LE(c.lines[0].t_lo, 0.0);
  EXPECT_GE(c.lines[0].t_hi, 20.0);
  const double line = rules.lines()[0].s;
  rules.observe(line - 8.0, 0.0);  // standing, but too far back
  rules.cycle(0, 0.1, r.s_of(20.0), 2.25, c);
  EXPECT_EQ(c.lines.size(), 1u);
  rules.observe(line - 2.0, 0.5);  // near, but rolling
  rules.cycle(0, 0.1, r.s_of(20.0), 2.25, c);
  EXPECT_EQ(c.lines.size(), 1u);
  rules.observe(line - 2.0, 0.05);  // stood
  rules.cycle(0, 0.1, r.s_of(20.0), 2.25, c);
  EXPECT_TRUE(c.lines.empty());
}

/// The closed loop on a shipped rules scenario: goal reached, and what the car did there.
struct RulesRun {
  sim::SimResult r;
  explicit RulesRun(const std::string& name) : r(sim::run_closed_loop(load_scenario(kShipped + "/" + name), 0, {})) {}
  /// The first step whose front (centre + 2.254 m) is beyond x; -1 none.
  [[nodiscard]] int crossing(double x) const {
    for (std::size_t i = 0; i < r.ego.size(); ++i)
      if (r.ego[i].x + 2.254 > x) return static_cast<int>(i);
    return -1;
  }
};

TEST(RulesClosedLoop, ALimitThatDropsFrom13_9To8_3IsMetAtItsLanelet) {
  const RulesRun run("ZAM_SpeedLimit-1_1_T-1.xml");
  EXPECT_EQ(run.r.outcome, sim::RunOutcome::GoalReached) << run.r.message;
  double fastest_after = 0.0;
  for (const sim::EgoSample& e : run.r.ego) {
    EXPECT_LE(e.v, e.x < 100.0 ? 13.89 : 8.33) << "at x " << e.x;
    if (e.x > 110.0) fastest_after = std::fmax(fastest_after, e.v);
  }
  EXPECT_GT(fastest_after, 7.5);  // at the limit, not crawling
}

TEST(RulesClosedLoop, ALightThatTurnsRedIsStoodBeforeAndPassedOnGreen) {
  const RulesRun run("ZAM_RedLight-1_1_T-1.xml");
  EXPECT_EQ(run.r.outcome, sim::RunOutcome::GoalReached) << run.r.message;
  const int k = run.crossing(100.0);
  ASSERT_GE(k, 0);
  // Red (or red-yellow) from step 50 to 169: the front crosses at 170 or later.
  EXPECT_GE(k, 170);
}

TEST(RulesClosedLoop, AYellowTooLateToStopForIsDrivenThroughBeforeRed) {
  const RulesRun run("ZAM_YellowLight-1_1_T-1.xml");
  EXPECT_EQ(run.r.outcome, sim::RunOutcome::GoalReached) << run.r.message;
  const int k = run.crossing(100.0);
  ASSERT_GE(k, 0);
  EXPECT_LT(k, 40);  // before the red at step 40
  EXPECT_GT(run.r.ego[static_cast<std::size_t>(k)].v, 10.0);  // it went, it did not brake hard
}

TEST(RulesClosedLoop, AStopSignIsStoodAtThenPassed) {
  const RulesRun run("ZAM_StopSign-1_1_T-1.xml");
  EXPECT_EQ(run.r.outcome, sim::RunOutcome::GoalReached) << run.r.message;
  const int k = run.crossing(100.0);
  ASSERT_GT(k, 0);
  bool stood = false;
  for (int i = 0; i < k; ++i) {
    const sim::EgoSample& e = run.r.ego[static_cast<std::size_t>(i)];
    stood = stood || (e.v <= 0.1 && 100.0 - (e.x + 2.254) <= 5.0);
  }
  EXPECT_TRUE(stood);
}

}  // namespace
}  // namespace rtplan::commonroad

namespace rtplan::sim {
namespace {

TEST(RulesJudge, CountsWhatADriveWithoutTheRulesBreaksAndNothingWithThem) {
  // The sim's own judge (summary row: rule_violations, rules) on the hand-made scenarios:
  // driven as if the map had no rules each breaks its rule; obeying, none does.
  struct Case {
    const char* name;
    int RuleCounts::*count;
  };
  for (const Case& c : {Case{"ZAM_SpeedLimit-1_1_T-1", &RuleCounts::speed_steps}, Case{"ZAM_RedLight-1_1_T-1", &RuleCounts::red_crossings},
                        Case{"ZAM_StopSign-1_1_T-1", &RuleCounts::stop_sign_misses}}) {
    const commonroad::Scenario sc = commonroad::load_scenario(commonroad::kShipped + "/" + c.name + ".xml");
    SimOptions ignore;
    ignore.traffic_rules = false;
    const SimResult broke = run_closed_loop(sc, 0, ignore);
    EXPECT_GT(broke.rules.*c.count, 0) << c.name;
    EXPECT_EQ(broke.rules.total(), broke.rules.*c.count) << c.name;
    const SimResult kept = run_closed_loop(sc, 0, {});
    EXPECT_EQ(kept.rules.total(), 0) << c.name;
    EXPECT_FALSE(kept.rules.start_over) << c.name;
  }
}

}  // namespace
}  // namespace rtplan::sim

namespace rtplan::sim {
namespace {

TEST(RulesClosedLoop, AGoalThatNeedsARuleBrokenIsNotMetAndTheMessageSaysWhich) {
  commonroad::Scenario sc = commonroad::load_scenario(commonroad::kShipped + "/ZAM_SpeedLimit-1_1_T-1.xml");
  // Its goal (300-340 m, on the 8.33 m/s lanelet) asked to be reached at 12 to 14 m/s.
  sc.problems[0].goals[0].velocity = commonroad::Interval{12.0, 14.0};
  const SimResult fast = run_closed_loop(sc, 0, {});
  EXPECT_EQ(fast.outcome, RunOutcome::Timeout);
  EXPECT_NE(fast.message.find("the goal needs a rule broken: its speed interval starts at 12.00 m/s, above the posted 8.33 m/s"),
            std::string::npos)
      << fast.message;
  EXPECT_EQ(fast.rules.total(), 0);
  // Or within 15 s: 90 m at 13.89 m/s and 200 m at 8.33 m/s take 30 s.
  sc.problems[0].goals[0].velocity.reset();
  sc.problems[0].goals[0].time = commonroad::Interval{0.0, 150.0};
  const SimResult soon = run_closed_loop(sc, 0, {});
  EXPECT_EQ(soon.outcome, RunOutcome::Timeout);
  EXPECT_NE(soon.message.find("the goal needs a rule broken: at the posted limits its area is reached 3"), std::string::npos) << soon.message;
  EXPECT_NE(soon.message.find("its time interval ends at 15.0 s"), std::string::npos) << soon.message;
  // A red light that opens too late: red for the first 12 s, the goal 220 m past its line
  // by 15 s. Above the limits the car would be in time; the message names the light.
  commonroad::Scenario red = commonroad::load_scenario(commonroad::kShipped + "/ZAM_RedLight-1_1_T-1.xml");
  red.lights.begin()->second.cycle = {{commonroad::LightColor::Red, 120}, {commonroad::LightColor::Green, 1000}};
  red.problems[0].goals[0].time = commonroad::Interval{0.0, 150.0};
  const SimResult late = run_closed_loop(red, 0, {});
  EXPECT_EQ(late.outcome, RunOutcome::Timeout);
  EXPECT_NE(late.message.find("the goal needs a rule broken: the light at the stop line of lanelet"), std::string::npos) << late.message;
  EXPECT_NE(late.message.find("lets the car's front across 11.9 s after the start at the earliest"), std::string::npos) << late.message;
  EXPECT_EQ(late.rules.total(), 0);
  // A goal 300 m away within 2 s is out of the car's own reach: no rule is blamed.
  sc.problems[0].goals[0].time = commonroad::Interval{0.0, 20.0};
  const SimResult far = run_closed_loop(sc, 0, {});
  EXPECT_EQ(far.outcome, RunOutcome::Timeout);
  EXPECT_NE(far.message.find("the goal is out of reach: at the car's own limits, traffic and rules aside, its area is reached"),
            std::string::npos)
      << far.message;
  EXPECT_EQ(far.message.find("rule broken"), std::string::npos) << far.message;
  // A goal the rules allow says nothing of them.
  const commonroad::Scenario kept = commonroad::load_scenario(commonroad::kShipped + "/ZAM_SpeedLimit-1_1_T-1.xml");
  EXPECT_EQ(run_closed_loop(kept, 0, {}).message.find("rule broken"), std::string::npos);
}

}  // namespace
}  // namespace rtplan::sim
