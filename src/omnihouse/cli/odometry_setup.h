// SPDX-License-Identifier: MIT
#pragma once

// The drift calibration run in the simulator (`omnihouse calibrate-odometry --scene wall`, and the
// commands that calibrate first): the unit drives straight beside the hall's long wall
// (sim::DriftCalibrationRoom) and measures its deviation with its own calibrated lower camera
// (navigation::CalibrateDrift).

#include <string>

#include "omnihouse/geometry/result.h"
#include "omnihouse/io/rig_file.h"
#include "omnihouse/navigation/drift_calibration.h"
#include "omnihouse/sim/hardware.h"

namespace omnihouse::cli {

// The run of the simulated unit `hardware` with the perception of `rig` (its lower table), each
// trial a fresh placement at the start with its own slip (seeded from `seed`), each straight move
// measured with a tape off by up to tape_error_cm (the distance scale, navigation::TapeReading) —
// except on the ideal unit (`--hardware ideal`, sim::IdealHardware), whose wheels are the rig's
// nominal ones by construction: a tape would only add its slip's scatter (0.14 % on 21 moves).
Result<navigation::DriftCalibration> CalibrateDriftInScene(const sim::Hardware& hardware, const io::RigFile& rig,
                                                           double tape_error_cm, unsigned seed = 1);

// One line for the user: the odometer noise the run measured, and what is still the rig's own.
std::string OdometerNoiseLine(const navigation::DriftCalibration& run, const odometry::OdometerNoise& noise);

}  // namespace omnihouse::cli
