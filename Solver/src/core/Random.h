// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A reproducible random source: std::mt19937_64 (whose output sequence the standard fixes) with
// our own mappings to uniform and normal numbers, since the std distributions are
// implementation-defined and would give different networks with different standard libraries.

#include "core/Constants.h"

#include <cmath>
#include <cstdint>
#include <random>

namespace jointmesh::detail {

/// SplitMix64 step: decorrelates nearby seeds (seed, seed + 1, ...) before they seed the engine.
inline std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(SplitMix64(seed)) {}
  /// Uniform in [0, 1), 53 random bits.
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in (0, 1], safe for log.
  double UniformOpenZero() { return 1.0 - Uniform(); }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Standard normal by Box-Muller (one value per call, the sine twin is dropped for simplicity).
  double Normal() {
    const double r = std::sqrt(-2.0 * std::log(UniformOpenZero()));
    return r * std::cos(2.0 * kPi * Uniform());
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace jointmesh::detail
