#pragma once
/// A candidate trajectory: one longitudinal and one lateral profile of the same tau,
/// combined point by point into Cartesian kinematics, then judged and costed.
#include <cstddef>
#include <cstdint>

#include "rtplan/arc_length_lateral.hpp"
#include "rtplan/cost.hpp"
#include "rtplan/feasibility.hpp"
#include "rtplan/goal_cost.hpp"
#include "rtplan/lateral_profiles.hpp"
#include "rtplan/longitudinal_profiles.hpp"
#include "rtplan/obstacle_set.hpp"
#include "rtplan/trajectory.hpp"

namespace rtplan {

/// What the planner keeps of each candidate: its samples, verdict and cost terms.
struct Candidate {
  double tau = 0.0;    ///< end time [s]
  double d_end = 0.0;  ///< lateral end offset [m]
  double v_end = 0.0;  ///< end velocity [m/s]
  CostTerms cost{};    ///< per-term costs; total = +inf when rejected
  RejectReason reason = RejectReason::None;  ///< first violated constraint
  std::uint8_t fail_step = 0;                ///< its step
  std::uint16_t lon = 0;                     ///< longitudinal profile index
  std::uint16_t lat = 0;                     ///< lateral profile index
  bool collision_checked = false;            ///< the collision and road checks ran on it
  std::int16_t obstacle = -1;                ///< obstacle index of a Collision, else -1
};

/// Cartesian kinematics of (lon profile p) x (lat profile q), all points.
void compute_kinematics(const LongitudinalProfiles& lon, std::size_t p, const LateralProfiles& lat,
                        std::size_t q, CandidateKinematics& out);

/// The same for a lateral profile in arc length (low-speed mode and the fallback).
void compute_kinematics(const LongitudinalProfiles& lon, std::size_t p, const ArcLengthLateral& lat,
                        CandidateKinematics& out);

/// Cost terms of a candidate whose kinematics are `k`.
/// What the cost needs besides the candidate: desired speed, step, obstacles, ego size.
struct CostContext {
  double v_des = 0.0;             ///< [m/s]
  double dt = 0.1;                ///< [s]
  const ObstacleSet* obstacles = nullptr;
  double ego_half_length = 0.0;   ///< half the ego footprint's length [m]
  double ego_half_width = 0.0;    ///< half its width [m]
  const PreparedGoal* goal = nullptr;  ///< the cycle's goal region (inactive: no J_goal)
  /// The proximity cost's culling in s per longitudinal profile of this cycle, if made
  /// (without it each candidate makes its own: the same result).
  const ProximityChunks* prox_chunks = nullptr;
};

CostTerms candidate_cost(const LongitudinalProfiles& lon, std::size_t p, const LateralProfiles& lat,
                         std::size_t q, const CandidateKinematics& k, const CostContext& ctx,
                         const CostConfig& config);

/// The same for a lateral profile in arc length.
CostTerms candidate_cost(const LongitudinalProfiles& lon, std::size_t p, const ArcLengthLateral& lat,
                         const CandidateKinematics& k, const CostContext& ctx, const CostConfig& config);

/// The full trajectory (t, x, y, theta, v, a, kappa, s, d) of (p, q) on `path`.
void write_trajectory(const ReferencePath& path, const LongitudinalProfiles& lon, std::size_t p,
                      const LateralProfiles& lat, std::size_t q, double dt, Trajectory& out);
/// The same for a lateral profile in arc length.
void write_trajectory(const ReferencePath& path, const LongitudinalProfiles& lon, std::size_t p,
                      const ArcLengthLateral& lat, double dt, Trajectory& out);

}  // namespace rtplan
