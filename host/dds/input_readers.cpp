#include "dds/input_readers.hpp"

#include <chrono>
#include <cstdio>

namespace rtplan::dds {
namespace {

template <class Msg>
bool has_stamp(dds_entity_t reader, const TimeMsg& stamp) {
  const Loan<Msg> s(reader, false);
  return s.get() != nullptr && same_stamp(s.get()->header.stamp, stamp);
}

}  // namespace

InputReaders::InputReaders(Participant& pp, const char* path_topic) {
  const TopicNames names;
  const QosSpec latest{1, false}, latched{1, true};
  state = pp.reader(pp.topic(nav_msgs_msg_dds__Odometry__desc, names.state), latest);
  acceleration = pp.reader(pp.topic(geometry_msgs_msg_dds__AccelWithCovarianceStamped__desc, names.acceleration), latest);
  objects = pp.reader(pp.topic(autoware_perception_msgs_msg_dds__PredictedObjects__desc, names.objects), latest);
  goal = pp.reader(pp.topic(rtplan_msgs_msg_dds__Goal__desc, names.goal), latest);
  reference = pp.reader(pp.topic(rtplan_msgs_msg_dds__ReferencePath__desc, names.reference), latched);
  // Volatile: Autoware's behaviour planner publishes its Path volatile, every cycle, and a
  // transient-local reader would not match such a writer (it still matches a latched one).
  path = pp.reader(pp.topic(autoware_planning_msgs_msg_dds__Path__desc, path_topic), latest);
  waitset = dds_create_waitset(pp.id());
  dds_waitset_attach(waitset, dds_create_readcondition(state, DDS_ANY_STATE), state);
  dds_waitset_attach(waitset, dds_create_readcondition(reference, DDS_ANY_STATE), reference);
  dds_waitset_attach(waitset, dds_create_readcondition(path, DDS_ANY_STATE), path);
}

void InputReaders::wait(dds_duration_t timeout) const {
  dds_attach_t triggered[3];
  dds_waitset_wait(waitset, triggered, 3, timeout);
}

void copy_text(char* dst, std::size_t size, const char* src) { std::snprintf(dst, size, "%s", src); }

bool InputReaders::wait_for_stamp(const TimeMsg& stamp, double wait_s, dds_entity_t extra) const {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
  for (;;) {  // one look at least, also with wait_s 0
    if (has_stamp<AccelMsg>(acceleration, stamp) && has_stamp<ObjectsMsg>(objects, stamp) && has_stamp<GoalMsg>(goal, stamp) &&
        (extra == 0 || has_stamp<TrajectoryMsg>(extra, stamp)))
      return true;
    if (std::chrono::steady_clock::now() >= until) return false;
    dds_sleepfor(DDS_USECS(50));
  }
}

}  // namespace rtplan::dds
