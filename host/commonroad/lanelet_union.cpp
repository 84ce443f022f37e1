#include "commonroad/lanelet_union.hpp"

#include <limits>
#include <algorithm>
#include <cmath>
#include <set>

#include "commonroad/route.hpp"

namespace rtplan::commonroad {
namespace {

/// Length of the strip that continues an open lane end [m] (the drivability checker
/// extends open ends without limit; no run goes a kilometre beyond the map).
constexpr double kOpenEndLength = 1000.0;

/// The cross-section l0-r0 continued away from its neighbours l1-r1, as a quadrilateral.
std::vector<Point2> open_end(Point2 l0, Point2 r0, Point2 l1, Point2 r1) {
  double tx = (l0.x - l1.x) + (r0.x - r1.x), ty = (l0.y - l1.y) + (r0.y - r1.y);
  const double n = std::hypot(tx, ty);
  if (n < 1e-9) return {};
  tx *= kOpenEndLength / n;
  ty *= kOpenEndLength / n;
  return {l0, r0, {r0.x + tx, r0.y + ty}, {l0.x + tx, l0.y + ty}};
}

/// Bound points per piece of a long lanelet: its polygon in pieces of this many segments
/// (each its own area with its own box), so that a query near it tests a few dozen edges
/// instead of every one (a 20,000-point lanelet made the road bounds take 36 s). The union
/// of the pieces is the lanelet: the distance to it is the same.
constexpr std::size_t kPiecePoints = 64;

}  // namespace

LaneletUnion::LaneletUnion(const Scenario& sc) {
  std::set<LaneletId> has_predecessor;
  for (const auto& [id, l] : sc.lanelets)
    for (const LaneletId s : l.successors) has_predecessor.insert(s);
  for (const auto& [id, l] : sc.lanelets) {
    add_lanelet(l);
    if (l.left.size() < 2 || l.right.size() < 2) continue;
    if (l.predecessors.empty() && !has_predecessor.count(id)) add(open_end(l.left[0], l.right[0], l.left[1], l.right[1]));
    const std::size_t n = l.left.size(), m = l.right.size();
    if (l.successors.empty()) add(open_end(l.left[n - 1], l.right[m - 1], l.left[n - 2], l.right[m - 2]));
  }
}

void LaneletUnion::add_lanelet(const Lanelet& l) {
  const std::size_t n = l.left.size();
  // Bounds of unequal point counts have no pairs of points to cut at: whole.
  if (n <= kPiecePoints || l.right.size() != n) {
    add(l.polygon());
    return;
  }
  for (std::size_t i = 0; i + 1 < n; i += kPiecePoints - 1) {
    const std::size_t end = std::min(n, i + kPiecePoints);  // points i .. end - 1, overlapping at the cut
    std::vector<Point2> piece(l.left.begin() + static_cast<std::ptrdiff_t>(i), l.left.begin() + static_cast<std::ptrdiff_t>(end));
    for (std::size_t k = end; k-- > i;) piece.push_back(l.right[k]);
    add(std::move(piece));
  }
}

void LaneletUnion::add(std::vector<Point2> polygon) {
  if (polygon.size() < 3) return;
  Area a{std::move(polygon), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Point2& p : a.polygon) {
    a.x_lo = std::min(a.x_lo, p.x);
    a.x_hi = std::max(a.x_hi, p.x);
    a.y_lo = std::min(a.y_lo, p.y);
    a.y_hi = std::max(a.y_hi, p.y);
  }
  areas_.push_back(std::move(a));
}

double LaneletUnion::distance(Point2 p, double reach) const {
  double best = reach;
  for (const Area& a : areas_) {
    if (p.x < a.x_lo - best || p.x > a.x_hi + best || p.y < a.y_lo - best || p.y > a.y_hi + best) continue;
    if (point_in_polygon(p, a.polygon)) return 0.0;
    for (std::size_t i = 0, j = a.polygon.size() - 1; i < a.polygon.size(); j = i++)
      best = std::min(best, segment_distance(p, a.polygon[j], a.polygon[i]));
  }
  return best;
}

}  // namespace rtplan::commonroad
