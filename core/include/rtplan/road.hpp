#pragma once
/// The drivable area along the reference path: left and right boundary polylines sampled
/// once in `init` as lateral limits d_left(s) > 0 and d_right(s) < 0 at every path sample
/// (where the normal meets the boundary). `contains` checks the ego footprint's corners,
/// each projected exactly into the curvilinear frame, so a car that fits a tight turn
/// passes. Where a boundary is not met the side is unlimited. A boundary may consist of
/// several pieces: a point with NaN coordinates ends one piece and starts the next (no
/// segment joins them).
#include <cstddef>
#include <span>

#include "rtplan/capacity.hpp"
#include "rtplan/plan_status.hpp"
#include "rtplan/reference_path.hpp"

namespace rtplan {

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
  /// True if all `n` corners lie within the limits widened by `tolerance` [m]; `s_hint` is
  /// the arc length of the footprint's centre.
  [[nodiscard]] bool contains(const ReferencePath& path, const Point2* corners, std::size_t n, double s_hint,
                              double tolerance) const;

private:
  double d_left_[kMaxReferenceSamples] = {};
  double d_right_[kMaxReferenceSamples] = {};
  std::size_t count_ = 0;
  double ds_ = 1.0;
  bool enabled_ = false;
};

}  // namespace rtplan
