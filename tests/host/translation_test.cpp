// The drive does not depend on where the map lies (issue 42 item 9): every file of
// ../shared/scenarios, shifted as a whole, drives the same to within rounding.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "commonroad/loader.hpp"
#include "sim/closed_loop.hpp"

namespace rtplan::sim {
namespace {

const std::string kShared = RTPLAN_SHARED_SCENARIOS;  // ../shared/scenarios

/// How far apart the two drives' positions may be [m]: their inputs differ by the rounding
/// of coordinates this far out (0.9 nm at 5,000 km); the set stays within 0.2 um.
constexpr double kSameDrive = 1e-5;

/// Whether `e` is inside an obstacle's own <shape>, whose coordinates are about the
/// obstacle's position and move with it, not with the map.
bool in_obstacle_shape(pugi::xml_node e) {
  for (pugi::xml_node n = e.parent(); n && n.parent(); n = n.parent()) {
    const std::string parent = n.parent().name();
    if (std::string(n.name()) == "shape" && parent.size() > 8 && parent.compare(parent.size() - 8, 8, "Obstacle") == 0)
      return true;
    if (std::string(n.name()) == "shape" && parent == "obstacle") return true;  // 2018b
  }
  return false;
}

/// The scenario text `xml` with every map coordinate moved by (dx, dy) [m].
std::string shifted(const std::string& xml, double dx, double dy) {
  pugi::xml_document doc;
  if (!doc.load_string(xml.c_str(), pugi::parse_default | pugi::parse_declaration)) return {};
  std::vector<pugi::xml_node> coordinates;
  for (const pugi::xpath_node& x : doc.select_nodes("//x | //y")) coordinates.push_back(x.node());
  for (pugi::xml_node e : coordinates) {
    if (in_obstacle_shape(e)) continue;
    const double v = std::strtod(e.child_value(), nullptr);
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", v + (std::string(e.name()) == "x" ? dx : dy));
    e.text().set(text);
  }
  std::ostringstream out;
  doc.save(out, "", pugi::format_raw);
  return out.str();
}

std::vector<std::string> scenario_files() {
  std::vector<std::string> files;
  if (!std::filesystem::exists(kShared)) return files;
  for (const auto& e : std::filesystem::directory_iterator(kShared))
    if (e.path().extension() == ".xml") files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

class Translation : public ::testing::TestWithParam<std::string> {};

TEST_P(Translation, TheDriveIsTheSameWhereverTheMapLies) {
  // Before: 5 km away the drives of BEL_Zaventem-1_2, ZAM_Intersection-1_1 and
  // test_reading_complex_tl parted (the emergency's choice at an impact in step 0, a goal
  // slice border, a goal sample on the goal's edge, a lateral sample tie on -1e-15).
  std::ifstream in(kShared + "/" + GetParam(), std::ios::binary);
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const commonroad::Scenario base = commonroad::parse_scenario(xml, GetParam());
  if (base.problems.empty()) GTEST_SKIP() << "no planning problem";
  std::vector<SimResult> here;
  for (std::size_t p = 0; p < base.problems.size(); ++p) here.push_back(run_closed_loop(base, p, {}));
  for (const double shift : {5e3, 1e5, 5e6}) {
    SCOPED_TRACE("shifted by " + std::to_string(shift) + " m");
    const std::string moved = shifted(xml, shift, -shift);
    ASSERT_FALSE(moved.empty());
    const commonroad::Scenario far = commonroad::parse_scenario(moved, GetParam());
    ASSERT_EQ(far.problems.size(), base.problems.size());
    for (std::size_t p = 0; p < base.problems.size(); ++p) {
      const SimResult there = run_closed_loop(far, p, {});
      EXPECT_EQ(static_cast<int>(there.outcome), static_cast<int>(here[p].outcome)) << there.message;
      ASSERT_EQ(there.ego.size(), here[p].ego.size()) << "problem " << base.problems[p].id;
      double worst = 0.0;
      for (std::size_t i = 0; i < there.ego.size(); ++i)
        worst = std::max({worst, std::fabs(there.ego[i].x - shift - here[p].ego[i].x),
                          std::fabs(there.ego[i].y + shift - here[p].ego[i].y)});
      EXPECT_LT(worst, kSameDrive) << "problem " << base.problems[p].id;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SharedScenarios, Translation, ::testing::ValuesIn(scenario_files()),
                         [](const ::testing::TestParamInfo<std::string>& file) {
                           std::string name = file.param.substr(0, file.param.size() - 4);
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Translation);

}  // namespace
}  // namespace rtplan::sim
