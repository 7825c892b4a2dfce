// SPDX-License-Identifier: MIT
#pragma once

// Steps of Stage 3 (house_layout.h) declared for their unit tests; not an interface.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "omnihouse/layout/house_layout.h"
#include "omnihouse/vision/wall_objects.h"

namespace omnihouse::layout::internal {

// An edge along a profile (EdgeOffset): its position in samples from the coarse boundary,
// positive inwards, and its contrast across it for the object's polarity.
struct Edge {
  double position = 0.0, contrast = 0.0;
};

// The edge of an object along a profile: at(i) is the grey level i samples from the coarse
// boundary (i < 0 outside the object, NaN where not seen); see the definition for the rule.
std::optional<Edge> EdgeOffset(const std::function<float(int)>& at, int snap, Polarity polarity);

// The longest run of 1s in `line` as a span (black ratio 1), when at least min_run long.
std::optional<vision::ScanSpan> LongestRun(const std::vector<std::uint8_t>& line, int min_run);

// The upper camera's objects with those lying over one lower object that touches the mopboard
// joined into one (an open door's leaf beside its doorway), the top the widest piece's.
std::vector<WallObject> JoinedOverDoors(const std::vector<WallObject>& upper, const std::vector<WallObject>& lower);

}  // namespace omnihouse::layout::internal
