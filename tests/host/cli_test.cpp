// End-to-end tests of the rtplan CLI binary.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_run.hpp"
#include "rtplan/planner_config.hpp"

namespace {

using namespace rtplan::cli_test;

TEST(Cli, PlanWritesAllFiles) {
  const fs::path d = temp_dir("plan");
  const CliRun r = run("plan --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("status Ok"), std::string::npos) << r.out;
  const std::string csv = read(d / "trajectory.csv");
  EXPECT_EQ(csv.rfind("t,x,y,v,a,theta,kappa\n", 0), 0u);
  const auto traj = nlohmann::json::parse(read(d / "trajectory.json"));
  EXPECT_EQ(traj["status"], "Ok");
  // What a user relies on: the CSV and the JSON hold the same states (the horizon's N + 1),
  // and candidates.json every candidate the plan counted, whatever the default grid is.
  const rtplan::PlannerConfig defaults;
  EXPECT_EQ(traj["trajectory"].size(), defaults.horizon.steps + 1u);
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), traj["trajectory"].size() + 1);  // + header
  const auto cand = nlohmann::json::parse(read(d / "candidates.json"));
  ASSERT_EQ(cand["candidates"].size(), traj["candidate_count"].get<std::size_t>());
  ASSERT_GT(cand["candidates"].size(), 1u);
  int selected = 0;
  for (const auto& c : cand["candidates"]) {
    selected += c["selected"].get<bool>() ? 1 : 0;
    EXPECT_EQ(c["feasible"].get<bool>(), c["reason"] == "None");
    EXPECT_TRUE(c.contains("tau") && c.contains("d_end") && c.contains("v_end") && c.contains("cost"));
  }
  EXPECT_EQ(selected, 1);
  for (const char* svg : {"candidates_sd.svg", "candidates_xy.svg"}) {
    const std::string s = read(d / svg);
    EXPECT_EQ(s.rfind("<svg", 0), 0u) << svg;
    EXPECT_NE(s.find("infeasible"), std::string::npos) << svg;
    EXPECT_NE(s.find("optimum"), std::string::npos) << svg;
    EXPECT_GE(static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')), cand["candidates"].size()) << svg;  // each drawn
  }
  fs::remove_all(d);
}

TEST(Cli, PlanCsvRoundTripsTheJsonNumbers) {
  const fs::path d = temp_dir("round");
  ASSERT_EQ(run("plan --out " + d.string()).code, 0);
  const auto traj = nlohmann::json::parse(read(d / "trajectory.json"));
  std::istringstream csv(read(d / "trajectory.csv"));
  std::string line;
  std::getline(csv, line);
  for (const auto& p : traj["trajectory"]) {
    std::getline(csv, line);
    double t, x, y;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &t, &x, &y), 3);
    EXPECT_EQ(t, p["t"].get<double>());
    EXPECT_EQ(x, p["x"].get<double>());
    EXPECT_EQ(y, p["y"].get<double>());
  }
  fs::remove_all(d);
}

TEST(Cli, BadConfigIsExitCode2WithLocation) {
  const fs::path d = temp_dir("cfg");
  fs::create_directories(d);
  std::ofstream(d / "bad.yaml") << "sampling:\n  t_count: 4\n  bogus: 1\n";
  const CliRun r = run("plan --config " + (d / "bad.yaml").string() + " --out " + (d / "o").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("bad.yaml:3:3: sampling.bogus: unknown key"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "o" / "trajectory.json"));
  fs::remove_all(d);
}

TEST(Cli, UnwritableOutputIsExitCode3) {
  const fs::path d = temp_dir("unwritable");
  fs::create_directories(d);
  std::ofstream(d / "file") << "x";
  const CliRun r = run("plan --out " + (d / "file").string());
  EXPECT_EQ(r.code, 3) << r.out;
  fs::remove_all(d);
}

TEST(Cli, AnEmptyOutputPathIsAUsageErrorThatNamesTheOption) {
  // `--out ""` had written /trajectory.json, /summary.json and /runs/ with exit 0 (issue 42).
  // Run from a fresh folder: nothing may appear there either.
  const fs::path d = temp_dir("empty_out");
  fs::create_directories(d);
  const std::string scenario = std::string(RTPLAN_SHIPPED_SCENARIOS) + "/ZAM_Tjunction-1_42_T-1.xml";
  const std::pair<const char*, std::string> cases[] = {
      {"--out", "plan --out ''"},
      {"--out", "sim --out '' " + scenario},
      {"--out", "sim --out ' ' " + scenario},
      {"--record-inputs", "sim --out " + (d / "o").string() + " --record-inputs '' " + scenario},
      {"--json", "bench --json ''"},
      {"--out", "bench --paper --out ''"},
      {"--out", "report --out '' " + (d / "o").string()},
  };
  // A --record-name that is no identifier would be pasted into the generated C++ source.
  const CliRun name = run("sim --out " + (d / "o").string() + " --record-inputs " + (d / "x.inc").string() +
                          " --record-name 'f(); system(\"x\")' " + scenario);
  EXPECT_EQ(name.code, 2) << name.out;
  EXPECT_NE(name.out.find("--record-name: 'f(); system(\"x\")' is not a C++ identifier"), std::string::npos) << name.out;
  for (const auto& [option, args] : cases) {
    const std::string cmd = "cd " + d.string() + " && " + std::string(RTPLAN_CLI) + " " + args + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    std::string out;
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
    const int status = pclose(p);
    EXPECT_EQ(WEXITSTATUS(status), 2) << args << ": " << out;
    EXPECT_NE(out.find(std::string(option) + ": an empty path names no output"), std::string::npos) << args << ": " << out;
  }
  EXPECT_TRUE(fs::is_empty(d)) << "something was written where the command ran";
  fs::remove_all(d);
}

TEST(Cli, AReportOnARowWithAWronglyTypedFieldNamesTheRowAndTheField) {
  // Issue 42: "internal error ... type_error.302" for a string `steps`; a string where a
  // number belongs elsewhere was read silently.
  const fs::path d = temp_dir("report_types");
  fs::create_directories(d);
  const std::pair<const char*, const char*> cases[] = {
      {R"("steps": "x")", "summary row 2 (B): field 'steps' must be an integer, not \"x\""},
      {R"("max_abs_jerk": "3")", "summary row 2 (B): field 'max_abs_jerk' must be a number or null, not \"3\""},
      {R"("message": 5)", "summary row 2 (B): field 'message' must be a string, not 5"},
  };
  for (const auto& [field, message] : cases) {
    std::ofstream(d / "summary.json") << R"([{"scenario": "A", "outcome": "goal_reached", "steps": 3},)"
                                      << R"( {"scenario": "B", "outcome": "timeout", )" << field << "}]\n";
    const CliRun r = run("report " + d.string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
  }
  fs::remove_all(d);
}

TEST(Cli, HelpOnEverySubcommand) {
  for (const char* sub : {"", "plan ", "bench "}) {
    const CliRun r = run(std::string(sub) + "--help");
    EXPECT_EQ(r.code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub;
  }
  EXPECT_EQ(run("frobnicate").code, 2);
}

TEST(Cli, BenchPrintsAndWritesJson) {
  const fs::path d = temp_dir("bench");
  const CliRun r = run("bench --trajectories 16,100 --cycles 5 --json " + (d / "bench.json").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("us/traj"), std::string::npos);
  const auto j = nlohmann::json::parse(read(d / "bench.json"));
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[1]["trajectories"], 100);
  EXPECT_EQ(j[1]["cycles"], 5);
  for (const char* k : {"cycle_us_median", "cycle_us_p99", "cycle_us_max", "us_per_traj", "generation_us", "evaluation_us"})
    EXPECT_GT(j[1][k].get<double>(), 0.0) << k;
  EXPECT_EQ(run("bench --trajectories 7919 --cycles 1").code, 2);  // a prime beyond capacity
  fs::remove_all(d);
}

TEST(Cli, BenchWallLeavesNoCandidateFree) {
  // --wall: every candidate is evaluated and the feasible ones all checked (none pruned: none
  // is free), the worst case of bench/instruction_table.sh.
  const fs::path d = temp_dir("bench_wall");
  ASSERT_EQ(run("bench --trajectories 100 --cycles 2 --wall --json " + (d / "wall.json").string()).code, 0);
  const auto j = nlohmann::json::parse(read(d / "wall.json"));
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["obstacles"], 9);
  EXPECT_EQ(j[0]["feasible"], 0);  // every feasible one met the wall
  EXPECT_GT(j[0]["collision_checks"].get<int>(), 50);
  fs::remove_all(d);
}

}  // namespace

namespace {

TEST(Cli, SimWritesSummaryAndPerScenarioFiles) {
  const fs::path d = temp_dir("sim");
  const std::string scenario = std::string(RTPLAN_SHIPPED_SCENARIOS) + "/ZAM_Tjunction-1_42_T-1.xml";
  const CliRun r = run("sim --out " + d.string() + " " + scenario);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("goal_reached"), std::string::npos) << r.out;
  const auto summary = nlohmann::json::parse(read(d / "summary.json"));
  ASSERT_EQ(summary.size(), 1u);
  for (const char* k : {"scenario", "planning_problem", "outcome", "message", "steps", "time_to_goal_s",
                        "min_obstacle_distance_m", "max_abs_lat_accel", "max_abs_jerk", "cycle_time_us_median",
                        "cycle_time_us_max"})
    EXPECT_TRUE(summary[0].contains(k)) << k;
  EXPECT_EQ(summary[0]["scenario"], "ZAM_Tjunction-1_42_T-1");
  EXPECT_EQ(summary[0]["run_dir"], "ZAM_Tjunction-1_42_T-1");  // one planning problem: the file's name
  EXPECT_EQ(summary[0]["outcome"], "goal_reached");
  const std::string csv = read(d / "summary.csv");
  EXPECT_EQ(csv.rfind("scenario,planning_problem,outcome,message,steps,", 0), 0u);
  const std::string ego = read(d / "ZAM_Tjunction-1_42_T-1" / "ego.csv");
  EXPECT_EQ(ego.rfind("t,x,y,theta,v,a\n", 0), 0u);
  const int steps = summary[0]["steps"].get<int>();
  EXPECT_EQ(std::count(ego.begin(), ego.end(), '\n'), steps + 2);  // header + the start + a state per step
  const std::string trace = read(d / "ZAM_Tjunction-1_42_T-1" / "trace.csv");
  EXPECT_EQ(trace.rfind("step,status,s,d,kappa_r,dkappa_r,v_des,d_target,", 0), 0u);
  EXPECT_NE(trace.find(",rejected_Collision,rejected_OffRoad,rejected_SpeedLimit,rejected_StopLine,rejected_Pruned,rejected_OverBudget,blocking_obstacle,"
                           "speed_limit,closed_lines,rules_broken,lines_passed\n"), std::string::npos);
  EXPECT_EQ(std::count(trace.begin(), trace.end(), '\n'), steps + 1);  // header + a cycle per step
  EXPECT_NE(trace.find("\n0,Ok,"), std::string::npos);  // the first cycle, planned
  const std::string sol = read(d / "ZAM_Tjunction-1_42_T-1" / "solution.xml");
  EXPECT_NE(sol.find("<CommonRoadSolution benchmark_id=\"KS2:SM1:ZAM_Tjunction-1_42_T-1:2020a\">"), std::string::npos);
  EXPECT_NE(sol.find("<ksTrajectory planningProblem=\"60000\">"), std::string::npos);
  EXPECT_EQ(read(d / "ZAM_Tjunction-1_42_T-1" / "snapshot.svg").rfind("<svg", 0), 0u);
  fs::remove_all(d);
}

TEST(Cli, SimGivesEveryPlanningProblemItsOwnFolderAndTheFilesVersion) {
  const fs::path d = temp_dir("simmulti");
  fs::create_directories(d);
  // The shipped T-junction with its planning problem twice (ids 60000 and 60001), as 2018b.
  std::string xml = read(std::string(RTPLAN_SHIPPED_SCENARIOS) + "/ZAM_Tjunction-1_42_T-1.xml");
  const std::size_t a = xml.find("<planningProblem"), b = xml.find("</planningProblem>") + 18;
  ASSERT_NE(a, std::string::npos);
  std::string second = xml.substr(a, b - a);
  second.replace(second.find("60000"), 5, "60001");
  xml.insert(b, "\n" + second);
  xml.replace(xml.find("commonRoadVersion=\"2020a\""), 25, "commonRoadVersion=\"2018b\"");
  std::ofstream(d / "two.xml") << xml;
  ASSERT_EQ(run("sim --out " + (d / "o").string() + " " + (d / "two.xml").string()).code, 0);
  const auto summary = nlohmann::json::parse(read(d / "o" / "summary.json"));
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_EQ(summary[0]["run_dir"], "two/pp60000");
  EXPECT_EQ(summary[1]["run_dir"], "two/pp60001");
  for (const auto& row : summary) {
    EXPECT_EQ(row["outcome"], "goal_reached");
    EXPECT_EQ(row["time_to_goal_s"].dump(), "14.6");  // no binary noise (14.600000000000001)
    const fs::path run_dir = d / "o" / row["run_dir"].get<std::string>();
    for (const char* f : {"ego.csv", "trace.csv", "solution.xml", "snapshot.svg", "replay.html"})
      EXPECT_TRUE(fs::exists(run_dir / f)) << run_dir / f;
    const std::string sol = read(run_dir / "solution.xml");
    EXPECT_NE(sol.find(":2018b\">"), std::string::npos) << sol.substr(0, 200);
    EXPECT_NE(sol.find("planningProblem=\"" + std::to_string(row["planning_problem"].get<int>()) + "\""), std::string::npos);
  }
  fs::remove_all(d);
}

TEST(Cli, SimBadFilesAreErrorsNotCrashes) {
  const fs::path d = temp_dir("simbad");
  fs::create_directories(d);
  std::ofstream(d / "garbage.xml") << "this is not xml";
  std::ofstream(d / "truncated.xml") << "<commonRoad timeStepSize=\"0.1\"><lanelet id=\"1\"><leftBound><point><x>1";
  const CliRun r = run("sim --out " + (d / "o").string() + " " + (d / "garbage.xml").string() + " " +
                       (d / "truncated.xml").string() + " " + (d / "missing.xml").string());
  EXPECT_EQ(r.code, 2) << r.out;
  const auto summary = nlohmann::json::parse(read(d / "o" / "summary.json"));
  ASSERT_EQ(summary.size(), 3u);
  for (const auto& s : summary) EXPECT_EQ(s["outcome"], "error");
  EXPECT_NE(summary[0]["message"].get<std::string>().find("garbage.xml:1: invalid XML"), std::string::npos);
  EXPECT_NE(summary[2]["message"].get<std::string>().find("missing.xml: cannot open"), std::string::npos);
  fs::remove_all(d);
}

TEST(Cli, SimReportsEachFinishedFileUnlessQuiet) {
  // Bad files end at once: the progress is what is tested, not the planner.
  const fs::path d = temp_dir("simprogress");
  fs::create_directories(d);
  std::ofstream(d / "a.xml") << "not xml";
  std::ofstream(d / "b.xml") << "not xml";
  const std::string files = (d / "a.xml").string() + " " + (d / "b.xml").string();
  const CliRun loud = run("sim --out " + (d / "o1").string() + " " + files);
  EXPECT_NE(loud.out.find("[1/2] "), std::string::npos) << loud.out;
  EXPECT_NE(loud.out.find("[2/2] "), std::string::npos) << loud.out;
  EXPECT_EQ(loud.out.find("\033[K"), std::string::npos) << "a pipe is not a terminal: no status line";
  const CliRun quiet = run("sim --quiet --out " + (d / "o2").string() + " " + files);
  EXPECT_EQ(quiet.out.find("[1/2] "), std::string::npos) << quiet.out;
  EXPECT_NE(quiet.out.find("goal reached in 0 of 0 runs"), std::string::npos) << quiet.out;  // the table stays
  fs::remove_all(d);
}

TEST(Cli, ReportCountsOutcomesAndFamiliesAndSaysWhatGotBetterOrWorse) {
  const fs::path d = temp_dir("report");
  fs::create_directories(d / "base");
  fs::create_directories(d / "now");
  auto row = [](const std::string& name, const std::string& outcome, const std::string& message) {
    return nlohmann::json{{"scenario", name}, {"planning_problem", 1}, {"run_dir", name}, {"outcome", outcome},
                          {"message", message}, {"steps", 10}, {"max_abs_lat_accel", 1.0}, {"max_abs_jerk", 2.0},
                          {"cycle_time_us_median", 100.0}, {"min_obstacle_distance_m", 3.0}};
  };
  std::ofstream(d / "base" / "summary.json")
      << nlohmann::json::array({row("DEU_A-1_1_T-1", "goal_reached", ""), row("DEU_A-2_1_T-1", "collision", "hit"),
                                row("USA_B-1_1_T-1", "timeout", "late")}).dump();
  std::ofstream(d / "now" / "summary.json")
      << nlohmann::json::array({row("DEU_A-1_1_T-1", "collision", "hit <b>|x"), row("DEU_A-2_1_T-1", "goal_reached", ""),
                                row("USA_B-1_1_T-1", "off_road", "out"), row("USA_B-2_1_T-1", "goal_reached", "")}).dump();
  const CliRun r = run("report " + (d / "now").string() + " " + (d / "base").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("goal reached in 2 of 4 runs"), std::string::npos) << r.out;
  const std::string md = read(d / "now" / "report.md");
  EXPECT_NE(md.find("| DEU_A | 1 of 2 (50.0 %) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| USA_B | 1 of 2 (50.0 %) |"), std::string::npos) << md;
  EXPECT_NE(md.find("[DEU_A-1_1_T-1](DEU_A-1_1_T-1/replay.html)"), std::string::npos) << md;  // a failure links its replay
  EXPECT_NE(md.find("hit <b>\\|x"), std::string::npos) << md;  // a "|" in a message does not split its cell
  for (const char* line : {"| better | 1 |", "| worse | 1 |", "| another failure | 1 |", "| new | 1 |", "| gone | 0 |"})
    EXPECT_NE(md.find(line), std::string::npos) << line << "\n" << md;
  const std::string html = read(d / "now" / "report.html");
  EXPECT_NE(html.find("hit &lt;b&gt;"), std::string::npos);  // escaped in the page
  EXPECT_NE(html.find("<svg"), std::string::npos);
  // A folder without a summary is an error that says where.
  const CliRun bad = run("report " + (d / "missing").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("missing/summary.json: cannot open"), std::string::npos) << bad.out;
  fs::remove_all(d);
}

TEST(Cli, SimResumeReusesKeptRowsAndRunsTheRest) {
  const fs::path d = temp_dir("simresume");
  fs::create_directories(d);
  const std::string scenario = std::string(RTPLAN_SHIPPED_SCENARIOS) + "/ZAM_Tjunction-1_42_T-1.xml";
  ASSERT_EQ(run("sim --out " + (d / "o").string() + " " + scenario).code, 0);
  const fs::path record = d / "o" / "runs" / "ZAM_Tjunction-1_42_T-1.json";
  auto rows = nlohmann::json::parse(read(record));
  ASSERT_EQ(rows.size(), 1u);
  rows[0]["message"] = "kept from the first run";  // marks the row: a rerun would overwrite it
  std::ofstream(record) << rows.dump();
  std::ofstream(d / "garbage.xml") << "not xml";
  const CliRun r = run("sim --resume --out " + (d / "o").string() + " " + scenario + " " + (d / "garbage.xml").string());
  EXPECT_EQ(r.code, 0) << r.out;
  const auto summary = nlohmann::json::parse(read(d / "o" / "summary.json"));
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_EQ(summary[0]["message"], "kept from the first run");
  EXPECT_EQ(summary[0]["outcome"], "goal_reached");
  EXPECT_EQ(summary[1]["outcome"], "error");
  // A damaged record is reported and its file run again.
  std::ofstream(record) << "{ truncated";
  const CliRun again = run("sim --resume --out " + (d / "o").string() + " " + scenario);
  EXPECT_EQ(again.code, 0) << again.out;
  EXPECT_NE(again.out.find("running it again"), std::string::npos) << again.out;
  EXPECT_EQ(nlohmann::json::parse(read(record))[0]["message"], "");
  fs::remove_all(d);
}

// Issue 19 item 1: invalid UTF-8 in a benchmark id or a file name aborted the batch
// (nlohmann::json type_error 316, exit 134) and left a temporary file behind.
TEST(Cli, SimWithInvalidUtf8InTheFileAndItsIdWritesValidOutputs) {
  const fs::path d = temp_dir("simutf8");
  fs::create_directories(d);
  std::string xml = read(std::string(RTPLAN_SHIPPED_SCENARIOS) + "/ZAM_Tjunction-1_42_T-1.xml");
  const std::string id = "benchmarkID=\"ZAM_Tjunction-1_42_T-1\"";
  ASSERT_NE(xml.find(id), std::string::npos);
  xml.replace(xml.find(id), id.size(), "benchmarkID=\"bad\xff\xc3(&lt;/script&gt;\"");
  const fs::path file = d / "odd\xfe\xffname.xml";
  std::ofstream(file) << xml;
  const CliRun r = run("sim --out " + (d / "o").string() + " '" + file.string() + "'");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto summary = nlohmann::json::parse(read(d / "o" / "summary.json"));  // throws on invalid UTF-8
  ASSERT_EQ(summary.size(), 1u);
  EXPECT_EQ(summary[0]["outcome"], "goal_reached");
  EXPECT_EQ(summary[0]["benchmark_id"], "bad\xef\xbf\xbd\xef\xbf\xbd(</script>");
  const fs::path run_dir = d / "o" / ("odd\xfe\xffname");
  for (const char* f : {"replay.html", "snapshot.svg", "solution.xml", "ego.csv"}) EXPECT_TRUE(fs::exists(run_dir / f)) << f;
  const std::string html = read(run_dir / "replay.html");
  EXPECT_EQ(html.find("\xff"), std::string::npos);
  EXPECT_EQ(html.find("(</script>"), std::string::npos) << "a value closed the script element";
  EXPECT_NE(read(run_dir / "solution.xml").find("KS2:SM1:bad\xef\xbf\xbd\xef\xbf\xbd(&lt;/script&gt;:2020a"),
            std::string::npos);
  for (const auto& e : fs::recursive_directory_iterator(d / "o"))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  fs::remove_all(d);
}

// Issue 19 item 4: files of the same name in two folders shared a record and a run folder;
// a resume reported both rows as the second file's.
TEST(Cli, SimKeepsFilesOfTheSameNameApartAlsoOnResume) {
  const fs::path d = temp_dir("simsame");
  const std::string xml = read(std::string(RTPLAN_SHIPPED_SCENARIOS) + "/ZAM_Tjunction-1_42_T-1.xml");
  fs::create_directories(d / "a");
  fs::create_directories(d / "b");
  std::ofstream(d / "a" / "same.xml") << xml;
  std::ofstream(d / "b" / "same.xml") << "not xml";
  const std::string files = (d / "a" / "same.xml").string() + " " + (d / "b" / "same.xml").string();
  ASSERT_EQ(run("sim --out " + (d / "o").string() + " " + files).code, 0);
  for (const char* flags : {"", "--resume "}) {
    const CliRun r = run(std::string("sim ") + flags + "--out " + (d / "o").string() + " " + files);
    EXPECT_EQ(r.code, 0) << r.out;
    const auto summary = nlohmann::json::parse(read(d / "o" / "summary.json"));
    ASSERT_EQ(summary.size(), 2u) << flags;
    EXPECT_EQ(summary[0]["outcome"], "goal_reached") << flags;
    EXPECT_EQ(summary[1]["outcome"], "error") << flags;
    EXPECT_EQ(summary[0]["file"], (d / "a" / "same.xml").string());
    EXPECT_EQ(summary[1]["file"], (d / "b" / "same.xml").string());
    EXPECT_NE(summary[0]["scenario"], summary[1]["scenario"]);
    EXPECT_TRUE(fs::exists(d / "o" / summary[0]["run_dir"].get<std::string>() / "solution.xml"));
  }
  // A record of another file of the same name is not taken for this one.
  fs::remove_all(d / "o");
  ASSERT_EQ(run("sim --out " + (d / "o").string() + " " + (d / "a" / "same.xml").string()).code, 0);
  const CliRun other = run("sim --resume --out " + (d / "o").string() + " " + (d / "b" / "same.xml").string());
  EXPECT_EQ(other.code, 2) << other.out;
  EXPECT_NE(other.out.find("holds the results of another file"), std::string::npos) << other.out;
  fs::remove_all(d);
}

// Issue 42 item 10: --resume reuses a record only of the same configuration, options and
// file; two batches never write into one folder at once.
TEST(Cli, ResumeRunsAgainWhatAnotherConfigurationOrAnEditedFileMade) {
  const fs::path d = temp_dir("resumeinputs");
  fs::create_directories(d);
  const std::string xml = read(std::string(RTPLAN_SHIPPED_SCENARIOS) + "/ZAM_Tjunction-1_42_T-1.xml");
  std::ofstream(d / "x.xml") << xml;
  std::ofstream(d / "slow.yaml") << "cost:\n  desired_speed: 5.0\n";
  const std::string out = " --out " + (d / "o").string() + " " + (d / "x.xml").string();
  ASSERT_EQ(run("sim" + out).code, 0);
  const auto first = nlohmann::json::parse(read(d / "o" / "summary.json"));
  EXPECT_EQ(first[0]["inputs"].get<std::string>().size(), 16u);
  // The same inputs: the record is taken, the row the same.
  const CliRun same = run("sim --resume" + out);
  EXPECT_EQ(same.out.find("running it again"), std::string::npos) << same.out;
  EXPECT_EQ(nlohmann::json::parse(read(d / "o" / "summary.json"))[0]["inputs"], first[0]["inputs"]);
  // Another configuration, another option, an edited file: run again, and said so.
  for (const std::string& flags : {std::string(" --config ") + (d / "slow.yaml").string(), std::string(" --ignore-rules")}) {
    const CliRun other = run("sim --resume" + flags + out);
    EXPECT_EQ(other.code, 0) << other.out;
    EXPECT_NE(other.out.find("was made with another configuration, other options or another version of"), std::string::npos)
        << flags << "\n" << other.out;
    EXPECT_NE(nlohmann::json::parse(read(d / "o" / "summary.json"))[0]["inputs"], first[0]["inputs"]) << flags;
  }
  ASSERT_EQ(run("sim" + out).code, 0);
  std::ofstream(d / "x.xml", std::ios::app) << "<!-- edited -->\n";
  const CliRun edited = run("sim --resume" + out);
  EXPECT_NE(edited.out.find("running it again"), std::string::npos) << edited.out;
  fs::remove_all(d);
}

TEST(Cli, TwoBatchesDoNotWriteIntoOneOutputFolder) {
  const fs::path d = temp_dir("outlock");
  fs::create_directories(d / "o");
  // Another process holds the folder's lock (flock, as rtplan sim takes it).
  const std::string held = "flock " + (d / "o" / ".lock").string() + " sleep 3 & sleep 0.5; ";
  const std::string scenario = std::string(RTPLAN_SHIPPED_SCENARIOS) + "/ZAM_Tjunction-1_42_T-1.xml";
  const std::string cmd = held + RTPLAN_CLI + " sim --out " + (d / "o").string() + " " + scenario + " 2>&1; echo rc=$?; wait";
  FILE* p = popen(cmd.c_str(), "r");
  std::string text;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) text.append(buf, n);
  pclose(p);
  EXPECT_NE(text.find("is being written by another rtplan sim"), std::string::npos) << text;
  EXPECT_NE(text.find("rc=2"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(d / "o" / "summary.json"));
  // Once it is free, the batch runs.
  EXPECT_EQ(run("sim --out " + (d / "o").string() + " " + scenario).code, 0);
  fs::remove_all(d);
}

// Issue 42 items 14 and 16: a time step the planner cannot step at is the file's; inputs that
// are no files (/dev/zero as configuration, a FIFO as scenario) are refused, not read
// forever; a file given twice runs once.
TEST(Cli, InputsThatAreNoFilesOrGivenTwiceAreNamed) {
  const fs::path d = temp_dir("inputkinds");
  fs::create_directories(d);
  std::string xml = read(std::string(RTPLAN_SHIPPED_SCENARIOS) + "/ZAM_Tjunction-1_42_T-1.xml");
  const std::size_t at = xml.find("timeStepSize=\"0.1\"");
  ASSERT_NE(at, std::string::npos);
  std::ofstream(d / "tiny_dt.xml") << xml.replace(at, 18, "timeStepSize=\"1e-9\"");
  const CliRun dt = run("sim --out " + (d / "o1").string() + " " + (d / "tiny_dt.xml").string());
  EXPECT_NE(dt.out.find("the scenario's timeStepSize 1e-09 s: the car is simulated at the scenario's time step, and horizon.dt"),
            std::string::npos)
      << dt.out;
  const CliRun zero = run("sim --config /dev/zero --out " + (d / "o2").string() + " " + (d / "tiny_dt.xml").string());
  EXPECT_EQ(zero.code, 2);
  EXPECT_NE(zero.out.find("/dev/zero: more than 1024 KiB: not a configuration file"), std::string::npos) << zero.out;
  ASSERT_EQ(::mkfifo((d / "pipe.xml").c_str(), 0600), 0);
  const CliRun fifo = run("sim --out " + (d / "o3").string() + " " + (d / "pipe.xml").string());
  EXPECT_EQ(fifo.code, 2);
  EXPECT_NE(fifo.out.find("pipe.xml: not a regular file (a FIFO, socket or device)"), std::string::npos) << fifo.out;
  const std::string shipped = std::string(RTPLAN_SHIPPED_SCENARIOS) + "/ZAM_Tjunction-1_42_T-1.xml";
  const std::string again = std::string(RTPLAN_SHIPPED_SCENARIOS) + "/./ZAM_Tjunction-1_42_T-1.xml";
  const CliRun twice = run("sim --out " + (d / "o4").string() + " " + shipped + " " + again + " " + shipped);
  EXPECT_EQ(twice.code, 0) << twice.out;
  EXPECT_NE(twice.out.find("ZAM_Tjunction-1_42_T-1.xml again: it runs once"), std::string::npos) << twice.out;
  EXPECT_EQ(nlohmann::json::parse(read(d / "o4" / "summary.json")).size(), 1u);
  fs::remove_all(d);
}

// Issue 19 item 2: a report that cannot be written is an output error, not success.
TEST(Cli, StdoutThatCannotBeWrittenIsExitCode3) {
  const std::string cmd = std::string(RTPLAN_CLI) + " bench --trajectories 16 --cycles 2 > /dev/full 2>/dev/null";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 3);
  const CliRun r = run("bench --trajectories 16 --cycles 2 --json /dev/full");
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST(Cli, SimInterruptedKeepsWhatFinished) {
  const fs::path d = temp_dir("simint");
  fs::create_directories(d);
  const std::string scenario = std::string(RTPLAN_SHIPPED_SCENARIOS) + "/ZAM_Tjunction-1_42_T-1.xml";
  std::string files;
  for (int i = 0; i < 200; ++i) {
    const fs::path f = d / ("copy" + std::to_string(i) + ".xml");
    fs::copy_file(scenario, f);
    files += ' ';  // (not " " + f.string(): GCC 12 warns -Wrestrict, falsely, on that insert)
    files += f.string();
  }
  const std::string cmd = std::string(RTPLAN_CLI) + " sim --out " + (d / "o").string() + files + " > " +
                          (d / "log").string() + " 2>&1";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait for the first finished file, then interrupt.
  for (int i = 0; i < 600 && !fs::exists(d / "o" / "runs" / "copy0.json"); ++i) usleep(50000);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << read(d / "log");
  const std::string log = read(d / "log");
  EXPECT_NE(log.find("interrupted:"), std::string::npos) << log;
  const auto summary = nlohmann::json::parse(read(d / "o" / "summary.json"));
  std::size_t kept = 0;
  for (const auto& e : fs::directory_iterator(d / "o" / "runs")) kept += e.path().extension() == ".json" ? 1 : 0;
  EXPECT_GE(summary.size(), 1u);
  EXPECT_LT(summary.size(), 200u);
  EXPECT_EQ(summary.size(), kept);
  fs::remove_all(d);
}

// Issue 19 item 6: SIGTERM in the middle of a long run ends it within a step; the file
// is neither kept nor counted as finished (--resume runs it again).
TEST(Cli, SigtermEndsARunUnderWayNotOnlyTheBatch) {
  const fs::path d = temp_dir("simterm");
  fs::create_directories(d);
  // The shipped scenario with its goal window moved from step 146 to 1900..1990: a run of
  // about 1900 steps (seconds), which the old code finished before it looked at the signal.
  std::string xml = read(std::string(RTPLAN_SHIPPED_SCENARIOS) + "/ZAM_Tjunction-1_42_T-1.xml");
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"<intervalStart>146<", "<intervalStart>1900<"},
                                 {"<intervalEnd>147<", "<intervalEnd>1990<"}}) {
    const std::size_t at = xml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    xml.replace(at, from.size(), to);
  }
  std::ofstream(d / "long.xml") << xml;
  const std::string cmd = std::string(RTPLAN_CLI) + " sim --out " + (d / "o").string() + " " + (d / "long.xml").string() +
                          " > " + (d / "log").string() + " 2>&1";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  usleep(1000000);  // loading takes a fraction of this; the run then has seconds to go
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  const std::string log = read(d / "log");
  ASSERT_TRUE(WIFEXITED(status)) << log;
  EXPECT_EQ(WEXITSTATUS(status), 130) << log;
  EXPECT_NE(log.find("interrupted: 0 of 1 scenario files finished"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(d / "o" / "runs" / "long.json"));
  EXPECT_EQ(nlohmann::json::parse(read(d / "o" / "summary.json")).size(), 0u);
  fs::remove_all(d);
}

TEST(Cli, BenchPaperWritesTableSamplesAndPlots) {
  const fs::path d = temp_dir("paper");
  const CliRun r = run("bench --paper --runs 2 --cycles 5 --trajectories 16,32 --period-ms 1 --no-instructions --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string md = read(d / "table.md");
  for (const char* k : {"**idle, rt off**", "**idle, rt on**", "**load, rt off**", "**load, rt on**", "| Jitter (ms) |",
                        "| Avg. time / trajectory (us) |", "| Max. collision checks / cycle |"})
    EXPECT_NE(md.find(k), std::string::npos) << k;
  const std::string csv = read(d / "samples.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 4 * 2 * 2 * 5);  // header + conditions x counts x runs x cycles
  for (const char* f : {"runtime_16.svg", "runs_32.svg", "generation_evaluation.svg"})
    EXPECT_EQ(read(d / f).rfind("<svg", 0), 0u) << f;
  fs::remove_all(d);
}

}  // namespace

namespace {

TEST(Cli, RecordInputsFromAStepOfAChosenProblem) {
  // --record-from and --record-problem pick the cycles the embedded runner plans (the
  // worst recorded ones of bench/wcet.sh); a step no cycle reaches and a problem the file
  // does not have are errors, not an empty scene.
  const fs::path d = temp_dir("record_from");
  const std::string scenario = std::string(RTPLAN_SHIPPED_SCENARIOS) + "/ZAM_Tjunction-1_42_T-1.xml";
  const std::string inc = (d / "x.inc").string();
  const auto base = [&](const char* out) {
    return "sim --quiet --out " + (d / out).string() + " --record-inputs " + inc + " --record-cycles 2 ";
  };
  const CliRun ok = run(base("a") + "--record-from 40 --record-problem 60000 " + scenario);
  ASSERT_EQ(ok.code, 0) << ok.out;
  const std::string text = read(inc);
  EXPECT_NE(text.find("planning problem 60000, 2 cycles from step 40. Do not edit."), std::string::npos) << text.substr(0, 200);
  const CliRun late = run(base("b") + "--record-from 100000 " + scenario);
  EXPECT_NE(late.code, 0);
  EXPECT_NE(late.out.find("no cycle was planned from step 100000 on"), std::string::npos) << late.out;
  const CliRun other = run(base("c") + "--record-problem 7 " + scenario);
  EXPECT_NE(other.code, 0);
  EXPECT_NE(other.out.find("the file has no planning problem 7"), std::string::npos) << other.out;
  fs::remove_all(d);
}

}  // namespace
