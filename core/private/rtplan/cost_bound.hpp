#pragma once
/// A lower bound of a candidate's cost from its two 1-D profiles alone, before its
/// kinematics are computed: the lazy selection evaluates candidates in the order of their
/// bounds and stops once the cheapest free one costs less than the next bound (Apollo's
/// lattice planner orders its pairs by cost the same way). The bound never exceeds the
/// cost `candidate_cost` computes, rounding included: the terms the profiles fix (J_ref,
/// the jerks, J_target) are the very numbers the cost adds, J_vel is bounded below from the
/// speed's range, the other terms are >= 0, and the sum is shrunk by kCostBoundShrink.
#include <cstddef>

#include "rtplan/lateral_profiles.hpp"
#include "rtplan/longitudinal_profiles.hpp"
#include "rtplan/planner_config.hpp"

namespace rtplan {

/// The bound's share: it is multiplied by 1 - this, far more than the relative rounding
/// error of summing a candidate's terms (about kMaxPoints ulps) [-].
inline constexpr double kCostBoundShrink = 1e-9;
/// Each point's speed error is shrunk by this times v_max, far more than the rounding
/// error of the speed and of its bounds (a few ulps of v_max / q_min) [-].
inline constexpr double kSpeedBoundSlack = 1e-9;

/// What the bound needs besides the profiles.
struct CostBoundContext {
  double v_des = 0.0;       ///< the desired speed of J_vel [m/s]
  double speed_slack = 0.0;  ///< kSpeedBoundSlack * v_max [m/s]
  int exponent = 2;         ///< p of J_vel [-]
};

/// Lower bound of J_vel = sum |v_i - v_des|^p over n points: with q = 1 - kappa_r d and
/// h = sqrt(q^2 + d'^2), v = s_dot h lies in [s_dot (1 - |kappa_r d|), s_dot (1 + |kappa_r d|)
/// + |d_dot|] (h >= q for q > 0, h <= |q| + |d'|, s_dot |d'| <= |d_dot|); the distance of
/// v_des from that interval, less `slack`, bounds |v_i - v_des| below. The arrays hold
/// kMaxPoints entries (a profile's): the last vector may read beyond n.
double speed_cost_bound(const double* s_dot, const double* kappa_r, const double* d, const double* d_dot, std::size_t n,
                        double v_des, double slack, int p);

/// J_vel's bound for (longitudinal profile p) x (lateral profile q).
double pair_speed_bound(const LongitudinalProfiles& lon, std::size_t p, const LateralProfiles& lat, std::size_t q,
                        const CostBoundContext& ctx);

/// J_vel's bound for profile p with any of the lateral profiles: their largest |d| and
/// |d_dot| at each step in place of one profile's (a wider interval, a lower bound).
double envelope_speed_bound(const LongitudinalProfiles& lon, std::size_t p, const LateralProfiles& lat,
                            const CostBoundContext& ctx);

/// Lower bound of the cost of (longitudinal profile p) x (lateral profile q) given a bound
/// of its J_vel (pair_speed_bound or envelope_speed_bound).
double cost_lower_bound(const LongitudinalProfiles& lon, std::size_t p, const LateralProfiles& lat, std::size_t q,
                        double speed_bound, const CostConfig& config);

/// The same in low-speed mode, where the lateral motion d(s) is built per candidate: the
/// longitudinal profile's own terms alone.
double cost_lower_bound(const LongitudinalProfiles& lon, std::size_t p, const CostConfig& config);

}  // namespace rtplan
