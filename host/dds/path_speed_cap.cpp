#include "dds/path_speed_cap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rtplan::dds {

double path_speed_cap(std::span<const Point2> centre, std::span<const double> speeds, Point2 ego, double decel) {
  const std::size_t n = std::min(centre.size(), speeds.size());
  if (n < 2) return std::numeric_limits<double>::infinity();
  // 1. The car's place on the path: the nearest segment, its arc length there.
  std::size_t seg = 0;
  double best = std::numeric_limits<double>::infinity(), f_best = 0.0, s_best = 0.0, s = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double dx = centre[i + 1].x - centre[i].x, dy = centre[i + 1].y - centre[i].y;
    const double len2 = dx * dx + dy * dy;
    const double f = len2 > 0.0 ? std::clamp(((ego.x - centre[i].x) * dx + (ego.y - centre[i].y) * dy) / len2, 0.0, 1.0) : 0.0;
    const double ex = centre[i].x + f * dx - ego.x, ey = centre[i].y + f * dy - ego.y;
    if (const double d2 = ex * ex + ey * ey; d2 < best) best = d2, seg = i, f_best = f, s_best = s + f * std::sqrt(len2);
    s += std::sqrt(len2);
  }
  // 2. Its velocity there, 3. what every later point allows from here.
  double cap = speeds[seg] + f_best * (speeds[seg + 1] - speeds[seg]);
  s = s_best;
  Point2 prev = {centre[seg].x + f_best * (centre[seg + 1].x - centre[seg].x), centre[seg].y + f_best * (centre[seg + 1].y - centre[seg].y)};
  for (std::size_t i = seg + 1; i < n; ++i) {
    s += std::hypot(centre[i].x - prev.x, centre[i].y - prev.y);
    prev = centre[i];
    cap = std::min(cap, std::sqrt(speeds[i] * speeds[i] + 2.0 * decel * (s - s_best)));
  }
  return cap;
}

}  // namespace rtplan::dds
