#include "commonroad/polyline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rtplan::commonroad {
namespace {

/// Points closer than this are one [m].
constexpr double kSamePoint = 0.05;

double dist(Point2 a, Point2 b) { return std::hypot(b.x - a.x, b.y - a.y); }

}  // namespace

void append_point(std::vector<Point2>& out, Point2 p) {
  if (out.empty() || dist(out.back(), p) >= kSamePoint) out.push_back(p);
}

double polyline_length(const std::vector<Point2>& p) {
  double l = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) l += dist(p[i - 1], p[i]);
  return l;
}

double segment_distance(Point2 p, Point2 a, Point2 b) {
  const double ex = b.x - a.x, ey = b.y - a.y, l2 = ex * ex + ey * ey;
  const double t = l2 > 0.0 ? std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(a.x + t * ex - p.x, a.y + t * ey - p.y);
}

double polyline_distance(Point2 p, const std::vector<Point2>& pts) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) best = std::min(best, segment_distance(p, pts[i], pts[i + 1]));
  return best;
}

bool point_in_polygon(Point2 p, const std::vector<Point2>& poly) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    if ((poly[i].y > p.y) != (poly[j].y > p.y) &&
        p.x < (poly[j].x - poly[i].x) * (p.y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x)
      inside = !inside;
  }
  return inside;
}

double arc_of(const std::vector<Point2>& pts, Point2 p) {
  double best = std::numeric_limits<double>::infinity(), s_best = 0.0, run = 0.0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double ex = pts[i + 1].x - pts[i].x, ey = pts[i + 1].y - pts[i].y, l2 = ex * ex + ey * ey;
    const double t = l2 > 0 ? std::clamp(((p.x - pts[i].x) * ex + (p.y - pts[i].y) * ey) / l2, 0.0, 1.0) : 0.0;
    const double d = std::hypot(pts[i].x + t * ex - p.x, pts[i].y + t * ey - p.y);
    if (d < best) {
      best = d;
      s_best = run + t * std::sqrt(l2);
    }
    run += std::sqrt(l2);
  }
  return s_best;
}

double first_pass_arc(const std::vector<Point2>& pts, Point2 p, double slack) {
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) nearest = std::min(nearest, segment_distance(p, pts[i], pts[i + 1]));
  // The first run of consecutive segments within the slack is the first pass; its nearest
  // segment holds the foot.
  double run = 0.0, best = std::numeric_limits<double>::infinity(), s_best = 0.0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double d = segment_distance(p, pts[i], pts[i + 1]);
    if (d <= nearest + slack) {
      if (d < best) {
        best = d;
        s_best = run + arc_of({pts[i], pts[i + 1]}, p);
      }
    } else if (best < std::numeric_limits<double>::infinity()) {
      break;
    }
    run += std::hypot(pts[i + 1].x - pts[i].x, pts[i + 1].y - pts[i].y);
  }
  return s_best;
}

Point2 point_at(const std::vector<Point2>& pts, double s) {
  if (pts.empty()) return {};
  double run = 0.0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double l = dist(pts[i], pts[i + 1]);
    if (s <= run + l && l > 0.0) {
      const double t = std::clamp((s - run) / l, 0.0, 1.0);
      return {pts[i].x + t * (pts[i + 1].x - pts[i].x), pts[i].y + t * (pts[i + 1].y - pts[i].y)};
    }
    run += l;
  }
  return s <= 0.0 ? pts.front() : pts.back();
}

void append_between(std::vector<Point2>& out, const std::vector<Point2>& pts, double s0, double s1) {
  if (pts.empty() || s1 <= s0) return;
  append_point(out, point_at(pts, s0));
  double run = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i > 0) run += dist(pts[i - 1], pts[i]);
    if (run > s0 && run < s1) append_point(out, pts[i]);
  }
  append_point(out, point_at(pts, s1));
}

std::vector<Point2> simplified(const std::vector<Point2>& pts, double tolerance) {
  if (pts.size() <= 2) return pts;
  std::vector<char> keep(pts.size(), 0);
  keep.front() = keep.back() = 1;
  // Iteratively, not recursively: a bound of 20,000 points must not recurse that deep.
  std::vector<std::pair<std::size_t, std::size_t>> spans = {{0, pts.size() - 1}};
  while (!spans.empty()) {
    const auto [a, b] = spans.back();
    spans.pop_back();
    double worst = -1.0;
    std::size_t at = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double d = segment_distance(pts[i], pts[a], pts[b]);
      if (d > worst) worst = d, at = i;
    }
    if (worst > tolerance) {
      keep[at] = 1;
      spans.push_back({a, at});
      spans.push_back({at, b});
    }
  }
  std::vector<Point2> out;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (keep[i] != 0) out.push_back(pts[i]);
  return out;
}

}  // namespace rtplan::commonroad
