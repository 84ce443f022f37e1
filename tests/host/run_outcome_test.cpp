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

SimResult campaign_row(const std::string& scenario, RunOutcome o, const std::string& config, const std::string& t_max) {
  SimResult r;
  r.scenario = scenario;
  r.outcome = o;
  r.campaign_config = RunConfig{config, {{"sampling.t_max", t_max}}};
  return r;
}

TEST(SummaryRows, TheRuleCountsReadBack) {
  SimResult a = campaign_row("a", RunOutcome::GoalReached, "c1", "4.5");
  a.rules = {12, true, 1, 2};
  const std::vector<SimResult> back = summary_from_json(summary_json({a}));
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].rules.speed_steps, 12);
  EXPECT_TRUE(back[0].rules.start_over);
  EXPECT_EQ(back[0].rules.red_crossings, 1);
  EXPECT_EQ(back[0].rules.stop_sign_misses, 2);
  EXPECT_NE(summary_json({a}).find("\"rule_violations\": 15"), std::string::npos);
}

TEST(CampaignRows, ConfigurationReadsBackAndIsACsvColumnOnlyWhenAnyRowHasOne) {
  const SimResult a = campaign_row("a", RunOutcome::GoalReached, "c1", "4.5");
  const std::vector<SimResult> back = summary_from_json(summary_json({a}));
  ASSERT_EQ(back.size(), 1u);
  ASSERT_TRUE(back[0].campaign_config.has_value());
  EXPECT_EQ(back[0].campaign_config->id, "c1");
  ASSERT_EQ(back[0].campaign_config->values.size(), 1u);
  EXPECT_EQ(back[0].campaign_config->values[0].first, "sampling.t_max");
  EXPECT_EQ(back[0].campaign_config->values[0].second, "4.5");
  EXPECT_NE(summary_json({a}).find("\"sampling.t_max\": 4.5"), std::string::npos);  // a number, not a string
  EXPECT_NE(summary_csv({a}).find(",deadline_misses,rule_violations,config\n"), std::string::npos);
  EXPECT_NE(summary_csv({a}).find(",\"c1\"\n"), std::string::npos);
  SimResult plain;
  plain.scenario = "p";
  EXPECT_EQ(summary_csv({plain}).find("config"), std::string::npos);  // `rtplan sim`'s columns unchanged
  EXPECT_EQ(summary_json({plain}).find("config"), std::string::npos);
  EXPECT_FALSE(summary_from_json(summary_json({plain}))[0].campaign_config.has_value());
  try {
    summary_from_json(R"([{"scenario": "b", "outcome": "error", "config": "c0"}])");
    FAIL() << "a config that is not an object was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("a summary row of b whose config is not"), std::string::npos) << e.what();
  }
}

TEST(CampaignReport, ConfigurationsGetTheirRatesAndAreComparedEachWithItself) {
  const std::vector<SimResult> base = {campaign_row("a", RunOutcome::GoalReached, "c0", "5.0"),
                                       campaign_row("a", RunOutcome::Collision, "c1", "4.0")};
  const std::vector<SimResult> now = {campaign_row("a", RunOutcome::GoalReached, "c0", "5.0"),
                                      campaign_row("a", RunOutcome::GoalReached, "c1", "4.0")};
  const std::string md = report_markdown(now, &base, "base");
  EXPECT_NE(md.find("| c0 | sampling.t_max = 5.0 | 1 of 1 (100.0 %) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| c1 | sampling.t_max = 4.0 | 1 of 1 (100.0 %) |"), std::string::npos) << md;
  const std::vector<ProblemChange> c = compare_campaigns(base, now);
  ASSERT_EQ(c.size(), 2u);  // matched per configuration: c1's collision became a goal, c0 stayed
  EXPECT_EQ(c[0].run, "c0/a");
  EXPECT_EQ(c[0].change, Change::Same);
  EXPECT_EQ(c[1].run, "c1/a");
  EXPECT_EQ(c[1].change, Change::Better);
  EXPECT_EQ(report_markdown({SimResult{}}, nullptr, "").find("## Configurations"), std::string::npos);
}

}  // namespace
}  // namespace rtplan::sim
