#pragma once
/// What `rtplan node` does with messages, without DDS: decode, plan, encode. The DDS runner
/// feeds it samples; the in-process wire exchange calls it directly, so both behave the
/// same by construction. Everything is allocated in the constructor: `on_reference`,
/// `cycle` and `brake` do not allocate (tests/dds count it).
#include <array>
#include <cstdint>
#include <memory>

#include "dds/message_codec.hpp"
#include "dds/stamp_check.hpp"
#include "dds/ros_messages.hpp"
#include "rtplan/planner.hpp"

namespace rtplan::dds {

/// The latest sample of each input topic for one cycle (nullptr: none received).
struct NodeInputs {
  const OdometryMsg* state = nullptr;
  const AccelMsg* acceleration = nullptr;
  const ObjectsMsg* objects = nullptr;
  const GoalMsg* goal = nullptr;
};

/// The stamps of `in`'s messages (nullptr where a message is absent).
CycleStamps stamps_of(const NodeInputs& in);

/// Decoding, planning and encoding of the planner node.
class NodeCore {
public:
  /// `base`: the node's configuration (a reference path message may override its reference
  /// settings, horizon step and sampled top speed).
  /// `stamps`: how the inputs' stamps are judged (dds/stamp_check.hpp).
  explicit NodeCore(const PlannerConfig& base, const StampPolicy& stamps = {});

  /// (Re)initialises the planner on a reference path; false (diagnostics say why) keeps
  /// the previous accepted path in use.
  bool on_reference(const ReferencePathMsg& msg);
  /// The same for an Autoware Path (autoware_planning_msgs/Path), which carries no planner
  /// settings: the reference preparation is relaxed as the simulation's is
  /// (sim::init_with_ladder), and the path's velocities cap the desired speed (see
  /// path_speed_cap, braking at pursuit.stop_decel).
  bool on_path(const PathMsg& msg);
  /// One cycle on `in`: true when trajectory() holds a new plan (Ok, Fallback, Emergency).
  /// diagnostics() always describes the cycle.
  bool cycle(const NodeInputs& in);
  /// The braking fallback from the last accepted state, stamped `stamp` (a stale state).
  bool brake(const TimeMsg& stamp);

  [[nodiscard]] const TrajectoryMsg& trajectory() const { return trajectory_msg_; }
  [[nodiscard]] const DiagnosticsMsg& diagnostics() const { return diagnostics_; }
  [[nodiscard]] bool ready() const { return planner_->initialized(); }
  [[nodiscard]] bool has_state() const { return has_state_; }
  /// True if the last cycle's messages decoded (its cycle_input() is this cycle's).
  [[nodiscard]] bool inputs_valid() const { return inputs_valid_; }
  [[nodiscard]] const Planner& planner() const { return *planner_; }
  /// The planner itself, for a caller that brakes with it (the supervisor's manoeuvre).
  [[nodiscard]] Planner& planner() { return *planner_; }
  /// The decoded input of the last cycle whose messages were valid (its obstacles live in
  /// this object, until the next cycle).
  [[nodiscard]] const PlannerInput& cycle_input() const { return cycle_input_; }
  /// The last plan or brake as rtplan's trajectory (valid when cycle or brake returned true).
  [[nodiscard]] const Trajectory& plan() const { return out_->trajectory; }
  /// The last plan's or brake's whole output (its status and trajectory).
  [[nodiscard]] const PlannerOutput& output() const { return *out_; }

private:
  PlanStatus init_on(const ReferenceInput& r);
  /// Initialises on *reference_ (decoded from `stamp`'s message; with `ladder`, relaxing its
  /// preparation as sim::init_with_ladder does), keeps it as accepted.
  bool accept_reference(const TimeMsg& stamp, const char* what, bool ladder);
  /// Predicted paths beyond each object's most confident one (not used).
  static std::size_t unused_paths(const ObjectsMsg& objects);
  /// An Autoware Path's velocities as a cap on the cycle's desired speed (path_speed_cap).
  void cap_desired_speed(PlannerInput& input) const;
  /// True when `a` is the Autoware Path `b` was decoded from (bit for bit).
  static bool same_path(const ReferenceInput& a, const ReferenceInput& b);
  bool reject_input(const TimeMsg& stamp, const DecodeError& err);
  void describe(const TimeMsg& stamp, PlanStatus st, const char* message, double cycle_us);
  bool finish_plan(const TimeMsg& stamp, PlanStatus st, double cycle_us);

  PlannerConfig base_;
  StampPolicy stamps_;
  std::unique_ptr<Planner> planner_ = std::make_unique<Planner>();
  std::unique_ptr<PlannerOutput> out_ = std::make_unique<PlannerOutput>();
  std::unique_ptr<ReferenceInput> reference_ = std::make_unique<ReferenceInput>();
  std::unique_ptr<ReferenceInput> accepted_ = std::make_unique<ReferenceInput>();  ///< the last path init accepted
  bool have_accepted_ = false;
  std::uint64_t reference_id_ = 0;  ///< reference_digest of *accepted_ (Diagnostics.reference_id), 0: none
  std::unique_ptr<std::array<Obstacle, kMaxObstacles>> obstacles_ = std::make_unique<std::array<Obstacle, kMaxObstacles>>();
  std::array<TrajectoryPointMsg, kMaxPoints> points_{};
  TrajectoryMsg trajectory_msg_{};
  DiagnosticsMsg diagnostics_{};
  PlannerInput last_input_{};   ///< of the last cycle that planned: the stale fallback's start
  PlannerInput cycle_input_{};  ///< of the last cycle with valid messages
  std::size_t last_obstacles_ = 0;
  std::size_t dropped_objects_ = 0;  ///< this cycle's objects beyond kMaxObstacles, left out
  std::size_t unused_paths_ = 0;     ///< this cycle's predicted paths beyond each object's most confident
  /// The goal region's slices: decoded into the scratch half, kept once the cycle's
  /// messages are all valid (last_input_ and cycle_input_ refer to the kept half).
  std::array<std::array<GoalSlice, kMaxGoalSlices>, 2> goal_slices_{};
  std::array<std::array<SpeedLimit, kMaxSpeedLimits>, 2> speed_limits_{};  ///< the rules' limits, kept as the slices
  std::array<std::array<StopLine, kMaxStopLines>, 2> stop_lines_{};       ///< the rules' stop lines, kept as the slices
  std::size_t kept_goal_ = 0;
  bool has_state_ = false;
  bool inputs_valid_ = false;
  std::uint64_t cycles_ = 0;
  std::uint32_t rejected_inputs_ = 0;
};

}  // namespace rtplan::dds
