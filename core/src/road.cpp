#include "rtplan/road.hpp"

#include "rtplan/road_stretches.hpp"

#include "rtplan/portable_math.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace rtplan {
namespace {

constexpr double kUnlimited = 1e9;

/// floor(x) as an index, for 0 <= x < 2^31 (arc lengths over ds, at most a reference's
/// samples): the conversion to the signed integer of pointer width is one instruction (on
/// x86-64 and on 32-bit Arm alike), the unsigned one a comparison and a branch more, and a
/// 64-bit one on 32-bit Arm a library call; the same value.
inline std::size_t sample_floor(double x) { return static_cast<std::size_t>(static_cast<std::ptrdiff_t>(x)); }

/// Signed distance t along the normal (nx, ny) from (px, py) to the first crossing of
/// segment a-b, or NaN if the normal line does not cross it.
double normal_hit(double px, double py, double nx, double ny, Point2 a, Point2 b) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double den = nx * ey - ny * ex;
  if (den == 0.0) return kNaN;
  const double wx = a.x - px, wy = a.y - py;
  const double t = (wx * ey - wy * ex) / den;   // along the normal
  const double u = (wx * ny - wy * nx) / den;   // along the segment
  return u >= 0.0 && u <= 1.0 ? t : std::numeric_limits<double>::quiet_NaN();
}

/// A boundary that crosses the normal this close behind the path (on the other side) is
/// taken as the limit [m]: there the path itself is beyond the road's edge (a smoothed
/// reference that cuts the inside of a tight turn), and the limit is on the far side of it.
constexpr double kBoundaryBehind = 2.0;

/// The nearest crossing on the side `sign` (+1 left, -1 right) of the normal at sample k,
/// or a crossing within kBoundaryBehind on the other side if that is nearer.
double sample_side(const ReferencePath& path, std::size_t k, std::span<const Point2> b, double sign,
                   std::size_t& hint) {
  const RefPoint r = path.eval(static_cast<double>(k) * path.ds());
  const double nx = -r.sin_theta, ny = r.cos_theta;
  double best = kUnlimited, behind = kBoundaryBehind;
  bool any_behind = false;
  std::size_t hint_behind = hint;
  auto scan = [&](std::size_t lo, std::size_t hi) {
    for (std::size_t j = lo; j + 1 < b.size() && j < hi; ++j) {
      // A segment touching a NaN break point gives NaN, which never counts as a hit.
      const double t = normal_hit(r.x, r.y, nx, ny, b[j], b[j + 1]) * sign;
      if (t >= 0.0 && t < best) {
        best = t;
        hint = j;
      } else if (t < 0.0 && -t < behind) {
        behind = -t;
        any_behind = true;
        hint_behind = j;
      }
    }
  };
  // Boundaries run along the path: search near the last hit first, then everywhere.
  scan(hint > 20 ? hint - 20 : 0, hint + 40);
  if (best == kUnlimited && !any_behind) scan(0, b.size());
  if (any_behind && behind < best) {
    hint = hint_behind;
    return -sign * behind;
  }
  return sign * best;
}

/// Tightens the limits at the samples around each vertex of boundary `b` (side `sign`):
/// between two samples the limits are interpolated linearly, and a corner of the boundary
/// that lies between two normals would otherwise be cut by the straight line between them.
void tighten_at_vertices(const ReferencePath& path, std::span<const Point2> b, double sign, double* limit,
                         std::size_t count) {
  double s_hint = 0.0;
  for (const Point2& v : b) {
    Projection pr;
    if (std::isnan(v.x) || path.project_near(v.x, v.y, s_hint, pr) != PlanStatus::Ok) continue;
    s_hint = pr.s;
    if (pr.d * sign <= 0.0) continue;  // a vertex on the other side bounds nothing here
    const double x = pr.s / path.ds();
    const std::size_t k = x <= 0.0 ? 0 : static_cast<std::size_t>(x);
    for (std::size_t j = k; j <= k + 1 && j < count; ++j)
      if (pr.d * sign < limit[j] * sign) limit[j] = pr.d;
  }
}

/// Whether boundary `b` is malformed (one point; a point infinite or half NaN), into detail.
bool boundary_error(std::span<const Point2> b, ErrorDetail& detail) {
  if (b.size() == 1) {
    detail = {"road boundary needs at least 2 points", 1};
    return true;
  }
  for (std::size_t i = 0; i < b.size(); ++i) {
    const bool nan_break = std::isnan(b[i].x) && std::isnan(b[i].y);
    if (!nan_break && (!std::isfinite(b[i].x) || !std::isfinite(b[i].y))) {
      detail = {"road boundary point is infinite or half NaN (a break is NaN in x and y)", static_cast<std::int32_t>(i)};
      return true;
    }
  }
  return false;
}

}  // namespace

PlanStatus Road::init(const ReferencePath& path, std::span<const Point2> left, std::span<const Point2> right,
                      ErrorDetail& detail) {
  enabled_ = false;
  count_ = 0;
  if (left.empty() && right.empty()) return PlanStatus::Ok;
  for (std::span<const Point2> b : {left, right})
    if (boundary_error(b, detail)) return PlanStatus::InvalidInput;
  count_ = path.size();
  ds_ = path.ds();
  length_ = path.length();
  width_ = path.projection_width();
  near_samples_ = static_cast<std::size_t>(std::ceil(kRoadNearWindow / ds_)) + 2;
  prepare_kappa_blocks(path);
  std::size_t hint_left = 0, hint_right = 0;
  for (std::size_t k = 0; k < count_; ++k) {
    d_left_[k] = left.empty() ? kUnlimited : sample_side(path, k, left, 1.0, hint_left);
    d_right_[k] = right.empty() ? -kUnlimited : sample_side(path, k, right, -1.0, hint_right);
  }
  tighten_at_vertices(path, left, 1.0, d_left_, count_);
  tighten_at_vertices(path, right, -1.0, d_right_, count_);
  prepare_limit_runs();
  enabled_ = true;
  return PlanStatus::Ok;
}

void Road::prepare_kappa_blocks(const ReferencePath& path) {
  for (std::size_t b = 0; b * kKappaBlock < count_; ++b) {
    double kappa = 0.0;
    for (std::size_t j = b * kKappaBlock; j < (b + 1) * kKappaBlock && j < count_; ++j)
      kappa = std::fmax(kappa, std::fabs(path.sample_kappa(j)));
    kappa_block_[b] = kappa;
  }
  for (std::size_t k = 0; k < count_; ++k) {
    const std::size_t lo = (k > near_samples_ ? k - near_samples_ : 0) / kKappaBlock;
    const std::size_t hi = (k + near_samples_ < count_ ? k + near_samples_ : count_ - 1) / kKappaBlock;
    std::size_t best = lo;
    for (std::size_t b = lo + 1; b <= hi; ++b) best = kappa_block_[b] > kappa_block_[best] ? b : best;
    kappa_near_block_[k] = static_cast<KappaBlockIndex>(best);
  }
}

void Road::prepare_limit_runs() {
  for (std::size_t k = 0; k < count_; ++k) {
    std::size_t jl = 0, jr = 0;
    for (std::size_t j = 1; j < kLimitRun && k + j < count_; ++j) {
      jl = d_left_[k + j] < d_left_[k + jl] ? j : jl;
      jr = d_right_[k + j] > d_right_[k + jr] ? j : jr;
    }
    left_run_[k] = static_cast<std::uint8_t>(jl);
    right_run_[k] = static_cast<std::uint8_t>(jr);
  }
}

void Road::limits(double s, double& d_left, double& d_right) const {
  const double x = s / ds_;
  if (!(x > 0.0)) {
    d_left = d_left_[0];
    d_right = d_right_[0];
    return;
  }
  std::size_t k = static_cast<std::size_t>(x);
  if (k + 1 >= count_) {
    d_left = d_left_[count_ - 1];
    d_right = d_right_[count_ - 1];
    return;
  }
  const double u = x - static_cast<double>(k);
  d_left = d_left_[k] + u * (d_left_[k + 1] - d_left_[k]);
  d_right = d_right_[k] + u * (d_right_[k + 1] - d_right_[k]);
}

inline double Road::kappa_near(std::size_t k) const {
  return kappa_block_[kappa_near_block_[k < count_ ? k : count_ - 1]];
}

double Road::quick_radius(double half_length, double half_width) {
  return std::sqrt(half_length * half_length + half_width * half_width) + kRoadQuickMargin;
}

double Road::quick_offset(const FootprintInFrame& box, double kappa, double r, double stretch) {
  return box.half_length * std::fabs(box.rel_sin) + box.half_width * std::fabs(box.rel_cos) +
         0.5 * kappa * r * r / stretch + kRoadQuickMargin;
}

inline void Road::window_limits(std::size_t lo, std::size_t hi, double& left, double& right) const {
  double l = kUnlimited, r = -kUnlimited;  // the limits are finite: no fmin / fmax (library calls)
  if (hi < lo + kLimitRun) {  // fewer than a run (or none)
    for (std::size_t k = lo; k <= hi; ++k) {
      l = d_left_[k] < l ? d_left_[k] : l;
      r = d_right_[k] > r ? d_right_[k] : r;
    }
  } else {
    // Runs from lo on, then the run that ends at hi (overlaps are harmless for extremes).
    for (std::size_t k = lo;; k += kLimitRun) {
      const std::size_t run = k + kLimitRun - 1 <= hi ? k : hi + 1 - kLimitRun;
      const double a = d_left_[run + left_run_[run]], b = d_right_[run + right_run_[run]];
      l = a < l ? a : l;
      r = b > r ? b : r;
      if (run + kLimitRun - 1 >= hi) break;
    }
  }
  left = l;
  right = r;
}

inline bool Road::quick_window(double s, double d, double r, QuickWindow& w, bool whole_in_tube) const {
  if (!(s >= 0.0 && s <= length_)) return false;
  w.kappa = kappa_near(sample_floor(s / ds_));
  w.stretch = 1.0 - w.kappa * (std::fabs(d) + r);
  // Every point must project inside the tube and between the ends, as `contains` requires
  // (without whole_in_tube the caller checks the tube point by point), and reach no farther
  // than the stretch whose curvature bounds it.
  if ((whole_in_tube && !(std::fabs(d) + r <= width_)) || !(w.stretch > 0.0)) return false;
  const double reach = r / w.stretch;
  if (!(reach <= kRoadNearWindow && s - reach >= 0.0 && s + reach <= length_)) return false;
  // The limits interpolate linearly between samples: their extremes over the stretch are
  // at the samples that bracket it.
  const std::size_t lo = sample_floor((s - reach) / ds_);
  std::size_t hi = sample_floor((s + reach) / ds_) + 1;
  if (hi >= count_) hi = count_ - 1;
  window_limits(lo, hi, w.left, w.right);
  return true;
}

bool Road::surely_contains(double s, double d, const FootprintInFrame& box, double tolerance) const {
  if (!enabled_) return true;
  const double r = quick_radius(box.half_length, box.half_width);
  QuickWindow w;
  if (!quick_window(s, d, r, w)) return false;
  const double offset = quick_offset(box, w.kappa, r, w.stretch);
  return d + offset - w.left <= tolerance && w.right - (d - offset) <= tolerance;
}

bool Road::contains_near(const ReferencePath& path, const Point2* corners, std::size_t n, double s, double d,
                         const FootprintInFrame& box, double tolerance) const {
  if (!enabled_) return true;
  const double r = quick_radius(box.half_length, box.half_width);
  QuickWindow w;
  // A footprint near the tube's edge (a tube narrowed for a tight curve: most of them) is
  // settled corner by corner where a corner's offset bound stays inside the tube.
  const bool bounded = quick_window(s, d, r, w, false);
  // A point p of the footprint has the offset d + n_p +- bend, n_p its offset from the
  // centre along the path's normal at s (the derivation of surely_contains, point by point).
  const double bend = bounded ? 0.5 * w.kappa * r * r / w.stretch + kRoadQuickMargin : 0.0;
  const ProjectionHint hint = path.hint_at(s);  // one evaluation for every point
  const double nx = -hint.ref.sin_theta, ny = hint.ref.cos_theta;
  const double cx = hint.ref.x + d * nx, cy = hint.ref.y + d * ny;
  return visit_points(corners, n, [&](Point2 p) {
    const double np = (p.x - cx) * nx + (p.y - cy) * ny;
    if (bounded && std::fabs(d + np) + bend <= width_ && d + np + bend - w.left <= tolerance &&
        w.right - (d + np - bend) <= tolerance)
      return true;
    return point_excess(path, p, hint) <= tolerance;
  });
}

[[gnu::always_inline]] inline RoadStretch Road::stretch_inline(double s, double d_max, double r) const {
  RoadStretch st;
  // The same bounds as surely_contains at |d| = d_max: a footprint nearer the path reaches
  // a sub-stretch of this one.
  if (!enabled_ || !(s >= 0.0 && s <= length_) || !(d_max >= 0.0)) return st;
  // Footprints whose corners may leave the projection tube are never settled quickly:
  // beyond width - r the stretch need not hold.
  if (!(d_max + r <= width_)) d_max = width_ - r - kRoadQuickMargin;
  st.kappa = kappa_near(sample_floor(s / ds_));
  const double stretch = 1.0 - st.kappa * (d_max + r);
  if (!(d_max >= 0.0) || !(d_max + r <= width_) || !(stretch > 0.0)) return st;
  const double reach = r / stretch;
  if (!(reach <= kRoadNearWindow && s - reach >= 0.0 && s + reach <= length_)) return st;
  const std::size_t lo = sample_floor((s - reach) / ds_);
  std::size_t hi = sample_floor((s + reach) / ds_) + 1;
  if (hi >= count_) hi = count_ - 1;
  window_limits(lo, hi, st.left, st.right);
  st.d_max = d_max;
  st.valid = true;
  return st;
}

RoadStretch Road::stretch_at(double s, double d_max, double half_length, double half_width) const {
  return stretch_inline(s, d_max, quick_radius(half_length, half_width));
}

void Road::make_stretches(const double* s, std::size_t n, double half_length, double half_width,
                          RoadStretches& out) const {
  const double r = quick_radius(half_length, half_width);
  for (std::size_t i = 0; i < n; ++i) {
    if (out.ready[i]) continue;
    const RoadStretch st = stretch_inline(s[i], out.d_max[i], r);
    out.valid[i] = st.valid ? 1.0 : 0.0;
    out.d_max[i] = st.valid ? st.d_max : out.d_max[i];
    out.kappa[i] = st.kappa;
    out.left[i] = st.left;
    out.right[i] = st.right;
    out.ready[i] = true;
  }
}

bool Road::stretch_contains(const RoadStretch& st, double d, const FootprintInFrame& box, double tolerance) const {
  if (!enabled_) return true;
  if (!st.valid || !(std::fabs(d) <= st.d_max)) return false;
  const double r = quick_radius(box.half_length, box.half_width);
  const double offset = quick_offset(box, st.kappa, r, 1.0 - st.kappa * (std::fabs(d) + r));
  return d + offset - st.left <= tolerance && st.right - (d - offset) <= tolerance;
}

bool Road::point_sides(const ReferencePath& path, Point2 p, const ProjectionHint& hint, double& left,
                       double& right) const {
  Projection pr;
  if (path.project_near(p.x, p.y, hint, pr) != PlanStatus::Ok) return false;
  double d_left = 0.0, d_right = 0.0;
  limits(pr.s, d_left, d_right);
  left = pr.d - d_left;
  right = d_right - pr.d;
  return true;
}

double Road::point_excess(const ReferencePath& path, Point2 p, const ProjectionHint& hint) const {
  double left = 0.0, right = 0.0;
  return point_sides(path, p, hint, left, right) ? std::fmax(left, right) : kUnlimited;
}

template <class Visit>
bool Road::visit_points(const Point2* corners, std::size_t n, Visit&& visit) {
  for (std::size_t c = 0; c < n; ++c) {
    const Point2 a = corners[c];
    if (!visit(a)) return false;
    if (n < 2) continue;
    // The side to the next corner: in a turn its middle reaches over the inner boundary
    // while both ends stay inside (the sagitta), so points along it are checked too.
    const Point2 b = corners[(c + 1) % n];
    const double len = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y));
    const std::size_t pieces = static_cast<std::size_t>(std::ceil(len / kRoadSideSpacing));
    for (std::size_t j = 1; j < pieces; ++j) {
      const double u = static_cast<double>(j) / static_cast<double>(pieces);
      if (!visit(Point2{a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)})) return false;
    }
  }
  return true;
}

bool Road::contains(const ReferencePath& path, const Point2* corners, std::size_t n, double s_hint,
                    double tolerance) const {
  if (!enabled_) return true;
  const ProjectionHint hint = path.hint_at(s_hint);  // one evaluation for every point
  return visit_points(corners, n, [&](Point2 p) { return point_excess(path, p, hint) <= tolerance; });
}

double Road::excess(const ReferencePath& path, const Point2* corners, std::size_t n, double s_hint) const {
  if (!enabled_) return -kUnlimited;
  double worst = -kUnlimited;
  const ProjectionHint hint = path.hint_at(s_hint);
  visit_points(corners, n, [&](Point2 p) {
    worst = std::fmax(worst, point_excess(path, p, hint));
    return true;
  });
  return worst;
}

bool Road::side_excess(const ReferencePath& path, const Point2* corners, std::size_t n, double s_hint, double& left,
                       double& right) const {
  left = right = -kUnlimited;
  if (!enabled_) return true;
  const ProjectionHint hint = path.hint_at(s_hint);
  return visit_points(corners, n, [&](Point2 p) {
    double l = 0.0, r = 0.0;
    if (!point_sides(path, p, hint, l, r)) return false;
    left = std::fmax(left, l);
    right = std::fmax(right, r);
    return true;
  });
}

double Road::start_allowance(const ReferencePath& path, const Point2* corners, std::size_t n, double s_hint,
                             double tolerance) const {
  // A point that does not project onto the path has no measurable excess: allowing
  // "unlimited" would switch the road check off for the whole cycle.
  const double start = excess(path, corners, n, s_hint);
  return start > tolerance && start < kUnlimited ? start + kStartExcessSlack : tolerance;
}

}  // namespace rtplan
