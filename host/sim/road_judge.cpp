#include "sim/road_judge.hpp"

#include <algorithm>
#include <cmath>

namespace rtplan::sim {
namespace {

/// Largest distance between checked points along a footprint side [m]: a judge must not
/// miss a side that cuts a corner.
constexpr double kSideSpacing = 0.25;

}  // namespace

double RoadJudge::outside(double x, double y, double theta, double length, double width) const {
  if (road_.empty()) return 0.0;
  const double c = std::cos(theta), s = std::sin(theta), hl = 0.5 * length, hw = 0.5 * width;
  const Point2 corners[4] = {{x + c * hl - s * hw, y + s * hl + c * hw},
                             {x - c * hl - s * hw, y - s * hl + c * hw},
                             {x - c * hl + s * hw, y - s * hl - c * hw},
                             {x + c * hl + s * hw, y + s * hl - c * hw}};
  // Beyond a little more than the tolerance the exact depth does not change the verdict.
  const double reach = tolerance_ + 1.0;
  double worst = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    const Point2 a = corners[k], b = corners[(k + 1) % 4];
    const std::size_t pieces = static_cast<std::size_t>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / kSideSpacing));
    for (std::size_t j = 0; j < pieces; ++j) {
      const double u = static_cast<double>(j) / static_cast<double>(pieces);
      worst = std::max(worst, road_.distance({a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)}, reach));
    }
  }
  return worst;
}

}  // namespace rtplan::sim
