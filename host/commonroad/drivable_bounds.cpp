#include "commonroad/drivable_bounds.hpp"

#include <cmath>

namespace rtplan::commonroad {
namespace {

/// Spacing of the boundary points along the reference [m].
constexpr double kSpacing = 0.5;
/// Step of the march outwards along the normal [m]; the edge is then found by bisection.
constexpr double kMarch = 0.1;
/// A point this close to some lanelet counts as on the map [m]: adjacent lanelets of real
/// maps leave slivers of a few millimetres between them, which are no edge of the road.
constexpr double kGap = 0.03;

bool on_map(const LaneletUnion& road, Point2 p) { return road.distance(p, 2.0 * kGap) <= kGap; }

/// Distance along unit normal (nx, ny) from p to where the map ends, at most max_width.
double reach(const LaneletUnion& road, Point2 p, double nx, double ny, double max_width) {
  double inside = 0.0;
  while (inside < max_width) {
    const double d = std::fmin(inside + kMarch, max_width);
    if (!on_map(road, {p.x + d * nx, p.y + d * ny})) {
      double out = d;
      for (int k = 0; k < 8; ++k) {
        const double mid = 0.5 * (inside + out);
        (on_map(road, {p.x + mid * nx, p.y + mid * ny}) ? inside : out) = mid;
      }
      return inside;
    }
    inside = d;
  }
  return max_width;
}

}  // namespace

void drivable_bounds(const LaneletUnion& road, const std::vector<Point2>& reference, double max_width,
                     std::vector<Point2>& left, std::vector<Point2>& right) {
  left.clear();
  right.clear();
  // The reference densified to kSpacing, with a tangent per point from its segment.
  for (std::size_t i = 0; i + 1 < reference.size(); ++i) {
    const Point2 a = reference[i], b = reference[i + 1];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len <= 0.0) continue;
    const double tx = (b.x - a.x) / len, ty = (b.y - a.y) / len;
    const bool last = i + 2 == reference.size();
    const std::size_t pieces = static_cast<std::size_t>(std::ceil(len / kSpacing));
    for (std::size_t j = 0; j < pieces + (last ? 1 : 0); ++j) {
      const double u = static_cast<double>(j) / static_cast<double>(pieces);
      const Point2 p{a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)};
      if (!on_map(road, p)) {
        // Beyond the map (the straight run-up before the start, the tail after the goal):
        // no boundary there.
        if (!left.empty() && !std::isnan(left.back().x)) {
          left.push_back({NAN, NAN});
          right.push_back({NAN, NAN});
        }
        continue;
      }
      const double dl = reach(road, p, -ty, tx, max_width), dr = reach(road, p, ty, -tx, max_width);
      left.push_back({p.x - dl * ty, p.y + dl * tx});
      right.push_back({p.x + dr * ty, p.y - dr * tx});
    }
  }
  while (!left.empty() && std::isnan(left.back().x)) {
    left.pop_back();
    right.pop_back();
  }
}

}  // namespace rtplan::commonroad
