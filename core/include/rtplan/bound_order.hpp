#pragma once
/// The candidates still to evaluate, least cost bound first: a binary min-heap of indices
/// over a fixed array (no allocation), ordered by (bound, index) so that the order is the
/// same on every target. A pending candidate's bound is its cost.total until it is
/// evaluated (Planner's lazy selection). A bound starts coarse (cheap, shared by many
/// candidates) and may be refined once: the candidate is then pushed back with the tighter one.
#include <cstddef>
#include <cstdint>

#include "rtplan/candidate.hpp"
#include "rtplan/capacity.hpp"

namespace rtplan {

class BoundOrder {
public:
  /// Empties the order; `candidates` (whose cost.total is the bound) must outlive its use.
  void reset(const Candidate* candidates) {
    candidates_ = candidates;
    size_ = 0;
    for (std::uint32_t& w : refined_) w = 0;
  }
  /// Adds candidate i (before build) [-].
  void add(std::uint16_t i) { heap_[size_++] = i; }
  /// Adds candidate i to the ordered heap again, its bound refined (after pop).
  void push_refined(std::uint16_t i) {
    refined_[i / 32] |= 1u << (i % 32);
    std::size_t k = size_++;
    heap_[k] = i;
    while (k > 0 && before(heap_[k], heap_[(k - 1) / 2])) {
      const std::size_t up = (k - 1) / 2;
      const std::uint16_t t = heap_[k];
      heap_[k] = heap_[up];
      heap_[up] = t;
      k = up;
    }
  }
  /// Candidate i's bound was refined.
  [[nodiscard]] bool refined(std::uint16_t i) const { return (refined_[i / 32] >> (i % 32)) & 1u; }
  /// Orders what was added: O(n).
  void build() {
    for (std::size_t k = size_ / 2; k-- > 0;) sift_down(k);
  }
  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  /// The least bound still to evaluate (the heap is not empty).
  [[nodiscard]] double least_bound() const { return bound(heap_[0]); }
  /// Removes and returns the candidate of the least bound (the heap is not empty).
  std::uint16_t pop() {
    const std::uint16_t top = heap_[0];
    heap_[0] = heap_[--size_];
    sift_down(0);
    return top;
  }
  /// The candidates left, in no particular order.
  [[nodiscard]] const std::uint16_t* left() const { return heap_; }

private:
  [[nodiscard]] double bound(std::uint16_t i) const { return candidates_[i].cost.total; }
  /// a comes before b.
  [[nodiscard]] bool before(std::uint16_t a, std::uint16_t b) const {
    const double ba = bound(a), bb = bound(b);
    return ba < bb || (ba == bb && a < b);
  }
  void sift_down(std::size_t k) {
    for (;;) {
      std::size_t least = k;
      const std::size_t l = 2 * k + 1, r = l + 1;
      if (l < size_ && before(heap_[l], heap_[least])) least = l;
      if (r < size_ && before(heap_[r], heap_[least])) least = r;
      if (least == k) return;
      const std::uint16_t t = heap_[k];
      heap_[k] = heap_[least];
      heap_[least] = t;
      k = least;
    }
  }

  const Candidate* candidates_ = nullptr;
  std::uint16_t heap_[kMaxCandidates] = {};
  std::uint32_t refined_[(kMaxCandidates + 31) / 32] = {};
  std::size_t size_ = 0;
};

}  // namespace rtplan
