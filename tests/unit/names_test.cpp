// The core's names and error descriptions: what every surface prints for a status.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "rtplan/plan_status.hpp"
#include "rtplan/reject_reason.hpp"

namespace rtplan {
namespace {

TEST(Names, EveryStatusHasItsOwnName) {
  EXPECT_STREQ(to_string(PlanStatus::Ok), "Ok");
  EXPECT_STREQ(to_string(PlanStatus::PathCurvatureTooHigh), "PathCurvatureTooHigh");
  EXPECT_STREQ(to_string(static_cast<PlanStatus>(-100)), "Unknown");
}

TEST(Names, AnErrorIsDescribedWithItsIndexWhenItHasOne) {
  char buf[96];
  EXPECT_STREQ(describe({"reference path curvature exceeds reference.kappa_max at sample", 1234}, buf, sizeof buf),
               "reference path curvature exceeds reference.kappa_max at sample (index 1234)");
  EXPECT_STREQ(describe({"obstacle vertex", 0}, buf, sizeof buf), "obstacle vertex (index 0)");
  EXPECT_STREQ(describe({"ego state is not finite", -1}, buf, sizeof buf), "ego state is not finite");
  EXPECT_STREQ(describe({"big", 2147483647}, buf, sizeof buf), "big (index 2147483647)");
  EXPECT_STREQ(describe({nullptr, 3}, buf, sizeof buf), " (index 3)");
}

TEST(Names, ADescriptionIsCutToTheBufferAndAlwaysTerminated) {
  char buf[12];
  std::memset(buf, 'x', sizeof buf);
  EXPECT_STREQ(describe({"abcdefgh", 42}, buf, sizeof buf), "abcdefgh (i");
  EXPECT_EQ(std::strlen(buf), sizeof buf - 1);
  char one[1] = {'x'};
  EXPECT_STREQ(describe({"abc", 1}, one, sizeof one), "");
  EXPECT_EQ(describe({"abc", 1}, nullptr, 0), nullptr);
}

}  // namespace
}  // namespace rtplan
