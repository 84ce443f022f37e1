// Lockstep (--sync-wait-ms): a state waits for its companions until one wait times out,
// then the states are planned at once until one finds its companions there.
#include "dds/lockstep.hpp"

#include <gtest/gtest.h>

namespace rtplan::dds {
namespace {

TEST(Lockstep, OneTimedOutWaitThenNoneUntilTheCompanionsAreThereAgain) {
  Lockstep l(0.2);
  ASSERT_TRUE(l.enabled());
  EXPECT_EQ(l.wait_s(), 0.2);
  l.found(true);
  EXPECT_EQ(l.wait_s(), 0.2);
  l.found(false);  // timed out: not in step
  EXPECT_FALSE(l.in_step());
  EXPECT_EQ(l.wait_s(), 0.0);  // the next state only looks
  l.found(false);
  EXPECT_EQ(l.wait_s(), 0.0);
  l.found(true);  // its companions were there: lockstep again
  EXPECT_TRUE(l.in_step());
  EXPECT_EQ(l.wait_s(), 0.2);
}

TEST(Lockstep, NoWaitAskedForIsNoLockstep) {
  EXPECT_FALSE(Lockstep(0.0).enabled());
  EXPECT_FALSE(Lockstep(-1.0).enabled());
  EXPECT_EQ(Lockstep(-1.0).wait_s(), 0.0);
}

}  // namespace
}  // namespace rtplan::dds
