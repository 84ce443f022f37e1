#pragma once
/// The readers of the planner's input topics, shared by `rtplan node` and `rtplan supervisor`.
#include "dds/dds_entities.hpp"
#include "dds/ros_messages.hpp"

namespace rtplan::dds {

/// State, acceleration, obstacles and goal (reliable, volatile, keep last 1), the reference
/// path as rtplan_msgs/ReferencePath (transient-local) and as Autoware's Path on `path_topic`
/// (volatile, as Autoware publishes it), and a waitset that wakes on a state or either path.
struct InputReaders {
  explicit InputReaders(Participant& participant, const char* path_topic = TopicNames{}.path);
  dds_entity_t state = 0, acceleration = 0, objects = 0, goal = 0, reference = 0, path = 0, waitset = 0;
  /// Waits up to `timeout` for a state or a reference path.
  void wait(dds_duration_t timeout) const;
  /// Lockstep: polls until acceleration, obstacles and goal (and the trajectory reader
  /// `extra`, when not 0) carry `stamp`, or `wait_s` passed (looks once with 0). False on time-out.
  bool wait_for_stamp(const TimeMsg& stamp, double wait_s, dds_entity_t extra = 0) const;
};

/// Copies `src` into the bounded string `dst` of `size` bytes, truncating.
void copy_text(char* dst, std::size_t size, const char* src);

/// True if the two stamps are equal.
inline bool same_stamp(const TimeMsg& a, const TimeMsg& b) { return a.sec == b.sec && a.nanosec == b.nanosec; }

}  // namespace rtplan::dds
