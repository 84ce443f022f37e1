#pragma once
/// The trip count of a per-point kernel: n rounded up to whole vectors of four doubles
/// (one AVX2 register, two SSE2 or NEON ones) where the arrays have room for them, so the
/// loop runs no scalar tail. The points beyond n compute values nobody reads (the arrays
/// are members, set at construction, or written by the same kernel first); where there is
/// no room (kMaxPoints itself not a multiple of four, as in the embedded profile) the count
/// stays n.
#include <cstddef>

#include "rtplan/capacity.hpp"

namespace rtplan {

/// Points a kernel over the points first..n-1 of arrays of `room` entries may run to [-].
constexpr std::size_t vector_count(std::size_t n, std::size_t first = 0, std::size_t room = kMaxPoints) {
  const std::size_t up = first + (n - first + 3) / 4 * 4;
  return n > first && up <= room ? up : n;
}

}  // namespace rtplan
