// Name tables of the core's enums (one table beside each enum's values, as in OSQP).
#include "rtplan/plan_status.hpp"
#include "rtplan/reject_reason.hpp"
#include "rtplan/supervisor.hpp"

namespace rtplan {

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Ok: return "Ok";
    case PlanStatus::Fallback: return "Fallback";
    case PlanStatus::Emergency: return "Emergency";
    case PlanStatus::BudgetExhausted: return "BudgetExhausted";
    case PlanStatus::InvalidInput: return "InvalidInput";
    case PlanStatus::NotInitialized: return "NotInitialized";
    case PlanStatus::InvalidConfig: return "InvalidConfig";
    case PlanStatus::PathTooShort: return "PathTooShort";
    case PlanStatus::PathNotFinite: return "PathNotFinite";
    case PlanStatus::PathSelfIntersecting: return "PathSelfIntersecting";
    case PlanStatus::PathCurvatureTooHigh: return "PathCurvatureTooHigh";
    case PlanStatus::PathCapacity: return "PathCapacity";
    case PlanStatus::OutsideProjectionDomain: return "OutsideProjectionDomain";
    case PlanStatus::Capacity: return "Capacity";
  }
  return "Unknown";
}

const char* to_string(RejectReason r) {
  switch (r) {
    case RejectReason::None: return "None";
    case RejectReason::OutsidePath: return "OutsidePath";
    case RejectReason::Velocity: return "Velocity";
    case RejectReason::Acceleration: return "Acceleration";
    case RejectReason::Curvature: return "Curvature";
    case RejectReason::CurvatureRate: return "CurvatureRate";
    case RejectReason::YawRate: return "YawRate";
    case RejectReason::Collision: return "Collision";
    case RejectReason::OffRoad: return "OffRoad";
    case RejectReason::SpeedLimit: return "SpeedLimit";
    case RejectReason::StopLine: return "StopLine";
    case RejectReason::Pruned: return "Pruned";
    case RejectReason::OverBudget: return "OverBudget";
    case RejectReason::Count: break;
  }
  return "Unknown";
}

namespace {

/// Appends `text` to buf[at..size - 1); returns the new end.
std::size_t append(char* buf, std::size_t size, std::size_t at, const char* text) {
  for (; text != nullptr && *text != '\0' && at + 1 < size; ++text) buf[at++] = *text;
  return at;
}

}  // namespace

char* describe(const ErrorDetail& e, char* buf, std::size_t size) {
  if (buf == nullptr || size == 0) return buf;
  std::size_t at = append(buf, size, 0, e.what);
  if (e.index >= 0) {
    // The digits from the last one back, into the end of a buffer that holds any int32.
    char number[12];
    char* first = number + sizeof number - 1;
    *first = '\0';
    auto v = static_cast<std::uint32_t>(e.index);
    do *--first = static_cast<char>('0' + v % 10);
    while ((v /= 10) > 0);
    at = append(buf, size, at, " (index ");
    at = append(buf, size, at, first);
    at = append(buf, size, at, ")");
  }
  buf[at] = '\0';
  return buf;
}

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

const char* to_string(SupervisorReason r) {
  switch (r) {
    case SupervisorReason::Start: return "start";
    case SupervisorReason::NewReference: return "new reference path";
    case SupervisorReason::PrimaryFailed: return "primary failed";
    case SupervisorReason::Recovered: return "primary passed recover_cycles cycles in a row";
    case SupervisorReason::OwnPlanFailed: return "rtplan's own plan is not Ok or Fallback";
    case SupervisorReason::FallbackTimeout: return "fallback_timeout passed";
    case SupervisorReason::StandingStill: return "standing still";
    case SupervisorReason::BrakeNotCollisionFree: return "braking now is not collision-free: rtplan's plan until a stop is";
    case SupervisorReason::NothingPasses: return "no braking level and no plan passes every check";
  }
  return "unknown";
}

const char* to_string(ActiveSource a) {
  switch (a) {
    case ActiveSource::None: return "None";
    case ActiveSource::Primary: return "Primary";
    case ActiveSource::OwnPlan: return "OwnPlan";
    case ActiveSource::Brake: return "Brake";
  }
  return "unknown";
}

}  // namespace rtplan
