// An interactive scenario folder read without SUMO (issue 41, sumo/interactive_scenario.hpp),
// and the drive written back as a CommonRoad scenario (commonroad/driven_scenario.hpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "box_obstacle.hpp"
#include "cli_run.hpp"
#include "commonroad/driven_scenario.hpp"
#include "commonroad/loader.hpp"
#include "sumo/interactive_scenario.hpp"

namespace rtplan::sumo {
namespace {

namespace fs = std::filesystem;
const std::string kInteractive = RTPLAN_SHARED_INTERACTIVE;  // ../shared/scenarios-interactive

/// A copy of the Aachen-2 folder in a fresh temporary folder, to break.
fs::path copy_of_aachen(const std::string& test) {
  const fs::path d = cli_test::temp_dir(test) / "DEU_Aachen-2_1_I-1";
  fs::create_directories(d);
  for (const auto& e : fs::directory_iterator(kInteractive + "/DEU_Aachen-2_1_I-1")) {
    fs::copy_file(e.path(), d / e.path().filename());
    fs::permissions(d / e.path().filename(), fs::perms::owner_write, fs::perm_options::add);
  }
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string error_of(const fs::path& dir) {
  try {
    read_interactive(dir.string());
  } catch (const InteractiveError& e) {
    return e.what();
  }
  return "";
}

TEST(InteractiveScenario, TheBenchmarksSettingsAndFiles) {
  if (!fs::exists(kInteractive)) GTEST_SKIP() << "no shared interactive scenarios";
  const InteractiveScenario a = read_interactive(kInteractive + "/DEU_Aachen-2_1_I-1/");
  EXPECT_EQ(a.name, "DEU_Aachen-2_1_I-1");
  EXPECT_EQ(fs::path(a.commonroad).filename(), "DEU_Aachen-2_1_I-1.cr.xml");
  EXPECT_EQ(fs::path(a.sumo_config).filename(), "DEU_Aachen-2_1_I-1.sumo.cfg");
  EXPECT_DOUBLE_EQ(a.dt, 0.1);
  EXPECT_EQ(a.presimulation_steps, 198);
  EXPECT_EQ(a.simulation_steps, 150);
  EXPECT_EQ(a.seed, 369);
  EXPECT_EQ(a.lateral_resolution, 1.2);
  EXPECT_DOUBLE_EQ(a.protection_margin, 2.0);
  // Frankfurt's configuration sets lanechange.duration: SUMO takes that model, not both.
  const InteractiveScenario f = read_interactive(kInteractive + "/DEU_Frankfurt-34_11_I-1");
  EXPECT_FALSE(f.lateral_resolution.has_value());
  EXPECT_EQ(f.seed, 873);
}

TEST(InteractiveScenario, AFolderThatIsNotOneSaysWhatIsWrong) {
  if (!fs::exists(kInteractive)) GTEST_SKIP() << "no shared interactive scenarios";
  const fs::path d = copy_of_aachen("interactive_errors");
  write(d / "simulation_config.json", R"({"dt": 0.1, "presimulation_steps": 1.5, "simulation_steps": 10, "random_seed": 1})");
  EXPECT_NE(error_of(d).find("\"presimulation_steps\" is 1.5, not a whole number"), std::string::npos) << error_of(d);
  write(d / "simulation_config.json", R"({"dt": "0.1"})");
  EXPECT_NE(error_of(d).find("\"dt\" is \"0.1\", not a number"), std::string::npos) << error_of(d);
  write(d / "simulation_config.json", R"({"dt": 0.1, "presimulation_steps": 0, "simulation_steps": 10})");
  EXPECT_NE(error_of(d).find("no \"random_seed\""), std::string::npos) << error_of(d);
  write(d / "simulation_config.json", "{nope");
  EXPECT_NE(error_of(d).find("simulation_config.json: not JSON"), std::string::npos) << error_of(d);
  fs::remove(d / "simulation_config.json");
  EXPECT_NE(error_of(d).find("simulation_config.json: missing"), std::string::npos) << error_of(d);
  fs::copy_file(d / "DEU_Aachen-2_1_I-1.cr.xml", d / "other.cr.xml");
  EXPECT_NE(error_of(d).find("one *.cr.xml file, this one has 2"), std::string::npos) << error_of(d);
  EXPECT_TRUE(is_scenario_folder(d.string()));
  EXPECT_FALSE(is_scenario_folder((d / "other.cr.xml").string()));
  fs::remove_all(d.parent_path());
}

TEST(DrivenScenario, TheVehiclesAsTheyDroveReplaceTheFilesDynamicObstacles) {
  if (!fs::exists(kInteractive)) GTEST_SKIP() << "no shared interactive scenarios";
  const std::string source = kInteractive + "/DEU_Aachen-2_1_I-1/DEU_Aachen-2_1_I-1.cr.xml";
  const commonroad::Scenario original = commonroad::load_scenario(source);
  commonroad::Obstacle driven = test::box_obstacle(100000, "truck", 7.1, 2.45, {0, 150.1, -180.3, 0.1, 13.7, -0.25, std::nullopt});
  for (int k = 1; k <= 5; ++k) driven.trajectory.push_back({k, 150.1 + 1.37 * k, -180.3, 0.1 + 1e-17 * k, 13.7, -0.25, std::nullopt});
  commonroad::Obstacle once = driven;  // seen in one step only: no trajectory to write
  once.id = 100001;
  once.trajectory.clear();
  std::size_t left_out = 0;
  const std::string xml = commonroad::driven_scenario_xml(source, original.problems[0].id, {driven, once}, {}, left_out);
  EXPECT_EQ(left_out, 1u);
  const commonroad::Scenario back = commonroad::parse_scenario(xml, "driven.xml");
  ASSERT_EQ(back.obstacles.size(), 1u);  // the file's nine dynamic obstacles are gone
  const commonroad::Obstacle& o = back.obstacles[0];
  EXPECT_EQ(o.id, 100000);
  EXPECT_EQ(o.type, "truck");
  EXPECT_EQ(o.shapes[0].length, 7.1);
  ASSERT_EQ(o.trajectory.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {  // exact to the bit
    EXPECT_EQ(o.trajectory[k].x, driven.trajectory[k].x);
    EXPECT_EQ(o.trajectory[k].theta, driven.trajectory[k].theta);
    EXPECT_EQ(o.trajectory[k].a, driven.trajectory[k].a);
  }
  EXPECT_EQ(back.lanelets.size(), original.lanelets.size());
  ASSERT_EQ(back.problems.size(), 1u);
  EXPECT_EQ(back.problems[0].id, original.problems[0].id);
  EXPECT_EQ(back.benchmark_id, original.benchmark_id);
}

TEST(DrivenScenario, A2018bFileKeepsItsFormAndTheObstaclesThatStayedRecorded) {
  if (!fs::exists(RTPLAN_SHARED_LARGE_SCENARIOS)) GTEST_SKIP() << "no shared scenarios";
  // CHN_Sha-6_4_T-1 is 2018b: <obstacle> elements with a role. Every dynamic one goes but
  // the kept one (as the file has it); the driven vehicle is written in the file's form.
  const std::string source = std::string(RTPLAN_SHARED_LARGE_SCENARIOS) + "/CHN_Sha-6_4_T-1.xml";
  const commonroad::Scenario original = commonroad::load_scenario(source);
  ASSERT_EQ(original.version, "2018b");
  const commonroad::Obstacle* kept = nullptr;
  for (const commonroad::Obstacle& o : original.obstacles)
    if (o.dynamic && o.id == 354) kept = &o;
  ASSERT_NE(kept, nullptr);
  commonroad::Obstacle driven = *kept;
  driven.id = 999999;
  std::size_t left_out = 0;
  const std::string xml = commonroad::driven_scenario_xml(source, original.problems[0].id, {driven}, {354}, left_out);
  EXPECT_EQ(xml.find("<dynamicObstacle"), std::string::npos);
  const commonroad::Scenario back = commonroad::parse_scenario(xml, "driven.xml");
  std::size_t dynamic = 0;
  for (const commonroad::Obstacle& o : back.obstacles) {
    if (!o.dynamic) continue;
    ++dynamic;
    EXPECT_TRUE(o.id == 354 || o.id == 999999) << o.id;
    ASSERT_EQ(o.trajectory.size(), kept->trajectory.size());
    EXPECT_EQ(o.trajectory.back().x, kept->trajectory.back().x);
  }
  EXPECT_EQ(dynamic, 2u);
}

}  // namespace
}  // namespace rtplan::sumo
