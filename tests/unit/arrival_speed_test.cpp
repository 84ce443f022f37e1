// The arrival law through stretches with lower limits (rtplan/arrival_speed.hpp).
#include "rtplan/arrival_speed.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace rtplan {
namespace {

/// Braking so hard it takes no time: the stretches' own time only.
constexpr double kInstant = 1e12;

TEST(ArrivalSpeed, WithoutALimitBelowItTheSpeedIsDistanceOverTimeExactly) {
  EXPECT_EQ(arrival_speed({}, 10.0, 0.0, 50.0, 7.0, 0.1, kInstant), 50.0 / 7.0);
  const SpeedLimit fast[] = {{0.0, 100.0, 13.9}};
  EXPECT_EQ(arrival_speed(fast, 10.0, 0.0, 50.0, 7.0, 0.1, kInstant), 50.0 / 7.0);
  EXPECT_EQ(arrival_speed(fast, 10.0, 0.0, 0.0, 7.0, 0.1, kInstant), 0.0);
  EXPECT_EQ(arrival_speed(fast, 10.0, 0.0, -3.0, 7.0, 0.1, kInstant), 0.0);
}

TEST(ArrivalSpeed, ASlowStretchOnTheWayTakesItsTimeAndTheRestIsDrivenFaster) {
  // 40 m to go in 10 s, 10 m of them at 2.778 - 0.1 m/s: those take 3.73 s, so the other
  // 30 m need 30 / 6.27 = 4.78 m/s (4 m/s without the limit).
  const SpeedLimit zone[] = {{30.0, 40.0, 2.778}};
  const double t_zone = 10.0 / 2.678;
  EXPECT_NEAR(arrival_speed(zone, 10.0, 0.0, 40.0, 10.0, 0.1, kInstant), 30.0 / (10.0 - t_zone), 1e-9);
  // The limit's band is beside the car: it does not slow it.
  const SpeedLimit beside[] = {{30.0, 40.0, 2.778, 1.0, 4.0}};
  EXPECT_EQ(arrival_speed(beside, 10.0, 0.0, 40.0, 10.0, 0.1, kInstant), 4.0);
  EXPECT_NEAR(arrival_speed(beside, 10.0, 2.0, 40.0, 10.0, 0.1, kInstant), 30.0 / (10.0 - t_zone), 1e-9);
  // Only the part of a stretch on the way counts (the zone ends 5 m beyond the distance).
  const SpeedLimit long_zone[] = {{40.0, 55.0, 2.778}};
  EXPECT_NEAR(arrival_speed(long_zone, 10.0, 0.0, 40.0, 10.0, 0.1, kInstant), 30.0 / (10.0 - t_zone), 1e-9);
}

TEST(ArrivalSpeed, BrakingDownToALimitAheadCostsItsTimeToo) {
  // As above, braking at 1.5 m/s^2 into the zone: from v to 2.678 m/s takes (v - 2.678)^2 /
  // (2 1.5 v) more than driving its distance at v, so v is higher; the car in the zone
  // already does not brake for it.
  const SpeedLimit zone[] = {{30.0, 40.0, 2.778}};
  const double v = arrival_speed(zone, 10.0, 0.0, 40.0, 10.0, 0.1, 1.5);
  EXPECT_GT(v, 30.0 / (10.0 - 10.0 / 2.678));
  EXPECT_NEAR(10.0 / 2.678 + 30.0 / v + (v - 2.678) * (v - 2.678) / (3.0 * v), 10.0, 1e-9);
  EXPECT_EQ(arrival_speed(zone, 30.0, 0.0, 20.0, 10.0, 0.1, 1.5),
            arrival_speed(zone, 30.0, 0.0, 20.0, 10.0, 0.1, kInstant));
}

TEST(ArrivalSpeed, LimitsThatAloneTakeTheTimeLeaveNoSpeedOnTime) {
  const SpeedLimit zone[] = {{10.0, 50.0, 2.778}};
  EXPECT_EQ(arrival_speed(zone, 10.0, 0.0, 40.0, 10.0, 0.1, kInstant), std::numeric_limits<double>::infinity());
  const SpeedLimit stop[] = {{20.0, 21.0, 0.05}};  // below the margin: cannot be passed
  EXPECT_EQ(arrival_speed(stop, 10.0, 0.0, 40.0, 100.0, 0.1, kInstant), std::numeric_limits<double>::infinity());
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
    const double v = arrival_speed(limits, s0, 0.0, distance, time, 0.1, 2.0);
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
