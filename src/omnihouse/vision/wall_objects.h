// SPDX-License-Identifier: MIT
#pragma once

// Objects on walls (thesis §5.3.3): the two-way angular scan along one scan line L_theta of a
// scanning region, and the black-pixel ratio rule that decides whether the two pixels it finds
// bound one object. Pure functions over the line's samples; where the samples come from (a
// radial line of an omni-image, a column of a resampled wall) is the caller's business.

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace omnihouse::vision {

struct TwoWayScanOptions {
  // A boundary is the first black sample followed by this many black samples in a row (the
  // thesis' Alg. 4.1 Step 5.2 asks for 10 pixels).
  int min_run = 10;
  // The two boundaries bound one object when at least this fraction of the samples between
  // them (both included) is black (the rule n_b / n_sum of §5.3.3, its threshold).
  double min_black_ratio = 0.8;

  std::string Check() const;
};

// An object's extent along a scan line: samples first..last (from the inner end), both black.
struct ScanSpan {
  int first = 0, last = 0;
  double black_ratio = 0.0;  // n_b / n_sum between them
};

// §5.3.3: traverse `black` (1 = a black pixel of the binarized region, 0 = white) from its inner
// end outwards and from its outer end inwards, each to its first black sample that starts a run
// of min_run black samples; the two bound an object when the black ratio between them reaches
// min_black_ratio. nullopt when either traversal finds nothing or the ratio is too low.
std::optional<ScanSpan> TwoWayScan(std::span<const std::uint8_t> black, const TwoWayScanOptions& options);

// Where the grey level crosses `threshold` between two neighbouring samples a (at 0) and b (at
// 1), by linear interpolation: the sub-sample position of an edge, in [0, 1]. 0.5 when a == b.
double ThresholdCrossing(double a, double b, double threshold);

}  // namespace omnihouse::vision
