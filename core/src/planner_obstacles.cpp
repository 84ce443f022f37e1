/// The planner's step 6: how far any candidate reaches, and the obstacles within that reach.
#include "rtplan/planner.hpp"

#include <cmath>

namespace rtplan {

double Planner::ego_reach(bool with_candidates) const {
  // The Cartesian path length of any candidate (and of the fallback, which stays within
  // the longest profile) bounds how far the ego gets from its start: v = s_dot h with
  // h <= q + |d'|, so length <= (1 + kappa_r,max D) (s_N - s_0) + sum |d_i - d_{i-1}|.
  // Without candidates (brake), the fallback alone: it never gets faster than s_dot after
  // its first step, whose acceleration is at most the start's.
  const double horizon = config_.horizon.dt * static_cast<double>(config_.horizon.steps);
  double ds_max = with_candidates ? 0.0 : std::fabs(start_.s_dot) * horizon + std::fmax(0.0, start_.s_ddot) * horizon * horizon;
  const std::size_t lon_count = with_candidates ? lon_.count : 0;
  const std::size_t lat_count = with_candidates ? lat_.count : 0;
  for (std::size_t p = 0; p < lon_count; ++p) ds_max = std::fmax(ds_max, lon_.s[p][lon_.points - 1] - lon_.s[p][0]);
  double d_max = std::fabs(start_.d), lateral = 0.0;
  for (std::size_t q = 0; q < lat_count; ++q) lateral = lat_.travel[q] > lateral ? lat_.travel[q] : lateral;
  // Finite offsets: no fmax (a library call). Step 0 is the start's |d| for every profile.
  for (std::size_t i = 0; lat_count > 0 && i < lat_.points; ++i)
    d_max = lat_.d_abs_max[i] > d_max ? lat_.d_abs_max[i] : d_max;
  // Low-speed mode: d(s) from d_0 to a sample within the distance driven (at least
  // kLowSpeedMinSpan); the start slope and curvature add at most |d'_0| S + |d''_0| S^2.
  const double span = std::fmax(ds_max, kLowSpeedMinSpan);
  const double slope_share = std::fabs(start_.d_prime) * span + std::fabs(start_.d_pprime) * span * span;
  if (with_candidates && low_speed_)
    for (const double d_end : samples_.d) {
      lateral = std::fmax(lateral, std::fabs(d_end - start_.d) + slope_share);
      d_max = std::fmax(d_max, std::fabs(d_end) + slope_share);
    }
  // The fallback settles within its own lateral profile: at most the start's lateral
  // speed for settle_time, or the slope's share, counted generously.
  lateral += std::fabs(start_.d_dot) * config_.fallback.settle_time + std::fabs(start_.d_ddot) * config_.fallback.settle_time +
             slope_share;
  const double ego_radius = std::sqrt(footprint_.half_length * footprint_.half_length + footprint_.half_width * footprint_.half_width);
  return (1.0 + config_.reference.kappa_max * d_max) * ds_max + lateral + ego_radius + config_.cost.prox_distance + 1.0;
}

void Planner::prepare_obstacles(const PlannerInput& input) {
  reach_ = input.obstacles.empty() ? 0.0 : ego_reach(true);
  obstacles_.prepare(input.obstacles, config_.horizon.steps + 1, config_.horizon.dt, path_, {input.ego.x, input.ego.y},
                     reach_);
  // The proximity cost's culling in s, once per longitudinal profile: its candidates share it.
  if (obstacles_.relevant_count > 0 && config_.cost.w_prox > 0.0)
    prox_chunks_.reset(lon_.count);  // filled per profile on first use (evaluate_one)
}

}  // namespace rtplan
