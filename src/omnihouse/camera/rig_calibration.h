// SPDX-License-Identifier: MIT
#pragma once

// One camera of the rig calibrated from a calibration object's marks as the user measured them
// (§3.2.2): the focal point's height from the focal pair (3.12)-(3.13), the camera's yaw on the
// mast from the marks' image angles, the radial stretching function by landmark learning
// (3.14)-(3.17), and the pano-mapping table over the calibrated range (3.18)-(3.21). This is the
// robot's side: it sees the marks' measured positions and their detected pixels, nothing else.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "omnihouse/camera/landmark_calibration.h"
#include "omnihouse/camera/pano_table.h"
#include "omnihouse/camera/rig.h"
#include "omnihouse/geometry/result.h"

namespace omnihouse::camera {

// A mark of the calibration object where the user's tape put it, and where it was seen.
struct MarkSighting {
  std::string id;
  Eigen::Vector3d p_in_local_cm = Eigen::Vector3d::Zero();  // measured from the mast's foot O_w, CCS_local axes
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
};

// What a camera saw of the object. The first two sightings are the focal pair: two marks the user
// lined up so that the far one hides behind the near one in the image (one ray through O_m).
struct CameraSightings {
  CameraId camera = CameraId::kLower;
  Mount mount = Mount::kUpright;
  int width_px = 640;
  int height_px = 480;
  std::vector<MarkSighting> marks;
  Eigen::Vector2d center_guess_px{319.5, 239.5};  // e.g. the mirror disc's centre in the image
};

// The table's size and how far it reaches beyond the calibrated elevations (f_r extrapolated).
struct TableCoverage {
  int azimuth_samples = 360;
  int elevation_samples = 161;
  double margin_deg = 1.5;   // in [0, 10]
};
// The table options covering a calibrated camera's range widened by the margin, within (-90, 90).
PanoTableOptions CoveringTableOptions(const RadialCamera& camera, const TableCoverage& coverage);
// ... of a leaning camera, whose table's rays are the mast's: widened by its lean as well (its
// calibrated ring spans the mast's elevations lean away from its own range).
PanoTableOptions CoveringTableOptions(const TiltedCamera& camera, const TableCoverage& coverage);
// The table of a leaning camera: each entry the pixel where it sees the mast's ray.
PanoTable TableOf(const TiltedCamera& camera, const PanoTableOptions& options);

struct CameraCalibration {
  double focal_height_cm = 0.0;  // O_m above O_w, along the mast (3.13)
  double yaw_rad = 0.0;          // the CCS X axis' turn about the mast after the mount
  std::vector<Landmark> landmarks_in_ccs;  // the marks in the calibrated CCS, sighting order
  std::array<std::string, 2> focal_pair;
  LandmarkCalibration fit;       // the radial camera (in its own, leaning frame) and its residuals
  Eigen::Vector2d tilt_rad = Eigen::Vector2d::Zero();  // its lean on the mast (TiltedCamera)
  double untilted_rms_px = 0.0;  // the thesis' fit's RMS, with no lean
  PanoTable table;               // rays in the CCS (mast-aligned): the lean is in its entries
};

// Calibrates one camera from its sightings: (3.13) from the focal pair, then the yaw (the circular
// mean of each mark's image angle about the centre against its azimuth; twice, the second time
// about the fitted centre), then CalibrateFromLandmarks in the CCS so found, then the camera's
// lean with it (CalibrateTiltedFromLandmarks, unless estimate_tilt is false: the thesis' radially
// symmetric camera), then the table, whose rays are the mast's: a leaning camera's floor points
// and wall heights need nothing else downstream.
// Errors: fewer than two sightings, a degenerate focal pair, the landmark fit's own errors.
Result<CameraCalibration> CalibrateCameraFromSightings(const CameraSightings& sightings,
                                                       const LandmarkCalibrationOptions& fit_options,
                                                       const TableCoverage& coverage = {}, bool estimate_tilt = true);

}  // namespace omnihouse::camera
