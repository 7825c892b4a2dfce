// SPDX-License-Identifier: MIT
#pragma once

// Tests' poses: where a test wants the mast (CCS_local's origin), not the vehicle's V.

#include <cmath>

#include <Eigen/Core>

#include "omnihouse/geometry/pose2.h"

namespace omnihouse::testing {

// The vehicle pose (GCS from VCS) that puts the mast at `mast` facing heading_rad, the mast
// l_bias_cm ahead of V.
inline geometry::Pose2 PoseWithMastAt(double l_bias_cm, const Eigen::Vector2d& mast, double heading_rad) {
  const Eigen::Vector2d forward(std::cos(heading_rad), std::sin(heading_rad));
  const Eigen::Vector2d v = mast - l_bias_cm * forward;
  return geometry::GcsFromVehicle(v.x(), v.y(), heading_rad);
}

}  // namespace omnihouse::testing
