// The earliest arrival along a route under the car's limits and the traffic rules: the
// classic two-pass speed profile (forward at the top acceleration, backward at the top
// braking, both below the caps), then each light's line crossed at its first open step.
#include "sim/rules_arrival.hpp"

#include <algorithm>
#include <cmath>

namespace rtplan::sim {
namespace {

/// A line closed this many steps in a row is closed for good: a light's cycle lasts
/// minutes at most, this is hours at any CommonRoad time step.
constexpr long long kClosedForGood = 100000;
/// Below this speed [m/s] the power limit a_max v_switch / v is not divided by v.
constexpr double kCrawl = 1e-3;

/// The highest speed at s: the top speed, or the lowest posted limit there.
double cap_at(const std::vector<SpeedLimit>& limits, double s, double v_max) {
  double cap = v_max;
  for (const SpeedLimit& l : limits)
    if (s >= l.s_lo && s < l.s_hi) cap = std::min(cap, l.v);
  return cap;
}

/// The grid's point at or just after arc length s.
std::size_t point_at(const ArrivalQuery& q, double ds, double s, std::size_t n) {
  const double i = std::ceil((s - q.s_start) / ds - 1e-9);
  return std::min(n - 1, static_cast<std::size_t>(std::max(0.0, i)));
}

/// The speed profile's times [s] at the grid's points.
std::vector<double> profile_times(const ArrivalQuery& q, const VehicleParams& vehicle, const std::vector<double>& cap,
                                  const std::vector<double>& s) {
  const std::size_t n = s.size();
  std::vector<double> v(n);
  v[0] = q.v_start;  // a start above a cap is where it is: the car brakes from there
  for (std::size_t i = 1; i < n; ++i) {
    const double accel = vehicle.a_max * std::min(1.0, vehicle.v_switch / std::max(v[i - 1], kCrawl));
    v[i] = std::min(cap[i], std::sqrt(v[i - 1] * v[i - 1] + 2.0 * accel * (s[i] - s[i - 1])));
  }
  for (std::size_t i = n - 1; i-- > 1;)
    v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] - 2.0 * vehicle.a_min * (s[i + 1] - s[i])));
  std::vector<double> t(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    const double mean = 0.5 * (v[i - 1] + v[i]);
    t[i] = mean > 0.0 ? t[i - 1] + (s[i] - s[i - 1]) / mean : std::numeric_limits<double>::infinity();
  }
  return t;
}

}  // namespace

Arrival earliest_arrival(const ArrivalQuery& q, const VehicleParams& vehicle, const std::vector<SpeedLimit>& limits,
                         const std::vector<commonroad::RouteStopLine>& lines, const commonroad::Scenario& sc, double ds) {
  Arrival a;
  if (!(q.s_goal > q.s_start)) {
    a.t = 0.0;
    return a;
  }
  // 1. The grid and its caps: the top speed, the limits, a stand at each stop sign's line.
  const std::size_t n = static_cast<std::size_t>(std::ceil((q.s_goal - q.s_start) / ds)) + 1;
  std::vector<double> s(n), cap(n);
  for (std::size_t i = 0; i < n; ++i) {
    s[i] = std::min(q.s_goal, q.s_start + static_cast<double>(i) * ds);
    cap[i] = cap_at(limits, s[i], vehicle.v_max);
  }
  const auto ahead = [&](const commonroad::RouteStopLine& line) {
    const double gate = line.s - q.half_length;  // the centre when the front is at the line
    return gate > q.s_start && gate <= q.s_goal;
  };
  for (const commonroad::RouteStopLine& line : lines) {
    if (!line.stop_sign || !ahead(line)) continue;
    cap[point_at(q, ds, line.s - q.half_length, n)] = 0.0;
    if (a.rule == ArrivalRule::None) a = {0.0, ArrivalRule::StopSign, line.lanelet, line.s, 0.0};
  }
  // 2. The profile, and its times.
  const std::vector<double> t = profile_times(q, vehicle, cap, s);
  // 3. Each light's line: its front crosses between two steps, the later of them open.
  double shift = 0.0, longest = 0.0;
  for (const commonroad::RouteStopLine& line : lines) {
    if (line.stop_sign || line.lights.empty() || !ahead(line)) continue;
    const double t_arrive = t[point_at(q, ds, line.s - q.half_length, n)] + shift;
    const long long first = static_cast<long long>(std::ceil(t_arrive / q.dt - 1e-9));
    long long k = first;
    while (k - first < kClosedForGood && commonroad::lights_closed(line, sc, q.start_step + k)) ++k;
    if (k - first >= kClosedForGood) return {std::numeric_limits<double>::infinity(), ArrivalRule::Light, line.lanelet, line.s, a.t_open};
    const double t_cross = std::max(t_arrive, static_cast<double>(k - 1) * q.dt);
    if (t_cross - t_arrive > longest) {
      longest = t_cross - t_arrive;
      a.rule = ArrivalRule::Light;
      a.lanelet = line.lanelet;
      a.s_line = line.s;
      a.t_open = t_cross;
    }
    shift += t_cross - t_arrive;
  }
  a.t = t[n - 1] + shift;
  return a;
}

}  // namespace rtplan::sim
