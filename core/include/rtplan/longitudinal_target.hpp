#pragma once
/// The optional arrival target of a planning cycle.

namespace rtplan {

/// Arrive at arc length s inside a time window with speed v (Werling's stopping / merging
/// mode): `plan` adds up to kMaxTargetProfiles quintic profiles that end exactly there at
/// steps in the window, and J_target for every candidate. Inactive when the window lies
/// beyond the horizon. Given as an optional (PlannerInput::target, Pursuit::target).
struct LongitudinalTarget {
  double s = 0.0;     ///< target arc length on the reference path [m]
  double t_lo = 0.0;  ///< earliest arrival, from now [s]
  double t_hi = 0.0;  ///< latest arrival, from now [s]
  double v = 0.0;     ///< speed at arrival [m/s]
};

}  // namespace rtplan
