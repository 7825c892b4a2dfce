// SPDX-License-Identifier: MIT
#include "omnihouse/sim/calibration_object.h"

#include <cmath>

#include <gtest/gtest.h>

#include "omnihouse/camera/mirror.h"

namespace omnihouse::sim {
namespace {

using camera::CameraId;

TEST(CalibrationObject, MarksLieInTheRoomAndSpanTheFieldOfView) {
  const camera::Rig rig{camera::RigOptions{}};
  const CalibrationObjectOptions options;
  for (const CameraId id : {CameraId::kLower, CameraId::kUpper}) {
    const CalibrationObservation seen = ObserveCalibrationObject(rig, id, options);
    const camera::HyperboloidalMirror mirror(rig.mirror_options(id));
    EXPECT_EQ(seen.landmarks.size(), 2u + options.poles * options.marks_per_pole);
    double lo = 1e9, hi = -1e9;
    for (const camera::Landmark& l : seen.landmarks) {
      const Eigen::Vector3d p = rig.LocalFromCcs(id, l.p_in_ccs_cm);
      EXPECT_GE(p.z(), -1e-9) << l.id << " is below the floor";
      EXPECT_LE(p.z(), options.ceiling_height_cm + 1e-9) << l.id << " is above the ceiling";
      EXPECT_LE(p.head<2>().norm(), options.pole_distance_cm + 1e-9) << l.id;
      const double rho = std::atan2(l.p_in_ccs_cm.z(), l.p_in_ccs_cm.head<2>().norm());
      lo = std::min(lo, rho);
      hi = std::max(hi, rho);
      // The pixel is the exact projection plus noise of 0.3 px per axis.
      EXPECT_LT((*mirror.Project(l.p_in_ccs_cm) - l.pixel).norm(), 2.0) << l.id;
    }
    EXPECT_NEAR(lo, mirror.min_elevation_rad(), 1e-5);
    EXPECT_NEAR(hi, mirror.max_elevation_rad(), 1e-5);
  }
}

// The focal pair lies on one ray through O_m, so (3.13) from the mast's foot finds the focal height.
TEST(CalibrationObject, FocalPairFixesTheFocalHeight) {
  const camera::Rig rig{camera::RigOptions{}};
  for (const CameraId id : {CameraId::kLower, CameraId::kUpper}) {
    const CalibrationObservation seen = ObserveCalibrationObject(rig, id, CalibrationObjectOptions{});
    ASSERT_EQ(seen.focal_pair[0], seen.landmarks[0].id);
    ASSERT_EQ(seen.focal_pair[1], seen.landmarks[1].id);
    const double lift = seen.focal_height_above_reference_cm;
    EXPECT_NEAR(std::abs(lift), rig.focal_height_cm(id), 1e-12);
    const Eigen::Vector3d a = seen.landmarks[0].p_in_ccs_cm, b = seen.landmarks[1].p_in_ccs_cm;
    // Measured from the foot O_w: heights shift by the focal point's position along the axis.
    const auto h = camera::FocalPointHeight(a.head<2>().norm(), a.z() + lift, b.head<2>().norm(), b.z() + lift);
    ASSERT_TRUE(h);
    EXPECT_NEAR(*h, lift, 1e-9);
    EXPECT_LT((seen.landmarks[0].pixel - seen.landmarks[1].pixel).norm(), 1.0);
  }
}

}  // namespace
}  // namespace omnihouse::sim
