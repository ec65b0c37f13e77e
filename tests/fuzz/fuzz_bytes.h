#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <numbers>

namespace hypark::fuzz {

/// Turns fuzz bytes into numbers. Once the bytes run out every read gives 0,
/// so any input decodes to something.
///
/// Numbers are decoded through a tag byte, so that libFuzzer reaches the
/// interesting values by mutating a few bytes: exact small integers and exact
/// multiples of π/4 (parallel, opposite and perpendicular headings, collinear
/// poses), values a hair away from those, values of a typical scale, and raw
/// doubles (huge, tiny, subnormal, infinite, NaN).
class FuzzBytes {
 public:
  FuzzBytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }

  std::int32_t int32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | byte();
    return static_cast<std::int32_t>(v);
  }

  double rawDouble() {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits = (bits << 8) | byte();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }

  /// A length or coordinate whose usual size is `typical_m`.
  double length(double typical_m) {
    const std::uint8_t tag = byte();
    switch (tag % 8) {
      case 0:
        return rawDouble();
      case 1:
        return static_cast<std::int8_t>(byte());  // exact small integers, 0 included
      case 6:
        return int32() * 1e-12;  // next to zero
      case 7:
        return unit() * 1e9;  // far from the origin
      default:
        return unit() * typical_m * std::pow(10.0, (tag % 8) - 3);  // 0.1x .. 100x typical
    }
  }

  /// In [-half_range, half_range): for values that must stay in a box.
  double within(double half_range) { return unit() * half_range; }

  /// An angle in radians (not normalised).
  double angle() {
    constexpr double kQuarter = std::numbers::pi / 4;
    const std::uint8_t tag = byte();
    switch (tag % 4) {
      case 0:
        return rawDouble();
      case 1:
        return static_cast<std::int8_t>(byte()) * kQuarter;
      case 2:
        return static_cast<std::int8_t>(byte()) * kQuarter + int32() * 1e-15;
      default:
        return unit() * std::numbers::pi;
    }
  }

 private:
  /// In [-1, 1).
  double unit() { return int32() / 2147483648.0; }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_{0};
};

}  // namespace hypark::fuzz
