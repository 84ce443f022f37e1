#pragma once
/// A lateral profile as a function of arc length, d(s), along one longitudinal profile:
/// Werling's low-speed mode. In the time domain a lateral motion at (nearly) zero speed
/// has no defined heading (d' = d_dot / s_dot), so the car would turn in place; in the
/// arc-length domain the heading theta_r + atan2(d', 1 - kappa_r d) is defined at any
/// speed and changes only as the car moves. Used by the planner below
/// SamplingConfig::low_speed and by the braking fallback.
#include <cstddef>

#include "rtplan/capacity.hpp"
#include "rtplan/frenet.hpp"
#include "rtplan/longitudinal_profiles.hpp"

namespace rtplan {

/// Shortest distance over which a low-speed candidate's lateral motion ends [m]: a car
/// that barely moves in the horizon then barely moves sideways.
inline constexpr double kLowSpeedMinSpan = 3.0;

/// Share of the curvature-rate limit a low-speed lateral motion is planned to use at most:
/// its quintic's peak third derivative assumes a start at rest in d, which the start seldom
/// is [-].
inline constexpr double kLowSpeedRateShare = 0.8;

/// The shortest span [m] over which a quintic to rest moves the car `delta_d` [m] sideways
/// at speeds up to `v` [m/s] within kLowSpeedRateShare of `kappa_dot_max` [1/(m s)]: its
/// curvature rate peaks at 60 |delta_d| v / span^3. A creeping car whose horizon drives
/// only a few metres then moves towards a distant offset over a span longer than the
/// horizon (the next cycle goes on) instead of not at all.
[[nodiscard]] double rate_limited_span(double delta_d, double v, double kappa_dot_max);

/// d(s) sampled at the points s_i of longitudinal profile `lon`, `p`.
struct ArcLengthLateral {
  std::size_t points = 0;          ///< N + 1
  double d[kMaxPoints];            ///< [m]
  double d_prime[kMaxPoints];      ///< d' = dd/ds [-]
  double d_pprime[kMaxPoints];     ///< d'' [1/m]
  double jerk_cost = 0.0;          ///< int d'''(s)^2 ds over the distance driven [1/m^3]
  double ref_cost = 0.0;           ///< J_ref = sum (d_i - d_target)^2 [m^2]

  /// A quintic in s from the start state (d, d', d'') to rest at d_end over `span` metres
  /// [m] (span > 0), evaluated at s_i - s_0 of profile p; beyond `span` it stays at d_end.
  void build(const FrenetState& start, const LongitudinalProfiles& lon, std::size_t p, double d_end, double span,
             double d_target);
  /// The start state continued: d'' stays d''_0 (the steering is held), for a car that
  /// barely moves; heading and curvature stay continuous.
  void hold(const FrenetState& start, const LongitudinalProfiles& lon, std::size_t p, double d_target);
};

}  // namespace rtplan
