// check_stamps: unset and malformed stamps, companions from another time, and the state
// against the node's clock.
#include <gtest/gtest.h>

#include "dds/stamp_check.hpp"

namespace rtplan::dds {
namespace {

double g_now = 100.0;
double fake_clock() { return g_now; }

struct Stamps : ::testing::Test {
  DecodeError err;
  TimeMsg state = to_time(100.0), accel = to_time(100.0), objects = to_time(100.0), goal = to_time(100.0);
  CycleStamps all() { return {&state, &accel, &objects, &goal}; }
  bool ok(const StampPolicy& p = {}) { return check_stamps(all(), p, err); }
};

TEST_F(Stamps, ACoherentCycleAndAbsentCompanionsPass) {
  EXPECT_TRUE(ok());
  EXPECT_TRUE(check_stamps({&state, nullptr, nullptr, nullptr}, {}, err));
}

TEST_F(Stamps, ZeroAndTooManyNanosecondsAreRejected) {
  state = {0, 0};
  EXPECT_FALSE(ok());
  EXPECT_STREQ(err.what, "state.header.stamp is zero (not set)");
  state = {100, 1000000000u};
  EXPECT_FALSE(ok());
  EXPECT_STREQ(err.what, "state.header.stamp.nanosec is 1e9 or more");
  state = to_time(100.0);
  goal = {0, 0};
  EXPECT_FALSE(ok());
  EXPECT_STREQ(err.what, "goal.header.stamp is zero (not set)");
}

TEST_F(Stamps, CompanionsFromAnotherTimeAreRejected) {
  objects = to_time(100.4);  // within the 0.5 s tolerance
  EXPECT_TRUE(ok());
  objects = to_time(100.6);
  EXPECT_FALSE(ok());
  EXPECT_STREQ(err.what, "objects.header.stamp is after the state's");
  objects = to_time(98.9);  // more than 1 s before the state
  EXPECT_FALSE(ok());
  EXPECT_STREQ(err.what, "objects.header.stamp is older than the state's by more than max_age");
  objects = to_time(100.0);
  accel = to_time(99.5);
  EXPECT_TRUE(ok());
}

TEST_F(Stamps, ACompanionOlderThanMaxAgeIsTooOldOneFromTheFutureIsNot) {
  // What a lockstep node out of step waits for: the companion at hand would reject the
  // cycle as stale, while the state's own may be in flight.
  EXPECT_FALSE(companion_too_old(all(), {}));
  goal = to_time(98.9);  // 1.1 s before the state, max_age 1 s
  EXPECT_TRUE(companion_too_old(all(), {}));
  EXPECT_TRUE(companion_too_old({&state, nullptr, nullptr, &goal}, {}));
  EXPECT_FALSE(companion_too_old({&state, &accel, &objects, nullptr}, {}));  // absent: not too old
  goal = to_time(100.0);
  objects = to_time(101.0);  // after the state: rejected, but waiting would not help
  EXPECT_FALSE(companion_too_old(all(), {}));
  EXPECT_FALSE(companion_too_old({nullptr, &accel, &objects, &goal}, {}));
}

TEST_F(Stamps, WithAClockTheStateIsJudgedByIt) {
  StampPolicy p;
  p.clock = fake_clock;
  g_now = 100.2;
  EXPECT_TRUE(ok(p));
  g_now = 99.0;  // the state is 1 s ahead of the node's clock
  EXPECT_FALSE(ok(p));
  EXPECT_STREQ(err.what, "state.header.stamp is in the future by the node's clock");
  g_now = 102.0;
  EXPECT_FALSE(ok(p));
  EXPECT_STREQ(err.what, "state.header.stamp is stale by the node's clock (older than max_age)");
  EXPECT_TRUE(ok());  // without a clock: simulated time, any state time
}

}  // namespace
}  // namespace rtplan::dds
