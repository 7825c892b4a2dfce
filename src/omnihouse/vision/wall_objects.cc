// SPDX-License-Identifier: MIT
#include "omnihouse/vision/wall_objects.h"

#include <algorithm>
#include <cmath>

namespace omnihouse::vision {
namespace {

// The first index i (stepping by `step` from `begin`) where black[i] starts a run of min_run
// black samples; -1 when there is none.
int FirstRun(std::span<const std::uint8_t> black, int begin, int step, int min_run) {
  const int n = static_cast<int>(black.size());
  int run = 0;
  for (int i = begin; i >= 0 && i < n; i += step) {
    run = black[i] ? run + 1 : 0;
    if (run >= min_run) return i - step * (min_run - 1);
  }
  return -1;
}

}  // namespace

std::string TwoWayScanOptions::Check() const {
  if (min_run < 1) return "min_run: expected >= 1";
  if (!(min_black_ratio > 0 && min_black_ratio <= 1)) return "min_black_ratio: expected in (0, 1]";
  return "";
}

std::optional<ScanSpan> TwoWayScan(std::span<const std::uint8_t> black, const TwoWayScanOptions& options) {
  const int n = static_cast<int>(black.size());
  if (n == 0) return std::nullopt;
  const int inner = FirstRun(black, 0, +1, options.min_run);
  if (inner < 0) return std::nullopt;
  const int outer = FirstRun(black, n - 1, -1, options.min_run);
  if (outer < inner) return std::nullopt;
  int count = 0;
  for (int i = inner; i <= outer; ++i) count += black[i] ? 1 : 0;
  const double ratio = static_cast<double>(count) / (outer - inner + 1);
  if (ratio < options.min_black_ratio) return std::nullopt;
  return ScanSpan{inner, outer, ratio};
}

double ThresholdCrossing(double a, double b, double threshold) {
  if (a == b) return 0.5;
  return std::clamp((a - threshold) / (a - b), 0.0, 1.0);
}

}  // namespace omnihouse::vision
