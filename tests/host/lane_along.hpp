#pragma once
// A lanelet along a centre polyline, for hand-made maps in the host tests.
#include <cmath>
#include <vector>

#include "commonroad/scenario.hpp"

namespace rtplan::test {

/// A lanelet `width` wide [m] along the centre polyline `c` (the bounds offset along the
/// normal of the neighbouring points' chord).
inline commonroad::Lanelet lane_along(int id, const std::vector<Point2>& c, double width = 3.5) {
  commonroad::Lanelet l;
  l.id = id;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Point2 a = c[i > 0 ? i - 1 : 0], b = c[i + 1 < c.size() ? i + 1 : i];
    const double n = std::hypot(b.x - a.x, b.y - a.y), nx = -(b.y - a.y) / n, ny = (b.x - a.x) / n;
    l.center.push_back(c[i]);
    l.left.push_back({c[i].x + 0.5 * width * nx, c[i].y + 0.5 * width * ny});
    l.right.push_back({c[i].x - 0.5 * width * nx, c[i].y - 0.5 * width * ny});
  }
  return l;
}

}  // namespace rtplan::test
