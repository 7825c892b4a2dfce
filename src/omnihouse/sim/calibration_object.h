// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <string>
#include <vector>

#include "omnihouse/camera/landmark_calibration.h"
#include "omnihouse/camera/rig.h"
#include "omnihouse/sim/hardware.h"

namespace omnihouse::sim {

// A calibration object like the thesis' (§3.2.2, Fig. 3.5): vertical poles around the rig with
// marks whose elevations spread the camera's range, continued on the floor (or the ceiling) where
// a pole mark would lie below the floor (above the ceiling), plus two marks on one ray for the
// focal-point step (3.12)-(3.13). The rig stands on the floor as it does on the vehicle.
struct CalibrationObjectOptions {
  int poles = 16;                   // poles evenly spread in azimuth, >= 4
  int marks_per_pole = 12;          // >= 2
  double pole_distance_cm = 150;    // horizontal distance of the poles from the mast, > 0
  double ceiling_height_cm = 250;   // the room's ceiling, above the upper focal point
  double pixel_noise_px = 0.3;    // sigma of the simulated mark detection, px, >= 0
  unsigned seed = 1;
};

// What one camera sees of the calibration object.
struct CalibrationObservation {
  std::vector<camera::Landmark> landmarks;  // positions in the camera's CCS, cm
  // The first two landmarks are the focal pair: a near mark at 40 % of its ray's reach and a far
  // one placed where it covers the near mark in the image (on the ray of its detected pixel).
  std::array<std::string, 2> focal_pair;
  // Where the focal point O_m sits along the camera's Z axis above the mast's foot O_w, cm: what a
  // user measuring from the floor would have to find by (3.13) (negative for the inverted camera).
  double focal_height_above_reference_cm = 0.0;
};

// Until the simulator renders images (a later issue), a mark's pixel is the exact mirror model's
// projection plus Gaussian noise standing in for detection error.
CalibrationObservation ObserveCalibrationObject(const Hardware& hardware, camera::CameraId id,
                                                const CalibrationObjectOptions& options);

}  // namespace omnihouse::sim
