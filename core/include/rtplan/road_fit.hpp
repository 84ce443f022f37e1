#pragma once
/// Fitting the reference path to the road. A smoothed path cuts the inside of a tight turn
/// (and a route's centre line can run close to an edge where a lane narrows): a car
/// centred on it reaches over the road's edge there, so every candidate that follows the
/// path is off the road, and the planner can only get away from the path sideways at
/// speeds where that is still feasible; in a slow turn it is not, and nothing is left.
/// `RoadFit::fit` finds, per path sample, the sideways shift that leaves the footprint
/// (heading along the path) `fit_margin` of clearance on both sides, or balances the two
/// where the road is narrower than that; the shifts grow and fade at `fit_slope`.
#include <cstddef>
#include <span>

#include "rtplan/capacity.hpp"
#include "rtplan/planner_config.hpp"
#include "rtplan/reference_path.hpp"
#include "rtplan/road.hpp"

namespace rtplan {

/// Fitting passes in `Planner::init`: the prepared (smoothed) fitted path cuts the corner
/// again a little, and a second pass takes up most of that.
inline constexpr int kRoadFitPasses = 4;

/// The shifts of one fitting pass and the shifted path they give.
class RoadFit {
public:
  /// Computes the shifts of `path`'s samples for a footprint of half length and half width
  /// [m] on `road`; true when some shift is not zero.
  bool fit(const ReferencePath& path, const Road& road, double half_length, double half_width,
           const ReferenceConfig& config);
  /// Writes `raw` (the points `path` was prepared from; `path` as given to `fit`) moved by
  /// the shifts times `scale` as `shifted()`, the points to prepare the path from instead;
  /// false when `raw` exceeds kMaxPathPoints or `path` is not the fitted one.
  bool shift_points(const ReferencePath& path, std::span<const Point2> raw, double scale);
  /// The caller's points, shifted.
  [[nodiscard]] std::span<const Point2> shifted() const { return {points_[next_], point_count_}; }
  /// Keeps `shifted()` as the input of the next fits: they write into the other buffer.
  void accept() { next_ ^= 1; }
  /// Shift of sample k of the last `fit` [m], positive to the left.
  [[nodiscard]] double shift(std::size_t k) const { return k < count_ ? shift_[k] : 0.0; }

private:
  /// The shift at sample k alone [m]: 0 where the centred footprint fits.
  [[nodiscard]] static double sample_shift(const ReferencePath& path, const Road& road, std::size_t k,
                                           double half_length, double half_width, const ReferenceConfig& config);
  /// Point p moved by `scale` times the shift at its projection (warm-started at s_hint, updated).
  [[nodiscard]] Point2 shifted_point(const ReferencePath& path, Point2 p, double scale, double& s_hint) const;
  /// Spreads the shifts along the path so that they change by at most `slope` per metre.
  void spread(double slope, double ds);
  /// Rounds the spread shifts off over `window` [m] (the footprint's length).
  void round_off(double window, double ds);

  double shift_[kMaxReferenceSamples] = {};  ///< the shifts; while spreading, those to the left
  double right_[kMaxReferenceSamples] = {};  ///< while spreading: the shifts to the right
  Point2 points_[2][kMaxPathPoints] = {};  ///< the shifted points: of the last fit, and the accepted ones
  std::size_t next_ = 0;                    ///< the buffer `fit` writes
  std::size_t count_ = 0;
  std::size_t point_count_ = 0;
};

}  // namespace rtplan
