// The earliest arrival along a route under the car's limits and the traffic rules: against
// closed forms on a straight route (top acceleration, a limit, a light's first open step, a
// stand at a stop sign), and never where a light stays red.
#include "sim/rules_arrival.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rtplan::sim {
namespace {

/// A car without a power limit (v_switch above its top speed): a = a_max up to v_max.
VehicleParams plain_car() {
  VehicleParams v;
  v.a_max = 2.0;
  v.a_min = -4.0;
  v.v_switch = 100.0;
  v.v_max = 20.0;
  return v;
}

commonroad::RouteStopLine light_line(double s, int light) {
  commonroad::RouteStopLine line;
  line.s = s;
  line.lanelet = 7;
  line.lights = {light};
  return line;
}

/// Red for `red` steps from step 0, then green for `green`, repeating.
commonroad::Scenario with_light(int red, int green) {
  commonroad::Scenario sc;
  commonroad::TrafficLight l;
  l.id = 3;
  l.cycle = {{commonroad::LightColor::Red, red}, {commonroad::LightColor::Green, green}};
  sc.lights[3] = l;
  return sc;
}

TEST(RulesArrival, FromAStandAtTheTopAccelerationAndThenTheTopSpeed) {
  const commonroad::Scenario sc;
  // 64 m at 2 m/s^2 from rest: 8 s (16 m/s on arrival, below the top speed).
  const Arrival a = earliest_arrival({0.0, 0.0, 64.0, 0, 0.1, 2.0}, plain_car(), {}, {}, sc);
  EXPECT_NEAR(a.t, 8.0, 0.01);
  EXPECT_EQ(a.rule, ArrivalRule::None);
  // 200 m: 100 m to reach 20 m/s in 10 s, then 100 m at 20 m/s in 5 s.
  EXPECT_NEAR(earliest_arrival({0.0, 0.0, 200.0, 0, 0.1, 2.0}, plain_car(), {}, {}, sc).t, 15.0, 0.01);
  // A goal at or behind the start is reached at once.
  EXPECT_EQ(earliest_arrival({50.0, 3.0, 50.0, 0, 0.1, 2.0}, plain_car(), {}, {}, sc).t, 0.0);
}

TEST(RulesArrival, ALimitAheadIsMetAtItsStartAtTheTopBraking) {
  const commonroad::Scenario sc;
  // At 20 m/s; from 100 m on 10 m/s: brake from 62.5 m (75 m at 4 m/s^2), 2.5 s for the
  // 37.5 m of braking, 3.125 s for the first 62.5 m, then 100 m at 10 m/s.
  const std::vector<SpeedLimit> limits{{100.0, 1000.0, 10.0}};
  const Arrival a = earliest_arrival({0.0, 20.0, 200.0, 0, 0.1, 2.0}, plain_car(), limits, {}, sc);
  EXPECT_NEAR(a.t, 3.125 + 2.5 + 10.0, 0.01);
  // A start above the limit brakes from where it is: never earlier than at the start speed.
  const Arrival over = earliest_arrival({0.0, 20.0, 200.0, 0, 0.1, 2.0}, plain_car(), {{0.0, 1000.0, 10.0}}, {}, sc);
  EXPECT_GT(over.t, 200.0 / 20.0);
  EXPECT_LT(over.t, 200.0 / 10.0);
}

TEST(RulesArrival, ARedLightHoldsTheFrontUntilTheStepBeforeItsFirstOpenStep) {
  // At 10 m/s steady (the limit), the front at the line (60 m, the centre at 58 m) after
  // 5.8 s; red for the first 80 steps: the front crosses after step 79, 7.9 s.
  const commonroad::Scenario sc = with_light(80, 300);
  const std::vector<SpeedLimit> limits{{0.0, 1000.0, 10.0}};
  const Arrival a = earliest_arrival({0.0, 10.0, 100.0, 0, 0.1, 2.0}, plain_car(), limits, {light_line(60.0, 3)}, sc);
  EXPECT_EQ(a.rule, ArrivalRule::Light);
  EXPECT_EQ(a.lanelet, 7);
  EXPECT_DOUBLE_EQ(a.s_line, 60.0);
  EXPECT_NEAR(a.t_open, 7.9, 1e-9);
  EXPECT_NEAR(a.t, 10.0 + 2.1, 0.01);
  // Started 30 steps into the cycle, the red is 50 steps away: no wait at all.
  const Arrival later = earliest_arrival({0.0, 10.0, 100.0, 30, 0.1, 2.0}, plain_car(), limits, {light_line(60.0, 3)}, sc);
  EXPECT_NEAR(later.t, 10.0, 0.01);
  EXPECT_EQ(later.rule, ArrivalRule::None);
  // A line behind the front at the start is not waited for.
  EXPECT_NEAR(earliest_arrival({59.0, 10.0, 100.0, 0, 0.1, 2.0}, plain_car(), limits, {light_line(60.0, 3)}, sc).t, 4.1, 0.01);
}

TEST(RulesArrival, ALightThatStaysRedIsNeverPassed) {
  commonroad::Scenario sc = with_light(80, 300);
  sc.lights[3].cycle = {{commonroad::LightColor::Red, 10}, {commonroad::LightColor::RedYellow, 10}};
  const Arrival a = earliest_arrival({0.0, 10.0, 100.0, 0, 0.1, 2.0}, plain_car(), {}, {light_line(60.0, 3)}, sc);
  EXPECT_TRUE(std::isinf(a.t));
  EXPECT_EQ(a.rule, ArrivalRule::Light);
}

TEST(RulesArrival, AStopSignIsAStandBeforeItsLine) {
  const commonroad::Scenario sc;
  commonroad::RouteStopLine sign;
  sign.s = 34.0;  // the centre stands at 32 m
  sign.lanelet = 9;
  sign.stop_sign = true;
  // From 8 m/s: speeding up for 16 m (to sqrt(128) m/s, where braking at 4 m/s^2 ends at
  // the stand), braking for 16 m, then 68 m from rest.
  const Arrival a = earliest_arrival({0.0, 8.0, 100.0, 0, 0.1, 2.0}, plain_car(), {}, {sign}, sc);
  EXPECT_EQ(a.rule, ArrivalRule::StopSign);
  EXPECT_EQ(a.lanelet, 9);
  const double peak = std::sqrt(128.0);
  EXPECT_NEAR(a.t, (peak - 8.0) / 2.0 + peak / 4.0 + std::sqrt(2.0 * 68.0 / 2.0), 0.01);
}

}  // namespace
}  // namespace rtplan::sim
