#pragma once
/// The lateral 1-D profiles d(t) of one cycle, one per (tau, d_end), sampled once on the
/// time grid; structure of arrays like LongitudinalProfiles.
#include <cstddef>

#include "rtplan/capacity.hpp"
#include "rtplan/frenet.hpp"
#include "rtplan/sampler.hpp"

namespace rtplan {

/// Lateral profiles q = t_index * d_count + d_index; slot kMaxLatProfiles is the fallback.
struct LateralProfiles {
  std::size_t count = 0;   ///< number of profiles
  std::size_t points = 0;  ///< N + 1
  double time[kMaxPoints];  ///< the time grid t_i = i dt [s]
  double d[kMaxLatProfiles + 1][kMaxPoints];       ///< [m]
  double d_dot[kMaxLatProfiles + 1][kMaxPoints];   ///< [m/s]
  double d_ddot[kMaxLatProfiles + 1][kMaxPoints];  ///< [m/s^2]
  double jerk_cost[kMaxLatProfiles + 1];           ///< int d_dddot^2 dt
  double ref_cost[kMaxLatProfiles + 1];            ///< J_ref = sum (d_i - d_target)^2
  double travel[kMaxLatProfiles + 1];              ///< sum |d_i - d_{i-1}|, the lateral distance driven [m]
  double d_target = 0.0;                           ///< lateral target of J_ref [m]
  double d_abs_max[kMaxPoints] = {};                 ///< largest |d| of the profiles at step i [m]
  double d_dot_abs_max[kMaxPoints] = {};             ///< largest |d_dot| of the profiles at step i [m/s]

  /// Builds every (tau, d_end) profile from the start state over `points` points.
  void build(const FrenetState& start, const SampleSet& samples, std::size_t points, double dt);
  /// Builds profile q as a quintic from the start state to rest at d_end within tau.
  void build_one(std::size_t q, const FrenetState& start, double d_end, double tau, double dt);
};

}  // namespace rtplan
