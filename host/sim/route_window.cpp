// A window onto a route's reference (route_window.hpp).
#include "sim/route_window.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "commonroad/polyline.hpp"
#include "sim/init_ladder.hpp"

namespace rtplan::sim {

RouteWindow::RouteWindow(const commonroad::Scenario& sc, commonroad::Route route)
    : full_(std::move(route)), road_(std::make_unique<commonroad::LaneletUnion>(sc)), arc_(full_.reference.size(), 0.0) {
  for (std::size_t i = 1; i < arc_.size(); ++i)
    arc_[i] = arc_[i - 1] + std::hypot(full_.reference[i].x - full_.reference[i - 1].x,
                                       full_.reference[i].y - full_.reference[i - 1].y);
}

std::size_t RouteWindow::nearest(Point2 p) const {
  // The route may pass the car's place twice: at the start its first pass there, later
  // among the points the window holds.
  if (!placed_) {
    const double s = commonroad::first_pass_arc(full_.reference, p, commonroad::kFirstPassSlack);
    std::size_t i = 0;
    while (i + 1 < arc_.size() && arc_[i + 1] <= s) ++i;
    return i + 1 < arc_.size() && arc_[i + 1] - s < s - arc_[i] ? i + 1 : i;
  }
  const std::size_t lo = first_, hi = last_;
  std::size_t best = lo;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = lo; i <= hi; ++i)
    if (const double d = std::hypot(full_.reference[i].x - p.x, full_.reference[i].y - p.y); d < best_d) {
      best_d = d;
      best = i;
    }
  return best;
}

bool RouteWindow::fits(std::size_t first, std::size_t last, const PlannerConfig& base, Planner& planner,
                       PlannerConfig& cfg, commonroad::Route& route) const {
  route.lanelets = full_.lanelets;
  route.reference.assign(full_.reference.begin() + static_cast<std::ptrdiff_t>(first),
                         full_.reference.begin() + static_cast<std::ptrdiff_t>(last) + 1);
  commonroad::bound_reference(*road_, route);
  cfg = base;
  return init_with_ladder(planner, cfg, route.reference, route.left, route.right, kWindowTube) == PlanStatus::Ok;
}

double RouteWindow::arc_beyond(Point2 p, double from) const {
  std::size_t j = 0;
  while (j + 2 < arc_.size() && arc_[j + 1] <= from) ++j;
  const std::vector<Point2> rest(full_.reference.begin() + static_cast<std::ptrdiff_t>(j), full_.reference.end());
  return arc_[j] + commonroad::first_pass_arc(rest, p, commonroad::kFirstPassSlack);
}

std::size_t RouteWindow::next_min_last() const {
  std::size_t i = last_;
  while (i + 1 < arc_.size() && arc_[i] - arc_[last_] < kWindowStep) ++i;
  return i;
}

bool RouteWindow::place(Point2 p, const PlannerConfig& base, Planner& planner, PlannerConfig& cfg,
                        commonroad::Route& route, std::size_t min_last) {
  const std::size_t n = full_.reference.size();
  if (n < 2) return false;
  const std::size_t car = nearest(p);
  std::size_t first = car;
  while (first > 0 && arc_[car] - arc_[first] < kWindowBack) --first;
  std::size_t lo = car;
  while (lo + 1 < n && arc_[lo] - arc_[car] < kWindowMinAhead) ++lo;
  lo = std::max(lo, min_last);
  // None found: the current window again, as the caller had it.
  const auto keep = [&] {
    if (placed_) (void)fits(first_, last_, base, planner, cfg, route);
    return false;
  };
  if (lo >= n) return keep();
  // The whole rest of the route if it fits, else the longest window that does (bisection: a
  // longer window only comes back near more of itself).
  std::size_t last = n - 1;
  if (!fits(first, last, base, planner, cfg, route)) {
    if (lo == n - 1 || !fits(first, lo, base, planner, cfg, route)) return keep();
    std::size_t good = lo, bad = n - 1;
    while (bad - good > 1) {
      const std::size_t mid = good + (bad - good) / 2;
      (fits(first, mid, base, planner, cfg, route) ? good : bad) = mid;
    }
    last = good;
    // The planner holds the last window tried: the one kept, prepared once more.
    if (!fits(first, last, base, planner, cfg, route)) return keep();
  }
  first_ = first;
  last_ = last;
  placed_ = true;
  return true;
}

}  // namespace rtplan::sim
