#pragma once
/// The ego footprint swept over each step of a candidate, as oriented boxes in closed
/// form: the box along the heading at t_i that encloses the footprints at t_{i-1} and t_i,
/// inflated by the rotation bulge and the sagitta of the curved path between the samples.
/// Structure of arrays over the steps of one chunk, so the kernel vectorises; no corner
/// lists, no loops over vertices.
#include <cstddef>

#include "rtplan/collision_checker.hpp"
#include "rtplan/obstacle_set.hpp"

namespace rtplan {

/// The swept boxes of the steps [first, first + count) of a chunk; the box of step
/// first + j has the heading (g.hx, g.hy) of that step as its axis.
struct SweptFootprints {
  /// Entries: a chunk and room for the kernel to run on to whole vectors of four.
  static constexpr std::size_t kRoom = kBroadChunk + 3;
  std::size_t first = 0;           ///< step of entry 0
  std::size_t count = 0;           ///< entries (those up to kBroadChunk repeat entry 0's circle)
  double cx[kRoom];                ///< centre x [m]
  double cy[kRoom];                ///< centre y [m]
  double half_length[kRoom];       ///< along the heading [m]
  double half_width[kRoom];        ///< across it [m]
  double radius[kRoom];            ///< circumradius [m]

  /// The box of entry j.
  [[nodiscard]] OrientedBox box(const CandidateGeometry& g, std::size_t j) const {
    return {cx[j], cy[j], g.hx[first + j], g.hy[first + j], half_length[j], half_width[j]};
  }
};

/// The swept boxes of the steps [first, last) of `g` (last - first <= kBroadChunk); step 0
/// is the footprint at t_0.
void sweep_footprints(const CandidateGeometry& g, const FootprintSpec& spec, std::size_t first, std::size_t last,
                      SweptFootprints& out);

}  // namespace rtplan
