// Uses the installed rtplan::dds: a goal region through rtplan_msgs/Goal and back.
#include <array>
#include <cstdio>

#include "dds/message_codec.hpp"

int main() {
  std::array<rtplan::GoalSlice, 3> slices{{{-1.0, 1.0}, {-0.5, 1.5}, {0.0, 2.0}}};
  rtplan::PlannerInput in;
  in.desired_speed = 8.0;
  in.goal.slices = slices;
  in.goal.s0 = 40.0;
  in.goal.ds = 0.5;
  in.goal.has_time = false;
  std::array<rtplan::dds::GoalSliceMsg, 3> wire{};
  rtplan::dds::GoalMsg msg{};
  rtplan::dds::encode_goal(in, rtplan::dds::to_time(1.0), wire, msg);
  std::array<rtplan::GoalSlice, 3> back{};
  rtplan::PlannerInput out;
  rtplan::dds::DecodeError err;
  if (!rtplan::dds::decode_goal(msg, back, out, err)) {
    std::printf("decode_goal: %s\n", err.what);
    return 1;
  }
  std::printf("goal: %zu slices from s0 %.1f m, slice 2 [%.1f, %.1f] m, v_des %.1f m/s\n", out.goal.slices.size(), out.goal.s0,
              out.goal.slices[2].d_lo, out.goal.slices[2].d_hi, out.desired_speed);
  return out.goal.slices.size() == 3 && out.goal.slices[2].d_hi == 2.0 ? 0 : 1;
}
