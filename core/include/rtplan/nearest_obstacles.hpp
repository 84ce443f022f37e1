#pragma once
/// The one policy for which obstacles a cycle keeps when there are more than fit: the
/// nearest to the ego. The simulation, the recorded embedded scenes and the DDS node's
/// decoder all choose through it (issue 22: three policies had decided this).
#include <cstddef>
#include <span>

#include "rtplan/capacity.hpp"
#include "rtplan/reference_path.hpp"

namespace rtplan {

/// Keeps the `keep` (at most kMaxObstacles) nearest of the obstacles offered one by one,
/// by the distance of the position each is offered with from `ego`; a tie goes to the one
/// offered first. No allocation: O(keep) per offer.
class NearestObstacles {
public:
  /// `keep` is cut to kMaxObstacles.
  NearestObstacles(Point2 ego, std::size_t keep);
  /// Offers obstacle `index` at `position` [m] (indices in increasing order).
  void offer(std::size_t index, Point2 position);
  /// The kept indices, in increasing order (the order they were offered in); valid until
  /// the next offer.
  [[nodiscard]] std::span<const std::size_t> kept();
  /// How many were offered.
  [[nodiscard]] std::size_t offered() const { return offered_; }

private:
  Point2 ego_;
  std::size_t keep_;
  std::size_t count_ = 0, offered_ = 0;
  double d2_[kMaxObstacles]{};          ///< squared distances, ascending
  std::size_t index_[kMaxObstacles]{};  ///< their indices
  std::size_t kept_[kMaxObstacles]{};   ///< the same indices in increasing order (kept())
};

}  // namespace rtplan
