#include "dds/stamp_check.hpp"

namespace rtplan::dds {
namespace {

bool fail(DecodeError& err, const char* what) {
  err = {what, -1};
  return false;
}

/// One companion against the state's time `t` [s].
bool companion(const TimeMsg* stamp, double t, const StampPolicy& p, const char* what_zero, const char* what_ns,
               const char* what_future, const char* what_stale, DecodeError& err) {
  if (stamp == nullptr) return true;
  if (!valid_stamp(*stamp, what_zero, what_ns, err)) return false;
  const double c = from_time(*stamp);
  if (c > t + p.future_tolerance_s) return fail(err, what_future);
  if (c < t - p.max_age_s) return fail(err, what_stale);
  return true;
}

}  // namespace

bool valid_stamp(const TimeMsg& t, const char* what_zero, const char* what_ns, DecodeError& err) {
  if (t.nanosec >= 1000000000u) return fail(err, what_ns);
  if (t.sec == 0 && t.nanosec == 0) return fail(err, what_zero);
  return true;
}

bool check_stamps(const CycleStamps& s, const StampPolicy& p, DecodeError& err) {
  if (s.state == nullptr) return true;
  // 1. The state: well-formed, then against the node's clock if it has one.
  if (!valid_stamp(*s.state, "state.header.stamp is zero (not set)", "state.header.stamp.nanosec is 1e9 or more", err))
    return false;
  const double t = from_time(*s.state);
  if (p.clock != nullptr) {
    const double now = p.clock();
    if (t > now + p.future_tolerance_s) return fail(err, "state.header.stamp is in the future by the node's clock");
    if (t < now - p.max_age_s) return fail(err, "state.header.stamp is stale by the node's clock (older than max_age)");
  }
  // 2. Its companions against it.
  return companion(s.acceleration, t, p, "acceleration.header.stamp is zero (not set)",
                   "acceleration.header.stamp.nanosec is 1e9 or more", "acceleration.header.stamp is after the state's",
                   "acceleration.header.stamp is older than the state's by more than max_age", err) &&
         companion(s.objects, t, p, "objects.header.stamp is zero (not set)", "objects.header.stamp.nanosec is 1e9 or more",
                   "objects.header.stamp is after the state's", "objects.header.stamp is older than the state's by more than max_age",
                   err) &&
         companion(s.goal, t, p, "goal.header.stamp is zero (not set)", "goal.header.stamp.nanosec is 1e9 or more",
                   "goal.header.stamp is after the state's", "goal.header.stamp is older than the state's by more than max_age", err);
}

bool companion_too_old(const CycleStamps& s, const StampPolicy& p) {
  if (s.state == nullptr) return false;
  const double t = from_time(*s.state);
  for (const TimeMsg* c : {s.acceleration, s.objects, s.goal})
    if (c != nullptr && from_time(*c) < t - p.max_age_s) return true;
  return false;
}

}  // namespace rtplan::dds
