#pragma once

#include <cmath>
#include <cstdint>

namespace hypark {

/// Seeded pseudo-random numbers (SplitMix64, Steele et al. 2014). Written out
/// rather than taken from <random> because the standard distributions differ
/// between library implementations: the same seed must give the same plan
/// everywhere.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(next() >> 11) * 0x1.0p-53); }
  /// Standard normal, by Box–Muller from two uniforms (the same seed gives the
  /// same value wherever the math library is the same, as for uniform's users).
  double normal() {
    const double u1 = 1.0 - uniform(0.0, 1.0);  // (0, 1]: log(0) never taken
    const double u2 = uniform(0.0, 1.0);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  std::uint64_t state_;
};

}  // namespace hypark
