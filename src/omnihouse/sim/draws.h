// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <cstdint>
#include <cmath>
#include <optional>
#include <random>

namespace omnihouse::sim {

// Uniform draws from std::mt19937's raw 32-bit output, which the standard fixes bit for bit; the
// std::uniform_*_distribution mappings differ between standard libraries. Shared by the room
// generator and the room realism (internal to sim/), so that a seed gives the same room anywhere.
class Draws {
 public:
  explicit Draws(unsigned seed) : engine_(seed) {}

  // Uniform integer in [lo, hi] by multiply-shift (bias below 2^-32 per value). Precondition:
  // lo <= hi, hi - lo < 2^32.
  int64_t Int(int64_t lo, int64_t hi) {
    const uint64_t span = static_cast<uint64_t>(hi - lo) + 1;
    const uint64_t r = static_cast<uint32_t>(engine_());
    return lo + static_cast<int64_t>((r * span) >> 32);
  }
  // A whole number of centimetres in [lo, hi] (lo itself when the range holds none); nullopt when
  // lo > hi.
  std::optional<double> Cm(double lo, double hi) {
    if (!(lo <= hi)) return std::nullopt;
    const double a = std::ceil(lo), b = std::floor(hi);
    if (!(a <= b)) return lo;
    return static_cast<double>(Int(static_cast<int64_t>(a), static_cast<int64_t>(b)));
  }
  // Uniform index in [0, n). Precondition: n > 0.
  size_t Index(size_t n) { return static_cast<size_t>(Int(0, static_cast<int64_t>(n) - 1)); }
  // A multiple of 1 / steps in [lo, hi], uniform over those multiples (k / steps for a whole k, so
  // that 0.35 is the double nearest 0.35 and files show it as such); lo when there is none.
  // Precondition: lo <= hi.
  double Step(double lo, double hi, int steps) {
    const int64_t a = static_cast<int64_t>(std::ceil(lo * steps - 1e-9));
    const int64_t b = static_cast<int64_t>(std::floor(hi * steps + 1e-9));
    if (a > b) return lo;
    return static_cast<double>(Int(a, b)) / steps;
  }
  // True with probability percent / 100 (percent in [0, 100]).
  bool Percent(int percent) { return Int(0, 99) < percent; }

 private:
  std::mt19937 engine_;
};

}  // namespace omnihouse::sim
