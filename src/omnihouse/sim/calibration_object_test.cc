// SPDX-License-Identifier: MIT
#include "omnihouse/sim/calibration_object.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "omnihouse/camera/mirror.h"
#include "omnihouse/camera/pano_table.h"

namespace omnihouse::sim {
namespace {

using camera::CameraId;

TEST(CalibrationObject, MarksLieInTheRoomAndSpanTheFieldOfView) {
  const camera::Rig rig{camera::RigOptions{}};  // the ideal unit's geometry
  const Hardware unit = IdealHardware();
  const CalibrationObjectOptions options;
  for (const CameraId id : {CameraId::kLower, CameraId::kUpper}) {
    const CalibrationObservation seen = ObserveCalibrationObject(unit, id, options);
    const camera::HyperboloidalMirror mirror(unit.camera(id).TrueMirror());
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

// The focal pair lies (to the detection noise) on one ray through O_m, so (3.13) from the mast's
// foot finds the focal height.
TEST(CalibrationObject, FocalPairFixesTheFocalHeight) {
  const camera::Rig rig{camera::RigOptions{}};  // the ideal unit's geometry
  for (const CameraId id : {CameraId::kLower, CameraId::kUpper}) {
    const CalibrationObservation seen = ObserveCalibrationObject(IdealHardware(), id, CalibrationObjectOptions{});
    ASSERT_EQ(seen.focal_pair[0], seen.landmarks[0].id);
    ASSERT_EQ(seen.focal_pair[1], seen.landmarks[1].id);
    const double lift = seen.focal_height_above_reference_cm;
    EXPECT_NEAR(std::abs(lift), rig.focal_height_cm(id), 1e-12);
    const Eigen::Vector3d a = seen.landmarks[0].p_in_ccs_cm, b = seen.landmarks[1].p_in_ccs_cm;
    // Measured from the foot O_w: heights shift by the focal point's position along the axis.
    const auto h = camera::FocalPointHeight(a.head<2>().norm(), a.z() + lift, b.head<2>().norm(), b.z() + lift);
    ASSERT_TRUE(h);
    std::printf("%s camera: (3.13) gives %.3f cm for a focal point at %.3f cm\n", camera::CameraName(id), *h, lift);
    // Only the near mark's detection noise (0.3 px) separates the two rays.
    EXPECT_NEAR(*h, lift, 1.0);
    EXPECT_GT(std::abs(*h - lift), 1e-6);  // the noise does enter
    EXPECT_LT((seen.landmarks[0].pixel - seen.landmarks[1].pixel).norm(), 1.5);
  }
}

}  // namespace
}  // namespace omnihouse::sim

namespace omnihouse::sim {
namespace {

// The whole calibration chain as a user runs it: marks measured from the mast's foot, the focal
// point found by (3.13) from the noisy pair, landmark learning, a table, then floor points at
// known positions seen through the exact mirror and triangulated with the estimated MH_1. This is
// the floor accuracy the survey can expect from the default calibration object (0.3 px noise).
TEST(CalibrationObject, FloorAccuracyThroughTheCalibratedLowerCamera) {
  camera::RigOptions truth;  // the ideal unit's geometry
  const camera::HyperboloidalMirror mirror(IdealHardware().lower.TrueMirror());
  double worst[3] = {0, 0, 0};
  const double distances[3] = {100, 200, 400};
  for (unsigned seed = 1; seed <= 5; ++seed) {
    CalibrationObjectOptions options;
    options.seed = seed;
    CalibrationObservation seen = ObserveCalibrationObject(IdealHardware(), camera::CameraId::kLower, options);
    const double lift = seen.focal_height_above_reference_cm;
    const Eigen::Vector3d a = seen.landmarks[0].p_in_ccs_cm, b = seen.landmarks[1].p_in_ccs_cm;
    const double estimated = *camera::FocalPointHeight(a.head<2>().norm(), a.z() + lift, b.head<2>().norm(), b.z() + lift);
    for (camera::Landmark& l : seen.landmarks) l.p_in_ccs_cm.z() += lift - estimated;  // as measured
    const auto calibration = camera::CalibrateFromLandmarks(seen.landmarks, camera::LandmarkCalibrationOptions{});
    ASSERT_TRUE(calibration) << calibration.error();
    camera::PanoTableOptions table_options;
    table_options.min_elevation_rad = calibration->camera.min_elevation_rad;
    table_options.max_elevation_rad = calibration->camera.max_elevation_rad;
    const camera::PanoTable table = camera::PanoTable::Build(calibration->camera, table_options);
    camera::RigOptions calibrated = truth;
    calibrated.lower_focal_height_cm = estimated;
    const camera::Rig rig(calibrated);
    for (int k = 0; k < 3; ++k) {
      for (int step = 0; step < 72; ++step) {
        const double az = step * 5 * std::numbers::pi / 180;
        const Eigen::Vector3d p(distances[k] * std::cos(az), distances[k] * std::sin(az), 0);
        const auto ray = table.Inverse(*mirror.Project(camera::Rig(truth).CcsFromLocal(camera::CameraId::kLower, p)));
        ASSERT_TRUE(ray);
        worst[k] = std::max(worst[k], (*rig.FloorPoint(*ray) - p).norm());
      }
    }
  }
  std::printf("calibrated floor points, 5 seeds: %.3f cm at 1 m, %.3f cm at 2 m, %.3f cm at 4 m\n", worst[0],
              worst[1], worst[2]);
  // Measured 0.27 / 1.01 / 4.48 cm (with the true MH_1 instead of (3.13)'s: 0.26 / 0.57 / 2.40 cm);
  // the bounds are twice that. Near the horizon a floor point moves MH_1 / sin^2(rho) cm per radian,
  // so at 4 m 0.01 degree of f_r error is 0.8 cm: this calibration object limits the survey there.
  EXPECT_LT(worst[0], 0.55);
  EXPECT_LT(worst[1], 2.0);
  EXPECT_LT(worst[2], 9.0);
}

}  // namespace
}  // namespace omnihouse::sim
