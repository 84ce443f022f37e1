#include "sim/polygon_judge.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rtplan::sim {
namespace {

/// Twice the signed area of triangle (o, a, b): > 0 when b lies left of o -> a.
double turn(Point2 o, Point2 a, Point2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

/// Whether p, known to be on the line through a and b, lies within their bounding box.
bool within(Point2 a, Point2 b, Point2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}

/// Whether segments p1 p2 and q1 q2 share a point (collinear overlaps and end points count).
bool segments_meet(Point2 p1, Point2 p2, Point2 q1, Point2 q2) {
  const double d1 = turn(q1, q2, p1), d2 = turn(q1, q2, p2), d3 = turn(p1, p2, q1), d4 = turn(p1, p2, q2);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && within(q1, q2, p1)) || (d2 == 0 && within(q1, q2, p2)) || (d3 == 0 && within(p1, p2, q1)) ||
         (d4 == 0 && within(p1, p2, q2));
}

/// Whether p lies strictly inside `poly` by the crossing number (a ray towards +x); a point
/// on the boundary is found by segments_meet instead.
bool inside(Point2 p, std::span<const Point2> poly) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Point2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
  }
  return in;
}

/// Distance from p to segment a b [m].
double to_segment(Point2 p, Point2 a, Point2 b) {
  const double vx = b.x - a.x, vy = b.y - a.y, len2 = vx * vx + vy * vy;
  const double u = len2 > 0.0 ? std::clamp(((p.x - a.x) * vx + (p.y - a.y) * vy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + u * vx), p.y - (a.y + u * vy));
}

/// Smallest distance from a vertex of `from` to an edge of `to` [m].
double vertices_to_edges(std::span<const Point2> from, std::span<const Point2> to) {
  double best = std::numeric_limits<double>::infinity();
  for (const Point2& p : from)
    for (std::size_t i = 0, j = to.size() - 1; i < to.size(); j = i++) best = std::min(best, to_segment(p, to[j], to[i]));
  return best;
}

}  // namespace

std::array<Point2, 4> footprint_corners(double x, double y, double theta, double length, double width) {
  const double c = std::cos(theta), s = std::sin(theta), l = length / 2, w = width / 2;
  return {{{x + c * l - s * w, y + s * l + c * w},
           {x - c * l - s * w, y - s * l + c * w},
           {x - c * l + s * w, y - s * l - c * w},
           {x + c * l + s * w, y + s * l - c * w}}};
}

bool polygons_meet(std::span<const Point2> a, std::span<const Point2> b) {
  if (a.empty() || b.empty()) return false;
  for (std::size_t i = 0, j = a.size() - 1; i < a.size(); j = i++)
    for (std::size_t k = 0, m = b.size() - 1; k < b.size(); m = k++)
      if (segments_meet(a[j], a[i], b[m], b[k])) return true;
  return inside(a[0], b) || inside(b[0], a);
}

double polygon_distance(std::span<const Point2> a, std::span<const Point2> b) {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  if (polygons_meet(a, b)) return 0.0;
  // Apart, the nearest points of two polygons include a vertex of one of them.
  return std::min(vertices_to_edges(a, b), vertices_to_edges(b, a));
}

}  // namespace rtplan::sim
