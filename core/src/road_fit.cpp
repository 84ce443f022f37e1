#include "rtplan/road_fit.hpp"

#include <cmath>

#include "rtplan/portable_math.hpp"

namespace rtplan {
namespace {

/// Newton-like corrections per sample: a shift changes the footprint's excess on each
/// side by about the shift, so two or three settle it; four bound the work.
constexpr int kFitIterations = 4;
/// Shifts below this count as none [m]: the re-preparation of the path would change it
/// by more than it gains.
constexpr double kMinShift = 0.01;
/// Longest piece between the points that carry the shift [m] (more where capacity allows).
constexpr double kDenseStep = 1.0;

}  // namespace

double RoadFit::sample_shift(const ReferencePath& path, const Road& road, std::size_t k, double half_length,
                             double half_width, const ReferenceConfig& config) {
  const double s = static_cast<double>(k) * path.ds();
  const RefPoint r = path.eval(s);
  const double tx = r.cos_theta, ty = r.sin_theta, nx = -r.sin_theta, ny = r.cos_theta;
  const double m = config.fit_margin;
  // Half the projection tube at most: the shifted path stays well inside the old one's.
  const double limit = std::fmin(config.fit_max_shift, 0.5 * path.projection_width());
  double delta = 0.0;
  for (int it = 0; it < kFitIterations; ++it) {
    const double cx = r.x + delta * nx, cy = r.y + delta * ny;
    const Point2 corners[4] = {{cx + half_length * tx - half_width * nx, cy + half_length * ty - half_width * ny},
                               {cx + half_length * tx + half_width * nx, cy + half_length * ty + half_width * ny},
                               {cx - half_length * tx + half_width * nx, cy - half_length * ty + half_width * ny},
                               {cx - half_length * tx - half_width * nx, cy - half_length * ty - half_width * ny}};
    double left = 0.0, right = 0.0;
    if (!road.side_excess(path, corners, 4, s, left, right)) return it == 0 ? 0.0 : delta;
    const bool over_left = left > -m, over_right = right > -m;
    if (!over_left && !over_right) return delta;
    // Too narrow for the margin on both sides: equal clearance (or equal excess).
    const double step = over_left && over_right ? 0.5 * (right - left) : (over_left ? -(left + m) : right + m);
    delta = std::fmax(-limit, std::fmin(limit, delta + step));
    if (std::fabs(step) < 0.1 * kMinShift) break;
  }
  return delta;
}

Point2 RoadFit::shifted_point(const ReferencePath& path, Point2 p, double scale, double& s_hint) const {
  Projection pr;
  if (path.project_near(p.x, p.y, s_hint, pr) != PlanStatus::Ok) return p;  // beyond the path: as it is
  s_hint = pr.s;
  const double x = pr.s / path.ds();
  const std::size_t k = x <= 0.0 ? 0 : (x >= static_cast<double>(count_ - 1) ? count_ - 2 : static_cast<std::size_t>(x));
  const double u = std::fmax(0.0, std::fmin(1.0, x - static_cast<double>(k)));
  const double shift = scale * (shift_[k] + u * (shift_[k + 1] - shift_[k]));
  return {p.x - shift * pr.ref.sin_theta, p.y + shift * pr.ref.cos_theta};
}

void RoadFit::spread(double slope, double ds) {
  // The shifts to the left (shift_) and to the right (right_) separately, each the
  // envelope of cones of the given slope, forwards and then backwards; then added: where
  // both are needed close together the road is narrow on both sides and the sum is their
  // compromise.
  const double fall = slope * ds;
  for (std::size_t k = 0; k < count_; ++k) {
    right_[k] = std::fmin(shift_[k], 0.0);
    shift_[k] = std::fmax(shift_[k], 0.0);
    if (k > 0) {
      shift_[k] = std::fmax(shift_[k], shift_[k - 1] - fall);
      right_[k] = std::fmin(right_[k], right_[k - 1] + fall);
    }
  }
  for (std::size_t k = count_ - 1; k-- > 0;) {
    shift_[k] = std::fmax(shift_[k], shift_[k + 1] - fall);
    right_[k] = std::fmin(right_[k], right_[k + 1] + fall);
  }
  for (std::size_t k = 0; k < count_; ++k) shift_[k] += right_[k];
}

void RoadFit::round_off(double window, double ds) {
  // Two passes of a centred moving average: the cones' kinks become parabolic blends, so
  // the shift adds a bounded curvature (about slope / window) instead of a kink.
  const std::size_t h = static_cast<std::size_t>(0.5 * window / ds);
  if (h == 0) return;
  for (int pass = 0; pass < 2; ++pass) {
    double sum = 0.0;
    std::size_t lo = 0, hi = 0;  // the window [lo, hi) of the original values
    for (std::size_t k = 0; k < count_; ++k) right_[k] = shift_[k];
    for (std::size_t k = 0; k < count_; ++k) {
      const std::size_t want_lo = k > h ? k - h : 0, want_hi = k + h + 1 < count_ ? k + h + 1 : count_;
      while (hi < want_hi) sum += right_[hi++];
      while (lo < want_lo) sum -= right_[lo++];
      shift_[k] = sum / static_cast<double>(hi - lo);
    }
  }
}

bool RoadFit::fit(const ReferencePath& path, const Road& road, double half_length, double half_width,
                  const ReferenceConfig& config) {
  count_ = path.size();
  point_count_ = 0;
  if (!road.enabled() || count_ < 2) return false;
  bool any = false;
  for (std::size_t k = 0; k < count_; ++k) {
    shift_[k] = sample_shift(path, road, k, half_length, half_width, config);
    any = any || std::fabs(shift_[k]) >= kMinShift;
  }
  if (!any) return false;
  spread(config.fit_slope, path.ds());
  round_off(2.0 * half_length, path.ds());
  return true;
}

bool RoadFit::shift_points(const ReferencePath& path, std::span<const Point2> raw, double scale) {
  point_count_ = 0;
  if (raw.size() > kMaxPathPoints || count_ != path.size()) return false;
  // The caller's points move, not the smoothed samples: preparing the moved points smooths
  // them as it smoothed the caller's (a smoothed path smoothed again cuts its corners
  // further), so the result is about the prepared path plus the shift. Long segments get
  // points in between (on the segment, so the caller's geometry is unchanged) to carry it.
  // (sqrt, not hypot: correctly rounded on every target, so the count of points is too.)
  auto distance = [](Point2 a, Point2 b) { return std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y)); };
  double length = 0.0;
  for (std::size_t i = 1; i < raw.size(); ++i) length += distance(raw[i - 1], raw[i]);
  const std::size_t budget = kMaxPathPoints - raw.size();
  const double step = budget == 0 ? kInfinity : std::fmax(kDenseStep, length / static_cast<double>(budget));
  double s_hint = 0.0;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const Point2 a = raw[i];
    const double pieces_here = i + 1 < raw.size() && step < kInfinity ? std::ceil(distance(a, raw[i + 1]) / step) : 1.0;
    const std::size_t pieces = pieces_here > 1.0 ? static_cast<std::size_t>(pieces_here) : 1;
    for (std::size_t j = 0; j < pieces; ++j) {
      // Room is left for the caller's points still to come (the budget above keeps it; this
      // bounds the rounding of the pieces).
      if (j > 0 && point_count_ + (raw.size() - i) >= kMaxPathPoints) break;
      const double u = static_cast<double>(j) / static_cast<double>(pieces);
      const Point2 p = j == 0 ? a : Point2{a.x + u * (raw[i + 1].x - a.x), a.y + u * (raw[i + 1].y - a.y)};
      points_[next_][point_count_++] = shifted_point(path, p, scale, s_hint);
    }
  }
  return true;
}

}  // namespace rtplan
