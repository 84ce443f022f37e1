// The traffic rules along a route's reference path (route_rules.hpp).
#include "commonroad/route_rules.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "commonroad/band_stretches.hpp"
#include "commonroad/polyline.hpp"
#include "rtplan/capacity.hpp"

namespace rtplan::commonroad {
namespace {

constexpr double kLimitSpacing = 1.0;  // the path is looked at every metre for limits [m]
constexpr double kLateralSpacing = 0.5;  // and across it at most this far apart [m]
constexpr double kStandSpeed = 0.1;    // standing, for a stop sign [m/s]
constexpr double kStandWindow = 5.0;   // the front stands at most this far before its line [m]

/// The limit of one source (the signs, or the 2018b element) at a point under `under`:
/// the largest of theirs where every one has one.
std::optional<double> limit_of(const Scenario& sc, const std::vector<const Lanelet*>& under, bool signs) {
  if (under.empty()) return std::nullopt;
  double out = 0.0;
  for (const Lanelet* l : under) {
    // Plain values, not optionals: GCC 12 sees an optional's value as maybe uninitialised here.
    bool limited = !signs && l->speed_limit.has_value();
    double own = limited ? l->speed_limit.value_or(0.0) : 0.0;
    if (signs)
      for (const int id : l->signs)
        if (const auto it = sc.signs.find(id); it != sc.signs.end())
          if (const std::optional<double> v = it->second.max_speed()) {
            own = limited ? std::min(own, v.value_or(0.0)) : v.value_or(0.0);
            limited = true;
          }
    if (!limited) return std::nullopt;
    out = std::max(out, own);
  }
  return out;
}

/// The limit at each metre of the path (the rows) at offsets across it `step` apart out to
/// `half` steps on each side (the columns), row by row; none: no limit there.
std::vector<std::optional<double>> limit_grid(const Scenario& sc, const ReferencePath& path, double step, int half) {
  const MapLimits map(sc);
  std::vector<std::optional<double>> out;
  for (double s = 0.0; s <= path.length(); s += kLimitSpacing) {
    const RefPoint r = path.eval(s);
    for (int j = -half; j <= half; ++j) {
      const double d = j * step;
      out.push_back(map.at({r.x - d * r.sin_theta, r.y + d * r.cos_theta}));
    }
  }
  return out;
}

/// The limits of samples first.. (`at`) as stretches: each sample's is the lowest within a
/// sample of it (a limit starts up to a sample early, never late), equal neighbours merged.
std::vector<SpeedLimit> limit_stretches(const std::vector<std::optional<double>>& at, std::size_t first, double length) {
  std::vector<SpeedLimit> out;
  for (std::size_t k = 0; k < at.size(); ++k) {
    std::optional<double> v;
    for (std::size_t j = k == 0 ? 0 : k - 1; j <= std::min(k + 1, at.size() - 1); ++j)
      if (at[j]) v = v ? std::min(*v, *at[j]) : *at[j];
    if (!v) continue;
    const double at_s = static_cast<double>(first + k) * kLimitSpacing;
    const double lo = std::max(0.0, at_s - 0.5 * kLimitSpacing), hi = std::min(length, at_s + 0.5 * kLimitSpacing);
    if (!(lo < hi)) continue;
    if (!out.empty() && out.back().v == *v && out.back().s_hi >= lo) out.back().s_hi = hi;
    else out.push_back({lo, hi, *v});
  }
  return out;
}

/// The turn the route takes after lanelet `i` of `route` at an intersection ("" unknown).
std::string turn_after(const Scenario& sc, const Route& route, std::size_t i) {
  if (i + 1 >= route.lanelets.size()) return "";
  const LaneletId here = route.lanelets[i], next = route.lanelets[i + 1];
  const auto has = [](const std::vector<LaneletId>& v, LaneletId x) { return std::find(v.begin(), v.end(), x) != v.end(); };
  for (const Incoming& in : sc.incomings) {
    if (!has(in.lanelets, here)) continue;
    if (has(in.left, next)) return "left";
    if (has(in.straight, next)) return "straight";
    if (has(in.right, next)) return "right";
  }
  return "";
}

/// Lanelet i of the route's stop line, if it has one with a light governing its turn or a
/// stop sign and the line lies on the path.
std::optional<RouteStopLine> stop_line_of(const Scenario& sc, const Route& route, std::size_t i, const ReferencePath& path) {
  const Lanelet& l = sc.lanelets.at(route.lanelets[i]);
  std::vector<int> signs = l.signs, lights = l.lights;
  if (l.stop_line) {
    signs.insert(signs.end(), l.stop_line->signs.begin(), l.stop_line->signs.end());
    lights.insert(lights.end(), l.stop_line->lights.begin(), l.stop_line->lights.end());
  }
  RouteStopLine line;
  line.lanelet = l.id;
  for (const int id : signs)
    if (const auto it = sc.signs.find(id); it != sc.signs.end() && it->second.is_stop()) line.stop_sign = true;
  const std::string turn = turn_after(sc, route, i);
  for (const int id : lights)
    if (const auto it = sc.lights.find(id); it != sc.lights.end() && it->second.governs(turn) &&
                                            std::find(line.lights.begin(), line.lights.end(), id) == line.lights.end())
      line.lights.push_back(id);
  if (line.lights.empty() && !line.stop_sign) return std::nullopt;
  const bool own_points = l.stop_line && l.stop_line->points.size() == 2;
  const Point2 a = own_points ? l.stop_line->points[0] : l.left.back();
  const Point2 b = own_points ? l.stop_line->points[1] : l.right.back();
  Projection p;
  if (path.project(0.5 * (a.x + b.x), 0.5 * (a.y + b.y), p) != PlanStatus::Ok) return std::nullopt;
  line.s = p.s;
  // A line slanted to the path is crossed earlier on one side than in its middle: held at
  // the nearer of its ends, so that a front beside the path is not beyond it while the
  // planner's is before (DEU_Nuremberg-29_9: 8.6 degrees off the path's normal, its ends
  // 0.52 m apart along it, crossed 5 cm into red-yellow). An end whose nearest foot lies
  // farther from the middle's than the line is long is on another pass of the route.
  const double mid = p.s, reach = std::hypot(b.x - a.x, b.y - a.y);
  for (const Point2 end : {a, b})
    if (path.project(end.x, end.y, p) == PlanStatus::Ok && std::abs(p.s - mid) <= reach) line.s = std::min(line.s, p.s);
  return line;
}

}  // namespace

MapLimits::MapLimits(const Scenario& sc) : sc_(&sc) {
  for (const auto& [id, l] : sc.lanelets) {
    Area a{&l, l.polygon(), 1e300, 1e300, -1e300, -1e300};
    for (const Point2& p : a.polygon) {
      a.x0 = std::min(a.x0, p.x), a.y0 = std::min(a.y0, p.y);
      a.x1 = std::max(a.x1, p.x), a.y1 = std::max(a.y1, p.y);
    }
    areas_.push_back(std::move(a));
  }
}

std::optional<double> MapLimits::at(Point2 p) const {
  std::vector<const Lanelet*> under;
  for (const Area& a : areas_)
    if (p.x >= a.x0 && p.x <= a.x1 && p.y >= a.y0 && p.y <= a.y1 && point_in_polygon(p, a.polygon))
      under.push_back(a.lanelet);
  const std::optional<double> by_sign = limit_of(*sc_, under, true), by_element = limit_of(*sc_, under, false);
  if (by_sign && by_element) return std::min(by_sign.value_or(0.0), by_element.value_or(0.0));
  return by_sign ? by_sign : by_element;
}

RouteRules::RouteRules(const Scenario& sc, const Route& route, const ReferencePath& path, RulesReach reach)
    : sc_(&sc), reach_(reach) {
  // Looks at most half a metre apart across the path, `lateral` a whole number of them; the
  // bands out to `beside`, the grid `lateral` beyond.
  reach_cols_ = reach.lateral > 0.0 ? std::max(1, static_cast<int>(std::ceil(reach.lateral / kLateralSpacing))) : 0;
  d_step_ = reach.lateral > 0.0 ? reach.lateral / reach_cols_ : kLateralSpacing;
  bands_ = static_cast<int>(std::ceil(reach.beside / d_step_));
  d_half_ = bands_ + reach_cols_;
  length_ = path.length();
  grid_ = limit_grid(sc, path, d_step_, d_half_);
  build_limits();
  for (std::size_t i = 0; i < route.lanelets.size(); ++i)
    if (std::optional<RouteStopLine> line = stop_line_of(sc, route, i, path)) lines_.push_back(*line);
  std::sort(lines_.begin(), lines_.end(), [](const RouteStopLine& x, const RouteStopLine& y) { return x.s < y.s; });
}

bool lights_closed(const RouteStopLine& line, const Scenario& sc, long long step) {
  for (const int id : line.lights) {
    const LightColor c = sc.lights.at(id).color_at(step);
    if (c == LightColor::Red || c == LightColor::RedYellow) return true;
  }
  return false;
}

void RouteRules::add_closed_windows(const RouteStopLine& line, long long step, double dt, CycleRules& out) const {
  // Windows of whole steps, widened by a quarter step: the planner compares its points'
  // times i dt, which lie a step apart.
  const double slack = 0.25 * dt;
  const long long steps = static_cast<long long>(std::ceil(reach_.lookahead / dt));
  const auto closed = [&](long long i) { return (line.stop_sign && !line.stood) || lights_closed(line, *sc_, step + i); };
  for (long long i = 0; i <= steps && out.lines.size() < kMaxStopLines; ++i) {
    if (!closed(i)) continue;
    long long j = i;
    while (j < steps && closed(j + 1)) ++j;
    out.lines.push_back({line.s, static_cast<double>(i) * dt - slack, static_cast<double>(j) * dt + slack});
    i = j;
  }
}

std::optional<double> RouteRules::column_limit(std::size_t k, int j) const {
  std::optional<double> lowest;
  for (int i = j - reach_cols_; i <= j + reach_cols_; ++i) {
    const std::optional<double>& v = grid_[k * row() + static_cast<std::size_t>(i + d_half_)];
    if (v) lowest = lowest ? std::min(*lowest, *v) : *v;
  }
  return lowest;
}

void RouteRules::build_limits() {
  const std::size_t samples = grid_.size() / row();
  // Each sample's column limits, once; the path's own are column 0's.
  std::vector<std::vector<std::optional<double>>> columns(samples);
  std::vector<std::optional<double>> own(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    for (int j = -bands_; j <= bands_; ++j) columns[k].push_back(column_limit(k, j));
    own[k] = columns[k][static_cast<std::size_t>(bands_)];
  }
  limits_ = limit_stretches(own, 0, length_);
  // The bands: each column the lowest within a sample along s too (as limit_stretches does).
  std::vector<std::vector<std::optional<double>>> at(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    at[k] = columns[k];
    for (std::size_t n = k == 0 ? 0 : k - 1; n <= std::min(k + 1, samples - 1); ++n)
      for (std::size_t j = 0; j < at[k].size(); ++j)
        if (const std::optional<double>& c = columns[n][j]; c && (!at[k][j] || *c < *at[k][j])) at[k][j] = c;
  }
  BandStretches stretches(d_step_, bands_);
  for (std::size_t k = 0; k < samples; ++k) stretches.add(k, at[k]);
  banded_ = stretches.finish(kLimitSpacing, length_);
}

void RouteRules::cycle(long long step, double dt, double s, double half_length, CycleRules& out) const {
  out.limits.clear();
  out.lines.clear();
  // Whole stretches only (all bands of one s_lo), as many as the planner holds.
  for (std::size_t k = 0; k < banded_.size(); ++k) {
    const SpeedLimit& l = banded_[k];
    if (l.s_hi < s - reach_.behind) continue;
    if (l.s_lo > s + reach_.ahead) break;
    std::size_t end = k;
    while (end < banded_.size() && banded_[end].s_lo == l.s_lo) ++end;
    if (out.limits.size() + (end - k) > kMaxSpeedLimits) break;
    out.limits.insert(out.limits.end(), banded_.begin() + static_cast<std::ptrdiff_t>(k), banded_.begin() + static_cast<std::ptrdiff_t>(end));
    k = end - 1;
  }
  for (const RouteStopLine& line : lines_)
    if (line.s >= s + half_length - 1.0 && line.s <= s + reach_.ahead) add_closed_windows(line, step, dt, out);
}

void RouteRules::observe(double s_front, double v) {
  for (RouteStopLine& line : lines_) {
    const double gap = line.s - s_front;
    if (line.stop_sign && v <= kStandSpeed && gap >= 0.0 && gap <= kStandWindow) line.stood = true;
  }
}

}  // namespace rtplan::commonroad
