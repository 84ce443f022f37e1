#include "rtplan/nearest_obstacles.hpp"

namespace rtplan {

NearestObstacles::NearestObstacles(Point2 ego, std::size_t keep) : ego_(ego), keep_(keep < kMaxObstacles ? keep : kMaxObstacles) {}

void NearestObstacles::offer(std::size_t index, Point2 position) {
  ++offered_;
  if (keep_ == 0) return;
  const double dx = position.x - ego_.x, dy = position.y - ego_.y;
  const double d2 = dx * dx + dy * dy;
  // The list is sorted by distance; a later offer at the same distance goes behind.
  if (count_ == keep_ && !(d2 < d2_[count_ - 1])) return;
  std::size_t at = count_ < keep_ ? count_++ : count_ - 1;
  for (; at > 0 && d2 < d2_[at - 1]; --at) {
    d2_[at] = d2_[at - 1];
    index_[at] = index_[at - 1];
  }
  d2_[at] = d2;
  index_[at] = index;
}

std::span<const std::size_t> NearestObstacles::kept() {
  // Insertion sort of at most kMaxObstacles indices into the order they were offered in.
  for (std::size_t i = 0; i < count_; ++i) {
    std::size_t j = i;
    for (; j > 0 && index_[i] < kept_[j - 1]; --j) kept_[j] = kept_[j - 1];
    kept_[j] = index_[i];
  }
  return {kept_, count_};
}

}  // namespace rtplan
