// The traffic rules of a cycle: validation, the checks of a candidate and of a
// longitudinal profile, and the speed pursuit may ask for (rtplan/traffic_rules.hpp).
#include "rtplan/traffic_rules.hpp"

#include <cmath>

#include "rtplan/capacity.hpp"
#include "rtplan/portable_math.hpp"

namespace rtplan {
namespace {

static_assert(kMaxStopLines <= 32, "a waived stop line is one bit of a uint32_t");

bool finite(double x) { return std::isfinite(x); }

/// The index of the limit that holds at (s, d), rules.speed_limits.size() when none does.
/// `first`: no limit before it holds at s or beyond (a profile's arc lengths grow, so the
/// search starts on); reset when s goes back.
struct LimitCursor {
  std::size_t first = 0;
  double s = -kInfinity;
};

bool holds(const SpeedLimit& l, double s, double d) { return l.s_lo <= s && s < l.s_hi && l.d_lo <= d && d < l.d_hi; }

std::size_t limit_index(const TrafficRules& rules, double s, double d, LimitCursor& at) {
  const std::span<const SpeedLimit> l = rules.speed_limits;
  if (s < at.s) at.first = 0;
  at.s = s;
  while (at.first < l.size() && l[at.first].s_hi <= s) ++at.first;
  for (std::size_t k = at.first; k < l.size() && l[k].s_lo <= s; ++k)
    if (holds(l[k], s, d)) return k;
  return l.size();
}

/// Whether two limits hold at a common point.
bool overlap(const SpeedLimit& a, const SpeedLimit& b) {
  return a.s_lo < b.s_hi && b.s_lo < a.s_hi && a.d_lo < b.d_hi && b.d_lo < a.d_hi;
}

/// Whether a car with its front `gap` [m] before a line, at speed v [m/s], stands before it
/// braking at `decel` [m/s^2].
bool can_stop(double gap, double v, double decel) { return v * v <= 2.0 * decel * gap; }

}  // namespace

const char* rules_error(const TrafficRules& rules) {
  if (rules.speed_limits.size() > kMaxSpeedLimits) return "rules.speed_limits: more than kMaxSpeedLimits";
  if (rules.stop_lines.size() > kMaxStopLines) return "rules.stop_lines: more than kMaxStopLines";
  const std::span<const SpeedLimit> l = rules.speed_limits;
  for (std::size_t k = 0; k < l.size(); ++k) {
    if (!finite(l[k].s_lo) || !finite(l[k].s_hi) || !finite(l[k].v) || l[k].v < 0.0 || !(l[k].s_lo < l[k].s_hi) ||
        !(l[k].d_lo < l[k].d_hi))
      return "rules.speed_limits: a limit is not finite, negative, or has s_hi <= s_lo or d_hi <= d_lo";
    if (k > 0 && l[k].s_lo < l[k - 1].s_lo) return "rules.speed_limits: not sorted by s_lo";
    for (std::size_t j = 0; j < k; ++j)
      if (overlap(l[j], l[k])) return "rules.speed_limits: two limits hold at one point (overlapping stretches on overlapping bands)";
  }
  for (const StopLine& line : rules.stop_lines)
    if (!finite(line.s) || !finite(line.t_lo) || !finite(line.t_hi) || line.t_hi < line.t_lo)
      return "rules.stop_lines: a line is not finite or has t_hi < t_lo";
  return nullptr;
}

double limit_at(const TrafficRules& rules, double s, double d) {
  LimitCursor at;
  const std::size_t k = limit_index(rules, s, d, at);
  return k < rules.speed_limits.size() ? rules.speed_limits[k].v : -1.0;
}

Feasibility check_speed_limits(const double* s, const double* d, const double* v, const double* t, std::size_t n,
                               const TrafficRules& rules, double limit_decel) {
  LimitCursor at;
  // A car above the limit where it is comes down at limit_decel at least, within that limit
  // and any higher one; a lower limit ahead (or beside, on a band it moves into) must be met
  // where it starts.
  const std::size_t k0 = limit_index(rules, s[0], d[0], at);
  const double start_limit = k0 < rules.speed_limits.size() ? rules.speed_limits[k0].v : kInfinity;
  const bool above = v[0] > start_limit;
  for (std::size_t i = 1; i < n; ++i) {
    const std::size_t k = limit_index(rules, s[i], d[i], at);
    if (k == rules.speed_limits.size() || v[i] <= rules.speed_limits[k].v) continue;
    if (above && rules.speed_limits[k].v >= start_limit && v[i] <= v[0] - limit_decel * t[i]) continue;
    return {RejectReason::SpeedLimit, static_cast<std::uint8_t>(i)};
  }
  return {};
}

Feasibility check_stop_lines(const double* s, const double* s_dot, const double* t, std::size_t n,
                             double half_length, const TrafficRules& rules, double stop_decel_max,
                             std::uint32_t waived) {
  Feasibility worst{};
  for (std::size_t k = 0; k < rules.stop_lines.size(); ++k) {
    const StopLine& line = rules.stop_lines[k];
    if ((waived >> k) & 1u || s[0] + half_length > line.s) continue;  // not held, or passed
    std::size_t i = 1;
    while (i < n && s[i] + half_length <= line.s) ++i;
    Feasibility f{};
    if (i < n) {
      if (t[i] >= line.t_lo && t[i] <= line.t_hi) f = {RejectReason::StopLine, static_cast<std::uint8_t>(i)};
    } else if (line.t_hi >= t[n - 1]) {
      // Not reached in the horizon, the line still to close or closed at its end: the last
      // state must be able to stand before it, or pass it before it closes.
      const double gap = line.s - (s[n - 1] + half_length);
      const bool passes_first = s_dot[n - 1] > 0.0 && t[n - 1] + gap / s_dot[n - 1] < line.t_lo;
      if (!can_stop(gap, s_dot[n - 1], stop_decel_max) && !passes_first)
        f = {RejectReason::StopLine, static_cast<std::uint8_t>(n - 1)};
    }
    if (f.reason != RejectReason::None && (worst.reason == RejectReason::None || f.step < worst.step)) worst = f;
  }
  return worst;
}

std::uint32_t unstoppable_lines(const TrafficRules& rules, double s_front, double v, double stop_decel_max) {
  std::uint32_t bits = 0;
  for (std::size_t k = 0; k < rules.stop_lines.size(); ++k) {
    const double gap = rules.stop_lines[k].s - s_front;
    if (gap >= 0.0 && !can_stop(gap, v, stop_decel_max)) bits |= 1u << k;
  }
  return bits;
}

double rules_speed(const TrafficRules& rules, const RulesConfig& config, const RulesContext& x, double cap) {
  double v = cap;
  for (const SpeedLimit& l : rules.speed_limits) {
    if (l.s_hi <= x.s || x.d < l.d_lo || x.d >= l.d_hi) continue;
    const double lim = std::fmax(0.0, l.v - config.speed_margin);
    v = std::fmin(v, l.s_lo <= x.s ? lim : std::sqrt(lim * lim + 2.0 * config.limit_decel * (l.s_lo - x.s)));
  }
  const double front = x.s + x.half_length;
  for (std::size_t k = 0; k < rules.stop_lines.size(); ++k) {
    const StopLine& line = rules.stop_lines[k];
    const double gap = line.s - front;
    if ((x.waived >> k) & 1u || gap < 0.0) continue;
    const double t_arrive = x.v > 0.0 ? gap / x.v : kInfinity;
    if (t_arrive < line.t_lo) continue;  // through before it closes
    if (line.t_lo > 0.0 && !can_stop(gap, x.v, x.stop_decel)) continue;  // yellow: too late to stop
    // Braked for to stand stop_gap before it, or to reach it when it opens again (the car
    // is not held back beyond what the window asks). Held back by it, never faster than it
    // could still stand before it at the comfortable deceleration: a car timed onto the line
    // as it opens came to it at 1.4 m/s from 5 cm, could no longer stop (unstoppable_lines)
    // and crossed a step early.
    const double stand = std::sqrt(2.0 * x.stop_decel * std::fmax(0.0, gap - config.stop_gap));
    const double timed = line.t_hi > 0.0 ? gap / line.t_hi : 0.0;
    const double paced = timed >= v ? timed : std::fmin(timed, std::sqrt(2.0 * x.stop_decel * gap));
    v = std::fmin(v, std::fmax(stand, paced));
  }
  return v;
}

}  // namespace rtplan
