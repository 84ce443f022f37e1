#pragma once
/// The supervisor of the safety island (the paper's Fig. 1), freestanding: each cycle it
/// verifies the primary planner's trajectory with rtplan's checks, and chooses the active
/// trajectory through a state machine:
///   Normal        the primary passes: it is the active trajectory (as verified: resampled
///                 onto the check grid)
///   Fallback      the primary failed: rtplan's own plan (at once, on the first failure)
///   MrmOperating  rtplan's plan is not Ok or Fallback either, or Fallback lasted
///                 fallback_timeout: braking to a standstill in lane (Planner::brake,
///                 collision-checked); while braking now would not be collision-free but
///                 rtplan's plan is, that plan is followed until a stop is
///   MrmSucceeded  standing still after the manoeuvre
///   MrmFailed     neither a braking level nor rtplan's plan passes every check (the
///                 strongest braking is the active trajectory)
/// Back to Normal only after `recover_cycles` consecutive passing primaries (hysteresis).
/// No heap, no I/O: hosts decode their messages into the plain structs below.
#include <cstdint>
#include <span>

#include "rtplan/planner.hpp"
#include "rtplan/primary_resample.hpp"

namespace rtplan {

/// States of the supervisor (rtplan_msgs/SupervisorStatus.state).
enum class SupervisorState : std::uint8_t { Normal = 0, Fallback, MrmOperating, MrmSucceeded, MrmFailed };

/// Why the state last changed, or why the active trajectory is not the state's usual one.
enum class SupervisorReason : std::uint8_t {
  Start = 0,              ///< no cycle yet
  NewReference,           ///< reset(): a new route starts a new drive
  PrimaryFailed,          ///< the primary failed `SupervisorOutput::reason_check`
  Recovered,              ///< the primary passed recover_cycles cycles in a row
  OwnPlanFailed,          ///< rtplan's own plan is neither Ok nor Fallback
  FallbackTimeout,        ///< Fallback lasted longer than fallback_timeout
  StandingStill,          ///< the manoeuvre brought the car below standstill_speed
  BrakeNotCollisionFree,  ///< braking now is not collision-free: rtplan's plan until a stop is
  NothingPasses,          ///< no braking level and no plan passes every check
};

/// Where the active trajectory comes from.
enum class ActiveSource : std::uint8_t {
  None = 0,  ///< nothing passes and nothing could be computed: publish nothing
  Primary,   ///< the primary's, as verified
  OwnPlan,   ///< rtplan's own plan of this cycle
  Brake,     ///< the minimal-risk manoeuvre (Planner::brake)
};

/// Stable names, e.g. "MRM_OPERATING", "fallback_timeout passed", "Brake".
const char* to_string(SupervisorState s);
const char* to_string(SupervisorReason r);
const char* to_string(ActiveSource a);

/// Settings of the supervisor.
struct SupervisorConfig {
  VerifyTolerances tolerances{};   ///< of the primary's verification
  std::uint32_t recover_cycles = 5;  ///< consecutive passing primaries before Normal again (>= 1)
  double fallback_timeout = 10.0;  ///< Fallback longer than this starts the manoeuvre [s]
  double standstill_speed = 0.1;   ///< below this the manoeuvre succeeded [m/s]
};

/// The primary planner's trajectory of one cycle, as received.
struct PrimaryTrajectory {
  bool received = false;  ///< false: none arrived (verified as Stale)
  /// Its points, times from its own stamp [s], at its own spacing and length (resampled).
  std::span<const TrajectoryPoint> points{};
  double age = 0.0;  ///< the cycle's time minus the primary's stamp [s]
};

/// One supervisor cycle's result.
struct SupervisorOutput {
  SupervisorState state = SupervisorState::Normal;
  SupervisorReason reason = SupervisorReason::Start;
  VerifyResult reason_check{};   ///< the failed check a PrimaryFailed reason refers to
  /// This cycle's verification of the primary. Its index is the received point's for what the
  /// resampling rejects (Shape, NotFinite, Time), else the check grid's (t = index x dt).
  VerifyResult primary_check{};
  ActiveSource active = ActiveSource::None;
  Trajectory trajectory{};       ///< the active trajectory (empty for ActiveSource::None)
  std::uint64_t cycles = 0;      ///< cycles since init
  std::uint64_t switches = 0;    ///< state changes since init
  std::uint32_t primary_failures = 0;  ///< cycles whose primary failed, since init
};

/// The supervisor's decision logic. Holds a braking output of its own; give it static
/// storage like the Planner.
class Supervisor {
public:
  /// Validates `config` (finite, non-negative times and speed, recover_cycles >= 1) and starts
  /// in Normal; InvalidConfig otherwise (`last_error()` says which field).
  PlanStatus init(const SupervisorConfig& config);
  /// A new route is a new drive: Normal again, hysteresis and Fallback timer cleared.
  void reset();
  /// One cycle at time `now` [s]. `planner` is rtplan's own planner on the same reference; it
  /// has planned `own` from `input` this cycle, and brakes from `input` for the manoeuvre.
  /// Writes the state, the reasons and the active trajectory into `out`.
  void cycle(Planner& planner, const PlannerInput& input, const PlannerOutput& own, const PrimaryTrajectory& primary,
             double now, SupervisorOutput& out);

  [[nodiscard]] SupervisorState state() const { return state_; }
  [[nodiscard]] const SupervisorConfig& config() const { return config_; }
  [[nodiscard]] const ErrorDetail& last_error() const { return error_; }

private:
  VerifyResult verify_primary(const Planner& planner, const PlannerInput& input, const PrimaryTrajectory& primary);
  void update_state(bool primary_ok, bool own_ok, double speed, double now, const VerifyResult& v);
  void switch_to(SupervisorState s, SupervisorReason why, double now, VerifyResult check = {});
  ActiveSource select_active(Planner& planner, const PlannerInput& input, const PlannerOutput& own, bool own_ok,
                             double now, SupervisorOutput& out);

  SupervisorConfig config_{};
  ErrorDetail error_{};
  Trajectory primary_{};  ///< the primary as verified (resampled)
  PlannerOutput brake_{};
  SupervisorState state_ = SupervisorState::Normal;
  SupervisorReason reason_ = SupervisorReason::Start;
  VerifyResult reason_check_{};
  std::uint32_t passes_ = 0;      ///< consecutive passing primaries
  double fallback_since_ = 0.0;   ///< when the current Fallback began [s]
  std::uint64_t cycles_ = 0, switches_ = 0;
  std::uint32_t failures_ = 0;
};

}  // namespace rtplan
