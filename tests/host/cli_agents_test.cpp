// `rtplan sim --agents`: the multi-agent regression on real files (fixed outcomes), the
// same files with --jobs 1 and with --jobs 2 --agent-threads 2 (the same bytes), and bad
// selections.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "cli_run.hpp"

namespace {

using namespace rtplan::cli_test;

const std::string kShipped = RTPLAN_SHIPPED_SCENARIOS;
const std::string kShared = RTPLAN_SHARED_SCENARIOS;

TEST(CliAgents, EveryAgentOfThreeFilesReachesItsGoalWithAnyNumberOfThreads) {
  // The shipped file always; two of ../shared/scenarios where it is there. Each file's cars.
  std::vector<std::pair<std::string, std::size_t>> cases = {{kShipped + "/ZAM_Tjunction-1_42_T-1.xml", 5}};
  if (fs::exists(kShared)) cases.insert(cases.end(), {{kShared + "/ZAM_Tutorial-1_2_T-1.xml", 2}, {kShared + "/FRA_Anglet-1_1_T-1.xml", 8}});
  std::string files;
  std::size_t all_agents = 0;
  for (const auto& [f, n] : cases) files += " " + f, all_agents += n;
  const fs::path one = temp_dir("agents_j1"), two = temp_dir("agents_j2");
  const CliRun a = run("sim --quiet --agents all --jobs 1 --out " + one.string() + files);
  ASSERT_EQ(a.code, 0) << a.out;
  const CliRun b = run("sim --quiet --agents all --jobs 2 --agent-threads 2 --out " + two.string() + files);
  ASSERT_EQ(b.code, 0) << b.out;
  EXPECT_NE(a.out.find("ZAM_Tjunction-1_42_T-1: 5 agents driven (5 goal_reached), 0 not driven; 6 vehicles"), std::string::npos) << a.out;
  const auto rows = nlohmann::json::parse(read(one / "summary.json"));
  ASSERT_EQ(rows.size(), cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(rows[i]["outcome"], "goal_reached") << rows[i];
    ASSERT_EQ(rows[i]["agents"].size(), cases[i].second) << rows[i]["scenario"];
    for (const auto& x : rows[i]["agents"]) EXPECT_EQ(x["outcome"], "goal_reached") << rows[i]["scenario"] << " " << x;
    EXPECT_EQ(rows[i]["throughput"]["vehicles"], cases[i].second + 1);
    const std::string dir = rows[i]["run_dir"];
    for (const char* f : {"ego.csv", "agents.csv", "agent_states.csv", "trace.csv", "solution.xml"})
      EXPECT_EQ(read(one / dir / f), read(two / dir / f)) << dir << "/" << f << ": one thread and two differ";
    EXPECT_NE(read(one / dir / "replay.html").find("\"agents\":[{\"id\":"), std::string::npos) << dir;
  }
  // The report counts the agents.
  const CliRun rep = run("report " + one.string());
  ASSERT_EQ(rep.code, 0) << rep.out;
  const std::string n = std::to_string(all_agents);
  EXPECT_NE(read(one / "report.md").find(n + " agents driven, goal reached by " + n + " of " + n + " (100.0 %)"), std::string::npos)
      << read(one / "report.md");
  fs::remove_all(one);
  fs::remove_all(two);
}

TEST(CliAgents, ASelectionIsAllACountOrIdsAndAnythingElseIsAnError) {
  const fs::path d = temp_dir("agents_bad");
  const std::string file = " " + kShipped + "/ZAM_Tjunction-1_42_T-1.xml";
  for (const char* bad : {"some", "-1", "1,,2", "2x", ""}) {
    const CliRun r = run("sim --quiet --out " + d.string() + " --agents '" + bad + "'" + file);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.out;
    EXPECT_NE(r.out.find("is not all, a count or an obstacle id"), std::string::npos) << bad << ": " << r.out;
  }
  const CliRun ids = run("sim --quiet --out " + d.string() + " --agents 1,999" + file);
  ASSERT_EQ(ids.code, 0) << ids.out;
  const auto row = nlohmann::json::parse(read(d / "summary.json"))[0];
  ASSERT_EQ(row["agents"].size(), 2u);
  EXPECT_EQ(row["agents"][0]["id"], 1);
  EXPECT_TRUE(row["agents"][0]["driven"]);
  EXPECT_EQ(row["agents"][1]["message"], "no dynamic obstacle with this id");
  const CliRun one = run("sim --quiet --out " + d.string() + " --agents 4," + file);  // one id
  ASSERT_EQ(one.code, 0) << one.out;
  EXPECT_EQ(nlohmann::json::parse(read(d / "summary.json"))[0]["agents"].size(), 1u);
  const CliRun dds = run("sim --quiet --wire --out " + d.string() + " --agents all" + file);
  EXPECT_EQ(dds.code, 2);
  EXPECT_NE(dds.out.find("--agents drives the agents in-process: no --dds or --wire"), std::string::npos) << dds.out;
  fs::remove_all(d);
}

}  // namespace
