#pragma once
/// Lockstep with a simulation (`--sync-wait-ms`): how long an ego state waits for the other
/// inputs (acceleration, obstacles, goal; the supervisor's primary) with its stamp.

namespace rtplan::dds {

/// A state waits up to `wait_s` for its companions. A wait that times out says they are
/// not coming in step (a flood of states, a sender that stopped keeping pace): the states
/// after it are planned at once with the latest inputs, until one finds its companions
/// already there, and lockstep resumes. A flood costs one wait, not one per state (it
/// was 200 ms each: 5 plans a second under 6,000 states a second).
class Lockstep {
public:
  /// `wait_s` [s]; 0: no lockstep, every state is planned with the latest inputs.
  explicit Lockstep(double wait_s) : wait_s_(wait_s > 0.0 ? wait_s : 0.0) {}

  /// Whether states wait at all (a lockstep was asked for).
  [[nodiscard]] bool enabled() const { return wait_s_ > 0.0; }
  /// How long the next state may wait for its companions [s]: 0 (one look) while out of step.
  [[nodiscard]] double wait_s() const { return in_step_ ? wait_s_ : 0.0; }
  /// How long a state waits in step [s] (also out of step, for a state whose companions at
  /// hand are too old for it: its own may be in flight).
  [[nodiscard]] double step_wait_s() const { return wait_s_; }
  /// Whether the last state found its companions in time.
  [[nodiscard]] bool in_step() const { return in_step_; }
  /// Records what the wait of the last state found.
  void found(bool companions) { in_step_ = companions; }

private:
  double wait_s_;
  bool in_step_ = true;
};

}  // namespace rtplan::dds
