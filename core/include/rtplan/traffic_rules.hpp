#pragma once
/// The traffic rules of a planning cycle along the reference path: posted speed limits
/// (piecewise over s) and stop lines with the times they are closed (a light's red and
/// red-yellow phases, a stop sign until the car has stood). `plan` rejects a candidate that
/// breaks one (RejectReason::SpeedLimit, StopLine) and its pursuit slows for them; only the
/// fallback may break them, to avoid a collision. The caller owns the spans, as the
/// obstacles; a host adapter (host/commonroad/traffic_rules) derives them from a map.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

#include "rtplan/feasibility.hpp"
#include "rtplan/rules_config.hpp"

namespace rtplan {

/// A posted limit on the stretch s_lo <= s < s_hi of the reference path, across it on the
/// band d_lo <= d < d_hi (the whole width by default): the car's centre there moves at most
/// `v`. Bands let a lane beside the path carry its own limit, which binds a candidate only
/// where it moves into that lane.
struct SpeedLimit {
  double s_lo = 0.0;          ///< start of the stretch [m]
  double s_hi = 0.0;          ///< end of the stretch [m], > s_lo
  double v = 0.0;             ///< the limit [m/s], >= 0
  double d_lo = -std::numeric_limits<double>::infinity();  ///< the band's right edge, offset from the path [m]
  double d_hi = std::numeric_limits<double>::infinity();   ///< its left edge [m], > d_lo
};

/// A stop line at arc length s, closed from t_lo to t_hi: the car's front (centre + half
/// its length along the path) must not pass it then. A line closed twice in the horizon is
/// given twice; one closed beyond the horizon has t_hi beyond it.
struct StopLine {
  double s = 0.0;     ///< arc length of the line [m]
  double t_lo = 0.0;  ///< closed from [s from now]
  double t_hi = 0.0;  ///< closed until [s from now], >= t_lo
};

/// What the rules of one cycle hold: limits sorted by s_lo, no two holding at one point
/// (overlapping stretches lie on disjoint bands; at most kMaxSpeedLimits), and stop lines
/// (at most kMaxStopLines). Empty: no rules.
struct TrafficRules {
  std::span<const SpeedLimit> speed_limits{};  ///< owned by the caller
  std::span<const StopLine> stop_lines{};      ///< owned by the caller
};

/// The first problem of `rules` (non-finite, unsorted, overlapping, a window with
/// t_hi < t_lo, too many), or nullptr when they are valid.
const char* rules_error(const TrafficRules& rules);

/// The limit at arc length s [m] and offset d [m] [m/s], or a negative value where none
/// applies.
double limit_at(const TrafficRules& rules, double s, double d);

/// Points 1..n-1 of a candidate at arc lengths s [m] and offsets d [m] with speeds v [m/s]
/// at times t [s] against the limits. A car above the limit at point 0 may stay above it
/// while it comes down at limit_decel or faster (v_i <= v_0 - limit_decel t_i), within that
/// limit or a higher one; a lower limit ahead or beside must be met where it starts.
Feasibility check_speed_limits(const double* s, const double* d, const double* v, const double* t, std::size_t n,
                               const TrafficRules& rules, double limit_decel);

/// The stop lines a longitudinal profile (s, s_dot at times t, n points) must not pass:
/// its front (s + half_length) crosses no line while it is closed, and it can still stop
/// at stop_decel_max before a line closed at its last point. `waived`: bit k set for line
/// k the start cannot stop before (not held). StopLine when one is broken.
Feasibility check_stop_lines(const double* s, const double* s_dot, const double* t, std::size_t n,
                             double half_length, const TrafficRules& rules, double stop_decel_max,
                             std::uint32_t waived);

/// Bit k set for each stop line k closed at some time that a car at `s_front` [m] with
/// speed v [m/s] cannot stop before braking at stop_decel_max (lines behind the front are
/// not included: they are passed).
std::uint32_t unstoppable_lines(const TrafficRules& rules, double s_front, double v, double stop_decel_max);

/// Where the car stands, for the speed the rules let pursuit ask for.
struct RulesContext {
  double s = 0.0;            ///< centre arc length [m]
  double v = 0.0;            ///< speed [m/s]
  double half_length = 0.0;  ///< centre to front [m]
  double stop_decel = 1.5;   ///< comfortable braking for a stop line (PursuitConfig::stop_decel) [m/s^2]
  std::uint32_t waived = 0;  ///< lines not held this cycle (unstoppable_lines)
  double d = 0.0;            ///< centre offset: the band whose limits bind [m]
};

/// The highest speed the rules let pursuit ask for now [m/s] (`cap` where none binds): at
/// most the limit here less the margin, braking at limit_decel for a lower limit ahead, and
/// at stop_decel to stand stop_gap before a stop line that is closed when the car would
/// reach it (one it cannot stop before at stop_decel and that is still open is driven
/// through: the yellow light's rule), unless the line opens again by then.
double rules_speed(const TrafficRules& rules, const RulesConfig& config, const RulesContext& x, double cap);

}  // namespace rtplan
