#include "dds/node_core.hpp"

#include "dds/input_readers.hpp"
#include "dds/path_speed_cap.hpp"
#include "sim/init_ladder.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>

namespace rtplan::dds {

CycleStamps stamps_of(const NodeInputs& in) {
  return {in.state ? &in.state->header.stamp : nullptr, in.acceleration ? &in.acceleration->header.stamp : nullptr,
          in.objects ? &in.objects->header.stamp : nullptr, in.goal ? &in.goal->header.stamp : nullptr};
}

NodeCore::NodeCore(const PlannerConfig& base, const StampPolicy& stamps) : base_(base), stamps_(stamps) {
  bind_sequence(trajectory_msg_.points, points_.data(), 0, points_.size());
  static_assert(sizeof(DiagnosticsMsg::rejected) / sizeof(std::uint32_t) == kRejectReasonCount,
                "rtplan_msgs/Diagnostics.rejected has one entry per RejectReason");
}

bool NodeCore::on_reference(const ReferencePathMsg& msg) {
  DecodeError err;
  if (!decode_reference(msg, base_, *reference_, err)) return reject_input(msg.header.stamp, err);
  return accept_reference(msg.header.stamp, "initialised on a new reference path", false);
}

bool NodeCore::on_path(const PathMsg& msg) {
  DecodeError err;
  if (!decode_autoware_path(msg, base_, *reference_, err)) return reject_input(msg.header.stamp, err);
  // Autoware sends its Path every cycle: the same one again needs no new preparation.
  if (have_accepted_ && same_path(*reference_, *accepted_)) {
    describe(msg.header.stamp, PlanStatus::Ok, "the same Autoware Path again: kept", 0.0);
    return true;
  }
  // The Path carries no planner settings: the simulation's ladder finds the reference
  // preparation its centre line needs, from the node's configuration on.
  return accept_reference(msg.header.stamp, "initialised on a new reference path (an Autoware Path)", true);
}

std::size_t NodeCore::unused_paths(const ObjectsMsg& objects) {
  std::size_t n = 0;  // the planner predicts each obstacle along one path: the most confident
  for (std::uint32_t k = 0; k < objects.objects._length; ++k) {
    const std::uint32_t paths = objects.objects._buffer[k].kinematics.predicted_paths._length;
    n += paths > 1 ? paths - 1 : 0;
  }
  return n;
}

void NodeCore::cap_desired_speed(PlannerInput& input) const {
  if (!have_accepted_ || accepted_->speeds.empty()) return;  // only an Autoware Path has speeds
  const PlannerConfig& cfg = planner_->config();
  const double cap = path_speed_cap({accepted_->centre.data(), accepted_->centre.size()},
                                    {accepted_->speeds.data(), accepted_->speeds.size()}, {input.ego.x, input.ego.y},
                                    cfg.pursuit.stop_decel);
  const double wanted = input.desired_speed.value_or(cfg.cost.desired_speed);
  input.desired_speed = std::min(wanted, cap);
}

bool NodeCore::same_path(const ReferenceInput& a, const ReferenceInput& b) {
  const auto equal = [](const auto& x, const auto& y) {
    return x.size() == y.size() && std::equal(x.begin(), x.end(), y.begin(), [](const auto& p, const auto& q) {
             return std::memcmp(&p, &q, sizeof p) == 0;
           });
  };
  return !b.speeds.empty() && equal(a.centre, b.centre) && equal(a.left, b.left) && equal(a.right, b.right) &&
         equal(a.speeds, b.speeds);
}

bool NodeCore::accept_reference(const TimeMsg& stamp, const char* what_ok, bool ladder) {
  ReferenceInput& r = *reference_;
  const PlanStatus st = ladder ? sim::init_with_ladder(*planner_, r.config, {r.centre.data(), r.centre.size()},
                                                       {r.left.data(), r.left.size()}, {r.right.data(), r.right.size()})
                               : init_on(r);
  has_state_ = false;  // a state of the old path is no base for a fallback on the new one
  if (st == PlanStatus::Ok) {
    // A path that replaces another says so, with both ids: a second publisher on the
    // reference topic (a foreign path) is seen in the diagnostics, not only in the drive.
    const std::uint64_t id = reference_digest(*reference_);
    const bool replaced = have_accepted_ && id != reference_id_;
    char changed[200] = "";
    if (replaced)
      std::snprintf(changed, sizeof changed, "reference path changed (%016llx -> %016llx): %s", static_cast<unsigned long long>(reference_id_),
                    static_cast<unsigned long long>(id), what_ok);
    *accepted_ = *reference_;
    have_accepted_ = true;
    reference_id_ = id;
    describe(stamp, st, replaced ? changed : what_ok, 0.0);
    return true;
  }
  char error[128], what[160];
  std::snprintf(what, sizeof what, "%s%s", rtplan::describe(planner_->last_error(), error, sizeof error),
                have_accepted_ ? "; the previous path stays in use" : "");
  describe(stamp, st, what, 0.0);
  // A failed init leaves the planner uninitialised: back to the last accepted path.
  if (have_accepted_) init_on(*accepted_);
  return false;
}

PlanStatus NodeCore::init_on(const ReferenceInput& r) {
  return planner_->init(r.config, {r.centre.data(), r.centre.size()}, {r.left.data(), r.left.size()},
                        {r.right.data(), r.right.size()});
}

bool NodeCore::cycle(const NodeInputs& in) {
  const TimeMsg stamp = in.state != nullptr ? in.state->header.stamp : TimeMsg{};
  ++cycles_;
  inputs_valid_ = false;
  if (!planner_->initialized()) {
    describe(stamp, PlanStatus::NotInitialized, "no reference path yet", 0.0);
    return false;
  }
  DecodeError err;
  PlannerInput input;
  if (in.state == nullptr || !decode_state(*in.state, in.acceleration, input.ego, err)) {
    if (in.state == nullptr) err = {"no ego state", -1};
    return reject_input(stamp, err);
  }
  // The state's own content first, then whether its companions belong to its time.
  if (!check_stamps(stamps_of(in), stamps_, err)) return reject_input(stamp, err);
  // Decoded into the half not in use, so a rejected message leaves the kept goal intact.
  const std::size_t scratch = 1 - kept_goal_;
  if (in.goal != nullptr && (!decode_goal(*in.goal, goal_slices_[scratch], input, err) ||
                             !decode_rules(*in.goal, speed_limits_[scratch], stop_lines_[scratch], input, err)))
    return reject_input(stamp, err);
  std::size_t count = 0;
  const PlannerConfig& cfg = planner_->config();
  if (in.objects != nullptr &&
      !decode_objects(*in.objects, cfg.horizon.dt, cfg.horizon.steps + 1u, {input.ego.x, input.ego.y}, *obstacles_, count, err))
    return reject_input(stamp, err);
  dropped_objects_ = in.objects != nullptr ? in.objects->objects._length - count : 0;
  unused_paths_ = in.objects != nullptr ? unused_paths(*in.objects) : 0;
  input.obstacles = {obstacles_->data(), count};
  cap_desired_speed(input);
  kept_goal_ = scratch;
  inputs_valid_ = true;
  const auto t0 = std::chrono::steady_clock::now();
  const PlanStatus st = planner_->plan(input, *out_);
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  cycle_input_ = input;
  if (is_outcome(st)) {
    last_input_ = input;
    last_obstacles_ = count;
    has_state_ = true;
  }
  return finish_plan(stamp, st, us);
}

bool NodeCore::brake(const TimeMsg& stamp) {
  ++cycles_;
  if (!planner_->initialized() || !has_state_) {
    describe(stamp, PlanStatus::NotInitialized, "stale state: no accepted state to brake from", 0.0);
    diagnostics_.stale_state = true;
    return false;
  }
  PlannerInput input = last_input_;
  input.obstacles = {obstacles_->data(), last_obstacles_};
  const auto t0 = std::chrono::steady_clock::now();
  const PlanStatus st = planner_->brake(input, *out_);
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  const bool ok = finish_plan(stamp, st, us);
  copy_text(diagnostics_.message, sizeof diagnostics_.message, "stale ego state: braking fallback from the last state");
  diagnostics_.stale_state = true;
  return ok;
}

bool NodeCore::finish_plan(const TimeMsg& stamp, PlanStatus st, double cycle_us) {
  char error[128];
  char note[128] = "";
  std::size_t used = 0;
  if (dropped_objects_ > 0)
    used = static_cast<std::size_t>(std::snprintf(note, sizeof note, "%zu objects beyond kMaxObstacles left out (the farthest)", dropped_objects_));
  if (unused_paths_ > 0 && used < sizeof note)
    std::snprintf(note + used, sizeof note - used, "%s%zu less confident predicted paths not used (one per object)",
                  used > 0 ? "; " : "", unused_paths_);
  // A fallback or an emergency says what it is, before the notes on the inputs.
  char what[256];
  if (st == PlanStatus::Fallback)
    std::snprintf(what, sizeof what, "no feasible candidate: braking at %.2f m/s^2%s%s", out_->fallback_decel, note[0] ? "; " : "", note);
  else if (st == PlanStatus::Emergency && out_->collision_obstacle >= 0)
    std::snprintf(what, sizeof what, "no feasible candidate and no safe braking: the trajectory meets obstacle %d at step %d%s%s",
                  static_cast<int>(out_->collision_obstacle), static_cast<int>(out_->collision_step), note[0] ? "; " : "", note);
  else if (st == PlanStatus::Emergency)
    std::snprintf(what, sizeof what, "no feasible candidate and the strongest braking violates a check%s%s", note[0] ? "; " : "", note);
  else if (st == PlanStatus::BudgetExhausted)
    std::snprintf(what, sizeof what, "the work budget ran out: the cheapest free candidate among %u evaluated%s%s",
                  static_cast<unsigned>(out_->evaluations), note[0] ? "; " : "", note);
  else
    std::snprintf(what, sizeof what, "%s", note);
  describe(stamp, st, is_outcome(st) ? what : rtplan::describe(out_->error, error, sizeof error), cycle_us);
  diagnostics_.candidates = out_->candidate_count;
  diagnostics_.feasible = out_->feasible_count;
  for (std::size_t i = 0; i < kRejectReasonCount; ++i) diagnostics_.rejected[i] = out_->rejections[i];
  if (!is_outcome(st)) return false;
  encode_trajectory(out_->trajectory, planner_->config().vehicle.wheelbase, stamp, trajectory_msg_);
  return true;
}

bool NodeCore::reject_input(const TimeMsg& stamp, const DecodeError& err) {
  ++rejected_inputs_;
  char what[128];
  if (err.index >= 0) std::snprintf(what, sizeof what, "rejected input: %s (index %d)", err.what, static_cast<int>(err.index));
  else std::snprintf(what, sizeof what, "rejected input: %s", err.what);
  describe(stamp, PlanStatus::InvalidInput, what, 0.0);
  return false;
}

void NodeCore::describe(const TimeMsg& stamp, PlanStatus st, const char* message, double cycle_us) {
  diagnostics_.header.stamp = stamp;
  diagnostics_.header.frame_id = const_cast<char*>("map");
  diagnostics_.status = static_cast<std::int8_t>(st);
  copy_text(diagnostics_.status_name, sizeof diagnostics_.status_name, to_string(st));
  copy_text(diagnostics_.message, sizeof diagnostics_.message, message);
  diagnostics_.cycle = cycles_;
  diagnostics_.cycle_time_us = cycle_us;
  diagnostics_.candidates = diagnostics_.feasible = 0;
  std::memset(diagnostics_.rejected, 0, sizeof diagnostics_.rejected);
  diagnostics_.stale_state = false;
  diagnostics_.rejected_inputs = rejected_inputs_;
  diagnostics_.reference_id = reference_id_;
}

}  // namespace rtplan::dds
