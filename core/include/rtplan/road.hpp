#pragma once
/// The drivable area along the reference path: left and right boundary polylines sampled
/// once in `init` as lateral limits d_left(s) > 0 and d_right(s) < 0 at every path sample
/// (where the normal meets the boundary). `contains` checks the ego footprint's corners,
/// each projected exactly into the curvilinear frame, so a car that fits a tight turn
/// passes; the sides between the corners are checked at points at most kRoadSideSpacing
/// apart (a side cuts the inner edge of a turn while its corners stay inside). Where a boundary is not met the side is unlimited. A boundary may consist of
/// several pieces: a point with NaN coordinates ends one piece and starts the next (no
/// segment joins them).
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>

#include "rtplan/capacity.hpp"
#include "rtplan/plan_status.hpp"
#include "rtplan/reference_path.hpp"

namespace rtplan {

/// Largest distance between the checked points along a footprint side [m]: between two
/// of them a side bulges over a boundary of radius R by at most spacing^2 / (8 R), 0.05 m
/// at R = 3 m (below the default road tolerance).
inline constexpr double kRoadSideSpacing = 1.2;

/// How much more than a start already beyond the road reaches the planner allows along a
/// plan [m]: the limits between boundary samples vary by a few millimetres, so a plan that
/// keeps the start's excess exactly would fail on that noise alone.
inline constexpr double kStartExcessSlack = 0.02;

/// Stretch of path around a point over which Road keeps the largest |kappa_r| [m]: a
/// footprint is judged without projections when it reaches no farther along the path.
inline constexpr double kRoadNearWindow = 8.0;

/// Added to the radius and to the offset of the quick check [m]: rounding in the exact
/// projections is far below it, and it keeps "surely" sure.
inline constexpr double kRoadQuickMargin = 1e-9;

/// A footprint as the road's quick check sees it: its half extents [m] and its heading
/// relative to the path at its centre (sin and cos of theta - theta_r) [-].
struct FootprintInFrame {
  double half_length = 0.0;  ///< [m]
  double half_width = 0.0;   ///< [m]
  double rel_sin = 0.0;      ///< [-]
  double rel_cos = 1.0;      ///< [-]
};

/// The quick check's look-ups at one arc length, valid for every footprint of one size
/// whose centre lies at most d_max off the path there (`Road::stretch_at`): what the
/// candidates of one longitudinal profile share at a step.
struct RoadStretch {
  bool valid = false;  ///< false: no footprint is settled by it (surely_contains decides)
  double d_max = 0.0;  ///< the largest |d| it holds for [m]
  double kappa = 0.0;  ///< the largest |kappa_r| near s [1/m]
  double left = 0.0;   ///< the smallest left limit over the stretch such a footprint reaches [m]
  double right = 0.0;  ///< the largest right limit over it [m]
};

struct RoadStretches;

/// Lateral road limits along the reference path.
class Road {
public:
  /// Samples the boundaries along `path` (NaN points separate pieces); both empty disables
  /// the road check.
  PlanStatus init(const ReferencePath& path, std::span<const Point2> left, std::span<const Point2> right,
                  ErrorDetail& detail);
  /// True when the road check is active.
  [[nodiscard]] bool enabled() const { return enabled_; }
  /// Left and right limits at arc length s [m], linearly interpolated.
  void limits(double s, double& d_left, double& d_right) const;
  /// True if the polygon of `n` corners (closed: the last joins the first) lies within the
  /// limits widened by `tolerance` [m], its corners and points along its sides; `s_hint`
  /// is the arc length of the footprint's centre.
  [[nodiscard]] bool contains(const ReferencePath& path, const Point2* corners, std::size_t n, double s_hint,
                              double tolerance) const;

  /// True when the footprint `box` centred at the path point (s, d) lies within the
  /// limits widened by `tolerance` [m] at every point `contains` checks; false says
  /// nothing (check with `contains`). No projection: inside the projection tube a point
  /// at distance r from the centre lies within r / (1 - kappa (|d| + r)) of s along the
  /// path, and its offset differs from d by its offset along the path's normal at s plus
  /// at most kappa r^2 / (2 (1 - kappa (|d| + r))) (d's second derivative), with kappa the
  /// largest |kappa_r| within kRoadNearWindow; the limits over that stretch decide. Most
  /// footprints a road check sees pass here and skip the corner projections.
  [[nodiscard]] bool surely_contains(double s, double d, const FootprintInFrame& box, double tolerance) const;
  /// `contains` for the footprint `box` centred at the path point (s, d) with these corners:
  /// the same answer, with fewer projections. Where surely_contains' bounds hold (the
  /// stretch, its curvature and its limits), each checked point is first judged by them on
  /// its own, with its own offset along the path's normal at s in place of the footprint's
  /// largest; only the points they cannot settle are projected.
  [[nodiscard]] bool contains_near(const ReferencePath& path, const Point2* corners, std::size_t n, double s, double d,
                                   const FootprintInFrame& box, double tolerance) const;
  /// The look-ups of surely_contains at s for footprints of these half extents [m] whose
  /// centre is at most d_max [m] off the path: the stretch the farthest of them reaches.
  [[nodiscard]] RoadStretch stretch_at(double s, double d_max, double half_length, double half_width) const;
  /// RoadStretches::make: stretch_at for every step of `out` not made yet, at the arc
  /// lengths s[0..n) [m], for footprints of these half extents [m], in one loop.
  void make_stretches(const double* s, std::size_t n, double half_length, double half_width,
                      RoadStretches& out) const;
  /// True when `stretch` alone (made by stretch_at at the footprint's s for its size) shows
  /// the footprint at offset d within the limits widened by `tolerance` [m]; false when
  /// |d| exceeds its d_max or its limits are too tight. Only where surely_contains is true:
  /// the wider stretch's limits are at least as tight, and the rest is the same arithmetic.
  /// (RoadStretches::contain is this for every step of a candidate at once.)
  [[nodiscard]] bool stretch_contains(const RoadStretch& stretch, double d, const FootprintInFrame& box,
                                      double tolerance) const;
  /// The footprint's circumradius, widened by the quick check's margin [m].
  [[nodiscard]] static double quick_radius(double half_length, double half_width);
  /// How far the footprint reaches beyond its centre's offset across the path [m], given
  /// its radius r and the stretch factor 1 - kappa (|d| + r).
  [[nodiscard]] static double quick_offset(const FootprintInFrame& box, double kappa, double r, double stretch);

  /// How far the polygon reaches beyond the limits at its worst checked point [m]:
  /// negative inside, very large where a point does not project onto the path.
  [[nodiscard]] double excess(const ReferencePath& path, const Point2* corners, std::size_t n, double s_hint) const;
  /// How far the polygon reaches beyond the left and beyond the right limit at its worst
  /// checked points [m] (negative: inside by that much); false where a point does not
  /// project onto the path.
  [[nodiscard]] bool side_excess(const ReferencePath& path, const Point2* corners, std::size_t n, double s_hint,
                                 double& left, double& right) const;
  /// The road tolerance for a plan that starts with this footprint [m]: `tolerance`, or,
  /// where the start already reaches further beyond the road, its excess plus
  /// kStartExcessSlack (no plan can undo step 0); a start with a point that does not
  /// project onto the path gets `tolerance`. One policy for planning and verifying.
  [[nodiscard]] double start_allowance(const ReferencePath& path, const Point2* corners, std::size_t n, double s_hint,
                                       double tolerance) const;

private:
  /// init's steps: the largest |kappa_r| per block of kKappaBlock samples and the block of
  /// the largest near each sample; the runs of kLimitRun samples' extreme limits.
  void prepare_kappa_blocks(const ReferencePath& path);
  void prepare_limit_runs();
  /// surely_contains' look-ups for a footprint of radius r centred at (s, d).
  struct QuickWindow {
    double kappa = 0.0;    ///< the largest |kappa_r| near s [1/m]
    double stretch = 1.0;  ///< 1 - kappa (|d| + r) [-]
    double left = 0.0;     ///< the smallest left limit the footprint's points may reach [m]
    double right = 0.0;    ///< the largest right limit [m]
  };
  /// Fills `w`; false where the bounds do not hold (too curved, near the ends, or, with
  /// `whole_in_tube`, a point of the footprint may leave the projection tube).
  bool quick_window(double s, double d, double r, QuickWindow& w, bool whole_in_tube = true) const;
  /// The smallest left and the largest right limit over the samples [lo, hi] [m]: runs of
  /// kLimitRun samples where the window holds them, the samples one by one where not.
  void window_limits(std::size_t lo, std::size_t hi, double& left, double& right) const;
  /// How far point p lies beyond the limits [m] (negative inside).
  [[nodiscard]] double point_excess(const ReferencePath& path, Point2 p, const ProjectionHint& hint) const;
  /// How far p lies beyond the left and beyond the right limit [m]; false where it does
  /// not project onto the path.
  bool point_sides(const ReferencePath& path, Point2 p, const ProjectionHint& hint, double& left, double& right) const;
  /// Calls visit(point) for the corners and the points along the sides until it returns false.
  template <class Visit>
  static bool visit_points(const Point2* corners, std::size_t n, Visit&& visit);

  /// Largest |kappa_r| per block of kKappaBlock samples [1/m] (the path's curvature is
  /// piecewise linear, so its extremes are at samples).
  static constexpr std::size_t kKappaBlock = 16;
  double kappa_block_[kMaxReferenceSamples / kKappaBlock + 1] = {};
  std::size_t near_samples_ = 0;  ///< kRoadNearWindow in samples, and two
  /// Per sample k: the block whose curvature kappa_near(k) is, found at init (a look-up
  /// per step, not a loop over blocks); one byte where the profile's blocks fit in one.
  using KappaBlockIndex =
      std::conditional_t<(kMaxReferenceSamples / kKappaBlock + 1 <= 256), std::uint8_t, std::uint16_t>;
  KappaBlockIndex kappa_near_block_[kMaxReferenceSamples] = {};
  /// Largest |kappa_r| within kRoadNearWindow and two samples of sample k [1/m] (or more).
  [[nodiscard]] double kappa_near(std::size_t k) const;
  /// stretch_at's body for footprints of circumradius r [m], inlined into its loops
  /// (road.cpp only).
  [[nodiscard]] RoadStretch stretch_inline(double s, double d_max, double r) const;
  double length_ = 0.0;       ///< the path's length [m]
  double width_ = 0.0;        ///< the path's projection half-width [m]
  double d_left_[kMaxReferenceSamples] = {};
  double d_right_[kMaxReferenceSamples] = {};
  /// Samples per run of the limits' extremes: a window of w >= kLimitRun samples takes
  /// ceil(w / kLimitRun) look-ups in place of w (the quick check's windows span a footprint's
  /// reach, some 10 to 20 samples at the default ds of 0.5 m).
  static constexpr std::size_t kLimitRun = 8;
  /// For each sample k, the offset j < kLimitRun of the smallest left limit (of the largest
  /// right one) among the samples [k, k + kLimitRun) (cut at the last sample). One byte
  /// each, not the limit itself: the embedded profile's memory budget.
  std::uint8_t left_run_[kMaxReferenceSamples] = {};
  std::uint8_t right_run_[kMaxReferenceSamples] = {};
  std::size_t count_ = 0;
  double ds_ = 1.0;
  bool enabled_ = false;
};

}  // namespace rtplan
