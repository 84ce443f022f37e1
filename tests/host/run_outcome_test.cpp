#include "sim/run_outcome.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "sim/closed_loop.hpp"
#include "sim/campaign_report.hpp"
#include "sim/results.hpp"

namespace rtplan::sim {
namespace {

constexpr RunOutcome kAll[] = {RunOutcome::GoalReached, RunOutcome::Collision, RunOutcome::OffRoad, RunOutcome::InvalidPlan,
                               RunOutcome::Timeout,     RunOutcome::Error,     RunOutcome::Interrupted};

TEST(RunOutcome, EveryOutcomeHasItsOwnNameAndReadsBack) {
  std::set<std::string> names;
  for (const RunOutcome o : kAll) {
    const std::string name = outcome_name(o);
    EXPECT_NE(name, "unknown");
    names.insert(name);
    EXPECT_EQ(parse_outcome(name), o) << name;
  }
  EXPECT_EQ(names.size(), std::size(kAll));
  EXPECT_EQ(std::string(outcome_name(RunOutcome::OffRoad)), "off_road");  // summary.json's spelling
  EXPECT_FALSE(parse_outcome("Goal_Reached").has_value());
  EXPECT_FALSE(parse_outcome("").has_value());
}

TEST(RunOutcome, SummaryRowsKeepOutcomeAndMissingFiguresAndRejectAnUnknownOutcome) {
  SimResult a;
  a.scenario = "a";
  a.outcome = RunOutcome::OffRoad;
  a.min_obstacle_distance_m = 1.5;  // no goal reached: no time to goal
  const std::vector<SimResult> back = summary_from_json(summary_json({a}));
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].outcome, RunOutcome::OffRoad);
  EXPECT_FALSE(back[0].time_to_goal_s.has_value());
  EXPECT_EQ(back[0].min_obstacle_distance_m, 1.5);
  EXPECT_NE(summary_json({a}).find("\"time_to_goal_s\": null"), std::string::npos);
  try {
    summary_from_json(R"([{"scenario": "b", "outcome": "crashed"}])");
    FAIL() << "an unknown outcome was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown outcome 'crashed'"), std::string::npos) << e.what();
  }
}

TEST(CampaignReport, FamiliesAreCountryAndMap) {
  EXPECT_EQ(scenario_family("DEU_Flensburg-58_1_T-1"), "DEU_Flensburg");
  EXPECT_EQ(scenario_family("C-DEU_B471-1_3_T-1"), "C-DEU_B471");
  EXPECT_EQ(scenario_family("ZAM_Tjunction-1_42_T-1.a29dcd6b"), "ZAM_Tjunction");
  EXPECT_EQ(scenario_family("test_reading_all"), "test_reading_all");
  EXPECT_EQ(scenario_family("plain"), "plain");
}

}  // namespace
}  // namespace rtplan::sim
