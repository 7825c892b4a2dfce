// SPDX-License-Identifier: MIT
#pragma once

// For tests only: the rig as `omnihouse calibrate --scene default` leaves it, without the files.
// The calibration object is rendered through both simulated cameras, its marks detected and
// identified in the images, each camera calibrated from them (CalibrateFromLandmarks, focal height
// by (3.13)) into a 360 x 161 table over the calibration's range widened by 1.5 degrees (the CLI's
// defaults). The truth (the simulator's rig) only renders the scene.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include <Eigen/Core>

#include "omnihouse/camera/landmark_calibration.h"
#include "omnihouse/camera/mirror.h"
#include "omnihouse/camera/pano_table.h"
#include "omnihouse/camera/rig.h"
#include "omnihouse/sim/calibration_scene.h"

namespace omnihouse::testing {

struct CalibratedRig {
  camera::RigOptions rig;           // the rig as assembled, with the focal heights as measured
  camera::PanoTable lower_table, upper_table;
};

inline std::optional<CalibratedRig> CalibrateRigFromScene(const camera::RigOptions& true_rig = {}) {
  const camera::Rig rig(true_rig);
  const auto seen = sim::ObserveCalibrationScenes(rig, sim::CalibrationSceneOptions{});
  CalibratedRig out;
  out.rig = true_rig;
  for (int k = 0; k < 2; ++k) {
    const sim::CalibrationSceneObservation& view = seen[k];
    if (!view.missing.empty() || view.observation.landmarks.size() < 2) return std::nullopt;
    const sim::CalibrationObservation& o = view.observation;
    const Eigen::Vector3d lift(0, 0, o.focal_height_above_reference_cm);
    const Eigen::Vector3d near = o.landmarks[0].p_in_ccs_cm + lift, far = o.landmarks[1].p_in_ccs_cm + lift;
    const auto focal = camera::FocalPointHeight(near.head<2>().norm(), near.z(), far.head<2>().norm(), far.z());
    if (!focal) return std::nullopt;
    std::vector<camera::Landmark> landmarks = o.landmarks;
    for (camera::Landmark& l : landmarks) l.p_in_ccs_cm += lift - Eigen::Vector3d(0, 0, *focal);
    camera::LandmarkCalibrationOptions options;
    options.width_px = view.image.cols;
    options.height_px = view.image.rows;
    const auto calibration = camera::CalibrateFromLandmarks(landmarks, options);
    if (!calibration) return std::nullopt;
    const camera::RadialCamera& cam = calibration->camera;
    camera::PanoTableOptions table_options;
    const double margin = 1.5 * std::numbers::pi / 180.0, limit = std::numbers::pi / 2 - 1e-3;
    table_options.min_elevation_rad = std::max(cam.min_elevation_rad - margin, -limit);
    table_options.max_elevation_rad = std::min(cam.max_elevation_rad + margin, limit);
    (k == 0 ? out.lower_table : out.upper_table) = camera::PanoTable::Build(cam, table_options);
    // The upper camera is inverted: its (3.13) distance comes out along its own, downward axis.
    (k == 0 ? out.rig.lower_focal_height_cm : out.rig.upper_focal_height_cm) = std::abs(*focal);
  }
  return out;
}

}  // namespace omnihouse::testing
