// A CommonRoad map and its recorded vehicles for SUMO (issue 41 part 5): the plain-XML
// network (sumo/plain_network.hpp) and the vehicles' routes and insertions
// (sumo/recorded_routes.hpp). No SUMO needed: the text is what netconvert and SUMO read.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "box_obstacle.hpp"
#include "sumo/plain_network.hpp"
#include "sumo/recorded_routes.hpp"

namespace rtplan::sumo {
namespace {

using commonroad::Lanelet;
using commonroad::Obstacle;
using commonroad::Scenario;

/// A straight lanelet from (x0, y) to (x1, y), 3.5 m wide.
Lanelet straight(int id, double x0, double x1, double y, std::vector<commonroad::LaneletId> successors = {}) {
  Lanelet l;
  l.id = id;
  l.center = {{x0, y}, {0.5 * (x0 + x1), y}, {x1, y}};
  for (const Point2& p : l.center) {
    l.left.push_back({p.x, p.y + 1.75});
    l.right.push_back({p.x, p.y - 1.75});
  }
  l.successors = std::move(successors);
  return l;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(PlainNetwork, LaneletsThatMeetShareANodeAndAreConnected) {
  Scenario s;
  s.lanelets[1] = straight(1, 0.0, 50.0, 0.0, {2, 3});
  s.lanelets[2] = straight(2, 50.0, 100.0, 0.0);
  s.lanelets[3] = straight(3, 80.0, 120.0, 0.0);  // listed as a successor, 30 m away: no junction
  s.lanelets[4] = straight(4, 0.0, 30.0, 10.0, {4});  // its own successor: SUMO has no such edge
  s.lanelets[5] = straight(5, 0.0, 0.0, 20.0);  // no length: left out
  const PlainNetwork net = plain_network(s, 30.0);
  EXPECT_EQ(net.left_out, std::vector<commonroad::LaneletId>{5});
  ASSERT_EQ(net.joined.size(), 1u);
  EXPECT_EQ(net.joined[0], (std::pair<commonroad::LaneletId, commonroad::LaneletId>{1, 2}));
  EXPECT_EQ(count(net.connections, "<connection "), 1u);
  EXPECT_NE(net.connections.find("from=\"l1\" to=\"l2\""), std::string::npos);
  // Nodes: 1's start, the 1-2 joint, 2's end, 3's start and end, 4's start and end.
  EXPECT_EQ(count(net.nodes, "<node "), 7u);
  EXPECT_EQ(count(net.edges, "<edge "), 4u);
  EXPECT_NE(net.edges.find("id=\"l1\" from=\"n"), std::string::npos);
  EXPECT_NE(net.edges.find("shape=\"0.000,0.000 25.000,0.000 50.000,0.000\""), std::string::npos) << net.edges;
  EXPECT_NE(net.edges.find("width=\"3.500\""), std::string::npos);
  // No lanelet starts and ends at one node.
  for (std::size_t at = net.edges.find("from=\""); at != std::string::npos; at = net.edges.find("from=\"", at + 1)) {
    const std::string from = net.edges.substr(at + 6, net.edges.find('"', at + 6) - at - 6);
    const std::size_t to_at = net.edges.find("to=\"", at) + 4;
    EXPECT_NE(from, net.edges.substr(to_at, net.edges.find('"', to_at) - to_at));
  }
}

/// A car recorded along +x at 10 m/s from (x, y), steps first .. first + n.
Obstacle car(int id, double x, double y, int first, int n, const char* type = "car") {
  Obstacle o = test::box_obstacle(id, type, 4.5, 1.8, {first, x, y, 0.0, 10.0, 0.0, std::nullopt});
  for (int k = 1; k <= n; ++k) o.trajectory.push_back({first + k, x + 1.0 * k, y, 0.0, 10.0, 0.0, std::nullopt});
  return o;
}

TEST(RecordedRoutes, VehiclesAlongTheirRecordedLaneletsTheRestStayRecorded) {
  Scenario s;
  s.dt = 0.1;
  s.lanelets[1] = straight(1, 0.0, 50.0, 0.0, {2});
  s.lanelets[2] = straight(2, 50.0, 100.0, 0.0);
  commonroad::PlanningProblem pp;
  pp.initial = {2, -10.0, 0.0, 0.0, 5.0, 0.0, std::nullopt};
  s.obstacles = {car(7, 40.0, 0.0, 5, 30),            // from lanelet 1 into 2
                 car(8, 10.0, 0.0, 0, 10),            // recorded before the first step: from step 2 on
                 car(9, 20.0, 0.0, 0, 10, "pedestrian"),
                 car(10, 20.0, 30.0, 0, 10),          // on no lanelet
                 car(11, -10.0, 0.0, 2, 10),          // the ego's own recording
                 car(12, 60.0, 0.0, 0, 10)};          // parked: made to stand below
  s.obstacles.back().initial.v = 0.0;
  for (commonroad::State& st : s.obstacles.back().trajectory) st = {st.step, 60.0, 0.0, 0.0, 0.0, 0.0, std::nullopt};
  const RecordedRoutes r = recorded_routes(s, pp, {"l1", "l2"}, pp.initial.step);
  ASSERT_EQ(r.insertions.size(), 3u);
  EXPECT_EQ(r.insertions[0].id, "8");  // by first step
  EXPECT_EQ(r.insertions[0].step, 2);
  EXPECT_FALSE(r.insertions[0].hold);
  EXPECT_EQ(r.insertions[1].id, "12");  // the parked car, held by SUMO
  EXPECT_TRUE(r.insertions[1].hold);
  EXPECT_DOUBLE_EQ(r.insertions[0].x, 12.0);
  EXPECT_EQ(r.insertions[2].id, "7");
  EXPECT_EQ(r.insertions[2].step, 5);
  EXPECT_DOUBLE_EQ(r.insertions[2].v, 10.0);
  EXPECT_DOUBLE_EQ(r.insertions[2].length, 4.5);
  EXPECT_NE(r.routes.find("<route id=\"r7\" edges=\"l1 l2\"/>"), std::string::npos) << r.routes;
  EXPECT_NE(r.routes.find("<route id=\"r8\" edges=\"l1\"/>"), std::string::npos) << r.routes;
  EXPECT_NE(r.routes.find("id=\"t7\" length=\"4.500\" width=\"1.800\" maxSpeed=\"10.000\""), std::string::npos) << r.routes;
  ASSERT_EQ(r.recorded.size(), 2u);
  EXPECT_EQ(r.recorded[0], (std::pair<int, std::string>{9, "a pedestrian"}));
  EXPECT_EQ(r.recorded[1].first, 10);
  EXPECT_NE(r.recorded[1].second.find("no lanelet"), std::string::npos);
}

}  // namespace
}  // namespace rtplan::sumo
