#pragma once
// The fuzz targets' view of libFuzzer's bytes: numbers in ranges, sometimes raw bit patterns.
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace rtplan::fuzz {

/// Reads the fuzzer's bytes as numbers; zeros once they run out.
struct ByteReader {
  const std::uint8_t* p;
  std::size_t n;
  std::uint8_t u8() {
    if (n == 0) return 0;
    --n;
    return *p++;
  }
  double unit() { return (256.0 * u8() + u8()) / 65535.0; }
  double range(double lo, double hi) { return lo + (hi - lo) * unit(); }
  double raw() {  // any bit pattern: NaN, infinities, denormals
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits = (bits << 8) | u8();
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }
  /// Usually range(lo, hi); one time in 32 a raw bit pattern.
  double value(double lo, double hi) { return (u8() & 31) == 0 ? raw() : range(lo, hi); }
};

}  // namespace rtplan::fuzz
