// The right of way along a route from its lanelets' signs (junction_priority.hpp).
#include "commonroad/junction_priority.hpp"

#include <algorithm>
#include <cmath>

namespace rtplan::commonroad {
namespace {

/// The right of way the signs of lanelet `l` (and of its stop line) give, if any.
std::optional<ApproachRank> rank_of(const Scenario& sc, const Lanelet& l) {
  std::vector<int> ids = l.signs;
  if (l.stop_line) ids.insert(ids.end(), l.stop_line->signs.begin(), l.stop_line->signs.end());
  std::optional<SignPriority> lowest;
  for (const int id : ids)
    if (const auto it = sc.signs.find(id); it != sc.signs.end())
      if (const std::optional<SignPriority> p = it->second.priority()) lowest = lowest ? std::min(*lowest, *p) : *p;
  if (!lowest) return std::nullopt;
  switch (*lowest) {
    case SignPriority::Yield: return ApproachRank::Yield;
    case SignPriority::RightBeforeLeft: return ApproachRank::RightBeforeLeft;
    case SignPriority::Priority: return ApproachRank::Priority;
  }
  return std::nullopt;
}

}  // namespace

RoutePriorities::RoutePriorities(const Scenario& sc, const Route& route, const ReferencePath& path) {
  for (const LaneletId id : route.lanelets) {
    const Lanelet& l = sc.lanelets.at(id);
    const std::optional<ApproachRank> rank = rank_of(sc, l);
    if (!rank || l.left.empty() || l.right.empty()) continue;
    Projection p;
    const Point2 a = l.left.back(), b = l.right.back();
    if (path.project(0.5 * (a.x + b.x), 0.5 * (a.y + b.y), p) != PlanStatus::Ok) continue;
    signs_.push_back({p.s, *rank});
  }
  std::sort(signs_.begin(), signs_.end(), [](const Signed& x, const Signed& y) { return x.s < y.s; });
}

ApproachRank RoutePriorities::at(double s, double reach) const {
  // The nearest signed lanelet end around s: the junction the meeting belongs to.
  const Signed* best = nullptr;
  for (const Signed& x : signs_)
    if (std::fabs(x.s - s) <= reach && (best == nullptr || std::fabs(x.s - s) < std::fabs(best->s - s))) best = &x;
  return best != nullptr ? best->rank : ApproachRank::Unsigned;
}

std::optional<bool> goes_first(ApproachRank a, double theta_a, ApproachRank b, double theta_b) {
  // Right-before-left and no sign are the same level: the signs rank a priority road above
  // them and a give-way below them.
  const auto level = [](ApproachRank r) { return r == ApproachRank::RightBeforeLeft ? ApproachRank::Unsigned : r; };
  if (level(a) != level(b)) return level(a) > level(b);
  if (a != b) return std::nullopt;
  if (a != ApproachRank::RightBeforeLeft) return std::nullopt;
  // B comes from A's right when B's heading is A's turned to the left (a positive cross
  // product of the two directions); then B goes first.
  const double cross = std::cos(theta_a) * std::sin(theta_b) - std::sin(theta_a) * std::cos(theta_b);
  if (std::fabs(cross) < 0.5) return std::nullopt;  // about parallel or opposite: not a crossing from a side
  return cross < 0.0;
}

}  // namespace rtplan::commonroad
