#include "rtplan/arrival_speed.hpp"

#include <cmath>

#include "rtplan/portable_math.hpp"

namespace rtplan {
namespace {

/// Newton steps at most: from below the root of a convex function they converge
/// monotonically and quadratically; a bound keeps the cost fixed.
constexpr std::size_t kArrivalSteps = 32;
/// Relative travel-time error at which a speed counts as on time [-].
constexpr double kArrivalTolerance = 1e-12;

/// The travel time at cruise speed v and its derivative in v.
struct Travel {
  double time = 0.0;   ///< [s]
  double slope = 0.0;  ///< d time / d v [s^2/m]
  bool stops = false;  ///< a limit of margin or less on the way: it cannot be passed
};

/// Time over [s0, s0 + distance] at v, min(v, limit - margin) on the limited stretches of the
/// band at d, with the braking down to each lower limit ahead at decel: (v - l)/decel over
/// (v^2 - l^2)/(2 decel), which at v would take (v + l)(v - l)/(2 decel v), so it costs
/// (v - l)^2 / (2 decel v) more. Every term is convex in v, so the time is.
Travel travel(std::span<const SpeedLimit> limits, double s0, double d, double distance, double margin, double decel,
              double v) {
  Travel r;
  const double s1 = s0 + distance;
  double free = distance;
  for (const SpeedLimit& l : limits) {
    if (l.s_lo >= s1) break;  // sorted by s_lo
    if (l.s_hi <= s0 || d < l.d_lo || d >= l.d_hi) continue;
    const double lim = l.v - margin;
    if (lim >= v) continue;
    if (lim <= 0.0) {
      r.stops = true;
      return r;
    }
    const double len = std::fmin(l.s_hi, s1) - std::fmax(l.s_lo, s0);
    free -= len;
    r.time += len / lim;
    if (l.s_lo > s0) {
      r.time += (v - lim) * (v - lim) / (2.0 * decel * v);
      r.slope += (1.0 - lim * lim / (v * v)) / (2.0 * decel);
    }
  }
  r.time += free / v;
  r.slope -= free / (v * v);
  return r;
}

}  // namespace

double arrival_speed(std::span<const SpeedLimit> limits, double s0, double d, double distance, double time,
                     double margin, double decel) {
  if (distance <= 0.0) return 0.0;
  if (time <= 0.0) return kInfinity;
  // distance / time is on time unless a limit below it binds; then the travel time there
  // is longer, and Newton's steps on the convex travel time raise the speed to the
  // smallest one on time. A slope >= 0 while still late: no speed is on time.
  double v = distance / time;
  for (std::size_t step = 0; step < kArrivalSteps; ++step) {
    const Travel t = travel(limits, s0, d, distance, margin, decel, v);
    if (t.stops) return kInfinity;
    const double late = t.time - time;
    if (late <= kArrivalTolerance * time) return v;
    if (!(t.slope < 0.0)) return kInfinity;
    v -= late / t.slope;
  }
  return v;
}

}  // namespace rtplan
