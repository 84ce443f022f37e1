#pragma once
/// The planner's output trajectory xi_t: N + 1 states on the time grid t_i = i dt.
#include "rtplan/capacity.hpp"
#include "rtplan/fixed_vector.hpp"

namespace rtplan {

/// One state of a trajectory, in both frames.
struct TrajectoryPoint {
  double t = 0.0;      ///< time since the cycle start [s]
  double x = 0.0;      ///< [m]
  double y = 0.0;      ///< [m]
  double theta = 0.0;  ///< heading, wrapped to (-pi, pi] [rad]
  double v = 0.0;      ///< speed [m/s]
  double a = 0.0;      ///< tangential acceleration [m/s^2]
  double kappa = 0.0;  ///< curvature [1/m]
  double s = 0.0;      ///< arc length along the reference path [m]
  double d = 0.0;      ///< lateral offset from the reference path [m]
};

/// A trajectory of at most kMaxPoints states.
using Trajectory = FixedVector<TrajectoryPoint, kMaxPoints>;

}  // namespace rtplan
