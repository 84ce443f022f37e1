#pragma once
/// Cost terms of a candidate (the paper's J_i) and their weighted sum.
#include <cstddef>
#include <cstdint>

#include "rtplan/capacity.hpp"

#include "rtplan/planner_config.hpp"

namespace rtplan {

struct ObstacleSet;
struct LongitudinalProfiles;

/// Per-term costs of one trajectory over the full horizon, and the weighted total.
struct CostTerms {
  double ref = 0.0;       ///< J_ref = sum d_i^2 [m^2]
  double vel = 0.0;       ///< J_vel = sum |v_i - v_des|^p [(m/s)^p]
  double lat_acc = 0.0;   ///< J_lat = int (kappa v^2)^2 dt [m^2/s^3]
  double lon_acc = 0.0;   ///< J_lon = int a^2 dt [m^2/s^3]
  double lon_jerk = 0.0;  ///< int s_dddot^2 dt [m^2/s^5]
  double lat_jerk = 0.0;  ///< int d_dddot^2 dt [m^2/s^5]; in low-speed mode int d'''(s)^2 ds [1/m^3]
  double prox = 0.0;      ///< J_prox: obstacle proximity [m^2]
  double target = 0.0;    ///< J_target: squared miss of the arrival target [m^2]
  double goal = 0.0;      ///< J_goal: squared miss of the goal region at its best step [m^2]
  // The two flags and the float fill the room of one double, without padding (the terms
  // are compared byte for byte): a candidate is no larger for J_hold and J_stay (the small
  // profile's 384 KiB). J_hold needs no more digits.
  std::uint16_t goal_missed = 0;  ///< 1 if the goal is in the horizon and missed at every step of its window, else 0 [-]
  std::uint16_t goal_left = 0;    ///< J_stay: 1 if the plan leaves the goal the car is in (goal_left), else 0 [-]
  /// J_hold: with the goal's window beyond the horizon, the squared offset outside the
  /// goal at the last step, if that step lies in the goal's stretch (goal_miss) [m^2]
  float goal_hold = 0.0F;
  double total = 0.0;     ///< sum omega_i J_i; +inf for a rejected candidate
};
static_assert(sizeof(CostTerms) == 11 * sizeof(double), "CostTerms has no padding: its bytes are compared");

/// Trapezoidal integral of f_0..f_{n-1} sampled every dt [s].
double trapezoid(const double* f, std::size_t n, double dt);
/// sum_i f_i^2 of n values.
double sum_squares(const double* f, std::size_t n);
/// The weighted sum of the terms with the weights of `config`.
double weighted_total(const CostTerms& terms, const CostConfig& config);
/// J_prox of the Frenet path (s_i, d_i): sum over steps and obstacles of
/// max(0, prox_distance - clearance)^2, the clearance between the two boxes taken as
/// aligned with the path (half extents: the ego's [m], and each obstacle's in `obstacles`),
/// negative where they overlap. Boxes, not bounding circles: a car in the next lane, 3.5 m
/// beside, is 1.8 m clear, not 1.5 m into a circle (a circle's cost for driving beside
/// traffic pushed the ego out of its lane). Obstacles whose s-range is out of reach are skipped.
double proximity_cost(const double* s, const double* d, std::size_t n, const ObstacleSet& obstacles,
                      double ego_half_length, double ego_half_width, double prox_distance);
/// The obstacles a longitudinal profile comes near in s: the proximity cost's culling that
/// depends on s alone, which the profile's candidates share.
struct ProximityNear {
  std::size_t count = 0;                  ///< obstacles near in some chunk
  std::uint16_t index[kMaxObstacles];     ///< their indices, ascending
  /// mask[j]: bit c set where chunk c of the steps (kBroadChunk each) of obstacle index[j]
  /// may add proximity cost as far as s tells (the s ranges come within prox_distance
  /// beyond the half extents).
  std::uint32_t mask[kMaxObstacles];
};
/// The same as above, with the culling in s given: `near` from proximity_chunks for these
/// s (bit for bit the same result, without redoing that part).
double proximity_cost(const double* s, const double* d, std::size_t n, const ObstacleSet& obstacles,
                      double ego_half_length, double ego_half_width, double prox_distance,
                      const ProximityNear& near);
/// The obstacles near the steps s in some chunk, into `out`; an obstacle that is never
/// near, or not relevant, is left out.
void proximity_chunks(const double* s, std::size_t n, const ObstacleSet& obstacles, double ego_half_length,
                      double prox_distance, ProximityNear& out);

/// proximity_chunks of every longitudinal profile of a cycle.
struct ProximityChunks {
  ProximityNear near[kMaxLonProfiles + 1];  ///< [p]: out of proximity_chunks, where ready[p]
  bool ready[kMaxLonProfiles + 1] = {};     ///< near[p] is this cycle's

  /// Fills near[p] for the profiles of `lon` against the prepared `obstacles`.
  void prepare(const LongitudinalProfiles& lon, const ObstacleSet& obstacles, double ego_half_length,
               double prox_distance);
  /// Marks the first `count` profiles' lists stale (new profiles or obstacles).
  void reset(std::size_t count);
  /// Fills near[p] unless it is ready: a cycle that evaluates few candidates (pruning)
  /// culls for their profiles alone.
  void ensure(std::size_t p, const LongitudinalProfiles& lon, const ObstacleSet& obstacles, double ego_half_length,
              double prox_distance);
};
/// In one pass over n points: J_vel = sum |v_i - v_des|^p (integer p in [1, 8]),
/// J_lat = int (kappa v^2)^2 dt and J_lon = int a^2 dt (trapezoidal).
void kinematic_costs(const double* v, const double* a, const double* kappa, std::size_t n, double dt,
                     double v_des, int p, CostTerms& terms);

}  // namespace rtplan
