#include "commonroad/drivable_bounds.hpp"

#include "commonroad/polyline.hpp"

#include <algorithm>
#include <limits>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace rtplan::commonroad {
namespace {

/// Spacing of the boundary points along the reference [m].
constexpr double kSpacing = 0.5;
/// Longest reference segment that is sampled (100 km: longer than any real road's straight) [m].
constexpr double kMaxSegment = 1.0e5;
/// Step of the march outwards along the normal [m]; the edge is then found by bisection.
constexpr double kMarch = 0.1;
/// A point this close to some lanelet counts as on the map [m]: adjacent lanelets of real
/// maps leave slivers of a few millimetres between them, which are no edge of the road.
constexpr double kGap = 0.03;

/// Spacing of the points a piece of the boundary between two edge points is tested at [m].
constexpr double kChordStep = 0.1;

/// Halvings of a station gap where the boundary between two samples leaves the map
/// (0.5 m / 2^4 = 3 cm).
constexpr int kRefineDepth = 4;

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

/// A sample of the reference: its point and unit normal (left of the direction).
struct Station {
  Point2 p;
  double nx, ny;
};

Point2 edge(const LaneletUnion& road, const Station& st, double side, double max_width) {
  const double d = reach(road, st.p, side * st.nx, side * st.ny, max_width);
  return {st.p.x + side * d * st.nx, st.p.y + side * d * st.ny};
}

/// Whether the straight piece between two edge points leaves the map somewhere, tested every
/// kChordStep: on the outside of a tight turn the normals of stations 0.5 m apart meet the
/// edge a metre or more apart, and a notch of the map narrower than that (where one
/// lanelet's bound ends 0.2 m off where the next one's begins) lay between the piece's
/// middle and its ends (DEU_Lohmar-12_1: a car 0.1 m into it).
bool chord_leaves_map(const LaneletUnion& road, Point2 ea, Point2 eb) {
  const double len = std::hypot(eb.x - ea.x, eb.y - ea.y);
  const int pieces = std::max(2, static_cast<int>(std::ceil(len / kChordStep)));
  for (int j = 1; j < pieces; ++j) {
    const double u = static_cast<double>(j) / pieces;
    if (!on_map(road, {ea.x + u * (eb.x - ea.x), ea.y + u * (eb.y - ea.y)})) return true;
  }
  return false;
}

/// Appends the boundary between stations a and b (edge points ea, eb; ea already out)
/// on `side`: where the straight piece between the edge points leaves the map (a corner
/// of the map between two normals), the station between them is sampled too, down to
/// kRefineDepth halvings, so the polyline follows the corner instead of cutting it.
void refine(const LaneletUnion& road, const Station& a, const Station& b, Point2 ea, Point2 eb, double side,
            double max_width, int depth, std::vector<Point2>& out) {
  if (depth < kRefineDepth && chord_leaves_map(road, ea, eb)) {
    double nx = a.nx + b.nx, ny = a.ny + b.ny;
    const double n = std::hypot(nx, ny);
    if (n > 0.0) {
      nx /= n;
      ny /= n;
      const Station m{{0.5 * (a.p.x + b.p.x), 0.5 * (a.p.y + b.p.y)}, nx, ny};
      const Point2 em = edge(road, m, side, max_width);
      refine(road, a, m, ea, em, side, max_width, depth + 1, out);
      refine(road, m, b, em, eb, side, max_width, depth + 1, out);
      return;
    }
  }
  out.push_back(eb);
}

/// One side's boundary over a run of stations on the map.
void side_bound(const LaneletUnion& road, const std::vector<Station>& run, double side, double max_width,
                std::vector<Point2>& out) {
  Point2 prev = edge(road, run[0], side, max_width);
  out.push_back(prev);
  for (std::size_t i = 1; i < run.size(); ++i) {
    const Point2 next = edge(road, run[i], side, max_width);
    refine(road, run[i - 1], run[i], prev, next, side, max_width, 0, out);
    prev = next;
  }
}

}  // namespace

void drivable_bounds(const LaneletUnion& road, const std::vector<Point2>& reference, double max_width,
                     std::vector<Point2>& left, std::vector<Point2>& right) {
  left.clear();
  right.clear();
  // The reference densified to kSpacing, with a normal per point from its segment; runs of
  // stations on the map, each giving one piece of each boundary.
  std::vector<std::vector<Station>> runs(1);
  for (std::size_t i = 0; i + 1 < reference.size(); ++i) {
    const Point2 a = reference[i], b = reference[i + 1];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len <= 0.0) continue;
    const double tx = (b.x - a.x) / len, ty = (b.y - a.y) / len;
    const bool last = i + 2 == reference.size();
    // A segment longer than any road (a broken coordinate) cannot be sampled: say so
    // instead of converting an astronomic count (or allocating it).
    if (!(len <= kMaxSegment)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "the reference has a segment %.3g m long (more than %.0f km): a lanelet's coordinates are broken",
                    len, kMaxSegment / 1000.0);
      throw std::runtime_error(buf);
    }
    const std::size_t pieces = static_cast<std::size_t>(std::ceil(len / kSpacing));
    for (std::size_t j = 0; j < pieces + (last ? 1 : 0); ++j) {
      const double u = static_cast<double>(j) / static_cast<double>(pieces);
      const Point2 p{a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)};
      // Beyond the map (the straight run-up before the start, the tail after the goal):
      // no boundary there.
      if (!on_map(road, p)) {
        if (!runs.back().empty()) runs.emplace_back();
        continue;
      }
      runs.back().push_back({p, -ty, tx});
    }
  }
  for (const std::vector<Station>& run : runs) {
    if (run.empty()) continue;
    if (!left.empty()) {
      left.push_back({std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()});
      right.push_back({std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()});
    }
    side_bound(road, run, 1.0, max_width, left);
    side_bound(road, run, -1.0, max_width, right);
  }
}

void fit_bound_to_capacity(std::vector<Point2>& bound, std::size_t capacity) {
  if (bound.size() <= capacity) return;
  std::vector<Point2> out;
  for (double tol = kBoundTolerance; tol <= kMaxBoundTolerance && (out.empty() || out.size() > capacity); tol *= 2.0) {
    out.clear();
    std::vector<Point2> piece;
    const auto flush = [&] {
      for (const Point2& p : simplified(piece, tol)) out.push_back(p);
      piece.clear();
    };
    for (const Point2& p : bound) {
      if (std::isnan(p.x)) {
        flush();
        out.push_back(p);
      } else {
        piece.push_back(p);
      }
    }
    flush();
  }
  bound = std::move(out);
}

}  // namespace rtplan::commonroad
