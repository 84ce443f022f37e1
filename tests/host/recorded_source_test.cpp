// `rtplan sim --record-inputs`: the recorded cycles as C++ source for the embedded runner,
// with their traffic rules and goal region, and what the embedded profile cannot hold refused.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "commonroad/loader.hpp"
#include "sim/recorded_source.hpp"

namespace rtplan::sim {
namespace {

SimResult recorded_red_light(int cycles) {
  const commonroad::Scenario sc = commonroad::load_scenario(std::string(RTPLAN_SHIPPED_SCENARIOS) + "/ZAM_RedLight-1_1_T-1.xml");
  SimOptions o;
  o.record_cycles = cycles;
  return run_closed_loop(sc, 0, o);
}

TEST(RecordedSource, ACycleKeepsItsStopLineAndItsGoalRegion) {
  const SimResult r = recorded_red_light(2);
  ASSERT_EQ(r.recorded.size(), 2u);
  ASSERT_EQ(r.recorded[0].lines.size(), 1u);  // the light's line, closed within the lookahead
  EXPECT_TRUE(r.recorded[0].goal_in_horizon);
  EXPECT_FALSE(r.recorded[0].goal_slices.empty());
  EXPECT_TRUE(r.recorded[0].input.rules.stop_lines.empty());  // the spans do not outlive the cycle
  const std::string src = recorded_scene_source(r, "red", {8, 16, 8, 128});
  EXPECT_NE(src.find("namespace red_data {"), std::string::npos);
  EXPECT_NE(src.find("const double kc0s[] = {"), std::string::npos);
  EXPECT_NE(src.find("const double kc1g[] = {"), std::string::npos);
  EXPECT_NE(src.find(", 1, kc0s, true, {"), std::string::npos);
  EXPECT_NE(src.find("const RecordedScene& red() {\n  using namespace red_data;"), std::string::npos);
}

TEST(RecordedSource, MoreThanTheEmbeddedProfileHoldsIsRefusedNamingTheCycle) {
  const SimResult r = recorded_red_light(1);
  try {
    (void)recorded_scene_source(r, "red", {8, 16, 8, 10});
    FAIL() << "78 goal slices written into a profile of 10";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("recorded cycle 0 has 0 speed limits, 1 stop lines and 78 goal slices"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)recorded_scene_source(r, "red", {8, 16, 0, 128}), std::runtime_error);
}

}  // namespace
}  // namespace rtplan::sim
