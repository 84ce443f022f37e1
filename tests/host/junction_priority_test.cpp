// The right of way from the map's signs: what a sign says (give way, stop, priority road,
// right before left), the order of two approaches, and the signed approaches along a real
// route (ZAM_Intersection-1_1: a give-way approach crossing a priority road).
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <string>

#include "commonroad/junction_priority.hpp"
#include "commonroad/loader.hpp"
#include "commonroad/route.hpp"

namespace rtplan::commonroad {
namespace {

TrafficSign sign(std::vector<std::string> ids) {
  TrafficSign s;
  for (std::string& id : ids) s.elements.push_back({std::move(id), {}});
  return s;
}

TEST(SignPriority, GiveWayStopPriorityRoadAndRightBeforeLeft) {
  EXPECT_EQ(sign({"205"}).priority(), SignPriority::Yield);
  EXPECT_EQ(sign({"R1-2"}).priority(), SignPriority::Yield);
  EXPECT_EQ(sign({"206"}).priority(), SignPriority::Yield);
  EXPECT_EQ(sign({"R1-1"}).priority(), SignPriority::Yield);
  EXPECT_EQ(sign({"306"}).priority(), SignPriority::Priority);
  EXPECT_EQ(sign({"301"}).priority(), SignPriority::Priority);
  EXPECT_EQ(sign({"102"}).priority(), SignPriority::RightBeforeLeft);
  EXPECT_FALSE(sign({"274"}).priority().has_value());
  // A post with a priority road and a give-way: the lower right of way.
  EXPECT_EQ(sign({"306", "205"}).priority(), SignPriority::Yield);
}

TEST(GoesFirst, ByRankThenFromTheRightElseUndecided) {
  constexpr double east = 0.0, north = 0.5 * std::numbers::pi, south = -north;
  EXPECT_EQ(goes_first(ApproachRank::Priority, east, ApproachRank::Yield, north), true);
  EXPECT_EQ(goes_first(ApproachRank::Yield, east, ApproachRank::Unsigned, north), false);
  EXPECT_EQ(goes_first(ApproachRank::Unsigned, east, ApproachRank::Priority, north), false);
  // Right before left: heading east, a car heading north comes from the right and goes first;
  // one heading south comes from the left and waits.
  EXPECT_EQ(goes_first(ApproachRank::RightBeforeLeft, east, ApproachRank::RightBeforeLeft, north), false);
  EXPECT_EQ(goes_first(ApproachRank::RightBeforeLeft, east, ApproachRank::RightBeforeLeft, south), true);
  // The signs do not decide: both unsigned, both priority, right-before-left against none,
  // or two right-before-left approaches head on.
  EXPECT_FALSE(goes_first(ApproachRank::Unsigned, east, ApproachRank::Unsigned, north).has_value());
  EXPECT_FALSE(goes_first(ApproachRank::Priority, east, ApproachRank::Priority, north).has_value());
  EXPECT_FALSE(goes_first(ApproachRank::RightBeforeLeft, east, ApproachRank::Unsigned, north).has_value());
  EXPECT_FALSE(goes_first(ApproachRank::RightBeforeLeft, east, ApproachRank::RightBeforeLeft, std::numbers::pi).has_value());
}

TEST(RoutePriorities, TheGiveWayApproachOfARealRoute) {
  const std::string file = std::string(RTPLAN_SHARED_SCENARIOS) + "/ZAM_Intersection-1_1_T-1.xml";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no shared scenarios";
  const Scenario sc = load_scenario(file);
  const Route route = find_route(sc, sc.problems.at(0));
  ReferencePath path;
  ErrorDetail detail;
  ASSERT_EQ(path.init(route.reference, ReferenceConfig{}, detail), PlanStatus::Ok);
  const RoutePriorities p(sc, route, path);
  ASSERT_FALSE(p.empty());
  // The ego drives north from (44.5, -20); its lanelet 16 (sign 205) ends at y = -5.75.
  const auto s_at = [&](double y) {
    Projection pr;
    EXPECT_EQ(path.project(44.5, y, pr), PlanStatus::Ok);
    return pr.s;
  };
  EXPECT_EQ(p.at(s_at(0.0)), ApproachRank::Yield);   // in the junction
  EXPECT_EQ(p.at(s_at(-8.0)), ApproachRank::Yield);  // just before its line
  EXPECT_EQ(p.at(s_at(-8.0) + 40.0), ApproachRank::Unsigned);  // far beyond it
}

}  // namespace
}  // namespace rtplan::commonroad
