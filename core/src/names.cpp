// Name tables of the core's enums (one table beside each enum's values, as in OSQP).
#include "rtplan/plan_status.hpp"
#include "rtplan/reject_reason.hpp"

namespace rtplan {

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Ok: return "Ok";
    case PlanStatus::Fallback: return "Fallback";
    case PlanStatus::Emergency: return "Emergency";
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
    case RejectReason::Count: break;
  }
  return "Unknown";
}

}  // namespace rtplan
