// DiagnosticArrayBuffer: rtplan's diagnostics as diagnostic_msgs/DiagnosticArray.
#include <gtest/gtest.h>

#include <string>

#include "dds/diagnostic_array.hpp"
#include "dds/input_readers.hpp"

namespace rtplan::dds {
namespace {

std::string value(const DiagnosticStatusMsg& s, const std::string& key) {
  for (std::uint32_t i = 0; i < s.values._length; ++i)
    if (key == s.values._buffer[i].key) return s.values._buffer[i].value;
  return "<missing>";
}

TEST(DiagnosticArray, LevelMessageAndValuesFollowTheCycle) {
  DiagnosticArrayBuffer buf("rtplan: planner");
  DiagnosticsMsg d{};
  d.header.stamp = {12, 500};
  d.status = 0;
  copy_text(d.status_name, sizeof d.status_name, "Ok");
  d.cycle = 7;
  d.cycle_time_us = 321.25;
  d.candidates = 336;
  d.feasible = 120;
  d.rejected[static_cast<std::size_t>(RejectReason::Collision)] = 44;
  buf.fill(d);
  ASSERT_EQ(buf.msg().status._length, 1u);
  const DiagnosticStatusMsg& s = buf.msg().status._buffer[0];
  EXPECT_EQ(s.level, kDiagOk);
  EXPECT_STREQ(s.name, "rtplan: planner");
  EXPECT_STREQ(s.message, "Ok");  // no message: the status name
  EXPECT_EQ(buf.msg().header.stamp.sec, 12);
  EXPECT_EQ(value(s, "cycle"), "7");
  EXPECT_EQ(value(s, "cycle_time_us"), "321.2");
  EXPECT_EQ(value(s, "candidates"), "336");
  EXPECT_EQ(value(s, std::string("rejected_") + to_string(RejectReason::Collision)), "44");
  EXPECT_EQ(value(s, "stale_state"), "false");

  d.status = 1;  // Fallback
  copy_text(d.message, sizeof d.message, "no feasible candidate: braking at 3.00 m/s^2");
  buf.fill(d);
  EXPECT_EQ(s.level, kDiagWarn);
  EXPECT_STREQ(s.message, "no feasible candidate: braking at 3.00 m/s^2");
  d.status = 2;  // Emergency
  buf.fill(d);
  EXPECT_EQ(s.level, kDiagError);
  d.status = -1;  // an error: InvalidInput
  buf.fill(d);
  EXPECT_EQ(s.level, kDiagError);
  d.status = 0;
  d.stale_state = true;
  buf.fill(d);
  EXPECT_EQ(s.level, kDiagWarn);
  EXPECT_EQ(value(s, "stale_state"), "true");
}

}  // namespace
}  // namespace rtplan::dds
