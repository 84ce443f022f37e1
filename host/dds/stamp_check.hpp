#pragma once
/// What the stamps of a cycle's inputs must be. A stamp is never zero (a header nobody set)
/// and its nanoseconds are below 1e9. The companions of a state (acceleration, obstacles,
/// goal) are not from its future (beyond a tolerance) and not stale (older than max_age
/// before it). The state itself is judged by the node's clock when it has one: not from the
/// future, not stale. Without one (simulated time: the stamps are the clock) nothing says
/// how old a state is; a publisher that restarts with earlier stamps is accepted.

#include "dds/message_codec.hpp"

namespace rtplan::dds {

/// Tolerances of the stamp checks (`rtplan node` flags).
struct StampPolicy {
  double future_tolerance_s = 0.5;  ///< a stamp this far after its reference time is from the future [s]
  double max_age_s = 1.0;           ///< a stamp this far before its reference time is stale [s]
  /// The node's clock [s since the epoch]; nullptr: none (the stamps are the time).
  double (*clock)() = nullptr;
};

/// The stamps of one cycle's messages (nullptr: that message is absent).
struct CycleStamps {
  const TimeMsg* state = nullptr;
  const TimeMsg* acceleration = nullptr;
  const TimeMsg* objects = nullptr;
  const TimeMsg* goal = nullptr;
};

/// False, with what is wrong in `err`, when a stamp is unset or malformed.
bool valid_stamp(const TimeMsg& t, const char* what_zero, const char* what_ns, DecodeError& err);
/// False, with `err`, when the cycle's stamps break a rule above.
bool check_stamps(const CycleStamps& s, const StampPolicy& p, DecodeError& err);
/// Whether a companion that is there is older than the state by more than max_age: the
/// cycle would be rejected as stale, although the companion of the state's own time may
/// still be on its way (a lockstep node out of step waits for it).
bool companion_too_old(const CycleStamps& s, const StampPolicy& p);

}  // namespace rtplan::dds
