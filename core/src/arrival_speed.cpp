#include "rtplan/arrival_speed.hpp"

#include <cmath>

#include "rtplan/portable_math.hpp"
#include "rtplan/traffic_rules.hpp"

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

/// One set of stretches (sorted by s_lo, none overlapping in the band at d) walked along
/// [s0, s1]: the limit that holds at a point and where that changes next.
class Walk {
 public:
  Walk(std::span<const SpeedLimit> l, double d, double margin) : l_(l), d_(d), margin_(margin) {}
  /// The limit less the margin at `s` (+inf where none holds) [m/s]; `next` lowered to the
  /// next arc length where it changes. Calls come with growing s.
  double at(double s, double& next) {
    while (k_ < l_.size() && (l_[k_].s_hi <= s || d_ < l_[k_].d_lo || d_ >= l_[k_].d_hi)) ++k_;
    if (k_ == l_.size()) return kInfinity;
    if (l_[k_].s_lo > s) {
      next = std::fmin(next, l_[k_].s_lo);
      return kInfinity;
    }
    next = std::fmin(next, l_[k_].s_hi);
    return l_[k_].v - margin_;
  }

 private:
  std::span<const SpeedLimit> l_;
  double d_, margin_;
  std::size_t k_ = 0;
};

/// Braking down to each limit of `l` below v ahead of s0 (in the band at d) at decel: (v -
/// l) / decel over (v^2 - l^2) / (2 decel), which at v takes (v + l)(v - l) / (2 decel v),
/// so it costs (v - l)^2 / (2 decel v) more; convex in v.
void add_braking(std::span<const SpeedLimit> l, double s0, double s1, double d, double margin, double decel, double v,
                 Travel& r) {
  for (const SpeedLimit& x : l) {
    if (x.s_lo >= s1) break;
    if (x.s_lo <= s0 || d < x.d_lo || d >= x.d_hi) continue;
    const double lim = x.v - margin;
    if (lim >= v || lim <= 0.0) continue;
    r.time += (v - lim) * (v - lim) / (2.0 * decel * v);
    r.slope += (1.0 - lim * lim / (v * v)) / (2.0 * decel);
  }
}

/// Time over [s0, s0 + distance] at v, min(v, limit) on each piece where a limit of either
/// set holds (the lower of the two where both do), with the braking down to each.
Travel travel(const ArrivalRoad& road, double s0, double d, double distance, double v) {
  Travel r;
  const double s1 = s0 + distance;
  Walk rules(road.limits, d, road.margin), curves(road.curves, 0.0, 0.0);
  double unhindered = 0.0;  // driven at v [m]
  for (double s = s0; s < s1;) {
    double next = s1;
    const double lim = std::fmin(rules.at(s, next), curves.at(s, next));
    const double len = next - s;
    if (lim >= v) {
      unhindered += len;
    } else if (lim <= 0.0) {
      r.stops = true;
      return r;
    } else {
      r.time += len / lim;
    }
    s = next;
  }
  r.time += unhindered / v;
  r.slope -= unhindered / (v * v);
  add_braking(road.limits, s0, s1, d, road.margin, road.decel, v, r);
  add_braking(road.curves, s0, s1, 0.0, 0.0, road.decel, v, r);
  return r;
}

}  // namespace

double arrival_speed(const ArrivalRoad& road, double s0, double d, double distance, double time) {
  if (distance <= 0.0) return 0.0;
  if (time <= 0.0) return kInfinity;
  // distance / time is on time unless a limit below it binds; then the travel time there
  // is longer, and Newton's steps on the convex travel time raise the speed to the
  // smallest one on time. A slope >= 0 while still late: no speed is on time.
  double v = distance / time;
  for (std::size_t step = 0; step < kArrivalSteps; ++step) {
    const Travel t = travel(road, s0, d, distance, v);
    if (t.stops) return kInfinity;
    const double late = t.time - time;
    if (late <= kArrivalTolerance * time) return v;
    if (!(t.slope < 0.0)) return kInfinity;
    v -= late / t.slope;
  }
  return v;
}

}  // namespace rtplan
