#include "sumo/plain_network.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <utility>
#include <algorithm>

#include "commonroad/polyline.hpp"

namespace rtplan::sumo {
namespace {

/// Farthest apart a lanelet's end and its successor's start may be to meet at a node [m].
constexpr double kJoinDistance = 2.0;
/// Half the side of a node's square junction shape [m].
constexpr double kNodeHalfSide = 0.5;

/// Union-find over the lanelets' ends: 2 k is lanelet k's start, 2 k + 1 its end.
struct Ends {
  std::vector<std::size_t> parent;
  explicit Ends(std::size_t n) : parent(2 * n) { std::iota(parent.begin(), parent.end(), std::size_t{0}); }
  std::size_t root(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) { parent[root(a)] = root(b); }
};

/// The centre line without repeated points (fewer than two: no direction).
std::vector<Point2> clean_centre(const commonroad::Lanelet& l) {
  std::vector<Point2> pts;
  for (const Point2& p : l.center)
    if (pts.empty() || std::hypot(p.x - pts.back().x, p.y - pts.back().y) > 1e-3) pts.push_back(p);
  return pts;
}

/// The mean distance between the bounds at their points [m] (3 m where they differ in count).
double mean_width(const commonroad::Lanelet& l) {
  if (l.left.size() != l.right.size() || l.left.empty()) return 3.0;
  double w = 0.0;
  for (std::size_t i = 0; i < l.left.size(); ++i) w += std::hypot(l.left[i].x - l.right[i].x, l.left[i].y - l.right[i].y);
  return std::max(2.0, w / static_cast<double>(l.left.size()));
}

/// Whether lanelet a's end and its successor b's start may be one node: within
/// kJoinDistance of each other (a successor listed far away is no junction), and without
/// making any lanelet start and end at the same node (SUMO has no such edge).
bool joinable(Ends& ends, const std::vector<std::vector<Point2>>& centres, std::size_t a, std::size_t b) {
  const Point2 p = centres[a].back(), q = centres[b].front();
  if (std::hypot(p.x - q.x, p.y - q.y) > kJoinDistance) return false;
  const std::size_t x = ends.root(2 * a + 1), y = ends.root(2 * b);
  if (x == y) return true;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    const std::size_t from = ends.root(2 * k), to = ends.root(2 * k + 1);
    if ((from == x && to == y) || (from == y && to == x)) return false;
  }
  return true;
}

}  // namespace

std::string sumo_number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 3);
  return std::string(buf, r.ptr);
}

std::string edge_id(commonroad::LaneletId lanelet) {
  std::string id = "l";  // appended, not "l" + ...: GCC 12 warns falsely (-Wrestrict) on the latter
  id += std::to_string(lanelet);
  return id;
}

namespace {

/// The lanelets that have a direction, their centre lines, and their ends joined where
/// they meet (PlainNetwork::joined).
struct Lanes {
  std::vector<const commonroad::Lanelet*> lanelets;
  std::vector<std::vector<Point2>> centres;
  Ends ends{0};
};

Lanes joined_lanes(const commonroad::Scenario& sc, PlainNetwork& net) {
  Lanes l;
  std::map<commonroad::LaneletId, std::size_t> index;
  for (const auto& [id, lanelet] : sc.lanelets) {
    std::vector<Point2> c = clean_centre(lanelet);
    if (c.size() < 2) {
      net.left_out.push_back(id);
      continue;
    }
    index[id] = l.lanelets.size();
    l.lanelets.push_back(&lanelet);
    l.centres.push_back(std::move(c));
  }
  l.ends = Ends(l.lanelets.size());
  for (std::size_t k = 0; k < l.lanelets.size(); ++k)
    for (const commonroad::LaneletId s : l.lanelets[k]->successors)
      if (const auto it = index.find(s); it != index.end() && joinable(l.ends, l.centres, k, it->second)) {
        l.ends.join(2 * k + 1, 2 * it->second);
        net.joined.push_back({l.lanelets[k]->id, s});
      }
  return l;
}

/// A node per set of joined ends, at the mean of their points: nodes.xml's text, and each
/// set's (root's) node id in `node_id`.
std::string nodes_xml(Lanes& l, std::map<std::size_t, std::string>& node_id) {
  std::map<std::size_t, std::pair<Point2, int>> sums;  // root -> (sum, count)
  for (std::size_t k = 0; k < l.lanelets.size(); ++k)
    for (const std::size_t e : {2 * k, 2 * k + 1}) {
      const Point2 p = e % 2 == 0 ? l.centres[k].front() : l.centres[k].back();
      auto& [sum, n] = sums[l.ends.root(e)];
      sum = {sum.x + p.x, sum.y + p.y};
      ++n;
    }
  // (ostringstream rather than string +: GCC 12 warns falsely, -Wrestrict, on long + chains.)
  std::ostringstream nodes;
  nodes << "<nodes>\n";
  for (const auto& [root, sn] : sums) {
    std::string id = "n";
    id += std::to_string(node_id.size());
    node_id[root] = id;
    // A small square as the junction's shape: netconvert's own shape covers where the lanes
    // of a fork or merge overlap and cuts them back by metres, to a few centimetres on short
    // lanelets (on which SUMO 1.15 then trips an internal assertion).
    const double x = sn.first.x / sn.second, y = sn.first.y / sn.second, h = kNodeHalfSide;
    nodes << "  <node id=\"" << id << "\" x=\"" << sumo_number(x) << "\" y=\"" << sumo_number(y) << "\" type=\"priority\" shape=\"" << sumo_number(x - h)
          << "," << sumo_number(y - h) << " " << sumo_number(x + h) << "," << sumo_number(y - h) << " " << sumo_number(x + h) << "," << sumo_number(y + h) << " "
          << sumo_number(x - h) << "," << sumo_number(y + h) << "\"/>\n";
  }
  nodes << "</nodes>\n";
  return nodes.str();
}

}  // namespace

PlainNetwork plain_network(const commonroad::Scenario& sc, double speed) {
  PlainNetwork net;
  // 1. The lanelets and where they meet; 2. the nodes.
  Lanes l = joined_lanes(sc, net);
  std::map<std::size_t, std::string> node_id;
  net.nodes = nodes_xml(l, node_id);
  // 3. An edge per lanelet along its centre line; a connection per joined successor.
  std::ostringstream edges, connections;
  edges << "<edges>\n";
  connections << "<connections>\n";
  for (std::size_t k = 0; k < l.lanelets.size(); ++k) {
    const commonroad::LaneletId id = l.lanelets[k]->id;
    edges << "  <edge id=\"" << edge_id(id) << "\" from=\"" << node_id[l.ends.root(2 * k)] << "\" to=\""
          << node_id[l.ends.root(2 * k + 1)] << "\" numLanes=\"1\" speed=\"" << sumo_number(speed) << "\" width=\""
          << sumo_number(mean_width(*l.lanelets[k])) << "\" shape=\"";
    for (std::size_t i = 0; i < l.centres[k].size(); ++i) edges << (i == 0 ? "" : " ") << sumo_number(l.centres[k][i].x) << "," << sumo_number(l.centres[k][i].y);
    edges << "\" spreadType=\"center\"/>\n";
    for (const commonroad::LaneletId s : l.lanelets[k]->successors)
      if (std::find(net.joined.begin(), net.joined.end(), std::pair{id, s}) != net.joined.end())
        connections << "  <connection from=\"" << edge_id(id) << "\" to=\"" << edge_id(s) << "\" fromLane=\"0\" toLane=\"0\"/>\n";
  }
  edges << "</edges>\n";
  connections << "</connections>\n";
  net.edges = edges.str();
  net.connections = connections.str();
  return net;
}

}  // namespace rtplan::sumo
