// SPDX-License-Identifier: MIT
#pragma once

// For tests only: the rig as `omnihouse calibrate --scene default` leaves it, without the files
// (sim::CalibrateInScene, the CLI's defaults). The unit's hardware only renders the scene.

#include <optional>

#include "omnihouse/camera/pano_table.h"
#include "omnihouse/camera/rig.h"
#include "omnihouse/sim/calibration_scene.h"
#include "omnihouse/sim/hardware.h"

namespace omnihouse::testing {

struct CalibratedRig {
  camera::RigOptions rig;           // the rig as calibrated: focal heights and yaws as found
  camera::PanoTable lower_table, upper_table;
};

// `scene` defaults to the CLI's: a person's tape error included.
inline std::optional<CalibratedRig> CalibrateRigFromScene(const sim::Hardware& hardware,
                                                          const sim::CalibrationSceneOptions& scene = {}) {
  auto calibrated = sim::CalibrateInScene(hardware, scene);
  if (!calibrated) return std::nullopt;
  return CalibratedRig{calibrated->rig, std::move(calibrated->cameras[0].table), std::move(calibrated->cameras[1].table)};
}

// The ideal setting the accuracy tests of the survey run in, named as such: the ideal unit (the
// robot's nominal assumptions made real, sim::IdealHardware) calibrated with an exact tape. The
// figures it gives are what the algorithms reach when the world matches the robot's model, not
// what a real unit gives (docs/accuracy.md has those).
inline sim::CalibrationSceneOptions ExactTapeScene() {
  sim::CalibrationSceneOptions scene;
  scene.tape_error_cm = 0.0;
  return scene;
}

}  // namespace omnihouse::testing
