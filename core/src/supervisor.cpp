#include "rtplan/supervisor.hpp"

#include <cmath>

namespace rtplan {

PlanStatus Supervisor::init(const SupervisorConfig& config) {
  const auto bad = [this](const char* what) {
    error_ = {what, -1};
    return PlanStatus::InvalidConfig;
  };
  if (config.recover_cycles < 1) return bad("supervisor.recover_cycles is less than 1");
  if (!(std::isfinite(config.fallback_timeout) && config.fallback_timeout >= 0.0))
    return bad("supervisor.fallback_timeout is not finite and >= 0");
  if (!(std::isfinite(config.standstill_speed) && config.standstill_speed >= 0.0))
    return bad("supervisor.standstill_speed is not finite and >= 0");
  config_ = config;
  error_ = {};
  cycles_ = switches_ = 0;
  failures_ = 0;
  reset();
  reason_ = SupervisorReason::Start;
  return PlanStatus::Ok;
}

void Supervisor::reset() {
  state_ = SupervisorState::Normal;
  reason_ = SupervisorReason::NewReference;
  reason_check_ = {};
  passes_ = 0;
  fallback_since_ = 0.0;
}

void Supervisor::cycle(Planner& planner, const PlannerInput& input, const PlannerOutput& own,
                       const PrimaryTrajectory& primary, double now, SupervisorOutput& out) {
  ++cycles_;
  const bool own_ok =
      own.status == PlanStatus::Ok || own.status == PlanStatus::BudgetExhausted || own.status == PlanStatus::Fallback;
  // 1. The primary, resampled onto the check grid and verified against this cycle's input.
  const VerifyResult v = verify_primary(planner, input, primary);
  // 2. The state machine.
  update_state(v.ok(), own_ok, input.ego.v, now, v);
  // 3. The active trajectory (the manoeuvre may still change the state: MrmFailed).
  out.active = select_active(planner, input, own, own_ok, now, out);
  out.state = state_;
  out.reason = reason_;
  out.reason_check = reason_check_;
  out.primary_check = v;
  out.cycles = cycles_;
  out.switches = switches_;
  out.primary_failures = failures_;
}

VerifyResult Supervisor::verify_primary(const Planner& planner, const PlannerInput& input, const PrimaryTrajectory& primary) {
  primary_.clear();
  if (!primary.received) return {VerifyCheck::Stale, -1, -1};
  // Too old to be checked at all: said before the resampling needs a single point of it.
  if (!(primary.age <= config_.tolerances.max_age)) return {VerifyCheck::Stale, -1, -1};
  const HorizonConfig& h = planner.config().horizon;
  const double age = primary.age > 0.0 ? primary.age : 0.0;
  const VerifyResult r = resample_primary(primary.points, age, h.dt, h.steps, config_.tolerances.time_start, primary_);
  if (!r.ok()) return r;
  return planner.verify(primary_, input, primary.age, config_.tolerances);
}

void Supervisor::update_state(bool primary_ok, bool own_ok, double speed, double now, const VerifyResult& v) {
  passes_ = primary_ok ? passes_ + 1 : 0;
  failures_ += primary_ok ? 0 : 1;
  const bool recovered = passes_ >= config_.recover_cycles;
  switch (state_) {
    case SupervisorState::Normal:
      if (!primary_ok)
        switch_to(own_ok ? SupervisorState::Fallback : SupervisorState::MrmOperating, SupervisorReason::PrimaryFailed, now, v);
      break;
    case SupervisorState::Fallback:
      if (recovered) switch_to(SupervisorState::Normal, SupervisorReason::Recovered, now);
      else if (!own_ok) switch_to(SupervisorState::MrmOperating, SupervisorReason::OwnPlanFailed, now);
      else if (now - fallback_since_ > config_.fallback_timeout)
        switch_to(SupervisorState::MrmOperating, SupervisorReason::FallbackTimeout, now);
      break;
    case SupervisorState::MrmOperating:
      if (recovered) switch_to(SupervisorState::Normal, SupervisorReason::Recovered, now);
      else if (speed < config_.standstill_speed) switch_to(SupervisorState::MrmSucceeded, SupervisorReason::StandingStill, now);
      break;
    case SupervisorState::MrmSucceeded:
    case SupervisorState::MrmFailed:
      if (recovered) switch_to(SupervisorState::Normal, SupervisorReason::Recovered, now);
      break;
  }
}

void Supervisor::switch_to(SupervisorState s, SupervisorReason why, double now, VerifyResult check) {
  if (s == state_) return;
  if (s == SupervisorState::Fallback) fallback_since_ = now;
  state_ = s;
  reason_ = why;
  reason_check_ = check;
  ++switches_;
}

ActiveSource Supervisor::select_active(Planner& planner, const PlannerInput& input, const PlannerOutput& own, bool own_ok,
                                       double now, SupervisorOutput& out) {
  out.trajectory.clear();
  if (state_ == SupervisorState::Normal) {
    out.trajectory = primary_;
    return ActiveSource::Primary;
  }
  if (state_ == SupervisorState::Fallback) {
    out.trajectory = own.trajectory;
    return ActiveSource::OwnPlan;
  }
  // The minimal-risk manoeuvre: brake in lane from the current state, collision-checked.
  // Where braking now is not collision-free (Emergency: traffic behind, or beside during an
  // overtake) but rtplan's plan is, that plan is kept until a stop is possible.
  const PlanStatus brake = planner.brake(input, brake_);
  if (!is_outcome(brake)) {
    if (!own_ok) return ActiveSource::None;
    out.trajectory = own.trajectory;
    return ActiveSource::OwnPlan;
  }
  if (brake == PlanStatus::Fallback || state_ == SupervisorState::MrmSucceeded) {
    out.trajectory = brake_.trajectory;
    return ActiveSource::Brake;
  }
  if (own_ok) {
    reason_ = SupervisorReason::BrakeNotCollisionFree;
    reason_check_ = {};
    out.trajectory = own.trajectory;
    return ActiveSource::OwnPlan;
  }
  if (state_ == SupervisorState::MrmOperating) switch_to(SupervisorState::MrmFailed, SupervisorReason::NothingPasses, now);
  out.trajectory = brake_.trajectory;
  return ActiveSource::Brake;
}

}  // namespace rtplan
