#pragma once
/// The area a plot of a run shows: the map's lanelets and the driven path. Obstacles
/// outside it are left out of the plots (they would be off the canvas, or would zoom an
/// SVG out to where the road is a dot: 10,000 parked cars 300 m off the road made a 98 MB
/// replay page).
#include <algorithm>
#include <limits>
#include <vector>

#include "commonroad/scenario.hpp"

namespace rtplan::host {

/// Obstacles this far outside the lanelets and the driven path are not drawn [m].
inline constexpr double kViewMargin = 10.0;

/// An axis-aligned box [x0, x1] x [y0, y1], empty until a point is added.
struct ViewBox {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;

  void add(Point2 p) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }

  /// Whether any part of the polygon's bounding box lies within kViewMargin of the box.
  [[nodiscard]] bool sees(const std::vector<Point2>& poly) const {
    ViewBox b;
    for (const Point2& p : poly) b.add(p);
    return b.x1 >= x0 - kViewMargin && b.x0 <= x1 + kViewMargin && b.y1 >= y0 - kViewMargin && b.y0 <= y1 + kViewMargin;
  }
};

/// The box of the scenario's lanelets and the points `path`.
inline ViewBox scene_view(const commonroad::Scenario& sc, const std::vector<Point2>& path) {
  ViewBox v;
  for (const auto& [id, l] : sc.lanelets)
    for (const std::vector<Point2>* side : {&l.left, &l.right})
      for (const Point2& p : *side) v.add(p);
  for (const Point2& p : path) v.add(p);
  return v;
}

}  // namespace rtplan::host
