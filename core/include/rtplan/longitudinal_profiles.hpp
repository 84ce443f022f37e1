#pragma once
/// The longitudinal 1-D profiles s(t) of one cycle, one per (tau, v_end), sampled once on
/// the time grid together with the reference frame (heading, kappa_r, kappa_r') at
/// s(t_i); positions are not needed to judge a candidate and are evaluated only for the
/// trajectories written out. Structure of arrays: each quantity is contiguous over the
/// points of a profile, so the kernels vectorise.
#include <cstddef>
#include <optional>

#include "rtplan/capacity.hpp"
#include "rtplan/frenet.hpp"
#include "rtplan/longitudinal_target.hpp"
#include "rtplan/reference_path.hpp"
#include "rtplan/reject_reason.hpp"
#include "rtplan/sampler.hpp"

namespace rtplan {

/// Longitudinal profiles p = t_index * v_count + v_index (the grid), then the target
/// profiles; slot kMaxLonProfiles is the fallback.
struct LongitudinalProfiles {
  std::size_t count = 0;   ///< number of profiles
  std::size_t grid_count = 0;  ///< of which (tau, v_end) grid profiles; the rest reach the target
  std::size_t points = 0;  ///< N + 1
  double time[kMaxPoints];  ///< the time grid t_i = i dt [s]
  double s[kMaxLonProfiles + 1][kMaxPoints];          ///< [m]
  double s_dot[kMaxLonProfiles + 1][kMaxPoints];      ///< [m/s]
  double s_ddot[kMaxLonProfiles + 1][kMaxPoints];     ///< [m/s^2]
  double inv_s_dot[kMaxLonProfiles + 1][kMaxPoints];  ///< 1 / max(s_dot, kMinSDot) [s/m]
  double ref_cos[kMaxLonProfiles + 1][kMaxPoints];    ///< reference at s: cos theta_r [-]
  double ref_sin[kMaxLonProfiles + 1][kMaxPoints];    ///< sin theta_r [-]
  double ref_kappa[kMaxLonProfiles + 1][kMaxPoints];  ///< kappa_r [1/m]
  double ref_dkappa[kMaxLonProfiles + 1][kMaxPoints]; ///< kappa_r' [1/m^2]
  double ref_dtheta[kMaxLonProfiles + 1][kMaxPoints]; ///< theta_r(s_i) - theta_r(s_{i-1}); 0 at i = 0 [rad]
  double jerk_cost[kMaxLonProfiles + 1];              ///< int s_dddot^2 dt
  double target_cost[kMaxLonProfiles + 1];            ///< J_target = min over target steps (s_k - s_target)^2 [m^2]
  double target_tau[kMaxTargetProfiles];              ///< arrival time of each target profile [s]
  RejectReason reason[kMaxLonProfiles + 1];           ///< OutsidePath / Velocity or None
  std::uint8_t fail_step[kMaxLonProfiles + 1];        ///< first failing step

  /// Sets the time grid t_i = i dt of `n` points (build does; the braking fallback alone needs it too).
  void set_time_grid(std::size_t n, double dt);
  /// Builds every (tau, v_end) profile from the start state over `points` points, then
  /// the profiles reaching `target`, if any, when it is active within the horizon.
  void build(const FrenetState& start, const SampleSet& samples, const ReferencePath& path,
             std::size_t points, double dt, const std::optional<LongitudinalTarget>& target = {});
  /// Fills profile p from an explicit s(t) (used by the fallback), then samples the path.
  void sample_path(std::size_t p, const ReferencePath& path);
  /// The reference frame of profile p at step i (position left at zero).
  [[nodiscard]] RefPoint frame(std::size_t p, std::size_t i) const {
    return {0.0, 0.0, 0.0, ref_cos[p][i], ref_sin[p][i], ref_kappa[p][i], ref_dkappa[p][i]};
  }
};

}  // namespace rtplan
