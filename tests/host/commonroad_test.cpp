// CommonRoad loader, route, goal check and closed loop on real scenario files.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <filesystem>
#include <fstream>

#include "commonroad/drivable_bounds.hpp"
#include "commonroad/lanelet_union.hpp"
#include "commonroad/loader.hpp"
#include "commonroad/route.hpp"
#include "rtplan/capacity.hpp"
#include "rtplan/planner.hpp"
#include "rtplan/trajectory_verifier.hpp"
#include "sim/closed_loop.hpp"
#include "sim/goal.hpp"
#include "sim/plan_exchange.hpp"
#include "sim/road_judge.hpp"
#include "sim/scene_obstacles.hpp"
#include "sim/vehicle_run.hpp"

namespace rtplan::commonroad {
namespace {

const std::string kShared = RTPLAN_SHARED_SCENARIOS;  // ../shared/scenarios
const std::string kShipped = RTPLAN_SHIPPED_SCENARIOS;  // scenarios/ in the repository
const std::string kSharedLarge = RTPLAN_SHARED_LARGE_SCENARIOS;  // ../shared/scenarios-large

std::string error_of(const std::string& xml) {
  try {
    parse_scenario(xml, "bad.xml");
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

TEST(Loader, TjunctionCountsMatchTheFile) {
  const Scenario s = load_scenario(kShipped + "/ZAM_Tjunction-1_42_T-1.xml");
  EXPECT_EQ(s.name, "ZAM_Tjunction-1_42_T-1");
  EXPECT_EQ(s.version, "2020a");
  EXPECT_DOUBLE_EQ(s.dt, 0.1);
  EXPECT_EQ(s.lanelets.size(), 12u);
  EXPECT_EQ(s.obstacles.size(), 5u);
  ASSERT_EQ(s.problems.size(), 1u);
  ASSERT_EQ(s.problems[0].goals.size(), 1u);
  const GoalState& g = s.problems[0].goals[0];
  EXPECT_EQ(g.lanelets, std::vector<LaneletId>{50203});
  ASSERT_TRUE(g.time.has_value());
  EXPECT_EQ(g.time->lo, 146);
  EXPECT_EQ(g.time->hi, 147);
  ASSERT_TRUE(g.velocity.has_value());
  const Lanelet& l = s.lanelets.at(50195);
  EXPECT_EQ(l.successors, (std::vector<LaneletId>{50209, 50211}));
  EXPECT_EQ(l.adjacent_left, 50197);
  EXPECT_FALSE(l.left_same_direction);
  EXPECT_EQ(l.center.size(), l.left.size());
  const Obstacle& o = s.obstacles[0];
  EXPECT_TRUE(o.dynamic);
  EXPECT_EQ(o.shapes[0].kind, Shape::Kind::Rectangle);
  EXPECT_DOUBLE_EQ(o.shapes[0].length, 5.0);
  ASSERT_TRUE(o.at(1).has_value());
  EXPECT_NEAR(o.at(1)->x, 55.015194, 1e-9);
  EXPECT_FALSE(o.at(100000).has_value());  // only within its recorded time span
}

TEST(Loader, AnElementTheFormatDoesNotHaveWhereItAllowsNoneIsAnError) {
  // Issue 42 item 6: <Time> in a goal was dropped (the goal reached at step 0), an <ellipse>
  // goal position too, and a <dynamicobstacle> vanished from the scene.
  const std::string problem =
      "<planningProblem id=\"9\"><initialState><position><point><x>0</x><y>0</y></point></position>"
      "<orientation><exact>0</exact></orientation><time><exact>0</exact></time><velocity><exact>1</exact></velocity>"
      "</initialState><goalState>GOAL</goalState></planningProblem>";
  auto load = [&](const std::string& goal, const std::string& extra = "") {
    std::string pp = problem;
    pp.replace(pp.find("GOAL"), 4, goal);
    return parse_scenario("<commonRoad benchmarkID=\"ZAM_El-1_1_T-1\" commonRoadVersion=\"2020a\" timeStepSize=\"0.1\">" + extra +
                              "<!-- a comment is no element -->" + pp + "</commonRoad>",
                          "el.xml");
  };
  const std::string time = "<time><intervalStart>5</intervalStart><intervalEnd>9</intervalEnd></time>";
  EXPECT_EQ(load(time).problems.at(0).goals.at(0).time->hi, 9.0);
  const std::pair<std::string, std::string> bad[] = {
      {"<Time><intervalStart>5</intervalStart><intervalEnd>9</intervalEnd></Time>", "el.xml: <goalState>: unknown element <Time>"},
      {time + "<position><ellipse><a>1</a></ellipse></position>", "el.xml: <position>: unknown element <ellipse>"},
  };
  for (const auto& [goal, message] : bad) {
    try {
      (void)load(goal);
      ADD_FAILURE() << "accepted " << goal;
    } catch (const LoadError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  try {
    (void)load(time, "<dynamicobstacle id=\"3\"/>");
    ADD_FAILURE() << "accepted <dynamicobstacle>";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("el.xml: <commonRoad>: unknown element <dynamicobstacle>"), std::string::npos) << e.what();
  }
}

TEST(Loader, ANumberIsTheWholeTextOfItsElement) {
  // Issue 42: strtod read "1.5.5" as 1.5, "15abc" and "15 16" as 15, "0x23" as 35, and
  // <x>1<!-- c -->5</x> as 1. A number is its element's whole character data (XML's:
  // comments aside, white space around it trimmed) in XSD's lexical form.
  auto x_of = [](const std::string& x, const std::string& dt = "0.1") {
    const std::string xml = "<commonRoad benchmarkID=\"ZAM_Num-1_1_T-1\" commonRoadVersion=\"2020a\" timeStepSize=\"" + dt +
                            "\"><staticObstacle id=\"3\"><type>unknown</type><shape><circle><radius>1</radius></circle>"
                            "</shape><initialState><position><point><x>" + x + "</x><y>0</y></point></position>"
                            "<orientation><exact>0</exact></orientation><time><exact>0</exact></time></initialState>"
                            "</staticObstacle></commonRoad>";
    return parse_scenario(xml, "num.xml").obstacles.at(0).initial.x;
  };
  EXPECT_EQ(x_of("1.5"), 1.5);
  EXPECT_EQ(x_of(" \n -2.5e1 \t"), -25.0);
  EXPECT_EQ(x_of(".5"), 0.5);
  EXPECT_EQ(x_of("+3."), 3.0);
  EXPECT_EQ(x_of("1<!-- c -->5"), 15.0);
  for (const char* bad : {"1.5.5", "15abc", "15 16", "1_5", "0x23", "inf", "nan", "", "e5", "1e", "--1"}) {
    try {
      (void)x_of(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const LoadError& e) {
      EXPECT_NE(std::string(e.what()).find("num.xml: <point>: <x> is not a finite number: '" + std::string(bad) + "'"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_THROW((void)x_of("1", "0.1abc"), LoadError);
  EXPECT_THROW((void)x_of("1<b/>"), LoadError);
}

TEST(Loader, AnIdGivenTwiceToObstaclesOrPlanningProblemsIsAnError) {
  // Two planning problems of one id shared a run folder, the second overwriting the first.
  const std::string pp = "<planningProblem id=\"100\"><initialState><position><point><x>0</x><y>0</y></point></position>"
                         "<time><exact>0</exact></time></initialState></planningProblem>";
  const std::string head = "<commonRoad benchmarkID=\"ZAM_Dup-1_1_T-1\" commonRoadVersion=\"2020a\" timeStepSize=\"0.1\">";
  try {
    (void)parse_scenario(head + pp + pp + "</commonRoad>", "dup.xml");
    ADD_FAILURE() << "accepted";
  } catch (const LoadError& e) {
    EXPECT_STREQ(e.what(), "dup.xml: <planningProblem id=\"100\">: planning problem id given twice (CommonRoad ids are unique in a file)");
  }
  const std::string obstacle = "<staticObstacle id=\"7\"><type>unknown</type><shape><circle><radius>1</radius></circle></shape>"
                               "<initialState><position><point><x>0</x><y>0</y></point></position><orientation><exact>0"
                               "</exact></orientation><time><exact>0</exact></time></initialState></staticObstacle>";
  EXPECT_THROW((void)parse_scenario(head + obstacle + obstacle + "</commonRoad>", "dup.xml"), LoadError);
  EXPECT_NO_THROW((void)parse_scenario(head + obstacle + pp + "</commonRoad>", "dup.xml"));
}

TEST(Loader, APositionGivenAsARegionIsItsCentre) {
  // CommonRoad's schema allows a state's position as shapes (DEU_A9-3_1 has such
  // obstacles); it was rejected with "only an exact <point> position is supported".
  const std::string obstacle = R"(<dynamicObstacle id="7"><type>car</type>
      <shape><rectangle><length>4</length><width>2</width></rectangle></shape>
      <initialState><position><rectangle><length>0.6</length><width>0.4</width><orientation>0.3</orientation>
        <center><x>10</x><y>4</y></center></rectangle></position><orientation><exact>0</exact></orientation>
        <time><exact>0</exact></time><velocity><exact>1</exact></velocity></initialState>
      <trajectory><state><position><polygon><point><x>1</x><y>1</y></point><point><x>3</x><y>1</y></point>
        <point><x>3</x><y>5</y></point></polygon></position><orientation><exact>0</exact></orientation>
        <time><exact>1</exact></time><velocity><exact>1</exact></velocity></state></trajectory></dynamicObstacle>)";
  const Scenario s = parse_scenario(
      "<commonRoad benchmarkID=\"ZAM_Region-1_1_T-1\" commonRoadVersion=\"2020a\" timeStepSize=\"0.1\">" + obstacle +
          "</commonRoad>",
      "region.xml");
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(s.obstacles[0].initial.x, 10.0);
  EXPECT_DOUBLE_EQ(s.obstacles[0].initial.y, 4.0);
  ASSERT_EQ(s.obstacles[0].trajectory.size(), 1u);
  EXPECT_DOUBLE_EQ(s.obstacles[0].trajectory[0].x, 2.0);
  EXPECT_DOUBLE_EQ(s.obstacles[0].trajectory[0].y, 3.0);
  // A position with neither is still an error that says what it needs.
  EXPECT_THROW(parse_scenario("<commonRoad benchmarkID=\"ZAM_Region-1_1_T-1\" commonRoadVersion=\"2020a\" "
                              "timeStepSize=\"0.1\"><dynamicObstacle id=\"7\"><type>car</type><shape><circle>"
                              "<radius>1</radius></circle></shape><initialState><position/><time><exact>0</exact>"
                              "</time></initialState></dynamicObstacle></commonRoad>",
                              "bad.xml"),
               LoadError);
}

TEST(ClosedLoop, AnObstaclePolygonInMapCoordinatesFarFromTheOriginIsPlannedAround) {
  // A static obstacle at the origin whose polygon lies 5 km away (map coordinates): the
  // planner takes shapes about their own centre, so it is the same obstacle there, not an
  // "obstacle polygon vertex ... beyond 1000 m" error for every cycle.
  const double x0 = 5000.0;
  auto pts = [&](double y) {
    std::string out;
    for (double x : {0.0, 100.0, 200.0}) out += "<point><x>" + std::to_string(x0 + x) + "</x><y>" + std::to_string(y) + "</y></point>";
    return out;
  };
  const std::string xml =
      "<commonRoad benchmarkID=\"ZAM_Far-1_1_T-1\" commonRoadVersion=\"2020a\" timeStepSize=\"0.1\">"
      "<lanelet id=\"1\"><leftBound>" + pts(3.5) + "</leftBound><rightBound>" + pts(-3.5) + "</rightBound></lanelet>"
      "<staticObstacle id=\"5\"><type>parkedVehicle</type><shape><polygon>"
      "<point><x>" + std::to_string(x0 + 60) + "</x><y>-3.4</y></point><point><x>" + std::to_string(x0 + 64.5) +
      "</x><y>-3.4</y></point><point><x>" + std::to_string(x0 + 64.5) + "</x><y>-1.6</y></point><point><x>" +
      std::to_string(x0 + 60) + "</x><y>-1.6</y></point></polygon></shape><initialState><position><point><x>0</x>"
      "<y>0</y></point></position><orientation><exact>0</exact></orientation><time><exact>0</exact></time></initialState>"
      "</staticObstacle><planningProblem id=\"1\"><initialState><position><point><x>" + std::to_string(x0 + 20) +
      "</x><y>-1.75</y></point></position><orientation><exact>0</exact></orientation><time><exact>0</exact></time>"
      "<velocity><exact>8</exact></velocity></initialState><goalState><time><intervalStart>80</intervalStart>"
      "<intervalEnd>80</intervalEnd></time></goalState></planningProblem></commonRoad>";
  const Scenario s = parse_scenario(xml, "far.xml");
  const sim::SimResult r = sim::run_closed_loop(s, 0, {});
  EXPECT_EQ(r.outcome, sim::RunOutcome::GoalReached) << r.message;
  ASSERT_TRUE(r.min_obstacle_distance_m.has_value());
  EXPECT_GT(*r.min_obstacle_distance_m, 0.0);
  EXPECT_LT(*r.min_obstacle_distance_m, 5.0);  // it passed the parked car
}

TEST(Loader, GoalKindsAndOldFormat) {
  if (!std::filesystem::exists(kShared)) GTEST_SKIP() << "no shared scenarios";
  // A rectangle goal with orientation and time, and a 2018b file with <obstacle role>.
  const Scenario b = load_scenario(kShared + "/C-DEU_B471-1_3_T-1.xml");
  ASSERT_EQ(b.problems[0].goals[0].shapes.size(), 1u);
  EXPECT_DOUBLE_EQ(b.problems[0].goals[0].shapes[0].length, 44.0763);
  EXPECT_TRUE(b.problems[0].goals[0].orientation.has_value());
  const Scenario old = load_scenario(kShared + "/USA_US101-3_3_T-1.xml");
  EXPECT_EQ(old.version, "2018b");
  EXPECT_EQ(old.obstacles.size(), 12u);
  const Scenario none = load_scenario(kShared + "/test_reading_obstacles.xml");
  EXPECT_TRUE(none.lanelets.empty());
  EXPECT_TRUE(none.problems.empty());
}

TEST(Loader, EveryFileOfTheSetLoads) {
  if (!std::filesystem::exists(kShared)) GTEST_SKIP() << "no shared scenarios";
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(kShared)) {
    if (e.path().extension() != ".xml") continue;
    EXPECT_NO_THROW(load_scenario(e.path().string())) << e.path();
    ++files;
  }
  EXPECT_GE(files, 30);
}

TEST(Loader, ADirectoryOrAnEmptyFileIsNamedAsSuch) {
  // Before: both said "invalid XML: No document element found".
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "rtplan_loader_dir_test";
  std::filesystem::create_directories(dir);
  auto message = [](const std::string& path) {
    try {
      (void)load_scenario(path);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(dir.string()), dir.string() + ": is a directory, not a scenario file");
  const std::string empty = (dir / "empty.xml").string();
  std::ofstream(empty) << "  \n";
  EXPECT_EQ(message(empty), empty + ": the scenario file is empty");
  std::filesystem::remove_all(dir);
}

TEST(Loader, BadInputNamesFileElementAndId) {
  EXPECT_NE(error_of("<commonRoad><lanelet id=\"1\"><leftBound>").find("bad.xml:1: invalid XML"), std::string::npos);
  EXPECT_EQ(error_of("garbage"), "bad.xml:1: invalid XML: No document element found");
  EXPECT_EQ(error_of("<other/>"), "bad.xml: the root element is not <commonRoad>");
  const std::string lane =
      "<lanelet id=\"3\"><leftBound><point><x>0</x><y>1</y></point><point><x>10</x><y>1</y></point></leftBound>"
      "<rightBound><point><x>0</x><y>-1</y></point><point><x>10</x><y>Y</y></point></rightBound>%s</lanelet>";
  auto doc = [&](const std::string& y, const std::string& extra) {
    std::string l = lane;
    l.replace(l.find("Y"), 1, y);
    l.replace(l.find("%s"), 2, extra);
    return "<commonRoad timeStepSize=\"0.1\">" + l + "</commonRoad>";
  };
  EXPECT_EQ(error_of(doc("nan", "")), "bad.xml: <point>: <y> is not a finite number: 'nan'");
  EXPECT_EQ(error_of(doc("-1", "<successor ref=\"99\"/>")), "bad.xml: <lanelet id=\"3\">: reference to missing lanelet 99");
  EXPECT_EQ(error_of(doc("-1", "")), "");
  EXPECT_EQ(error_of("<commonRoad timeStepSize=\"0.1\"><dynamicObstacle id=\"7\"><shape><rectangle><length>-1</length>"
                     "<width>2</width></rectangle></shape></dynamicObstacle></commonRoad>"),
            "bad.xml: <rectangle>: length and width must be > 0");
  EXPECT_EQ(error_of("<commonRoad timeStepSize=\"0.1\"><dynamicObstacle id=\"7\"><shape><circle><radius>1</radius></circle>"
                     "</shape></dynamicObstacle></commonRoad>"),
            "bad.xml: <dynamicObstacle id=\"7\">: missing <initialState>");
}

TEST(Loader, NumbersOutsideTheirRangeAreRejectedNotWrapped) {
  // Before: a goal intervalEnd of 3e9 ended the run "at step 0", an initial time of
  // 2147483640 overflowed after one step, 1e300 ran as 0 and ref 4294967298 meant lanelet 2
  // (lanelet ids are 64-bit now: it is lanelet 4294967298, which the file does not have).
  const std::string lane =
      "<lanelet id=\"2\"><leftBound><point><x>0</x><y>1</y></point><point><x>10</x><y>1</y></point></leftBound>"
      "<rightBound><point><x>0</x><y>-1</y></point><point><x>10</x><y>-1</y></point></rightBound>REF</lanelet>";
  auto problem = [&](const std::string& t0, const std::string& goal_end, const std::string& ref) {
    std::string l = lane;
    l.replace(l.find("REF"), 3, ref);
    return "<commonRoad timeStepSize=\"0.1\">" + l +
           "<planningProblem id=\"9\"><initialState><position><point><x>1</x><y>0</y></point></position>"
           "<orientation><exact>0</exact></orientation><time><exact>" + t0 + "</exact></time>"
           "<velocity><exact>5</exact></velocity></initialState><goalState><time><intervalStart>0</intervalStart>"
           "<intervalEnd>" + goal_end + "</intervalEnd></time></goalState></planningProblem></commonRoad>";
  };
  EXPECT_EQ(error_of(problem("0", "50", "")), "");
  EXPECT_EQ(error_of(problem("0", "3e9", "")),
            "bad.xml: <time>: <intervalEnd> is not a time step (an integer in [0, 100000000]): '3e9'");
  EXPECT_EQ(error_of(problem("0", "1e300", "")),
            "bad.xml: <time>: <intervalEnd> is not a time step (an integer in [0, 100000000]): '1e300'");
  EXPECT_EQ(error_of(problem("2147483640", "50", "")),
            "bad.xml: <time>: <exact> is not a time step (an integer in [0, 100000000]): '2147483640'");
  EXPECT_EQ(error_of(problem("0.5", "50", "")),
            "bad.xml: <time>: <exact> is not a time step (an integer in [0, 100000000]): '0.5'");
  EXPECT_EQ(error_of(problem("-1", "50", "")),
            "bad.xml: <time>: <exact> is not a time step (an integer in [0, 100000000]): '-1'");
  EXPECT_EQ(error_of(problem("0", "50", "<successor ref=\"4294967298\"/>")),
            "bad.xml: <lanelet id=\"2\">: reference to missing lanelet 4294967298");
  EXPECT_EQ(error_of(problem("0", "50", "<successor ref=\"18446744073709551618\"/>")),
            "bad.xml: <successor>: attribute ref is outside the 64-bit integer range: '18446744073709551618'");
  // An obstacle's id stays 32-bit (the planner's and the DDS messages' are): beyond, an error.
  EXPECT_EQ(error_of("<commonRoad timeStepSize=\"0.1\"><staticObstacle id=\"4294967298\"><type>parkedVehicle</type>"
                     "<shape><circle><radius>1</radius></circle></shape><initialState><position><point><x>0</x><y>0</y>"
                     "</point></position><orientation><exact>0</exact></orientation><time><exact>0</exact></time>"
                     "</initialState></staticObstacle></commonRoad>"),
            "bad.xml: <staticObstacle id=\"4294967298\">: attribute id is outside the 32-bit integer range: '4294967298'");
}

TEST(Route, LaneletIdsBeyond32BitsAreDrivenOn) {
  // scenarios_lg_borregas_ave_59 (an OpenStreetMap map) numbers its lanelets from 3041600000:
  // it was rejected ("outside the 32-bit integer range"); CommonRoad's ids are integers.
  auto lanelet = [](const std::string& id, double x0, const std::string& next) {
    auto pt = [](double x, double y) { return "<point><x>" + std::to_string(x) + "</x><y>" + std::to_string(y) + "</y></point>"; };
    return "<lanelet id=\"" + id + "\"><leftBound>" + pt(x0, 1.75) + pt(x0 + 50, 1.75) + "</leftBound><rightBound>" +
           pt(x0, -1.75) + pt(x0 + 50, -1.75) + "</rightBound>" + next + "</lanelet>";
  };
  const std::string xml = "<commonRoad benchmarkID=\"ZAM_Big-1_1_T-1\" commonRoadVersion=\"2020a\" timeStepSize=\"0.1\">" +
                          lanelet("3041600000", 0, "<successor ref=\"9223372036854775807\"/>") +
                          lanelet("9223372036854775807", 50, "<predecessor ref=\"3041600000\"/>") +
                          "<planningProblem id=\"1\"><initialState><position><point><x>5</x><y>0</y></point></position>"
                          "<orientation><exact>0</exact></orientation><time><exact>0</exact></time><velocity><exact>8"
                          "</exact></velocity></initialState><goalState><position><lanelet ref=\"9223372036854775807\"/>"
                          "</position><time><intervalStart>0</intervalStart><intervalEnd>100</intervalEnd></time>"
                          "</goalState></planningProblem></commonRoad>";
  const Scenario s = parse_scenario(xml, "big_ids.xml");
  ASSERT_EQ(s.lanelets.size(), 2u);
  EXPECT_EQ(s.lanelets.at(3041600000).successors, (std::vector<LaneletId>{9223372036854775807}));
  EXPECT_EQ(find_route(s, s.problems[0]).lanelets, (std::vector<LaneletId>{3041600000, 9223372036854775807}));
  const sim::SimResult r = sim::run_closed_loop(s, 0, {});
  EXPECT_EQ(r.outcome, sim::RunOutcome::GoalReached) << r.message;
}

TEST(Loader, OccupancySetsAreRead) {
  if (!std::filesystem::exists(kShared)) GTEST_SKIP() << "no shared scenarios";
  const Scenario s = load_scenario(kShared + "/ZAM_Urban-7_1_S-2.xml");
  const Obstacle* set_based = nullptr;
  for (const Obstacle& o : s.obstacles)
    if (o.id == 99) set_based = &o;
  ASSERT_NE(set_based, nullptr);
  EXPECT_EQ(set_based->occupancies.size(), 30u);
  EXPECT_TRUE(set_based->trajectory.empty());
  EXPECT_FALSE(set_based->at(1).has_value());
  ASSERT_EQ(set_based->occupied_at(1).size(), 1u);  // known at step 1 by its occupancy only
  EXPECT_EQ(set_based->occupied_at(1)[0].size(), 7u);
  EXPECT_TRUE(set_based->occupied_at(1000).empty());
}

TEST(Route, TjunctionLeftTurnRoute) {
  const Scenario s = load_scenario(kShipped + "/ZAM_Tjunction-1_42_T-1.xml");
  const Route r = find_route(s, s.problems[0]);
  ASSERT_GE(r.lanelets.size(), 2u);
  EXPECT_EQ(r.lanelets.back(), 50203);  // the goal lanelet
  EXPECT_TRUE(point_in_polygon({s.problems[0].initial.x, s.problems[0].initial.y}, s.lanelets.at(r.lanelets[0]).polygon()));
  EXPECT_GT(r.reference.size(), 10u);
  EXPECT_FALSE(r.left.empty());
  EXPECT_FALSE(r.right.empty());
}

/// A straight lanelet from x0 to x1 between y_right and y_right + 3.5, driving in +x.
Lanelet straight_lanelet(int id, double x0, double x1, double y_right) {
  Lanelet l;
  l.id = id;
  for (int i = 0; i <= 5; ++i) {
    const double x = x0 + (x1 - x0) * i / 5.0;
    l.left.push_back({x, y_right + 3.5});
    l.right.push_back({x, y_right});
    l.center.push_back({x, y_right + 1.75});
  }
  return l;
}

TEST(Route, LaneChangesComeAsEarlyAsTheGraphAllows) {
  // Two lanes of three lanelets: left 1 -> 2 -> 3, right 4 -> 5 -> 6; the goal is 6. The
  // right lane's first lanelet ends 1 m later than its neighbour, so changing there is 1 m
  // longer than changing from 2; the earlier change must still win, so that the ego is in
  // the goal's lane long before the goal.
  Scenario s;
  const double ends_left[] = {0.0, 50.0, 100.0, 150.0}, ends_right[] = {0.0, 51.0, 100.0, 150.0};
  for (int i = 0; i < 3; ++i) {
    Lanelet left = straight_lanelet(1 + i, ends_left[i], ends_left[i + 1], 0.0);
    Lanelet right = straight_lanelet(4 + i, ends_right[i], ends_right[i + 1], -3.5);
    if (i < 2) left.successors = {2 + i}, right.successors = {5 + i};
    left.adjacent_right = 4 + i;
    right.adjacent_left = 1 + i;
    s.lanelets[left.id] = left;
    s.lanelets[right.id] = right;
  }
  PlanningProblem pp;
  pp.initial.x = 5.0;
  pp.initial.y = 1.75;
  GoalState g;
  g.lanelets = {6};
  pp.goals = {g};
  EXPECT_EQ(find_route(s, pp).lanelets, (std::vector<LaneletId>{1, 4, 5, 6}));
}

TEST(Route, AStartInTheLaneOfTheOtherDirectionStartsInTheNearestLaneOfItsOwn) {
  // Issue 39 ("no lanelet under the initial state in driving direction", 1.75 m off a centre
  // line): a car overtaking in the lane of the other direction, on a map whose centre lines
  // have a point every 20 m. The nearest centre line of its direction was looked for among
  // the points (all farther than 5 m), not along the line (3.5 m).
  Scenario s;
  Lanelet own = straight_lanelet(1, 0.0, 100.0, -3.5), other = straight_lanelet(2, 0.0, 100.0, 0.0);
  std::reverse(other.left.begin(), other.left.end());  // the other direction: from x = 100 to 0
  std::reverse(other.right.begin(), other.right.end());
  std::reverse(other.center.begin(), other.center.end());
  std::swap(other.left, other.right);
  s.lanelets[1] = own;
  s.lanelets[2] = other;
  PlanningProblem pp;
  pp.initial.x = 30.0;  // 10 m from the nearest centre line points of either lanelet
  pp.initial.y = 1.75;  // in lanelet 2, heading along lanelet 1
  GoalState g;
  g.lanelets = {1};
  pp.goals = {g};
  EXPECT_EQ(find_route(s, pp).lanelets, (std::vector<LaneletId>{1}));
  pp.initial.y = 4.0;  // beside the road, 5.25 m from lanelet 1's centre line: too far
  try {
    (void)find_route(s, pp);
    ADD_FAILURE() << "a route from 5.25 m beside the lane";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("(lanelet 2) is 2.2 m away"), std::string::npos) << e.what();
  }
}

TEST(Polyline, TheFirstPassNearAPointIsTakenNotTheNearest) {
  // 0 -> 100 along y = 0, then back along y = 0.3: p = (40, 0.2) lies 0.2 m from the way out
  // and 0.1 m from the way back.
  const std::vector<Point2> pts{{0.0, 0.0}, {100.0, 0.0}, {100.0, 0.3}, {0.0, 0.3}};
  EXPECT_NEAR(arc_of(pts, {40.0, 0.2}), 100.0 + 0.3 + 60.0, 1e-9);
  EXPECT_NEAR(first_pass_arc(pts, {40.0, 0.2}, 0.5), 40.0, 1e-9);
  EXPECT_NEAR(first_pass_arc(pts, {40.0, 0.2}, 0.05), 100.0 + 0.3 + 60.0, 1e-9);  // beyond the slack
}

TEST(Route, OnARingTheCarStartsOnTheFirstPassOfTheRoute) {
  // DEU_Hhr-1_1: a 4.6 km track whose goal lies just behind the start; the tail beyond the
  // goal runs on past the start, and the start was placed there, 4.6 km along: the route was
  // cut to its last 48 m and the car stood at its end for 170 s.
  if (!std::filesystem::exists(kSharedLarge)) GTEST_SKIP() << "no shared scenarios";
  const Scenario s = load_scenario(kSharedLarge + "/DEU_Hhr-1_1.xml");
  const Route r = find_route(s, s.problems[0]);
  EXPECT_GT(polyline_length(r.reference), 4000.0);
  EXPECT_LT(arc_of(r.reference, {s.problems[0].initial.x, s.problems[0].initial.y}), 50.0);
}

TEST(Route, InitialStateOffTheMapSaysHowFar) {
  if (!std::filesystem::exists(kShared)) GTEST_SKIP() << "no shared scenarios";
  const Scenario s = load_scenario(kShared + "/DEU_TestIntersectionInteract-3_1_T-1.xml");
  try {
    (void)find_route(s, s.problems[0]);
    FAIL() << "a route from 58 m off the map";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("(0.00, -59.00)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(lanelet 15) is 58.5 m away"), std::string::npos) << e.what();
  }
}

TEST(Goal, AllConditionsOfAGoalStateMustHold) {
  const Scenario s = load_scenario(kShipped + "/ZAM_Tjunction-1_42_T-1.xml");
  const PlanningProblem& pp = s.problems[0];
  const auto& c = s.lanelets.at(50203).center;
  const Point2 mid = c[c.size() / 2];
  sim::EgoSample e{0, mid.x, mid.y, 0.0, 5.0, 0.0, 0.0};
  EXPECT_TRUE(sim::goal_reached(s, pp, 146, e));
  EXPECT_FALSE(sim::goal_reached(s, pp, 145, e));  // outside the time interval
  e.v = 11.0;                                      // outside [-2.37, 10.63]
  EXPECT_FALSE(sim::goal_reached(s, pp, 146, e));
  e.v = 5.0;
  e.x += 100.0;  // off the goal lanelet
  EXPECT_FALSE(sim::goal_reached(s, pp, 146, e));
}

TEST(ClosedLoop, TjunctionLeftTurnReachesTheGoal) {
  const Scenario s = load_scenario(kShipped + "/ZAM_Tjunction-1_42_T-1.xml");
  const sim::SimResult r = sim::run_closed_loop(s, 0, {});
  EXPECT_EQ(r.outcome, sim::RunOutcome::GoalReached) << r.message;
  EXPECT_EQ(r.steps, 146);
  ASSERT_TRUE(r.min_obstacle_distance_m.has_value());
  EXPECT_GT(*r.min_obstacle_distance_m, 0.5);
  EXPECT_EQ(r.ego.size(), static_cast<std::size_t>(r.steps) + 1);
  for (int st : r.statuses) EXPECT_GE(st, 0);
}

TEST(ClosedLoop, RegressionOutcomesOnAFewScenarios) {
  if (!std::filesystem::exists(kShared)) GTEST_SKIP() << "no shared scenarios";
  const std::pair<const char*, const char*> cases[] = {
      {"ZAM_Tutorial-1_2_T-1", "goal_reached"},   {"DEU_Flensburg-28_1_T-1", "goal_reached"},
      {"USA_US101-24_2_T-1", "goal_reached"},     {"ZAM_Zip-2_1_T-1", "error"},
      {"ZAM_Intersection-1_1_T-1", "goal_reached"}, {"ZAM_Urban-7_1_S-2", "goal_reached"},
      {"ZAM_Urban-3_3_Repair", "goal_reached"},
      // Reached its goal only by cutting a corner 0.4 m off the lanelets (the checker refuted
      // it); with the whole footprint on the road nothing was feasible in the turn, where
      // the smoothed reference runs beyond the road's inner edge. Needed the reference
      // fitted to the road (shifted out of the corner in init):
      {"DEU_Flensburg-16_1_T-1", "goal_reached"},
      // Its goal asks for 37-47 m/s on a road signed 33.3 m/s (sign 274): the rule wins
      // (issue 40); with the rules ignored it needed a cruise speed above 30 m/s and the
      // arrival-time speed feedback.
      {"OSC_Overtake-1_1_T-1", "timeout"},
      // Needed obstacles that keep their speed beyond their record (a lead car "stopped" there):
      {"USA_US101-6_1_T-1", "goal_reached"},
      // Needed the early lane change into the goal's lane:
      {"USA_US101-15_1_T-1", "goal_reached"},
      // Needed a tight turn followed (curvature bound 0.3 1/m) rather than cut off the road:
      {"DEU_Flensburg-58_1_T-1", "goal_reached"},
      // A swerve around the blocked lane at 20 m/s: the 4 x 4 x 4 grid's nearest end times
      // needed 13 m/s^2 of lateral acceleration (above the 11.5 m/s^2 friction limit); six
      // end times include one that swerves within it:
      {"ZAM_Over-1_1", "goal_reached"},
      // Starts inside an obstacle: step 0 is judged like every other step.
      {"test_reading_all", "collision"}};
  for (const auto& [name, outcome] : cases) {
    const Scenario s = load_scenario(kShared + "/" + name + ".xml");
    EXPECT_STREQ(sim::outcome_name(sim::run_closed_loop(s, 0, {}).outcome), outcome) << name;
  }
}

TEST(ClosedLoop, SmallGoalBoxesAreMetWithEveryConditionAndNoStepJumps) {
  const std::string large = kShared + "-large";
  if (!std::filesystem::exists(large)) GTEST_SKIP() << "no shared scenarios-large";
  const std::pair<const char*, const char*> cases[] = {
      // A 2.5 m goal box on a turn: the cruise asked for once late rushed the car through
      // it and past its heading; the car's own speed was on time.
      {"USA_Lanker-2_9_T-1", "goal_reached"},
      // Ended 0.008 rad outside the heading interval: J_goal aims inside it now.
      {"USA_US101-29_1_T-1", "goal_reached"},
      // Reached its stop goal after a 1.7 m step at 1.2 m/s (a one-step arrival profile),
      // then a step after its window closed (braked for at stop_decel from inside).
      {"ZAM_ACC-1_2_T-1", "goal_reached"},
      // Already in its goal lanelet, which is the goal at one instant 2.7 s on: left it to
      // pass a slowing car on the right, 0.2 m outside at the end (w_goal_miss).
      {"USA_US101-10_2_T-1", "goal_reached"}};
  for (const auto& [name, outcome] : cases) {
    const Scenario s = load_scenario(large + "/" + name + ".xml");
    const sim::SimResult r = sim::run_closed_loop(s, 0, {});
    EXPECT_STREQ(sim::outcome_name(r.outcome), outcome) << name << ": " << r.message;
    // The drive moves as its speeds say (what the sim ends as invalid_plan otherwise).
    for (std::size_t i = 1; i < r.ego.size(); ++i) {
      const auto& a = r.ego[i - 1];
      const auto& b = r.ego[i];
      EXPECT_LT(motion_excess({a.t, a.x, a.y, a.theta, a.v, a.a, a.kappa}, {b.t, b.x, b.y, b.theta, b.v, b.a, b.kappa}), 0.0)
          << name << " step " << i;
    }
  }
}

TEST(ClosedLoop, AFollowerClosingInIsNotBrakedInFrontOf) {
  // Issue 39's largest class: hit from behind after braking in front of a recorded follower
  // (which does not react). Two straight lanes, the follower 8 m behind closing at 4 m/s,
  // the ego at 14 m/s with a goal speed of 19-23 m/s: it must get away, not brake.
  const Scenario s = load_scenario(kShipped + "/ZAM_Follower-1_1_T-1.xml");
  const sim::SimResult r = sim::run_closed_loop(s, 0, {});
  EXPECT_EQ(r.outcome, sim::RunOutcome::GoalReached) << r.message;
  ASSERT_TRUE(r.min_obstacle_distance_m.has_value());
  EXPECT_GT(*r.min_obstacle_distance_m, 1.0);
}

TEST(Route, ARouteDrawnWithMorePointsThanThePlannerHoldsIsResampledNotRefused) {
  // Issue 42 item 3: a 1 km lanelet with a point every 0.5 m failed with PathCapacity; a
  // 20,000-point lanelet took 36 s of road bounds first. The route is the same road at a
  // spacing the planner holds, and the lanelet's area is queried piece by piece.
  Scenario s;
  Lanelet l;
  l.id = 1;
  for (int i = 0; i <= 2000; ++i) {
    const double x = 0.5 * i, y = 5.0 * std::sin(x / 100.0);
    l.left.push_back({x, y + 1.75});
    l.right.push_back({x, y - 1.75});
    l.center.push_back({x, y});
  }
  s.lanelets[1] = l;
  PlanningProblem pp;
  pp.initial = {0, 20.0, 5.0 * std::sin(0.2), std::atan(0.05 * std::cos(0.2)), 10.0, 0.0, std::nullopt};
  GoalState g;
  g.lanelets = {1};
  pp.goals = {g};
  const Route r = find_route(s, pp);
  EXPECT_LE(r.reference.size(), kMaxPathPoints);
  EXPECT_GT(polyline_length(r.reference), 540.0);  // to the goal lanelet's middle and 60 m on: 1,100 points at 0.5 m
  for (const Point2& p : r.reference) EXPECT_NEAR(p.y, 5.0 * std::sin(p.x / 100.0), 0.01) << p.x;  // on the road
  PlannerConfig cfg;
  Planner planner;
  EXPECT_EQ(sim::init_planner(planner, cfg, r), PlanStatus::Ok);
  // fit_to_capacity leaves a route the planner holds as it is.
  std::vector<Point2> few = {{0, 0}, {1, 0}, {3, 0}};
  fit_to_capacity(few, 10);
  EXPECT_EQ(few.size(), 3u);
  EXPECT_EQ(few[1].x, 1.0);
  // The area in pieces is the area: distances agree with the lanelet's whole polygon.
  const LaneletUnion pieces(s);
  const std::vector<Point2> whole = l.polygon();
  for (int k = 0; k < 200; ++k) {
    const Point2 p{5.0 * k, 6.0 * std::sin(0.37 * k)};
    const double d = point_in_polygon(p, whole) ? 0.0 : polyline_distance(p, whole);
    EXPECT_NEAR(pieces.distance(p, 50.0), std::min(d, 50.0), 1e-9) << p.x << " " << p.y;
  }
}

/// A ring of four lanelets of radius r [m] round the origin, counter-clockwise, 3.5 m wide.
Scenario ring_of_four(double r) {
  Scenario s;
  const double pi = std::acos(-1.0);
  for (int k = 0; k < 4; ++k) {
    Lanelet l;
    l.id = k + 1;
    for (int i = 0; i <= 20; ++i) {
      const double phi = 0.5 * pi * (k + i / 20.0);
      const Point2 u{std::cos(phi), std::sin(phi)};
      l.left.push_back({(r - 1.75) * u.x, (r - 1.75) * u.y});  // counter-clockwise: left is inside
      l.right.push_back({(r + 1.75) * u.x, (r + 1.75) * u.y});
      l.center.push_back({r * u.x, r * u.y});
    }
    l.successors = {k == 3 ? 1 : k + 2};
    l.predecessors = {k == 0 ? 4 : k};
    s.lanelets[k + 1] = l;
  }
  return s;
}

TEST(Route, AGoalOnTheStartLaneletsPredecessorOnARingIsDrivenRoundTo) {
  // Issue 42 item 8: a ring of four lanelets (radius 50 m), the start on lanelet 1, the goal
  // on lanelet 4 before it. The goal's nearest point on the route was taken behind the
  // start (the 10 m of predecessor the route begins with): the route was cut 60 m after the
  // start, and the car stopped at its end.
  const double r = 50.0, pi = std::acos(-1.0);
  Scenario s = ring_of_four(r);
  PlanningProblem pp;
  pp.initial = {0, r * std::cos(0.2), r * std::sin(0.2), 0.2 + 0.5 * pi, 8.0, 0.0, std::nullopt};
  GoalState g;
  g.lanelets = {4};
  g.time = Interval{1, 600};
  pp.goals = {g};
  s.problems = {pp};
  const Route route = find_route(s, pp);
  EXPECT_GT(polyline_length(route.reference), 1.5 * pi * r);  // round to lanelet 4, not 60 m on
  // ... and not on round over its own beginning.
  const Point2 first = route.reference.front(), last = route.reference.back();
  EXPECT_GT(std::hypot(last.x - first.x, last.y - first.y), 2.0);
  const sim::SimResult res = sim::run_closed_loop(s, 0, {});
  EXPECT_EQ(res.outcome, sim::RunOutcome::GoalReached) << res.message << " after " << res.steps << " steps";
}

TEST(Route, AGoalWithoutAPositionIsRoutedOnlyAsFarAsTheCarGetsInItsTime) {
  // Issue 39 (ESP_Toledo-10_1 and -10_2 of the pool): a goal of time only, 3.3 s, at a
  // roundabout. Its route was 500 m of successors, round the ring and over itself, and the
  // reference path was refused (PathSelfIntersecting). A ring of radius 20 m here.
  const double r = 20.0, pi = std::acos(-1.0);
  Scenario s = ring_of_four(r);
  PlanningProblem pp;
  pp.initial = {0, r, 0.0, 0.5 * pi, 5.0, 0.0, std::nullopt};
  GoalState g;
  g.time = Interval{33, 33};
  pp.goals = {g};
  s.problems = {pp};
  // At 20 m/s for 3.3 s: 66 m and the tail, less than twice round.
  const double once = 2.0 * pi * r;
  const Route route = find_route(s, pp);
  EXPECT_LT(polyline_length(route.reference), 2.0 * once);
  EXPECT_GT(polyline_length(route.reference), 66.0);
  // A top speed that reaches the 500 m cap routes round and over the start, as before: a
  // reference path the planner refuses.
  const Route round = find_route(s, pp, kRouteTail, 1000.0);
  EXPECT_GT(polyline_length(round.reference), once + 66.0);
  auto planner = std::make_unique<Planner>();
  PlannerConfig cfg;
  EXPECT_EQ(sim::init_planner(*planner, cfg, round), PlanStatus::PathSelfIntersecting);
  const sim::SimResult res = sim::run_closed_loop(s, 0, {});
  EXPECT_EQ(res.outcome, sim::RunOutcome::GoalReached) << res.message << " after " << res.steps << " steps";
  // Without a time interval the goal lasts: 500 m, as before.
  s.problems[0].goals[0].time.reset();
  EXPECT_GT(polyline_length(find_route(s, s.problems[0]).reference), once + 66.0);
}

TEST(Route, TheReferenceReachesAsFarBeyondTheGoalAsACandidateGetsOverTheHorizon) {
  // Issue 39 (ZAM_Sandra-4213 of the pool): at dt 0.2 s the 30-step horizon is 6 s, 120 m at
  // the top sampled speed of 20 m/s, and the route ended 60 m beyond the goal. Candidates
  // that ran past its end were rejected (OutsidePath), only braking ones were left, and the
  // car arrived 0.1 m short of a goal 52 m ahead whose window closes at 3.2 s. Here, at
  // 18 m/s braking at 3 m/s^2, 54 m to a goal that closes at 3.2 s: 1.0 m short before.
  Scenario s;
  s.dt = 0.2;
  Lanelet l;
  l.id = 1;
  for (int i = 0; i <= 500; ++i) {
    const double x = 2.0 * i;
    l.left.push_back({x, 1.75});
    l.right.push_back({x, -1.75});
    l.center.push_back({x, 0.0});
  }
  s.lanelets[1] = l;
  PlanningProblem pp;
  pp.initial = {0, 30.0, 0.0, 0.0, 18.0, -3.0, std::nullopt};
  GoalState g;
  Shape box;
  box.length = 5.0;
  box.width = 2.0;
  box.center = {30.0 + 54.0 + 2.5, 0.0};
  g.shapes = {box};
  g.time = Interval{0, 16};
  pp.goals = {g};
  s.problems = {pp};
  EXPECT_GT(polyline_length(find_route(s, pp, 120.0).reference), 20.0 + 56.5 + 120.0);  // from 20 m behind the start
  const sim::SimResult res = sim::run_closed_loop(s, 0, {});
  EXPECT_EQ(res.outcome, sim::RunOutcome::GoalReached) << res.message << " after " << res.steps << " steps";
}

TEST(Route, DegenerateGeometryIsAnErrorNamingTheLaneletOrIsDrivenPast) {
  // Issue 42: a lanelet whose bound points all coincide under the start crashed find_route
  // (SIGSEGV); it is a located error now, as are bounds that cross on the route. Repeated
  // points and a zero-length successor beyond the route's need are driven past.
  const std::string dir = std::string(RTPLAN_SHIPPED_SCENARIOS) + "/../tests/fuzz/corpus/commonroad/";
  auto route_error = [&](const std::string& name) -> std::string {
    const Scenario s = load_scenario(dir + name);
    try {
      (void)find_route(s, s.problems.at(0));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(route_error("degenerate_zero_length.xml"),
            "the start lies on lanelet 1 only, which is degenerate: its centre line is shorter than 0.01 m (the bound "
            "points coincide)");
  EXPECT_EQ(route_error("degenerate_crossing_bounds.xml"),
            "lanelet 1 on the route has crossing bounds: its left bound lies right of its right bound at vertex 1");
  EXPECT_EQ(route_error("degenerate_repeated_points.xml"), "");
  EXPECT_EQ(route_error("degenerate_zero_length_successor.xml"), "");
  const Scenario repeated = load_scenario(dir + "degenerate_repeated_points.xml");
  EXPECT_EQ(sim::run_closed_loop(repeated, 0, {}).outcome, sim::RunOutcome::GoalReached);
}

TEST(Route, BoundsAreJudgedAlongTheCentreLinesDirectionNotAlongACentimetreSegment) {
  // Issue 39: recorded maps repeat a bound point shifted by a few centimetres (a lanelet of
  // DEU_Guetersloh-30) or zigzag back by a few (one of DEU_Muc-28). The segment next to such
  // a vertex points anywhere, and the route was refused ("crossing bounds at vertex 0") on
  // lanes that were drivable; the direction over half a metre each way does not turn.
  Scenario s;
  Lanelet l;
  l.id = 1;
  const auto add = [&](double x, double y_left, double y_right) {
    l.left.push_back({x, y_left});
    l.right.push_back({x, y_right});
    l.center.push_back({x, 0.5 * (y_left + y_right)});
  };
  add(0.0, 1.75, -1.75);
  add(-0.02, 1.75, -1.81);  // the second bound points 2 cm behind the first
  for (int i = 1; i <= 50; ++i) {
    add(2.0 * i, 1.75, -1.75);
    if (i == 5) {  // a zigzag: 30 cm on, then 10 cm back
      add(10.3, 1.75, -1.75);
      add(10.2, 1.75, -1.75);
    }
  }
  s.lanelets[1] = l;
  PlanningProblem pp;
  pp.initial = {0, 10.0, 0.0, 0.0, 5.0, 0.0, std::nullopt};
  GoalState g;
  g.lanelets = {1};
  pp.goals = {g};
  s.problems = {pp};
  EXPECT_GT(polyline_length(find_route(s, pp).reference), 80.0);
  // Bounds that do swap over the lanelet are still refused, at the vertex where they do.
  l.left[30].y = -2.0;
  l.right[30].y = 2.0;
  s.lanelets[1] = l;
  try {
    (void)find_route(s, pp);
    ADD_FAILURE() << "crossing bounds were not refused";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "lanelet 1 on the route has crossing bounds: its left bound lies right of its right bound at vertex 30");
  }
}

TEST(ClosedLoop, TheStartCurvatureIsTheYawRateOverTheSpeed) {
  commonroad::State st;
  st.v = 5.0;
  EXPECT_EQ(sim::initial_curvature(st, 0.7), 0.0);  // no yaw rate: straight
  st.yaw_rate = 0.5;
  EXPECT_DOUBLE_EQ(sim::initial_curvature(st, 0.7), 0.1);
  st.yaw_rate = -5.0;
  EXPECT_DOUBLE_EQ(sim::initial_curvature(st, 0.7), -0.7);  // within the steering limit
  st.v = 0.0;
  EXPECT_EQ(sim::initial_curvature(st, 0.7), 0.0);  // standing: the yaw rate says nothing of the steering
  // Read from the file: USA_Lanker-1_6's problem 1664 starts at 7.495 m/s turning at -0.100786 rad/s.
  const std::string file = kShared + "/../scenarios-large/USA_Lanker-1_6_T-1.xml";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no shared scenarios-large";
  const Scenario sc = load_scenario(file);
  ASSERT_FALSE(sc.problems.empty());
  ASSERT_TRUE(sc.problems[0].initial.yaw_rate.has_value());
  EXPECT_DOUBLE_EQ(*sc.problems[0].initial.yaw_rate, -0.100786);
  const sim::SimResult r = sim::run_closed_loop(sc, 0, {});
  ASSERT_FALSE(r.ego.empty());
  EXPECT_DOUBLE_EQ(r.ego[0].kappa, -0.100786 / 7.495);
}

TEST(ClosedLoop, AnEmergencyPlanIsWithinTheFrictionCircleBetweenItsPointsToo) {
  // CHN_Sha-1_7 with the lane model's prediction: at step 143 every plan collides and the
  // emergency brakes while it turns; its points were within the friction circle, the step
  // to 144 needed 12.3 m/s^2 (the run ended invalid_plan). A fallback whose steps need more
  // than the circle (with the verifier's slack) is no longer chosen: the car drives on with a
  // motion it can drive (since the samples' near ties are settled by their order, issue 42
  // item 9, until a follower hit it at step 138, at 136 once the arrival law counted the
  // limits on the way; since it counts the curves too it reaches its goal; before all of
  // these, it left the road at step 145).
  if (!std::filesystem::exists(RTPLAN_SHARED_LARGE_SCENARIOS)) GTEST_SKIP() << "no shared scenarios";
  const Scenario sc = load_scenario(std::string(RTPLAN_SHARED_LARGE_SCENARIOS) + "/CHN_Sha-1_7_T-1.xml");
  sim::SimOptions opt;
  opt.prediction = sim::PredictionSource::Model;
  const sim::SimResult r = sim::run_closed_loop(sc, 0, opt);
  EXPECT_NE(r.outcome, sim::RunOutcome::InvalidPlan) << r.message;
  EXPECT_EQ(r.outcome, sim::RunOutcome::GoalReached) << r.message;
  EXPECT_EQ(r.steps, 165) << r.message;
}

TEST(ClosedLoop, AStepBeyondTheFrictionCircleEndsTheRunAsAnInvalidPlan) {
  // The judge measures each step between two states (speed change, heading change times
  // the mean speed) against vehicle.friction_max. With its slack at -80 % it allows 2.3
  // m/s^2, and the T-junction's braking for the turn needs more: the run ends there, with
  // the step and the value; at the default slack the same drive reaches its goal.
  const std::string file = kShared + "/ZAM_Tjunction-1_42_T-1.xml";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no shared scenarios";
  const Scenario s = load_scenario(file);
  sim::SimOptions strict;
  strict.friction_slack = -0.8;
  const sim::SimResult r = sim::run_closed_loop(s, 0, strict);
  EXPECT_EQ(r.outcome, sim::RunOutcome::InvalidPlan) << r.message;
  EXPECT_NE(r.message.find("beyond the friction circle of 11.50 m/s^2"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("the step to "), std::string::npos) << r.message;
  EXPECT_EQ(sim::run_closed_loop(s, 0, {}).outcome, sim::RunOutcome::GoalReached);
}

TEST(Route, LanesThatShareABoundWithoutAnAdjacencyLinkAreNeighbours) {
  // A 2018b file: the start lane (6) and the goal's lane lie side by side on one drawn
  // line, with no adjacentLeft/adjacentRight given; the route changes lanes by geometry.
  const std::string file = kShared + "/../scenarios-large/RUS_Bicycle-3_2_T-1.xml";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no shared scenarios-large";
  const Scenario s = load_scenario(file);
  const Route r = find_route(s, s.problems[0]);
  ASSERT_GE(r.lanelets.size(), 2u);
  EXPECT_EQ(r.lanelets[0], 6);
  EXPECT_EQ(s.lanelets.at(6).adjacent_right, 0);  // indeed no link in the file
  EXPECT_EQ(sim::run_closed_loop(s, 0, {}).outcome, sim::RunOutcome::GoalReached);
}

TEST(ClosedLoop, TightTurnsAreDrivenOnThePathFittedToTheRoad) {
  // Both turn where the smoothed reference cuts the road's inner edge: centred on it the
  // footprint left the lanelets, every candidate that followed it was off the road, and
  // the plans that were left ended off the road too (off_road at steps 83 and 113). The
  // path shifted out of the corner in init is driven to the goal.
  const std::string dir = kShared + "/../scenarios-large/";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no shared scenarios-large";
  for (const char* name : {"DEU_Muc-28_1_T-1", "CHN_Sha-1_2_T-1"}) {
    const Scenario s = load_scenario(dir + name + ".xml");
    // Smoothed over 16 m as configured: the init ladder then keeps that reference (it follows
    // the centre line more closely only where it smoothed beyond the configured length), and
    // the test is about the fit.
    PlannerConfig smoothed;
    smoothed.reference.smoothing_length = 16.0;
    PlannerConfig off = smoothed;
    off.reference.fit_road = false;
    // Without the map's rules: DEU_Muc-28_1's goal lies at a lanelet of 2.78 m/s (2018b
    // speedLimit), reached in time only above it; the test is about the road.
    sim::SimOptions opt;
    opt.config = off;
    opt.traffic_rules = false;
    EXPECT_NE(sim::run_closed_loop(s, 0, opt).outcome, sim::RunOutcome::GoalReached) << name << " without the fit";
    sim::SimOptions fit;
    fit.config = smoothed;
    fit.traffic_rules = false;
    EXPECT_EQ(sim::run_closed_loop(s, 0, fit).outcome, sim::RunOutcome::GoalReached) << name;
  }
}

/// Plans in process, but answers NotInitialized (a restarted node without its reference
/// path yet) for the cycles in [from, to).
class RestartingExchange : public sim::PlanExchange {
public:
  RestartingExchange(int from, int to) : from_(from), to_(to) {}
  std::string start(const PlannerConfig& config, std::span<const Point2> reference, std::span<const Point2> left,
                    std::span<const Point2> right) override {
    return planner_->init(config, reference, left, right) == PlanStatus::Ok ? "" : "init failed";
  }
  sim::ExchangeResult plan(const PlannerInput& input, double, Trajectory& trajectory) override {
    const int cycle = cycle_++;
    if (cycle >= from_ && cycle < to_) return {PlanStatus::NotInitialized, false, "no reference path yet"};
    const PlanStatus st = planner_->plan(input, *out_);
    trajectory = out_->trajectory;
    return {st, false, ""};
  }

private:
  int from_, to_, cycle_ = 0;
  std::unique_ptr<Planner> planner_ = std::make_unique<Planner>();
  std::unique_ptr<PlannerOutput> out_ = std::make_unique<PlannerOutput>();
};

TEST(ClosedLoop, APlannerThatRestartsIsFollowedThroughItsUninitialisedCycles) {
  const Scenario s = load_scenario(kShipped + "/ZAM_Tjunction-1_42_T-1.xml");
  RestartingExchange restarting(10, 13);
  sim::SimOptions opt;
  opt.exchange = &restarting;
  const sim::SimResult r = sim::run_closed_loop(s, 0, opt);
  EXPECT_EQ(r.outcome, sim::RunOutcome::GoalReached) << r.message;
  EXPECT_EQ(r.deadline_misses, 3);
  // Not initialised before any plan: nothing to follow, the run's error.
  RestartingExchange never(0, 1000);
  opt.exchange = &never;
  const sim::SimResult e = sim::run_closed_loop(s, 0, opt);
  EXPECT_EQ(e.outcome, sim::RunOutcome::Error);
  EXPECT_NE(e.message.find("no reference path yet"), std::string::npos) << e.message;
}

TEST(RoadJudge, TheStartIsOnTheLaneletsAndAStepBesideThemIsNot) {
  const Scenario s = load_scenario(kShipped + "/ZAM_Tjunction-1_42_T-1.xml");
  const sim::RoadJudge judge(s, 0.1);
  const State& e = s.problems[0].initial;
  EXPECT_EQ(judge.outside(e.x, e.y, e.theta, 4.508, 1.610), 0.0);
  // 30 m to the side of the road, across it: far outside.
  const double nx = -std::sin(e.theta), ny = std::cos(e.theta);
  EXPECT_GT(judge.outside(e.x + 30.0 * nx, e.y + 30.0 * ny, e.theta, 4.508, 1.610), 0.1);
  EXPECT_GT(judge.outside(e.x - 30.0 * nx, e.y - 30.0 * ny, e.theta, 4.508, 1.610), 0.1);
  // Turned across the lane, the car's ends stick out over the edges.
  EXPECT_GT(judge.outside(e.x, e.y, e.theta + M_PI / 2, 12.0, 1.610), 0.1);
}

TEST(DrivableBounds, BoundsLieOnTheMapsEdgesOnBothSidesOfTheReference) {
  const Scenario s = load_scenario(kShipped + "/ZAM_Tjunction-1_42_T-1.xml");
  const Route r = find_route(s, s.problems[0]);
  const LaneletUnion road(s);
  ASSERT_GT(r.left.size(), 10u);
  ASSERT_GT(r.right.size(), 10u);
  double worst_mid = 0.0;
  for (const std::vector<Point2>* side : {&r.left, &r.right}) {
    const std::vector<Point2>& b = *side;
    std::size_t at_edge = 0, points = 0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (std::isnan(b[i].x)) continue;
      ++points;
      // Each bound point is on the map (within the sliver tolerance) ...
      EXPECT_LE(road.distance(b[i], 1.0), 0.03 + 1e-9) << i;
      // ... and, unless capped at the largest width, 0.2 m further from the reference is off it.
      std::size_t k = 0;
      for (std::size_t j = 1; j < r.reference.size(); ++j)
        if (std::hypot(r.reference[j].x - b[i].x, r.reference[j].y - b[i].y) <
            std::hypot(r.reference[k].x - b[i].x, r.reference[k].y - b[i].y))
          k = j;
      const double w = std::hypot(b[i].x - r.reference[k].x, b[i].y - r.reference[k].y);
      if (w > 0.5) {
        const double ux = (b[i].x - r.reference[k].x) / w, uy = (b[i].y - r.reference[k].y) / w;
        at_edge += road.distance({b[i].x + 0.2 * ux, b[i].y + 0.2 * uy}, 1.0) > 0.03 ? 1 : 0;
      }
      // Between two bound points the boundary does not cut a corner of the map.
      if (i + 1 < b.size() && !std::isnan(b[i + 1].x))
        worst_mid = std::max(worst_mid, road.distance({0.5 * (b[i].x + b[i + 1].x), 0.5 * (b[i].y + b[i + 1].y)}, 1.0));
    }
    EXPECT_GT(2 * at_edge, points);  // most bounds are the map's edge, not the cap
  }
  EXPECT_LE(worst_mid, 0.04) << "a boundary piece cuts a corner of the map";
  // A boundary from a map without lanelets under the path is all breaks: nothing to limit.
  std::vector<Point2> left, right;
  drivable_bounds(road, {{1e5, 1e5}, {1e5 + 50.0, 1e5}}, 8.0, left, right);
  EXPECT_TRUE(left.empty());
  EXPECT_TRUE(right.empty());
}

TEST(DrivableBounds, ANotchOfTheMapBetweenTwoNormalsIsFollowed) {
  // A straight lane 3.5 m wide whose left edge has a notch 0.2 m wide and 0.15 m deep at
  // x = 10.05 .. 10.25: between the normals at x = 10 and 10.5, off the middle of the piece
  // between their edge points (as where one lanelet's bound ends 0.2 m off where the next
  // one's begins: DEU_Lohmar-12_1, a car 0.1 m into it).
  Scenario s;
  Lanelet l;
  l.id = 1;
  for (int i = 0; i <= 50; ++i) {
    const double x = static_cast<double>(i);
    l.left.push_back({x, 1.75});
    if (i == 10) {
      l.left.push_back({10.05, 1.75});
      l.left.push_back({10.15, 1.6});
      l.left.push_back({10.25, 1.75});
    }
  }
  for (int i = 0; i <= 50; ++i) l.right.push_back({static_cast<double>(i), -1.75});
  for (int i = 0; i <= 50; ++i) l.center.push_back({static_cast<double>(i), 0.0});
  s.lanelets[1] = l;
  const LaneletUnion road(s);
  std::vector<Point2> left, right;
  drivable_bounds(road, {{0.0, 0.0}, {50.0, 0.0}}, 8.0, left, right);
  // No point of the left boundary's pieces lies in the notch: every one is on the map.
  double worst = 0.0;
  for (std::size_t i = 0; i + 1 < left.size(); ++i)
    for (int j = 0; j <= 20; ++j) {
      const double u = j / 20.0;
      worst = std::max(worst, road.distance({left[i].x + u * (left[i + 1].x - left[i].x), left[i].y + u * (left[i + 1].y - left[i].y)}, 1.0));
    }
  EXPECT_LE(worst, 0.04) << "the boundary passes over the notch";
}

TEST(Goal, DistanceToTheGoalAreaIsEuclidean) {
  const Scenario s = load_scenario(kShipped + "/ZAM_Tjunction-1_42_T-1.xml");
  const PlanningProblem& pp = s.problems[0];
  const sim::EgoSample start{0.0, pp.initial.x, pp.initial.y, pp.initial.theta, pp.initial.v, 0.0, 0.0};
  const double d0 = sim::goal_distance(s, pp, start);
  EXPECT_GT(d0, 1.0);
  const std::optional<Point2> g = goal_point(s, pp);
  ASSERT_TRUE(g.has_value());
  const sim::EgoSample at_goal{0.0, g->x, g->y, 0.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(sim::goal_distance(s, pp, at_goal), 0.0);
  // Never more than the straight line to the goal's middle.
  EXPECT_LE(d0, std::hypot(g->x - pp.initial.x, g->y - pp.initial.y));
}

/// The sharpest turn between consecutive segments of a polyline (segments under 0.05 m
/// skipped) [rad].
double sharpest_turn(const std::vector<Point2>& p) {
  double worst = 0.0, prev = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double dx = p[i].x - p[i - 1].x, dy = p[i].y - p[i - 1].y;
    if (std::hypot(dx, dy) < 0.05) continue;
    const double h = std::atan2(dy, dx);
    if (!std::isnan(prev)) worst = std::max(worst, std::fabs(std::remainder(h - prev, 2.0 * M_PI)));
    prev = h;
  }
  return worst;
}

TEST(Route, LaneChangesOfTheReferenceTurnGentlyOnEveryExerciseFile) {
  // Before: a change into a short lanelet, or several in a row, left the lane at a quarter
  // of it and joined 20 m on, clamped at the lanelet's end: sideways jumps of 90 degrees
  // (US101-22_1 collided, Lanker-1_11 missed its goal). Consecutive changes are now placed
  // where they fit, and each follows the road's curve.
  const std::string large = kShared + "/../scenarios-large/";
  if (!std::filesystem::exists(large)) GTEST_SKIP() << "no shared scenarios-large";
  std::vector<std::filesystem::path> files;
  for (const std::string& dir : {large, kShared})
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".xml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  int kinked = 0;
  for (const auto& f : files) {
    const Scenario s = load_scenario(f.string());
    for (const PlanningProblem& pp : s.problems) {
      Route r;
      try {
        r = find_route(s, pp);
      } catch (const std::exception&) {
        continue;
      }
      const double turn = sharpest_turn(r.reference);
      if (turn > 0.6) {
        ++kinked;
        std::printf("%s pp %d: %.2f rad\n", f.stem().c_str(), pp.id, turn);
        if (std::getenv("RTPLAN_DUMP_ROUTE")) {
          for (int id : r.lanelets) std::printf(" %d", id);
          std::printf("\n");
          for (const Point2& q : r.reference) std::printf("  %.2f %.2f\n", q.x, q.y);
        }
      }
    }
  }
  EXPECT_EQ(kinked, 0);
}


/// Four lanes of five 20 m lanelets each (lane k: ids 10 k + 1 .. 10 k + 5, lane 0 on the
/// left), all neighbours in one direction.
Scenario four_short_lanes() {
  Scenario s;
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 5; ++i) {
      Lanelet l = straight_lanelet(10 * k + 1 + i, 20.0 * i, 20.0 * (i + 1), -3.5 * k);
      if (i < 4) l.successors = {l.id + 1};
      if (k > 0) l.adjacent_left = l.id - 10;
      if (k < 3) l.adjacent_right = l.id + 10;
      s.lanelets[l.id] = l;
    }
  return s;
}

/// The reference's y at x (its first segment that spans x).
double reference_y(const Route& r, double x) {
  for (std::size_t i = 0; i + 1 < r.reference.size(); ++i)
    if (r.reference[i].x <= x && r.reference[i + 1].x >= x && r.reference[i + 1].x > r.reference[i].x)
      return r.reference[i].y + (x - r.reference[i].x) / (r.reference[i + 1].x - r.reference[i].x) *
                                    (r.reference[i + 1].y - r.reference[i].y);
  return std::numeric_limits<double>::quiet_NaN();
}

/// A problem that starts in lane 0's first lanelet (x = 2 m, heading +x) with goal `g`.
PlanningProblem start_in_lane_0(const GoalState& g) {
  PlanningProblem pp;
  pp.initial.x = 2.0;
  pp.initial.y = 1.75;
  pp.goals = {g};
  return pp;
}

TEST(Route, ThreeLaneChangesOverShortLaneletsAreSpreadAndSmooth) {
  // Before: each change left its lanelet a quarter in and joined 20 m on, clamped at the
  // 20 m lanelet's end, so the changes stacked into sideways jumps at the lanelet ends.
  GoalState g;
  g.lanelets = {35};  // the rightmost lane's last lanelet, three lanes over
  const Route r = find_route(four_short_lanes(), start_in_lane_0(g));
  EXPECT_EQ(r.lanelets.back(), 35);
  EXPECT_LT(sharpest_turn(r.reference), 0.35);
  // Nowhere steeper sideways than a change of one lane width over kMinChangeLength (8 m).
  for (std::size_t i = 1; i < r.reference.size(); ++i) {
    const double dx = r.reference[i].x - r.reference[i - 1].x, dy = r.reference[i].y - r.reference[i - 1].y;
    EXPECT_LT(std::fabs(dy), 0.5 * std::fabs(dx) + 0.05) << "segment " << i;
  }
  EXPECT_NEAR(reference_y(r, 90.0), -3.5 * 3 + 1.75, 1e-9);  // on the goal lane's centre by its middle
}

TEST(Route, AChangeIntoAGoalLaneJoinsBeforeTheGoalShape) {
  // The goal: a 2 m box 12 m ahead in the next lane; the change joins its lane before the
  // box, not 20 m on (the car would still be between the lanes at the box).
  GoalState g;
  Shape box;
  box.kind = Shape::Kind::Rectangle;
  box.length = 2.0;
  box.width = 1.5;
  box.center = {14.0, -1.75};
  g.shapes = {box};
  const Route r = find_route(four_short_lanes(), start_in_lane_0(g));
  EXPECT_EQ(r.lanelets, (std::vector<LaneletId>{1, 11}));
  EXPECT_NEAR(reference_y(r, 14.0), -1.75, 0.05);
}

}  // namespace
}  // namespace rtplan::commonroad
