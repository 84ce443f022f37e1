#include "rtplan/reference_path.hpp"

#include <cmath>

#include "rtplan/portable_math.hpp"

namespace rtplan {
namespace {

double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

/// True if the closed segments p1-p2 and p3-p4 share a point.
bool segments_touch(Point2 p1, Point2 p2, Point2 p3, Point2 p4) {
  const double d1 = cross(p4.x - p3.x, p4.y - p3.y, p1.x - p3.x, p1.y - p3.y);
  const double d2 = cross(p4.x - p3.x, p4.y - p3.y, p2.x - p3.x, p2.y - p3.y);
  const double d3 = cross(p2.x - p1.x, p2.y - p1.y, p3.x - p1.x, p3.y - p1.y);
  const double d4 = cross(p2.x - p1.x, p2.y - p1.y, p4.x - p1.x, p4.y - p1.y);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  auto on_segment = [](Point2 a, Point2 b, Point2 p) {
    return std::fmin(a.x, b.x) <= p.x && p.x <= std::fmax(a.x, b.x) && std::fmin(a.y, b.y) <= p.y &&
           p.y <= std::fmax(a.y, b.y);
  };
  return (d1 == 0 && on_segment(p3, p4, p1)) || (d2 == 0 && on_segment(p3, p4, p2)) ||
         (d3 == 0 && on_segment(p1, p2, p3)) || (d4 == 0 && on_segment(p1, p2, p4));
}

// 3-point Gauss-Legendre nodes on [0, 1] and weights; exact to degree 5, so the tangent
// integral over one segment is exact to ~1e-11 m for kappa ds <= 0.2.
constexpr double kGaussNode[3] = {0.11270166537925831, 0.5, 0.88729833462074169};
constexpr double kGaussWeight[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
/// Width of the heading filter after position smoothing [m]: it only evens out the chord
/// headings of the resampled nodes; the shape is set by ReferenceConfig::smoothing_length.
constexpr double kHeadingSmoothing = 1.0;
/// Largest |x|, |y| of a reference point [m].
constexpr double kMaxCoordinate = 1e7;

}  // namespace

PlanStatus ReferencePath::init(std::span<const Point2> points, const ReferenceConfig& config,
                               ErrorDetail& detail) {
  count_ = 0;
  if (points.size() < 2) {
    detail = {"reference path needs at least 2 points", static_cast<std::int32_t>(points.size())};
    return PlanStatus::PathTooShort;
  }
  if (points.size() > kMaxPathPoints) {
    detail = {"reference path has more points than kMaxPathPoints", static_cast<std::int32_t>(points.size())};
    return PlanStatus::PathCapacity;
  }
  // 1. Copy finite, distinct points.  2. Reject self-intersection.
  PlanStatus st = copy_distinct(points, config.min_point_distance, detail);
  if (st != PlanStatus::Ok) return st;
  // 3. Uniform arc-length resampling.  4. Smoothed positions, resampled again, and lightly
  // smoothed headings.  5. Arc geometry.
  st = resample(raw_x_, raw_y_, raw_count_, config.ds, detail);
  if (st == PlanStatus::Ok) st = smooth_positions(config, detail);
  if (st != PlanStatus::Ok) return st;
  width_ = config.projection_width;
  smooth_headings(kHeadingSmoothing);
  integrate_clothoids();
  // 6. Curvature bound.  7. Clearance: a unique projection inside the tube |d| < width.
  st = check_curvature(config.kappa_max, detail);
  if (st == PlanStatus::Ok) st = check_clearance(detail);
  if (st != PlanStatus::Ok) {
    count_ = 0;
    return st;
  }
  build_grid();
  return PlanStatus::Ok;
}

PlanStatus ReferencePath::copy_distinct(std::span<const Point2> points, double min_dist,
                                        ErrorDetail& detail) {
  raw_count_ = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    // Beyond 1e7 m (a quarter of the earth) squared distances lose all precision or
    // overflow; no map is that large.
    if (!(std::fabs(points[i].x) <= kMaxCoordinate) || !(std::fabs(points[i].y) <= kMaxCoordinate)) {
      detail = {"reference path point is not finite or beyond 1e7 m", static_cast<std::int32_t>(i)};
      return PlanStatus::PathNotFinite;
    }
    if (raw_count_ > 0) {
      const double dx = points[i].x - raw_x_[raw_count_ - 1];
      const double dy = points[i].y - raw_y_[raw_count_ - 1];
      if (dx * dx + dy * dy < min_dist * min_dist) continue;
    }
    raw_x_[raw_count_] = points[i].x;
    raw_y_[raw_count_] = points[i].y;
    ++raw_count_;
  }
  if (raw_count_ < 2) {
    detail = {"reference path has fewer than 2 distinct points", static_cast<std::int32_t>(raw_count_)};
    return PlanStatus::PathTooShort;
  }
  for (std::size_t i = 0; i + 1 < raw_count_; ++i) {
    for (std::size_t j = i + 2; j + 1 < raw_count_; ++j) {
      if (segments_touch({raw_x_[i], raw_y_[i]}, {raw_x_[i + 1], raw_y_[i + 1]}, {raw_x_[j], raw_y_[j]},
                         {raw_x_[j + 1], raw_y_[j + 1]})) {
        detail = {"reference path segment intersects a later segment", static_cast<std::int32_t>(i)};
        return PlanStatus::PathSelfIntersecting;
      }
    }
  }
  return PlanStatus::Ok;
}

namespace {

/// One moving average of the n >= 2 points (px, py) into (qx, qy) over 2 half + 1 nodes.
/// Beyond the ends the polyline continues straight along its end chords, so every node
/// gets the full window: pinning the ends with shrinking windows would bend the path
/// sharply there (the curvature bound then fails at sample 0).
void moving_average(const double* px, const double* py, double* qx, double* qy, std::size_t n, std::size_t half) {
  const double hx0 = px[0] - px[1], hy0 = py[0] - py[1];
  const double hx1 = px[n - 1] - px[n - 2], hy1 = py[n - 1] - py[n - 2];
  const auto at = [&](std::ptrdiff_t j, double& x, double& y) {
    const auto last = static_cast<std::ptrdiff_t>(n) - 1;
    if (j < 0) {
      x = px[0] + static_cast<double>(-j) * hx0;
      y = py[0] + static_cast<double>(-j) * hy0;
    } else if (j > last) {
      x = px[n - 1] + static_cast<double>(j - last) * hx1;
      y = py[n - 1] + static_cast<double>(j - last) * hy1;
    } else {
      x = px[j];
      y = py[j];
    }
  };
  const auto h = static_cast<std::ptrdiff_t>(half);
  const double inv = 1.0 / static_cast<double>(2 * half + 1);
  for (std::size_t k = 0; k < n; ++k) {
    double sx = 0.0, sy = 0.0;
    for (std::ptrdiff_t j = static_cast<std::ptrdiff_t>(k) - h; j <= static_cast<std::ptrdiff_t>(k) + h; ++j) {
      double x = 0.0, y = 0.0;
      at(j, x, y);
      sx += x;
      sy += y;
    }
    qx[k] = sx * inv;
    qy[k] = sy * inv;
  }
}

}  // namespace

PlanStatus ReferencePath::smooth_positions(const ReferenceConfig& config, ErrorDetail& detail) {
  // Averaging positions, not headings, keeps straight runs on their lines: a smoothed
  // heading integrates to a lateral drift after every bend (3 m after a 90 deg corner
  // smoothed over 16 m). S = two moving averages (a triangular kernel of variance sigma^2)
  // rounds kinks but moves a curve of radius R inwards by about sigma^2 / (2 R); with
  // keep_curves the twiced filter 2 S - S(S) cancels that to second order, so circles keep
  // their radius. Plain S also cuts tight corners, which lets a too tight centre line meet
  // kappa_max.
  const std::size_t half = static_cast<std::size_t>(config.smoothing_length * 0.5 * inv_ds_);
  if (half == 0 || count_ < 3) return PlanStatus::Ok;
  const std::size_t n = count_;
  moving_average(x_, y_, theta_, kappa_, n, half);  // scratch arrays here
  moving_average(theta_, kappa_, cos_, sin_, n, half);  // A = S(p)
  if (!config.keep_curves) return resample(cos_, sin_, n, ds_, detail);
  moving_average(cos_, sin_, theta_, kappa_, n, half);
  moving_average(theta_, kappa_, x_, y_, n, half);  // B = S(A)
  for (std::size_t k = 0; k < n; ++k) {
    theta_[k] = 2.0 * cos_[k] - x_[k];
    kappa_[k] = 2.0 * sin_[k] - y_[k];
  }
  return resample(theta_, kappa_, n, ds_, detail);
}

PlanStatus ReferencePath::resample(const double* px, const double* py, std::size_t n, double ds, ErrorDetail& detail) {
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i)
    total += std::sqrt((px[i + 1] - px[i]) * (px[i + 1] - px[i]) + (py[i + 1] - py[i]) * (py[i + 1] - py[i]));
  const double segments = std::ceil(total / ds);
  if (segments + 1.0 > static_cast<double>(kMaxReferenceSamples)) {
    detail = {"reference path is longer than (kMaxReferenceSamples - 1) * ds",
              static_cast<std::int32_t>(std::fmin(segments, 2147483647.0))};
    return PlanStatus::PathCapacity;
  }
  count_ = static_cast<std::size_t>(segments) + 1;
  ds_ = total / segments;
  inv_ds_ = 1.0 / ds_;
  length_ = total;
  // Walk the polyline, emitting a node every ds_ of arc length.
  std::size_t seg = 0;
  double seg_start = 0.0;
  for (std::size_t k = 0; k < count_; ++k) {
    const double s = k + 1 == count_ ? total : static_cast<double>(k) * ds_;
    double seg_len = 0.0;
    while (true) {
      const double dx = px[seg + 1] - px[seg];
      const double dy = py[seg + 1] - py[seg];
      seg_len = std::sqrt(dx * dx + dy * dy);
      if (s <= seg_start + seg_len || seg + 2 >= n) break;
      seg_start += seg_len;
      ++seg;
    }
    double u = (s - seg_start) / seg_len;
    u = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
    x_[k] = px[seg] + u * (px[seg + 1] - px[seg]);
    y_[k] = py[seg] + u * (py[seg + 1] - py[seg]);
  }
  return PlanStatus::Ok;
}

void ReferencePath::smooth_headings(double smoothing_length) {
  // Chord headings, unwrapped, then node headings as the mean of the adjacent chords.
  double prev = 0.0;
  for (std::size_t k = 0; k + 1 < count_; ++k) {
    double phi = pm::atan2(y_[k + 1] - y_[k], x_[k + 1] - x_[k]);
    if (k > 0) phi = prev + pm::wrap_angle(phi - prev);
    cos_[k] = phi;  // cos_ is scratch here
    prev = phi;
  }
  // End nodes: the chord heading extrapolated by half a chord (a chord's heading is the
  // tangent's at its middle), so a curve does not start rotated by kappa ds / 2.
  const std::size_t m = count_ - 1;
  theta_[0] = m >= 2 ? cos_[0] - 0.5 * (cos_[1] - cos_[0]) : cos_[0];
  theta_[m] = m >= 2 ? cos_[m - 1] + 0.5 * (cos_[m - 1] - cos_[m - 2]) : cos_[m - 1];
  for (std::size_t k = 1; k + 1 < count_; ++k) theta_[k] = 0.5 * (cos_[k - 1] + cos_[k]);
  // Two passes of a moving average (a triangular kernel); the window shrinks
  // symmetrically at the ends so that the end headings stay as they are.
  const std::size_t half = static_cast<std::size_t>(smoothing_length * 0.5 * inv_ds_);
  for (int pass = 0; pass < 2 && half > 0; ++pass) {
    for (std::size_t k = 0; k < count_; ++k) cos_[k] = theta_[k];
    for (std::size_t k = 1; k + 1 < count_; ++k) {
      std::size_t h = half;
      if (h > k) h = k;
      if (h > count_ - 1 - k) h = count_ - 1 - k;
      double sum = 0.0;
      for (std::size_t j = k - h; j <= k + h; ++j) sum += cos_[j];
      theta_[k] = sum / static_cast<double>(2 * h + 1);
    }
  }
}

void ReferencePath::integrate_clothoids() {
  // Node curvature: mean of the adjacent chord curvatures of the smoothed headings
  // (dkappa_ is scratch for the chord curvatures here).
  for (std::size_t k = 0; k + 1 < count_; ++k) dkappa_[k] = (theta_[k + 1] - theta_[k]) * inv_ds_;
  kappa_[0] = dkappa_[0];
  kappa_[count_ - 1] = dkappa_[count_ - 2];
  for (std::size_t k = 1; k + 1 < count_; ++k) kappa_[k] = 0.5 * (dkappa_[k - 1] + dkappa_[k]);
  for (std::size_t k = 0; k + 1 < count_; ++k) dkappa_[k] = (kappa_[k + 1] - kappa_[k]) * inv_ds_;
  dkappa_[count_ - 1] = 0.0;
  // Heading: the exact integral of the piecewise-linear curvature. Its difference to the
  // smoothed heading is a telescoping sum of second differences: bounded, no drift.
  for (std::size_t k = 0; k + 1 < count_; ++k)
    theta_[k + 1] = theta_[k] + 0.5 * ds_ * (kappa_[k] + kappa_[k + 1]);
  for (std::size_t k = 0; k < count_; ++k) {
    cos_[k] = pm::cos(theta_[k]);
    sin_[k] = pm::sin(theta_[k]);
  }
  // Position: the integral of the tangent, segment by segment.
  deviation_ = 0.0;
  for (std::size_t k = 0; k + 1 < count_; ++k) {
    const RefPoint next = eval_segment(k, ds_, true);
    const double ex = next.x - x_[k + 1];
    const double ey = next.y - y_[k + 1];
    deviation_ = std::fmax(deviation_, std::sqrt(ex * ex + ey * ey));
    x_[k + 1] = next.x;
    y_[k + 1] = next.y;
  }
}

PlanStatus ReferencePath::check_curvature(double kappa_max, ErrorDetail& detail) const {
  for (std::size_t k = 0; k < count_; ++k) {
    if (!(std::fabs(kappa_[k]) <= kappa_max)) {
      detail = {"reference path curvature exceeds reference.kappa_max at sample", static_cast<std::int32_t>(k)};
      return PlanStatus::PathCurvatureTooHigh;
    }
  }
  return PlanStatus::Ok;
}

PlanStatus ReferencePath::check_clearance(ErrorDetail& detail) const {
  // Nodes farther apart than pi * width along the path must stay 2 * width apart in the
  // plane; with kappa_max * width < 1 this makes the projection in the tube unique.
  const std::size_t gap = static_cast<std::size_t>(std::ceil(pm::kPi * width_ * inv_ds_));
  const double limit = 2.0 * width_;
  for (std::size_t i = 0; i < count_; ++i) {
    std::size_t j = i + gap;
    while (j < count_) {
      const double dist = std::sqrt((x_[j] - x_[i]) * (x_[j] - x_[i]) + (y_[j] - y_[i]) * (y_[j] - y_[i]));
      if (dist < limit) {
        detail = {"reference path comes within 2 * projection_width of itself at sample",
                  static_cast<std::int32_t>(i)};
        return PlanStatus::PathSelfIntersecting;
      }
      // Nodes are ds apart along the path, so the next (dist - limit) / ds cannot be closer.
      j += 1 + static_cast<std::size_t>((dist - limit) * inv_ds_);
    }
  }
  return PlanStatus::Ok;
}

RefPoint ReferencePath::eval_segment(std::size_t k, double u, bool position) const {
  const double k0 = kappa_[k];
  const double half_dk = 0.5 * dkappa_[k];
  RefPoint r;
  if (position) {
    // x + i y = r_k + e^{i theta_k} int_0^u e^{i alpha(w)} dw, alpha(w) = k0 w + dk w^2 / 2.
    double ix = 0.0;
    double iy = 0.0;
    for (int j = 0; j < 3; ++j) {
      const double w = kGaussNode[j] * u;
      double c = 0.0;
      double s = 0.0;
      rotation_series(w * (k0 + half_dk * w), c, s);
      ix += kGaussWeight[j] * c;
      iy += kGaussWeight[j] * s;
    }
    ix *= u;
    iy *= u;
    r.x = x_[k] + cos_[k] * ix - sin_[k] * iy;
    r.y = y_[k] + sin_[k] * ix + cos_[k] * iy;
  }
  double c = 0.0;
  double s = 0.0;
  const double alpha = u * (k0 + half_dk * u);
  rotation_series(alpha, c, s);
  r.theta = theta_[k] + alpha;
  r.cos_theta = cos_[k] * c - sin_[k] * s;
  r.sin_theta = sin_[k] * c + cos_[k] * s;
  r.kappa = k0 + dkappa_[k] * u;
  r.dkappa = dkappa_[k];
  return r;
}

RefPoint ReferencePath::eval_at(double s, bool position) const {
  if (!(s > 0.0 && s < length_)) {
    // Straight continuation beyond the ends (NaN gives NaN, never an index).
    const bool past_end = s >= length_;
    const std::size_t k = past_end ? count_ - 1 : 0;
    const double u = past_end ? s - length_ : s;
    return {x_[k] + cos_[k] * u, y_[k] + sin_[k] * u, theta_[k], cos_[k], sin_[k], 0.0, 0.0};
  }
  std::size_t k = static_cast<std::size_t>(s * inv_ds_);
  if (k > count_ - 2) k = count_ - 2;
  return eval_segment(k, s - static_cast<double>(k) * ds_, position);
}

RefPoint ReferencePath::eval(double s) const { return eval_at(s, true); }


void ReferencePath::build_grid() {
  double x0 = x_[0], x1 = x_[0], y0 = y_[0], y1 = y_[0];
  for (std::size_t k = 1; k < count_; ++k) {
    x0 = x_[k] < x0 ? x_[k] : x0;
    x1 = x_[k] > x1 ? x_[k] : x1;
    y0 = y_[k] < y0 ? y_[k] : y0;
    y1 = y_[k] > y1 ? y_[k] : y1;
  }
  // Cells at least as large as the search radius, and few enough for the capacity.
  cell_ = width_ + ds_;
  while ((std::floor((x1 - x0) / cell_) + 1.0) * (std::floor((y1 - y0) / cell_) + 1.0) >
         static_cast<double>(kMaxGridCells))
    cell_ *= 1.5;
  grid_x0_ = x0;
  grid_y0_ = y0;
  grid_nx_ = static_cast<std::size_t>(std::floor((x1 - x0) / cell_)) + 1;
  grid_ny_ = static_cast<std::size_t>(std::floor((y1 - y0) / cell_)) + 1;
  const std::size_t cells = grid_nx_ * grid_ny_;
  // Counting sort of the samples by cell.
  for (std::size_t c = 0; c <= cells; ++c) cell_start_[c] = 0;
  auto cell_of = [&](std::size_t k) {
    return static_cast<std::size_t>((y_[k] - y0) / cell_) * grid_nx_ + static_cast<std::size_t>((x_[k] - x0) / cell_);
  };
  for (std::size_t k = 0; k < count_; ++k) ++cell_start_[cell_of(k) + 1];
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  // Place the samples with cell_start_ as the fill cursor (each start moves to its cell's
  // end, the next cell's start), then shift the starts back: no 16 KiB cursor array on the
  // stack.
  for (std::size_t k = 0; k < count_; ++k) cell_samples_[cell_start_[cell_of(k)]++] = static_cast<std::uint16_t>(k);
  for (std::size_t c = cells; c > 0; --c) cell_start_[c] = cell_start_[c - 1];
  cell_start_[0] = 0;
}

std::size_t ReferencePath::nearest_sample(double x, double y, bool& found) const {
  // A point within projection_width of the path is within width + ds / 2 of a sample,
  // so the 3 x 3 cells around it (cell >= width + ds) hold its nearest sample.
  found = false;
  std::size_t best = 0;
  double best_d2 = kInfinity;
  const double fx = std::floor((x - grid_x0_) / cell_), fy = std::floor((y - grid_y0_) / cell_);
  // Beyond the grid's one-cell margin no sample is near; this also keeps far points (where
  // fx + 1 == fx in floating point) out of the integer loops below.
  if (!(fx >= -1.0 && fx <= static_cast<double>(grid_nx_) && fy >= -1.0 && fy <= static_cast<double>(grid_ny_)))
    return best;
  const auto ix = static_cast<std::ptrdiff_t>(fx), iy = static_cast<std::ptrdiff_t>(fy);
  const auto nx = static_cast<std::ptrdiff_t>(grid_nx_), ny = static_cast<std::ptrdiff_t>(grid_ny_);
  for (std::ptrdiff_t cy = iy - 1; cy <= iy + 1; ++cy) {
    if (cy < 0 || cy >= ny) continue;
    for (std::ptrdiff_t cx = ix - 1; cx <= ix + 1; ++cx) {
      if (cx < 0 || cx >= nx) continue;
      const std::size_t c = static_cast<std::size_t>(cy * nx + cx);
      for (std::uint32_t j = cell_start_[c]; j < cell_start_[c + 1]; ++j) {
        const std::size_t k = cell_samples_[j];
        const double d2 = (x - x_[k]) * (x - x_[k]) + (y - y_[k]) * (y - y_[k]);
        if (d2 < best_d2 || (d2 == best_d2 && k < best)) {
          best_d2 = d2;
          best = k;
          found = true;
        }
      }
    }
  }
  return best;
}

PlanStatus ReferencePath::project(double x, double y, Projection& out) const {
  if (count_ < 2) return PlanStatus::NotInitialized;
  if (!std::isfinite(x) || !std::isfinite(y)) return PlanStatus::OutsideProjectionDomain;
  bool found = false;
  const std::size_t best = nearest_sample(x, y, found);
  if (!found) return PlanStatus::OutsideProjectionDomain;  // farther than width from every sample
  const double s0 = static_cast<double>(best) * ds_;
  return newton_project(x, y, s0, eval(s0), out);
}

PlanStatus ReferencePath::newton_project(double x, double y, double s, RefPoint r, Projection& out) const {
  // Newton on f(s) = (p - r(s)) . t(s); f'(s) = -(1 - kappa d), from r = eval(s).
  for (int it = 0; it < 20; ++it) {
    const double dx = x - r.x;
    const double dy = y - r.y;
    const double f = dx * r.cos_theta + dy * r.sin_theta;
    const double d = -dx * r.sin_theta + dy * r.cos_theta;
    const double q = 1.0 - r.kappa * d;
    if (!(q > 0.05)) return PlanStatus::OutsideProjectionDomain;
    const double step = f / q;
    s += step;
    r = eval(s);
    if (std::fabs(step) < 1e-12) break;
  }
  const double d = -(x - r.x) * r.sin_theta + (y - r.y) * r.cos_theta;
  if (!(s >= 0.0 && s <= length_ && std::fabs(d) <= width_)) return PlanStatus::OutsideProjectionDomain;
  out = {s, d, r};
  return PlanStatus::Ok;
}

PlanStatus ReferencePath::project_chord(double x, double y, double s_hint, Projection& out) const {
  if (count_ < 2 || !std::isfinite(x) || !std::isfinite(y)) return PlanStatus::OutsideProjectionDomain;
  std::size_t k = 0;
  if (s_hint >= 0.0 && s_hint <= length_) {
    k = static_cast<std::size_t>(s_hint * inv_ds_);
    if (k > count_ - 1) k = count_ - 1;
  } else {
    bool found = false;
    k = nearest_sample(x, y, found);
    if (!found) return PlanStatus::OutsideProjectionDomain;
  }
  auto dist2 = [&](std::size_t j) { return (x - x_[j]) * (x - x_[j]) + (y - y_[j]) * (y - y_[j]); };
  // Walk downhill to the nearest sample (a few steps from a warm start), each sample's
  // distance computed once; a missing neighbour counts as infinitely far.
  double here = dist2(k);
  double up = k + 1 < count_ ? dist2(k + 1) : kInfinity;
  while (up < here) {
    ++k;
    here = up;
    up = k + 1 < count_ ? dist2(k + 1) : kInfinity;
  }
  double down = k > 0 ? dist2(k - 1) : kInfinity;
  while (down < here) {
    --k;
    up = here;
    here = down;
    down = k > 0 ? dist2(k - 1) : kInfinity;
  }
  // Project on the better of the two chords at sample k (there are at least two samples).
  const std::size_t a = up < down ? k : k - 1;
  const double ex = x_[a + 1] - x_[a], ey = y_[a + 1] - y_[a];
  const double len = std::sqrt(ex * ex + ey * ey);
  double t = ((x - x_[a]) * ex + (y - y_[a]) * ey) / (len * len);
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  const double s = (static_cast<double>(a) + t) * ds_;
  const double d = ((y - y_[a]) * ex - (x - x_[a]) * ey) / len;
  if (!(std::fabs(d) <= width_)) return PlanStatus::OutsideProjectionDomain;
  out.s = s;
  out.d = d;
  return PlanStatus::Ok;
}

PlanStatus ReferencePath::project_near(double x, double y, double s_hint, Projection& out) const {
  if (count_ < 2) return PlanStatus::NotInitialized;
  // Inside the tube |d| <= width every foot point is the unique projection (init's
  // clearance check), so a warm-started Newton result that lands there is the answer.
  if (s_hint >= 0.0 && newton_project(x, y, s_hint, eval(s_hint), out) == PlanStatus::Ok) return PlanStatus::Ok;
  return project(x, y, out);
}

ProjectionHint ReferencePath::hint_at(double s_hint) const {
  if (!(s_hint >= 0.0)) return {};
  return {s_hint, eval(s_hint)};
}

PlanStatus ReferencePath::project_near(double x, double y, const ProjectionHint& hint, Projection& out) const {
  if (count_ < 2) return PlanStatus::NotInitialized;
  if (hint.s >= 0.0 && newton_project(x, y, hint.s, hint.ref, out) == PlanStatus::Ok) return PlanStatus::Ok;
  return project(x, y, out);
}

}  // namespace rtplan
