// SPDX-License-Identifier: MIT
#pragma once

#include <optional>

#include <opencv2/core/mat.hpp>

namespace omnihouse::robot {

// One capture of the two-camera omni-directional imaging system (§2.2): both images taken at the
// same stop.
struct ImagePair {
  cv::Mat lower;  // 8-bit, the lower camera (floor and mopboards)
  cv::Mat upper;  // 8-bit, the upper camera (walls and ceiling)
  double timestamp_s = 0.0;
};

// The rig's two cameras as the survey sees them. The simulator renders the pair; a real robot's
// driver grabs it from the video server. A failed capture is nullopt, never a stale image.
class OmniCameraPair {
 public:
  virtual ~OmniCameraPair() = default;
  virtual std::optional<ImagePair> Capture() = 0;
};

}  // namespace omnihouse::robot
