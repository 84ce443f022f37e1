#pragma once
/// A CommonRoad map as a SUMO network in SUMO's plain XML (nodes, edges, connections), the
/// form netconvert builds a net from (issue 41 part 5). One one-lane edge per lanelet along
/// its centre line, at its mean width; a node where lanelets meet (a lanelet's end and its
/// successors' starts are one node, found by union); a connection per successor. Lane
/// changes between lanelets side by side are not modelled (each lanelet is its own edge),
/// and lanelets that cross inside an intersection do not meet at a node, so SUMO's vehicles
/// there give way to nobody but the vehicle ahead in their lane.
#include <string>
#include <utility>
#include <vector>

#include "commonroad/scenario.hpp"

namespace rtplan::sumo {

/// The three plain-XML files' text, and what the map could not give.
struct PlainNetwork {
  std::string nodes, edges, connections;
  std::vector<commonroad::LaneletId> left_out;  ///< lanelets without a centre line of two distinct points
  /// (lanelet, successor) pairs that meet at a node and are connected; a successor more
  /// than 2 m from its predecessor's end, or one that would close a lanelet on itself, is not.
  std::vector<std::pair<commonroad::LaneletId, commonroad::LaneletId>> joined;
};

/// A value as SUMO's files get it: fixed-point to three decimals (millimetres, mm/s).
std::string sumo_number(double v);

/// SUMO's edge id of lanelet `id` ("l<id>").
std::string edge_id(commonroad::LaneletId lanelet);

/// The plain-XML network of `sc`'s lanelets; every edge is open to every vehicle class
/// and allows `speed` [m/s] (the vehicles' own top speeds bound them).
PlainNetwork plain_network(const commonroad::Scenario& sc, double speed);

}  // namespace rtplan::sumo
