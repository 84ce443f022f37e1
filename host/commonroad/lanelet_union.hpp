#pragma once
/// The drivable area of a map as CommonRoad's tools see it: the union of every lanelet,
/// with each open lane end (no predecessor, or no successor) continued straight on as a
/// strip as wide as the lane there (the drivability checker's open_lane_ends default).
#include <vector>

#include "commonroad/scenario.hpp"

namespace rtplan::commonroad {

/// Lanelet polygons (and open-end strips) with bounding boxes, for point queries.
class LaneletUnion {
public:
  explicit LaneletUnion(const Scenario& sc);
  /// Distance from p to the area [m]: 0 inside, else to the nearest edge, at most `reach`.
  [[nodiscard]] double distance(Point2 p, double reach) const;
  /// True when the map has no lanelet.
  [[nodiscard]] bool empty() const { return areas_.empty(); }

private:
  struct Area {
    std::vector<Point2> polygon;
    double x_lo, x_hi, y_lo, y_hi;
  };
  void add(std::vector<Point2> polygon);
  void add_lanelet(const Lanelet& l);  ///< its polygon, in pieces where it is long
  std::vector<Area> areas_;
};

}  // namespace rtplan::commonroad
