#include "rtplan/arrival_speed.hpp"

#include <cmath>

#include "rtplan/portable_math.hpp"

namespace rtplan {
namespace {

/// The stretches of [s0, s0 + distance] under limits below `v`: their length [m] and the
/// time they take at their limits [s].
struct Bound {
  double length = 0.0;
  double time = 0.0;
  bool stops = false;  ///< a limit of margin or less: the stretch cannot be passed
};

Bound binding(std::span<const SpeedLimit> limits, double s0, double d, double distance, double margin, double v) {
  Bound b;
  const double s1 = s0 + distance;
  for (const SpeedLimit& l : limits) {
    if (l.s_lo >= s1) break;  // sorted by s_lo
    if (l.s_hi <= s0 || d < l.d_lo || d >= l.d_hi) continue;
    const double v_lim = l.v - margin;
    if (v_lim >= v) continue;
    const double len = std::fmin(l.s_hi, s1) - std::fmax(l.s_lo, s0);
    if (v_lim <= 0.0) {
      b.stops = true;
      return b;
    }
    b.length += len;
    b.time += len / v_lim;
  }
  return b;
}

}  // namespace

double arrival_speed(std::span<const SpeedLimit> limits, double s0, double d, double distance, double time,
                     double margin) {
  if (distance <= 0.0) return 0.0;
  if (time <= 0.0) return kInfinity;
  // Start as if no limit bound; each pass lets the limits below the speed found take their
  // time and drives the rest faster. The speed only grows, so the set of binding limits
  // only grows: at most one pass per limit, and none when no limit binds.
  double v = distance / time;
  for (std::size_t pass = 0; pass <= limits.size(); ++pass) {
    const Bound b = binding(limits, s0, d, distance, margin, v);
    if (b.stops || b.time >= time) return kInfinity;
    if (b.length == 0.0) return v;
    const double next = (distance - b.length) / (time - b.time);
    if (!(next > v)) return v;  // the binding set is stable
    v = next;
  }
  return v;
}

}  // namespace rtplan
