#pragma once
/// What `rtplan supervisor` does each cycle, without DDS: decode the messages, let
/// rtplan's own planner plan (NodeCore), and run the core's Supervisor (rtplan/supervisor.hpp:
/// the primary resampled and verified, the state machine, the active trajectory and the
/// minimal-risk stop), then encode its decision. The decisions are the core's alone, the
/// code the safety island runs. Allocates in the constructor only.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "dds/node_core.hpp"
#include "rtplan/supervisor.hpp"

namespace rtplan::dds {

/// The supervisor's message side.
class SupervisorCore {
public:
  SupervisorCore(const PlannerConfig& planner, const SupervisorConfig& config);
  /// (Re)initialises rtplan's planner and, when accepted, starts the state machine over in
  /// NORMAL (a new route is a new drive); status() carries the reference's stamp and result.
  bool on_reference(const ReferencePathMsg& msg);
  /// An Autoware Path (NodeCore::on_path). It comes every cycle as the car moves: the state
  /// machine goes on (only a new rtplan_msgs/ReferencePath starts a new drive).
  bool on_path(const PathMsg& msg);
  /// One cycle: `primary` may be nullptr (none received); `age` [s] = state stamp - its stamp.
  /// True when active() holds a trajectory to publish.
  bool cycle(const NodeInputs& in, const TrajectoryMsg* primary, double age);
  [[nodiscard]] const TrajectoryMsg& active() const { return active_; }
  [[nodiscard]] const SupervisorStatusMsg& status() const { return status_; }
  [[nodiscard]] SupervisorState state() const { return supervisor_->state(); }
  /// The core's decision of the last cycle with valid inputs.
  [[nodiscard]] const SupervisorOutput& decision() const { return *out_; }
  [[nodiscard]] const NodeCore& node() const { return node_; }

private:
  bool started_on(bool accepted, const TimeMsg& stamp);
  void write_status(const TimeMsg& stamp, const VerifyResult& v, const char* reason, double cycle_us);

  NodeCore node_;
  std::unique_ptr<Supervisor> supervisor_ = std::make_unique<Supervisor>();
  std::unique_ptr<SupervisorOutput> out_ = std::make_unique<SupervisorOutput>();
  std::vector<TrajectoryPoint> primary_points_;  ///< the primary as received (kMaxPrimaryPoints)
  std::array<TrajectoryPointMsg, kMaxPoints> active_points_{};
  TrajectoryMsg active_{};
  SupervisorStatusMsg status_{};
};

}  // namespace rtplan::dds
