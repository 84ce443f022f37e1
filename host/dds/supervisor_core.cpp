#include "dds/supervisor_core.hpp"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "dds/input_readers.hpp"

namespace rtplan::dds {

SupervisorCore::SupervisorCore(const PlannerConfig& planner, const SupervisorConfig& config)
    : node_(planner), primary_points_(kMaxPrimaryPoints) {
  if (supervisor_->init(config) != PlanStatus::Ok) throw std::invalid_argument(supervisor_->last_error().what);
  bind_sequence(active_.points, active_points_.data(), 0, active_points_.size());
  write_status({}, {}, to_string(SupervisorReason::Start), 0.0);
}

bool SupervisorCore::on_reference(const ReferencePathMsg& msg) { return started_on(node_.on_reference(msg), msg.header.stamp); }

bool SupervisorCore::on_path(const PathMsg& msg) {
  // Autoware sends its Path every cycle, moving along with the car: an update of the drive,
  // not a new one, so the state machine (and its hysteresis) goes on.
  const bool ok = node_.on_path(msg);
  write_status(msg.header.stamp, {}, node_.diagnostics().message, 0.0);
  return ok;
}

bool SupervisorCore::started_on(bool accepted, const TimeMsg& stamp) {
  if (accepted) supervisor_->reset();  // a new route starts a new drive
  write_status(stamp, {}, node_.diagnostics().message, 0.0);
  return accepted;
}

bool SupervisorCore::cycle(const NodeInputs& in, const TrajectoryMsg* primary, double age) {
  const auto t0 = std::chrono::steady_clock::now();
  const TimeMsg stamp = in.state != nullptr ? in.state->header.stamp : TimeMsg{};
  // 1. rtplan's own plan; this also decodes and checks the cycle's inputs.
  node_.cycle(in);
  if (!node_.inputs_valid()) {  // no trustworthy state: nothing can be verified or chosen
    write_status(stamp, {VerifyCheck::None, -1, -1}, node_.diagnostics().message, 0.0);
    return false;
  }
  // 2. The primary as received (any length; what does not fit is a Shape failure).
  PrimaryTrajectory p{primary != nullptr, {}, age};
  if (primary != nullptr) {
    const auto n = convert_trajectory_points(*primary, node_.planner().config().vehicle.wheelbase, primary_points_);
    p.points = {primary_points_.data(), n.value_or(0)};
  }
  // 3. The core's decision.
  supervisor_->cycle(node_.planner(), node_.cycle_input(), node_.output(), p, from_time(stamp), *out_);
  // 4. The active trajectory as a message, and the status.
  const SupervisorOutput& d = *out_;
  const bool publish = d.active != ActiveSource::None;
  if (publish) encode_trajectory(d.trajectory, node_.planner().config().vehicle.wheelbase, stamp, active_);
  char reason[128];
  if (d.reason == SupervisorReason::PrimaryFailed)
    std::snprintf(reason, sizeof reason, "primary failed %s at point %d", to_string(d.reason_check.failed),
                  static_cast<int>(d.reason_check.index));
  else
    std::snprintf(reason, sizeof reason, "%s", to_string(d.reason));
  write_status(stamp, d.primary_check, reason,
               std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  return publish;
}

void SupervisorCore::write_status(const TimeMsg& stamp, const VerifyResult& v, const char* reason, double cycle_us) {
  const SupervisorOutput& d = *out_;
  status_.header.stamp = stamp;
  status_.header.frame_id = const_cast<char*>("map");
  status_.state = static_cast<std::uint8_t>(supervisor_->state());
  copy_text(status_.state_name, sizeof status_.state_name, to_string(supervisor_->state()));
  copy_text(status_.reason, sizeof status_.reason, reason);
  status_.primary_check = static_cast<std::uint8_t>(v.failed);
  copy_text(status_.primary_check_name, sizeof status_.primary_check_name, to_string(v.failed));
  status_.primary_index = v.index;
  status_.rtplan_status = node_.diagnostics().status;
  status_.cycle = d.cycles;
  status_.switches = d.switches;
  status_.primary_failures = d.primary_failures;
  status_.cycle_time_us = cycle_us;
}

}  // namespace rtplan::dds
