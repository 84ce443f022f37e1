#pragma once
/// Fixed-capacity vector (ETL style): storage inline, no heap; `FixedVectorView` erases
/// the capacity so that non-template code can take any FixedVector<T, N>.
#include <array>
#include <cstddef>
#include <span>

namespace rtplan {

/// Capacity-erased view of a FixedVector: size, capacity and element access.
template <typename T>
class FixedVectorView {
public:
  FixedVectorView(T* data, std::size_t* size, std::size_t capacity)
      : data_(data), size_(size), capacity_(capacity) {}
  /// Appends `value`; returns false (and changes nothing) when full.
  bool push_back(const T& value) {
    if (*size_ >= capacity_) return false;
    data_[(*size_)++] = value;
    return true;
  }
  void clear() { *size_ = 0; }
  [[nodiscard]] std::size_t size() const { return *size_; }
  [[nodiscard]] std::size_t capacity() const { return capacity_; }
  [[nodiscard]] bool empty() const { return *size_ == 0; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  [[nodiscard]] std::span<T> span() { return {data_, *size_}; }

private:
  T* data_;
  std::size_t* size_;
  std::size_t capacity_;
};

/// Vector of at most N elements of a default-constructible T, stored inline.
template <typename T, std::size_t N>
class FixedVector {
public:
  /// Appends `value`; returns false (and changes nothing) when full.
  bool push_back(const T& value) {
    if (size_ >= N) return false;
    data_[size_++] = value;
    return true;
  }
  /// Sets the size to `n` (<= N); returns false when n exceeds the capacity.
  bool resize(std::size_t n) {
    if (n > N) return false;
    size_ = n;
    return true;
  }
  void clear() { size_ = 0; }
  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] static constexpr std::size_t capacity() { return N; }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  T& back() { return data_[size_ - 1]; }
  const T& back() const { return data_[size_ - 1]; }
  T* begin() { return data_.data(); }
  T* end() { return data_.data() + size_; }
  const T* begin() const { return data_.data(); }
  const T* end() const { return data_.data() + size_; }
  T* data() { return data_.data(); }
  const T* data() const { return data_.data(); }
  [[nodiscard]] std::span<T> span() { return {data_.data(), size_}; }
  [[nodiscard]] std::span<const T> span() const { return {data_.data(), size_}; }
  /// Capacity-erased view for non-template code.
  FixedVectorView<T> view() { return {data_.data(), &size_, N}; }

private:
  std::array<T, N> data_{};
  std::size_t size_ = 0;
};

}  // namespace rtplan
