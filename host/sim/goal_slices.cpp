#include "sim/goal_slices.hpp"

#include <limits>
#include <algorithm>
#include <cmath>

#include "rtplan/capacity.hpp"

namespace rtplan::sim {
namespace {

using commonroad::Scenario;

/// Sampling step of the slicing along the path [m].
constexpr double kSliceStep = 0.5;
/// Gaps in the goal along the path up to this are bridged (lanelets of one goal that do
/// not quite touch) [m].
constexpr double kBridge = 1.0;
/// A stretch of the goal shorter than this is passed for a later, longer one [m].
constexpr double kMinStretch = 3.0;

struct Span {
  double lo, hi;
};

/// Vertices closer than this to a sample's normal line are on it [m]: hand-drawn maps end a
/// goal lanelet a whole number of metres along the route, exactly on a sample, and whether
/// the sample was in the goal or not must not be decided by rounding (a map 5 km away lost
/// a slice there).
constexpr double kOnLine = 1e-6;

/// The offsets d at which r + d n lies inside `poly` (even-odd rule), as intervals. Each
/// vertex is on one side of the normal line, ahead (a vertex on it counts as ahead) or
/// behind; an edge between the two sides crosses it.
void crossings(const RefPoint& r, const std::vector<Point2>& poly, std::vector<Span>& out) {
  const double nx = -r.sin_theta, ny = r.cos_theta;
  auto ahead = [&](const Point2& p) {
    const double u = (p.x - r.x) * r.cos_theta + (p.y - r.y) * r.sin_theta;
    return std::fabs(u) < kOnLine ? 0.0 : u;
  };
  std::vector<double> ds;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Point2 a = poly[j], b = poly[i];
    const double ua = ahead(a), ub = ahead(b);
    if ((ua >= 0.0) == (ub >= 0.0)) continue;
    const double t = ua / (ua - ub);  // along the edge, in [0, 1]
    ds.push_back((a.x - r.x + t * (b.x - a.x)) * nx + (a.y - r.y + t * (b.y - a.y)) * ny);
  }
  std::sort(ds.begin(), ds.end());
  for (std::size_t k = 0; k + 1 < ds.size(); k += 2) out.push_back({ds[k], ds[k + 1]});
}

/// The interval of offsets inside the goal at `s` nearest the path (merged over the
/// goal's polygons), empty (lo > hi) when the normal line misses them within `width`.
Span slice_at(const ReferencePath& path, double s, const std::vector<std::vector<Point2>>& polys, double width) {
  const RefPoint r = path.eval(s);
  std::vector<Span> spans;
  for (const auto& p : polys) crossings(r, p, spans);
  std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.lo < b.lo; });
  std::vector<Span> merged;
  for (const Span& sp : spans) {
    if (!merged.empty() && sp.lo <= merged.back().hi + 0.05) merged.back().hi = std::max(merged.back().hi, sp.hi);
    else merged.push_back(sp);
  }
  Span best{1.0, -1.0};
  double best_gap = std::numeric_limits<double>::infinity();
  for (const Span& sp : merged) {
    const double lo = std::max(sp.lo, -width), hi = std::min(sp.hi, width);
    if (hi < lo) continue;
    const double gap = lo > 0.0 ? lo : (hi < 0.0 ? -hi : 0.0);
    if (gap < best_gap) {
      best_gap = gap;
      best = {lo, hi};
    }
  }
  return best;
}

std::vector<std::vector<Point2>> goal_polygons(const Scenario& sc, const commonroad::GoalState& g) {
  std::vector<std::vector<Point2>> polys = commonroad::place_shapes(g.shapes, 0.0, 0.0, 0.0);
  for (const commonroad::LaneletId id : g.lanelets)
    if (const auto it = sc.lanelets.find(id); it != sc.lanelets.end()) polys.push_back(it->second.polygon());
  return polys;
}

}  // namespace

GoalSlices goal_slices(const Scenario& sc, const commonroad::GoalState& g, const ReferencePath& path, double s_from) {
  GoalSlices out;
  const std::vector<std::vector<Point2>> polys = goal_polygons(sc, g);
  if (polys.empty()) return out;
  const double width = path.projection_width();
  // Stretches of samples with room inside the goal (gaps up to kBridge bridged); the
  // first one long enough to aim at, else the longest.
  std::vector<std::vector<double>> stretch_s(1);
  std::vector<std::vector<Span>> stretch_span(1);
  for (double s = 0.0; s <= path.length(); s += kSliceStep) {
    const Span sp = slice_at(path, s, polys, width);
    if (sp.hi - sp.lo <= 2.0 * kGoalMargin) continue;
    if (!stretch_s.back().empty() && s - stretch_s.back().back() > kBridge) {
      stretch_s.emplace_back();
      stretch_span.emplace_back();
    }
    stretch_s.back().push_back(s);
    stretch_span.back().push_back(sp);
  }
  // A stretch wholly behind s_from is one the car has left (on a ring, the goal lanelet
  // is also the route's first metres): it does not count.
  for (std::size_t i = stretch_s.size(); i-- > 0;)
    if (!stretch_s[i].empty() && stretch_s[i].back() < s_from) {
      stretch_s.erase(stretch_s.begin() + static_cast<std::ptrdiff_t>(i));
      stretch_span.erase(stretch_span.begin() + static_cast<std::ptrdiff_t>(i));
    }
  if (stretch_s.empty()) return out;
  std::size_t pick = 0;
  auto extent = [&](std::size_t i) { return stretch_s[i].empty() ? 0.0 : stretch_s[i].back() - stretch_s[i].front(); };
  for (std::size_t i = 0; i < stretch_s.size(); ++i)
    if (extent(i) > extent(pick)) pick = i;
  for (std::size_t i = 0; i < stretch_s.size(); ++i)
    if (extent(i) >= kMinStretch) {
      pick = i;
      break;
    }
  const std::vector<double>& s_of = stretch_s[pick];
  const std::vector<Span>& span_of = stretch_span[pick];
  if (s_of.size() < 2) return out;
  // Slices of spacing ds, each the intersection of the samples it covers, less the margin.
  const double s_a = s_of.front() + kGoalMargin, s_b = s_of.back() - kGoalMargin;
  const double length = s_b - s_a;
  if (length <= 0.0) return out;
  out.ds = std::max(kSliceStep, length / static_cast<double>(kMaxGoalSlices));
  const std::size_t n = std::min(kMaxGoalSlices, static_cast<std::size_t>(length / out.ds));
  if (n == 0) return out;
  out.s0 = s_a + 0.5 * out.ds;
  for (std::size_t k = 0; k < n; ++k) {
    const double lo_s = out.s0 + (static_cast<double>(k) - 0.5) * out.ds, hi_s = lo_s + out.ds;
    GoalSlice sl{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    std::size_t nearest = 0;
    for (std::size_t i = 0; i < s_of.size(); ++i) {
      if (std::fabs(s_of[i] - lo_s - 0.5 * out.ds) < std::fabs(s_of[nearest] - lo_s - 0.5 * out.ds)) nearest = i;
      if (s_of[i] >= lo_s - kSliceStep && s_of[i] <= hi_s + kSliceStep) {
        sl.d_lo = std::max(sl.d_lo, span_of[i].lo + kGoalMargin);
        sl.d_hi = std::min(sl.d_hi, span_of[i].hi - kGoalMargin);
      }
    }
    // Where the goal's sides swerve within one slice, its nearest sample alone (which is
    // wider than both margins, so never empty).
    if (!(sl.d_hi >= sl.d_lo)) sl = {span_of[nearest].lo + kGoalMargin, span_of[nearest].hi - kGoalMargin};
    out.slices.push_back(sl);
  }
  return out;
}

GoalRegion goal_region(const commonroad::GoalState& g, const GoalSlices& slices, int step, double dt) {
  GoalRegion r;
  r.slices = slices.slices;
  r.s0 = slices.s0;
  r.ds = slices.ds;
  r.has_time = g.time.has_value();
  r.t_lo = g.time ? (g.time->lo - step) * dt : 0.0;
  r.t_hi = g.time ? (g.time->hi - step) * dt : 0.0;
  if (g.velocity) {
    r.v_lo = g.velocity->lo;
    r.v_hi = g.velocity->hi;
  }
  if (g.orientation) {
    r.has_heading = true;
    const commonroad::Interval h = commonroad::normalised_orientation(*g.orientation);
    r.heading = {h.lo, h.hi};
  }
  return r;
}

}  // namespace rtplan::sim
