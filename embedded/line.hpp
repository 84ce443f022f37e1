#pragma once
/// One output line of the scene runner, assembled without printf: newlib's snprintf (the C
/// library of Zephyr's toolchain builds) links malloc, and the runner must link no heap on any
/// target. Fields: text, unsigned and signed decimals, 64-bit words as 16 hex digits.
#include <cstddef>
#include <cstdint>

namespace rtplan::embedded {

class Line {
 public:
  /// Appends text (cut at the line's capacity, like snprintf).
  Line& text(const char* s) {
    while (*s != '\0') put(*s++);
    return *this;
  }
  /// Appends the first n characters of s (a name that is not NUL-terminated).
  Line& text(const char* s, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) put(s[i]);
    return *this;
  }
  /// Appends an unsigned decimal.
  Line& dec(std::uint64_t v) {
    char digits[20];
    std::size_t n = 0;
    do {
      digits[n++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0);
    while (n > 0) put(digits[--n]);
    return *this;
  }
  /// Appends a signed decimal.
  Line& dec_signed(std::int64_t v) {
    if (v >= 0) return dec(static_cast<std::uint64_t>(v));
    put('-');
    return dec(~static_cast<std::uint64_t>(v) + 1);  // |v| without overflow at INT64_MIN
  }
  /// Appends v as 16 lower-case hex digits (the bit pattern of a double, a hash).
  Line& hex(std::uint64_t v) {
    for (int shift = 60; shift >= 0; shift -= 4) put("0123456789abcdef"[(v >> shift) & 0xfu]);
    return *this;
  }
  /// The line so far, NUL-terminated.
  const char* c_str() {
    buf_[size_] = '\0';
    return buf_;
  }

 private:
  static constexpr std::size_t kCapacity = 255;  ///< characters; the replay's longest is ~190
  void put(char c) {
    if (size_ < kCapacity) buf_[size_++] = c;
  }
  char buf_[kCapacity + 1];
  std::size_t size_ = 0;
};

}  // namespace rtplan::embedded
