#include "rtplan/geometry.hpp"

#include "rtplan/portable_math.hpp"

#include <cmath>

namespace rtplan {
namespace {

// Plain comparisons: std::fmin/fmax are library calls here, and inputs are never NaN.
inline double lo(double a, double b) { return b < a ? b : a; }
inline double hi(double a, double b) { return b > a ? b : a; }

/// True if some edge normal of `a` separates a and b (projections do not overlap).
bool has_separating_edge(const Point2* a, std::size_t n, const Point2* b, std::size_t m) {
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 p = a[i];
    const Point2 q = a[(i + 1) % n];
    const double nx = q.y - p.y;  // edge normal (either orientation works for intervals)
    const double ny = p.x - q.x;
    double a_lo = kInfinity, a_hi = -kInfinity, b_lo = kInfinity, b_hi = -kInfinity;
    for (std::size_t k = 0; k < n; ++k) {
      const double t = nx * a[k].x + ny * a[k].y;
      a_lo = lo(a_lo, t);
      a_hi = hi(a_hi, t);
    }
    for (std::size_t k = 0; k < m; ++k) {
      const double t = nx * b[k].x + ny * b[k].y;
      b_lo = lo(b_lo, t);
      b_hi = hi(b_hi, t);
    }
    if (a_hi < b_lo || b_hi < a_lo) return true;
  }
  return false;
}

double segment_point_distance(Point2 a, Point2 b, Point2 p) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  const double ex = a.x + t * dx - p.x, ey = a.y + t * dy - p.y;
  return std::sqrt(ex * ex + ey * ey);
}

double cross(Point2 o, Point2 a, Point2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

bool segments_cross(Point2 a, Point2 b, Point2 c, Point2 d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

bool inside_convex(Point2 p, const Point2* poly, std::size_t n) {
  bool pos = false, neg = false;
  for (std::size_t i = 0; i < n; ++i) {
    const double c = cross(poly[i], poly[(i + 1) % n], p);
    pos |= c > 0.0;
    neg |= c < 0.0;
  }
  return !(pos && neg);
}

}  // namespace

void box_corners(const OrientedBox& b, Point2 out[4]) {
  const double ax = b.ux * b.half_length, ay = b.uy * b.half_length;
  const double wx = -b.uy * b.half_width, wy = b.ux * b.half_width;
  out[0] = {b.cx + ax - wx, b.cy + ay - wy};
  out[1] = {b.cx + ax + wx, b.cy + ay + wy};
  out[2] = {b.cx - ax + wx, b.cy - ay + wy};
  out[3] = {b.cx - ax - wx, b.cy - ay - wy};
}

OrientedBox enclosing_box(const Point2* pts, std::size_t count, double ux, double uy) {
  double lo_u = kInfinity, hi_u = -kInfinity, lo_n = kInfinity, hi_n = -kInfinity;
  for (std::size_t i = 0; i < count; ++i) {
    const double tu = pts[i].x * ux + pts[i].y * uy;
    const double tn = -pts[i].x * uy + pts[i].y * ux;
    lo_u = lo(lo_u, tu);
    hi_u = hi(hi_u, tu);
    lo_n = lo(lo_n, tn);
    hi_n = hi(hi_n, tn);
  }
  const double mu = 0.5 * (lo_u + hi_u), mn = 0.5 * (lo_n + hi_n);
  return {mu * ux - mn * uy, mu * uy + mn * ux, ux, uy, 0.5 * (hi_u - lo_u), 0.5 * (hi_n - lo_n)};
}

bool polygons_intersect(const Point2* a, std::size_t n, const Point2* b, std::size_t m) {
  return !has_separating_edge(a, n, b, m) && !has_separating_edge(b, m, a, n);
}

bool boxes_intersect(const OrientedBox& a, const OrientedBox& b) {
  // Separating axes: the four box axes. On a unit axis L a box reaches
  // half_length |u.L| + half_width |n.L| from its centre; with c = u_a.u_b and
  // s = u_a x u_b every such product is +-c or +-s. Touching boxes intersect.
  const double tx = b.cx - a.cx, ty = b.cy - a.cy;
  const double c = std::fabs(a.ux * b.ux + a.uy * b.uy), s = std::fabs(a.ux * b.uy - a.uy * b.ux);
  const double ta_u = std::fabs(tx * a.ux + ty * a.uy), ta_n = std::fabs(ty * a.ux - tx * a.uy);
  const double tb_u = std::fabs(tx * b.ux + ty * b.uy), tb_n = std::fabs(ty * b.ux - tx * b.uy);
  return !(ta_u > a.half_length + (b.half_length * c + b.half_width * s) ||
           ta_n > a.half_width + (b.half_length * s + b.half_width * c) ||
           tb_u > b.half_length + (a.half_length * c + a.half_width * s) ||
           tb_n > b.half_width + (a.half_length * s + a.half_width * c));
}

double point_polygon_distance(Point2 p, const Point2* poly, std::size_t n) {
  if (n >= 3 && inside_convex(p, poly, n)) return 0.0;
  double best = kInfinity;
  for (std::size_t i = 0; i < n; ++i) best = lo(best, segment_point_distance(poly[i], poly[(i + 1) % n], p));
  return best;
}

bool capsule_intersects_polygon(Point2 p0, Point2 p1, double r, const Point2* poly, std::size_t n) {
  if (point_polygon_distance(p0, poly, n) <= r || point_polygon_distance(p1, poly, n) <= r) return true;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 a = poly[i], b = poly[(i + 1) % n];
    if (segments_cross(p0, p1, a, b)) return true;
    if (segment_point_distance(p0, p1, a) <= r) return true;
  }
  return false;
}

}  // namespace rtplan
