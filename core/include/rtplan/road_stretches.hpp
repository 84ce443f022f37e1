#pragma once
/// The road's quick-check look-ups along one longitudinal profile, one per step
/// (Road::stretch_at for footprints within d_max of the path: the largest |d| of the
/// lateral profiles at that step), made on first use and shared by the candidates of that
/// profile; and the quick check of a whole candidate against them in one vectorised pass.
/// Structure of arrays; the flags are doubles (0 or 1) so the pass vectorises.
#include <cstddef>

#include "rtplan/capacity.hpp"
#include "rtplan/road.hpp"

namespace rtplan {

/// Road look-ups per step of one longitudinal profile.
struct RoadStretches {
  double d_max[kMaxPoints] = {};  ///< the offsets each step's look-up holds for [m]
  double valid[kMaxPoints] = {};  ///< 1 where the look-up settles footprints, else 0
  double kappa[kMaxPoints] = {};  ///< RoadStretch::kappa per step [1/m]
  double left[kMaxPoints] = {};   ///< RoadStretch::left per step [m]
  double right[kMaxPoints] = {};  ///< RoadStretch::right per step [m]
  bool ready[kMaxPoints] = {};    ///< step i's look-up is made

  /// Forgets the look-ups (a new profile) and keeps the bounds d_max[0..n) [m].
  void reset(const double* d_max_per_step, std::size_t n);
  /// Makes the look-ups of the steps [0, n) not made yet, at the profile's arc lengths s
  /// [m], for footprints of these half extents [m].
  void make(const Road& road, const double* s, std::size_t n, double half_length, double half_width);
  /// sure[i] = 1 where Road::stretch_contains holds for the footprint at step i (offset
  /// d[i], heading rel_sin[i], rel_cos[i] relative to the path), else 0: the same
  /// arithmetic, for every step at once. The look-ups of [0, n) must be made. The arrays
  /// are a profile's length (kMaxPoints): the pass may run on to whole vectors.
  void contain(std::size_t n, const double* d, const double* rel_sin, const double* rel_cos, double half_length,
               double half_width, double tolerance, double* sure) const;
};

}  // namespace rtplan
