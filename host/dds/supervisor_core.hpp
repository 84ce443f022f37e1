#pragma once
/// What `rtplan supervisor` does each cycle, without DDS: verify the primary planner's
/// trajectory with rtplan's checks (Planner::verify), keep rtplan's own plan and its
/// braking manoeuvre ready, and choose the active trajectory through a state machine:
///   NORMAL         the primary passes: it is the active trajectory
///   FALLBACK       the primary failed: rtplan's own plan (immediately, on the first failure)
///   MRM_OPERATING  rtplan's plan is not Ok either, or FALLBACK lasted fallback_timeout:
///                  braking to a standstill in lane (Planner::brake, collision-checked);
///                  while braking now would not be collision-free but rtplan's plan is,
///                  that plan is followed until a stop is
///   MRM_SUCCEEDED  standing still after the manoeuvre
///   MRM_FAILED     neither a braking level nor rtplan's plan passes every check (the
///                  strongest braking is published)
/// Back to NORMAL only after `recover_cycles` consecutive passing primaries (hysteresis).
/// Allocates in the constructor only.
#include <array>
#include <cstdint>
#include <memory>

#include "dds/node_core.hpp"

namespace rtplan::dds {

/// States of the supervisor (rtplan_msgs/SupervisorStatus.state).
enum class SupervisorState : std::uint8_t { Normal = 0, Fallback, MrmOperating, MrmSucceeded, MrmFailed };
const char* to_string(SupervisorState s);

/// Settings of the supervisor.
struct SupervisorConfig {
  VerifyTolerances tolerances{};
  int recover_cycles = 5;          ///< consecutive passing primaries before NORMAL again
  double fallback_timeout_s = 10.0;  ///< FALLBACK longer than this starts the manoeuvre [s]
  double standstill_speed = 0.1;   ///< below this the manoeuvre succeeded [m/s]
};

/// The supervisor's decision logic.
class SupervisorCore {
public:
  SupervisorCore(const PlannerConfig& planner, const SupervisorConfig& config);
  /// (Re)initialises rtplan's planner and, when accepted, starts the state machine over in
  /// NORMAL (a new route is a new drive); status() carries the reference's stamp and result.
  bool on_reference(const ReferencePathMsg& msg);
  /// One cycle: `primary` may be nullptr (none received); `age` [s] = state stamp - its stamp.
  /// True when active() holds a trajectory to publish.
  bool cycle(const NodeInputs& in, const TrajectoryMsg* primary, double age);
  [[nodiscard]] const TrajectoryMsg& active() const { return *active_; }
  [[nodiscard]] const SupervisorStatusMsg& status() const { return status_; }
  [[nodiscard]] SupervisorState state() const { return state_; }
  [[nodiscard]] const NodeCore& node() const { return node_; }

private:
  VerifyResult verify_primary(const TrajectoryMsg* primary, double age);
  void update_state(bool primary_ok, bool own_ok, const VerifyResult& v);
  void switch_to(SupervisorState s, const char* reason);
  bool select_active(const TimeMsg& stamp, bool own_ok);
  void copy_plan(const TrajectoryMsg& plan, const TimeMsg& stamp);
  void write_status(const TimeMsg& stamp, const VerifyResult& v, double cycle_us);

  SupervisorConfig cfg_;
  NodeCore node_;
  std::unique_ptr<Trajectory> primary_ = std::make_unique<Trajectory>();
  std::array<TrajectoryPointMsg, kMaxPoints> forward_points_{};
  TrajectoryMsg forward_{};
  std::array<TrajectoryPointMsg, kMaxPoints> own_points_{};
  TrajectoryMsg own_copy_{};  ///< rtplan's plan, kept while the manoeuvre's brake is computed
  const TrajectoryMsg* active_ = &forward_;
  SupervisorStatusMsg status_{};
  SupervisorState state_ = SupervisorState::Normal;
  int passes_ = 0;            ///< consecutive passing primaries
  double fallback_since_ = -1.0;  ///< stamp [s] FALLBACK began, -1 not in it
  double now_ = 0.0;
  std::uint64_t cycles_ = 0, switches_ = 0;
  std::uint32_t failures_ = 0;
  char reason_[128] = "start";
};

}  // namespace rtplan::dds
