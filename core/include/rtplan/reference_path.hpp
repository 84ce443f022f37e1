#pragma once
/// The reference path Gamma: a validated, uniformly resampled, smoothed curve, stored as
/// a G2 clothoid spline: kappa_r(s) is piecewise linear between the samples (kappa_r' is
/// its slope), theta_r(s) its exact integral and the position the integral of the
/// tangent. So r' = t, t' = kappa_r n and kappa_r' hold exactly and the Werling
/// transforms are exact on it. Evaluation at any s is O(1) and trigonometry-free (short
/// series of a rotation bounded by kappa_max ds <= 0.2). Beyond the ends the path
/// continues straight. Built once in `init`; `eval` and `project` only compute.
#include <cstddef>
#include <cstdint>
#include <span>

#include "rtplan/capacity.hpp"
#include "rtplan/plan_status.hpp"
#include "rtplan/planner_config.hpp"

namespace rtplan {

/// A Cartesian point [m].
struct Point2 {
  double x = 0.0;  ///< [m]
  double y = 0.0;  ///< [m]
};

/// The reference curve at one arc length.
struct RefPoint {
  double x = 0.0;       ///< position [m]
  double y = 0.0;       ///< position [m]
  double theta = 0.0;   ///< tangent angle theta_r, continuous (unwrapped) along the path [rad]
  double cos_theta = 1.0;  ///< cos of the tangent angle theta_r [-]
  double sin_theta = 0.0;  ///< sin of the tangent angle theta_r [-]
  double kappa = 0.0;   ///< curvature kappa_r [1/m]
  double dkappa = 0.0;  ///< curvature derivative kappa_r' [1/m^2]
};

/// The reference frame at many arc lengths, structure of arrays (kMaxPoints of each).
struct ProfileFrames {
  double* theta;      ///< theta_r [rad]
  double* cos_theta;  ///< [-]
  double* sin_theta;  ///< [-]
  double* kappa;      ///< kappa_r [1/m]
  double* dkappa;     ///< kappa_r' [1/m^2]
};

/// Foot point of a Cartesian point on the path.
struct Projection {
  double s = 0.0;  ///< arc length of the foot point [m]
  double d = 0.0;  ///< signed lateral offset, positive to the left [m]
  RefPoint ref{};  ///< the path at s
};

/// A warm start for projections: an arc length and the path there.
struct ProjectionHint {
  double s = -1.0;  ///< [m]; < 0: no warm start
  RefPoint ref{};   ///< the path at s, when s >= 0
};

/// Reference path Gamma with its curvilinear frame.
class ReferencePath {
public:
  /// Validates and prepares the polyline `points`: drops points closer than
  /// min_point_distance, rejects NaN, fewer than 2 points, self-intersection, a path that
  /// comes within 2 projection_width of itself, curvature above kappa_max.
  PlanStatus init(std::span<const Point2> points, const ReferenceConfig& config,
                  ErrorDetail& detail);
  /// The path at arc length s [m]; straight continuation beyond [0, length()].
  [[nodiscard]] RefPoint eval(double s) const;
  /// As `eval` without the position (x = y = 0): the part the candidate kernels need.
  /// Inline: it runs once per point of every longitudinal profile.
  [[nodiscard]] RefPoint eval_frame(double s) const {
    if (!(s > 0.0 && s < length_)) return eval_at(s, false);  // ends, beyond, NaN
    std::size_t k = static_cast<std::size_t>(s * inv_ds_);
    if (k > count_ - 2) k = count_ - 2;
    const double u = s - static_cast<double>(k) * ds_;
    double c = 0.0;
    double sn = 0.0;
    const double alpha = u * (kappa_[k] + 0.5 * dkappa_[k] * u);
    rotation_series(alpha, c, sn);
    return {0.0, 0.0, theta_[k] + alpha, cos_[k] * c - sin_[k] * sn, sin_[k] * c + cos_[k] * sn,
            kappa_[k] + dkappa_[k] * u, dkappa_[k]};
  }
  /// eval_frame at each of the n arc lengths s, into `out` (bit for bit the same values).
  /// `room` [-]: the length of s and of the outputs when they are longer than n; the loop
  /// may then run on to n rounded up to whole vectors (values beyond n are not defined).
  void eval_frames(const double* s, std::size_t n, ProfileFrames& out, std::size_t room = 0) const;
  /// The positions of eval at each of the n arc lengths s [m] (bit for bit the same);
  /// `room` as for eval_frames.
  void eval_positions(const double* s, std::size_t n, double* x, double* y, std::size_t room = 0) const;
  /// cos(a) and sin(a) by series, valid for |a| <= 0.2 (truncation error < 1e-15).
  static void rotation_series(double a, double& c, double& s) {
    const double z = a * a;
    c = 1.0 - z * 0.5 * (1.0 - z * (1.0 / 12) * (1.0 - z * (1.0 / 30) * (1.0 - z * (1.0 / 56) * (1.0 - z * (1.0 / 90)))));
    s = a * (1.0 - z * (1.0 / 6) * (1.0 - z * (1.0 / 20) * (1.0 - z * (1.0 / 42) * (1.0 - z * (1.0 / 72)))));
  }
  /// Projects (x, y); OutsideProjectionDomain when the foot point lies beyond an end or
  /// |d| > projection_width (inside that tube the projection is unique by construction).
  PlanStatus project(double x, double y, Projection& out) const;
  /// As `project`, starting Newton from s_hint [m] when s_hint >= 0 (a warm start for a
  /// point that moved a little); falls back to the full search when that fails.
  PlanStatus project_near(double x, double y, double s_hint, Projection& out) const;
  /// The warm start of project_near at s_hint [m] (s_hint < 0: none), with the path there
  /// evaluated once for many points near it (a footprint's corners).
  [[nodiscard]] ProjectionHint hint_at(double s_hint) const;
  /// project_near(x, y, hint.s, out), the same result, without evaluating the path at the
  /// hint again.
  PlanStatus project_near(double x, double y, const ProjectionHint& hint, Projection& out) const;
  /// Approximate (s, d) on the chord polyline of the samples (error <= kappa ds^2 / 8),
  /// warm-started at s_hint when >= 0: for cost terms, not for checks. `out.ref` is unset.
  PlanStatus project_chord(double x, double y, double s_hint, Projection& out) const;

  [[nodiscard]] double length() const { return length_; }          ///< S [m]
  [[nodiscard]] double ds() const { return ds_; }                  ///< sample step [m]
  [[nodiscard]] std::size_t size() const { return count_; }        ///< sample count
  [[nodiscard]] Point2 sample(std::size_t k) const { return {x_[k], y_[k]}; }  ///< node k
  [[nodiscard]] double sample_kappa(std::size_t k) const { return kappa_[k]; }  ///< [1/m]
  /// Largest distance between a smoothed node and the resampled input polyline [m].
  [[nodiscard]] double max_smoothing_deviation() const { return deviation_; }
  /// Half-width of the projection domain [m].
  [[nodiscard]] double projection_width() const { return width_; }

private:
  PlanStatus copy_distinct(std::span<const Point2> points, double min_dist, ErrorDetail& detail);
  PlanStatus resample(const double* px, const double* py, std::size_t n, double ds, ErrorDetail& detail);
  PlanStatus smooth_positions(const ReferenceConfig& config, ErrorDetail& detail);
  void smooth_headings(double smoothing_length);
  void integrate_clothoids();
  PlanStatus check_curvature(double kappa_max, ErrorDetail& detail) const;
  PlanStatus check_clearance(ErrorDetail& detail) const;
  void build_grid();
  [[nodiscard]] std::size_t nearest_sample(double x, double y, bool& found) const;
  [[nodiscard]] RefPoint eval_segment(std::size_t k, double u, bool position) const;
  [[nodiscard]] RefPoint eval_at(double s, bool position) const;  // out of line, complete
  PlanStatus newton_project(double x, double y, double s, RefPoint r, Projection& out) const;

  // Scratch for init: distinct raw points.
  double raw_x_[kMaxPathPoints] = {};
  double raw_y_[kMaxPathPoints] = {};
  std::size_t raw_count_ = 0;
  // Nodes, structure of arrays.
  double x_[kMaxReferenceSamples] = {};
  double y_[kMaxReferenceSamples] = {};
  double theta_[kMaxReferenceSamples] = {};   // unwrapped heading, used during init
  double cos_[kMaxReferenceSamples] = {};
  double sin_[kMaxReferenceSamples] = {};
  double kappa_[kMaxReferenceSamples] = {};   // node curvature
  double dkappa_[kMaxReferenceSamples] = {};  // slope of kappa on segment k
  std::size_t count_ = 0;
  // Uniform grid over the samples (cell >= projection_width + ds): a projection looks at
  // the 3 x 3 cells around the point only. cell_start_ has one extra entry.
  std::uint32_t cell_start_[kMaxGridCells + 1] = {};
  std::uint16_t cell_samples_[kMaxReferenceSamples] = {};
  double grid_x0_ = 0.0, grid_y0_ = 0.0, cell_ = 1.0;
  std::size_t grid_nx_ = 1, grid_ny_ = 1;
  double ds_ = 0.0;
  double inv_ds_ = 0.0;
  double length_ = 0.0;
  double width_ = 0.0;
  double deviation_ = 0.0;
};

}  // namespace rtplan
