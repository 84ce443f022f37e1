#include "dds/supervisor_core.hpp"

#include "dds/input_readers.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace rtplan::dds {

const char* to_string(SupervisorState s) {
  switch (s) {
    case SupervisorState::Normal: return "NORMAL";
    case SupervisorState::Fallback: return "FALLBACK";
    case SupervisorState::MrmOperating: return "MRM_OPERATING";
    case SupervisorState::MrmSucceeded: return "MRM_SUCCEEDED";
    case SupervisorState::MrmFailed: return "MRM_FAILED";
  }
  return "UNKNOWN";
}

SupervisorCore::SupervisorCore(const PlannerConfig& planner, const SupervisorConfig& config) : cfg_(config), node_(planner) {
  bind_sequence(forward_.points, forward_points_.data(), 0, forward_points_.size());
  bind_sequence(own_copy_.points, own_points_.data(), 0, own_points_.size());
}

bool SupervisorCore::on_reference(const ReferencePathMsg& msg) {
  const bool ok = node_.on_reference(msg);
  if (ok) {  // a new route starts a new drive: the state machine starts over
    state_ = SupervisorState::Normal;
    passes_ = 0;
    fallback_since_ = -1.0;
    copy_text(reason_, sizeof reason_, "new reference path");
  }
  write_status(msg.header.stamp, {}, 0.0);
  copy_text(status_.reason, sizeof status_.reason, node_.diagnostics().message);
  return ok;
}

bool SupervisorCore::cycle(const NodeInputs& in, const TrajectoryMsg* primary, double age) {
  const auto t0 = std::chrono::steady_clock::now();
  const TimeMsg stamp = in.state != nullptr ? in.state->header.stamp : TimeMsg{};
  ++cycles_;
  now_ = from_time(stamp);
  // 1. rtplan's own plan; this also decodes and checks the cycle's inputs.
  node_.cycle(in);
  if (!node_.inputs_valid()) {  // no trustworthy state: nothing can be verified or chosen
    write_status(stamp, {VerifyCheck::None, -1, -1}, 0.0);
    copy_text(status_.reason, sizeof status_.reason, node_.diagnostics().message);
    return false;
  }
  const auto own = static_cast<PlanStatus>(node_.diagnostics().status);
  const bool own_ok = own == PlanStatus::Ok || own == PlanStatus::Fallback;
  // 2. The primary, verified against this cycle's state and obstacles.
  const VerifyResult v = verify_primary(primary, age);
  // 3. The state machine, 4. the active trajectory.
  update_state(v.ok(), own_ok, v);
  const bool publish = select_active(stamp, own_ok);
  write_status(stamp, v, std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  return publish;
}

/// Decodes the primary, drops the part that lies in the past (`age`), and verifies the rest.
VerifyResult SupervisorCore::verify_primary(const TrajectoryMsg* primary, double age) {
  if (primary == nullptr) return {VerifyCheck::Stale, -1, -1};
  DecodeError err;
  if (!decode_trajectory(*primary, node_.planner().config().vehicle.wheelbase, *primary_, err))
    return {primary->points._length == 0 || primary->points._length > kMaxPoints ? VerifyCheck::Shape : VerifyCheck::NotFinite,
            err.index, -1};
  if (age > 0.0) {
    std::size_t k = 0;
    while (k + 1 < primary_->size() && (*primary_)[k].t < age - 1e-6) ++k;
    const double t_k = (*primary_)[k].t;
    Trajectory& t = *primary_;
    for (std::size_t i = k; i < t.size(); ++i) t[i - k] = t[i], t[i - k].t -= t_k;
    t.resize(t.size() - k);
  }
  return node_.planner().verify(*primary_, node_.cycle_input(), age, cfg_.tolerances);
}

void SupervisorCore::update_state(bool primary_ok, bool own_ok, const VerifyResult& v) {
  passes_ = primary_ok ? passes_ + 1 : 0;
  failures_ += primary_ok ? 0 : 1;
  const bool recovered = passes_ >= cfg_.recover_cycles;
  char why[128];
  std::snprintf(why, sizeof why, "primary failed %s at point %d", to_string(v.failed), static_cast<int>(v.index));
  switch (state_) {
    case SupervisorState::Normal:
      if (!primary_ok) switch_to(own_ok ? SupervisorState::Fallback : SupervisorState::MrmOperating, why);
      break;
    case SupervisorState::Fallback:
      if (recovered) switch_to(SupervisorState::Normal, "primary passed recover_cycles cycles in a row");
      else if (!own_ok) switch_to(SupervisorState::MrmOperating, "rtplan's own plan is not Ok or Fallback");
      else if (now_ - fallback_since_ > cfg_.fallback_timeout_s) switch_to(SupervisorState::MrmOperating, "fallback_timeout passed");
      break;
    case SupervisorState::MrmOperating:
      if (recovered) switch_to(SupervisorState::Normal, "primary passed recover_cycles cycles in a row");
      else if (node_.cycle_input().ego.v < cfg_.standstill_speed) switch_to(SupervisorState::MrmSucceeded, "standing still");
      break;
    case SupervisorState::MrmSucceeded:
    case SupervisorState::MrmFailed:
      if (recovered) switch_to(SupervisorState::Normal, "primary passed recover_cycles cycles in a row");
      break;
  }
}

void SupervisorCore::switch_to(SupervisorState s, const char* reason) {
  if (s == state_) return;
  if (s == SupervisorState::Fallback) fallback_since_ = now_;
  state_ = s;
  ++switches_;
  copy_text(reason_, sizeof reason_, reason);
}

bool SupervisorCore::select_active(const TimeMsg& stamp, bool own_ok) {
  const double wheelbase = node_.planner().config().vehicle.wheelbase;
  if (state_ == SupervisorState::Normal) {
    encode_trajectory(*primary_, wheelbase, stamp, forward_);  // what was verified, stamped with the cycle
    active_ = &forward_;
    return true;
  }
  if (state_ == SupervisorState::Fallback) {
    active_ = &node_.trajectory();
    return true;
  }
  // The minimal-risk manoeuvre: brake in lane from the current state, collision-checked.
  // Where braking now is not collision-free (Emergency: traffic behind, or beside during
  // an overtake) but rtplan's plan is, that plan is kept until a stop is possible.
  if (own_ok) copy_plan(node_.trajectory(), stamp);
  if (!node_.brake(stamp)) {
    if (!own_ok) return false;
    active_ = &own_copy_;
    return true;
  }
  const bool brake_safe = static_cast<PlanStatus>(node_.diagnostics().status) == PlanStatus::Fallback;
  if (brake_safe || state_ == SupervisorState::MrmSucceeded) {
    active_ = &node_.trajectory();
    return true;
  }
  if (own_ok) {
    copy_text(reason_, sizeof reason_, "braking now is not collision-free: rtplan's plan until a stop is");
    active_ = &own_copy_;
    return true;
  }
  if (state_ == SupervisorState::MrmOperating) switch_to(SupervisorState::MrmFailed, "no braking level and no plan passes every check");
  active_ = &node_.trajectory();
  return true;
}

void SupervisorCore::copy_plan(const TrajectoryMsg& plan, const TimeMsg& stamp) {
  own_copy_ = plan;
  std::copy(plan.points._buffer, plan.points._buffer + plan.points._length, own_points_.begin());
  bind_sequence(own_copy_.points, own_points_.data(), plan.points._length, own_points_.size());
  own_copy_.header.stamp = stamp;
}

void SupervisorCore::write_status(const TimeMsg& stamp, const VerifyResult& v, double cycle_us) {
  status_.header.stamp = stamp;
  status_.header.frame_id = const_cast<char*>("map");
  status_.state = static_cast<std::uint8_t>(state_);
  copy_text(status_.state_name, sizeof status_.state_name, to_string(state_));
  copy_text(status_.reason, sizeof status_.reason, reason_);
  status_.primary_check = static_cast<std::uint8_t>(v.failed);
  copy_text(status_.primary_check_name, sizeof status_.primary_check_name, to_string(v.failed));
  status_.primary_index = v.index;
  status_.rtplan_status = node_.diagnostics().status;
  status_.cycle = cycles_;
  status_.switches = switches_;
  status_.primary_failures = failures_;
  status_.cycle_time_us = cycle_us;
}

}  // namespace rtplan::dds
