// The arrival law through stretches with lower limits (rtplan/arrival_speed.hpp).
#include "rtplan/arrival_speed.hpp"

#include "rtplan/traffic_rules.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace rtplan {
namespace {

/// Braking so hard it takes no time: the stretches' own time only.
constexpr double kInstant = 1e12;

/// A road with the posted limits `l` only.
ArrivalRoad road(std::span<const SpeedLimit> l, double margin, double decel) { return {l, {}, margin, decel}; }

TEST(ArrivalSpeed, WithoutALimitBelowItTheSpeedIsDistanceOverTimeExactly) {
  EXPECT_EQ(arrival_speed(road(std::span<const SpeedLimit>{}, 0.1, kInstant), 10.0, 0.0, 50.0, 7.0), 50.0 / 7.0);
  const SpeedLimit fast[] = {{0.0, 100.0, 13.9}};
  EXPECT_EQ(arrival_speed(road(fast, 0.1, kInstant), 10.0, 0.0, 50.0, 7.0), 50.0 / 7.0);
  EXPECT_EQ(arrival_speed(road(fast, 0.1, kInstant), 10.0, 0.0, 0.0, 7.0), 0.0);
  EXPECT_EQ(arrival_speed(road(fast, 0.1, kInstant), 10.0, 0.0, -3.0, 7.0), 0.0);
}

TEST(ArrivalSpeed, ASlowStretchOnTheWayTakesItsTimeAndTheRestIsDrivenFaster) {
  // 40 m to go in 10 s, 10 m of them at 2.778 - 0.1 m/s: those take 3.73 s, so the other
  // 30 m need 30 / 6.27 = 4.78 m/s (4 m/s without the limit).
  const SpeedLimit zone[] = {{30.0, 40.0, 2.778}};
  const double t_zone = 10.0 / 2.678;
  EXPECT_NEAR(arrival_speed(road(zone, 0.1, kInstant), 10.0, 0.0, 40.0, 10.0), 30.0 / (10.0 - t_zone), 1e-9);
  // The limit's band is beside the car: it does not slow it.
  const SpeedLimit beside[] = {{30.0, 40.0, 2.778, 1.0, 4.0}};
  EXPECT_EQ(arrival_speed(road(beside, 0.1, kInstant), 10.0, 0.0, 40.0, 10.0), 4.0);
  EXPECT_NEAR(arrival_speed(road(beside, 0.1, kInstant), 10.0, 2.0, 40.0, 10.0), 30.0 / (10.0 - t_zone), 1e-9);
  // Only the part of a stretch on the way counts (the zone ends 5 m beyond the distance).
  const SpeedLimit long_zone[] = {{40.0, 55.0, 2.778}};
  EXPECT_NEAR(arrival_speed(road(long_zone, 0.1, kInstant), 10.0, 0.0, 40.0, 10.0), 30.0 / (10.0 - t_zone), 1e-9);
}

TEST(ArrivalSpeed, BrakingDownToALimitAheadCostsItsTimeToo) {
  // As above, braking at 1.5 m/s^2 into the zone: from v to 2.678 m/s takes (v - 2.678)^2 /
  // (2 1.5 v) more than driving its distance at v, so v is higher; the car in the zone
  // already does not brake for it.
  const SpeedLimit zone[] = {{30.0, 40.0, 2.778}};
  const double v = arrival_speed(road(zone, 0.1, 1.5), 10.0, 0.0, 40.0, 10.0);
  EXPECT_GT(v, 30.0 / (10.0 - 10.0 / 2.678));
  EXPECT_NEAR(10.0 / 2.678 + 30.0 / v + (v - 2.678) * (v - 2.678) / (3.0 * v), 10.0, 1e-9);
  EXPECT_EQ(arrival_speed(road(zone, 0.1, 1.5), 30.0, 0.0, 20.0, 10.0),
            arrival_speed(road(zone, 0.1, kInstant), 30.0, 0.0, 20.0, 10.0));
}

TEST(ArrivalSpeed, WhereALimitAndACurveOverlapTheSlowerOfThemCounts) {
  // A 5 m/s limit on 30..40 m (4.9 with the margin) and a 3 m/s curve on 35..45 m: from
  // 10 to 50 m in 8 s, 30..35 m at 4.9, 35..45 m at 3, the other 25 m at v (above 4.9). The curve's speed
  // keeps no margin: it is no posted limit.
  const SpeedLimit limit[] = {{30.0, 40.0, 5.0}};
  const SpeedLimit curve[] = {{35.0, 45.0, 3.0}};
  const ArrivalRoad both{limit, curve, 0.1, kInstant};
  EXPECT_NEAR(arrival_speed(both, 10.0, 0.0, 40.0, 8.0), 25.0 / (8.0 - 5.0 / 4.9 - 10.0 / 3.0), 1e-9);
  // The curve alone, and a limit in a band beside the car with it: the curve's time only.
  const ArrivalRoad curve_only{{}, curve, 0.1, kInstant};
  EXPECT_NEAR(arrival_speed(curve_only, 10.0, 0.0, 40.0, 8.0), 30.0 / (8.0 - 10.0 / 3.0), 1e-9);
  const SpeedLimit beside[] = {{30.0, 40.0, 5.0, 2.0, 5.0}};
  EXPECT_NEAR(arrival_speed({beside, curve, 0.1, kInstant}, 10.0, 0.0, 40.0, 8.0), 30.0 / (8.0 - 10.0 / 3.0), 1e-9);
}

TEST(ArrivalSpeed, LimitsThatAloneTakeTheTimeLeaveNoSpeedOnTime) {
  const SpeedLimit zone[] = {{10.0, 50.0, 2.778}};
  EXPECT_EQ(arrival_speed(road(zone, 0.1, kInstant), 10.0, 0.0, 40.0, 10.0), std::numeric_limits<double>::infinity());
  const SpeedLimit stop[] = {{20.0, 21.0, 0.05}};  // below the margin: cannot be passed
  EXPECT_EQ(arrival_speed(road(stop, 0.1, kInstant), 10.0, 0.0, 40.0, 100.0), std::numeric_limits<double>::infinity());
}

TEST(ArrivalSpeed, SeededTheTravelTimeAtTheSpeedFoundIsTheTimeGiven) {
  // Random limits along 200 m: driving min(v, limit - margin) on each stretch at the speed
  // found, braking at 2 m/s^2 into those ahead, takes the time given, within rounding,
  // whenever a speed is on time.
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 500; ++trial) {
    SpeedLimit limits[6];
    double s = 0.0;
    for (SpeedLimit& l : limits) {
      l.s_lo = s + 30.0 * u(rng);
      l.s_hi = l.s_lo + 1.0 + 30.0 * u(rng);
      l.v = 1.0 + 15.0 * u(rng);
      s = l.s_hi;
    }
    const double s0 = 20.0 * u(rng), distance = 10.0 + 150.0 * u(rng), time = 2.0 + 30.0 * u(rng);
    const double v = arrival_speed(road(limits, 0.1, 2.0), s0, 0.0, distance, time);
    if (!std::isfinite(v)) continue;
    double t = 0.0, limited = 0.0;
    for (const SpeedLimit& l : limits) {
      const double len = std::fmax(0.0, std::fmin(l.s_hi, s0 + distance) - std::fmax(l.s_lo, s0));
      limited += len;
      t += len / std::fmin(v, l.v - 0.1);
      if (len > 0.0 && l.v - 0.1 < v && l.s_lo > s0) t += (v - (l.v - 0.1)) * (v - (l.v - 0.1)) / (2.0 * 2.0 * v);
    }
    t += (distance - limited) / v;
    EXPECT_NEAR(t, time, 1e-9 * time) << "trial " << trial;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

}  // namespace
}  // namespace rtplan
