#pragma once
/// Exact fingerprints of results for the host-versus-target comparison.
#include <cstdint>
#include <cstring>

#include "rtplan/trajectory.hpp"

namespace rtplan::embedded {

/// The bit pattern of a double.
inline std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

/// FNV-1a over the bit patterns of every state of the trajectory.
inline std::uint64_t trajectory_hash(const Trajectory& t) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const TrajectoryPoint& p = t[i];
    for (double v : {p.t, p.x, p.y, p.theta, p.v, p.a, p.kappa, p.s, p.d}) {
      std::uint64_t b = bits(v);
      for (int k = 0; k < 8; ++k, b >>= 8) h = (h ^ (b & 0xffu)) * 1099511628211ull;
    }
  }
  return h;
}

}  // namespace rtplan::embedded
