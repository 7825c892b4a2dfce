// SPDX-License-Identifier: MIT
#pragma once

// `--hardware FILE|default|ideal`, shared by every command that simulates (render, calibrate
// --scene, survey, experiment, stress): which unit the simulator builds the world with.

#include <string>

#include <CLI/CLI.hpp>

#include "omnihouse/geometry/result.h"
#include "omnihouse/sim/hardware.h"

namespace omnihouse::cli {

// Adds the option to `cmd`, bound to `value` (empty: the built-in default unit).
CLI::Option* AddHardwareOption(CLI::App* cmd, std::string& value);

// The unit `value` names: "" or "default" the built-in imperfect unit (sim::DefaultHardware),
// "ideal" the robot's nominal assumptions (tests and comparisons only), else a hardware file.
Result<sim::Hardware> LoadHardware(const std::string& value);

// How far off the person's tape is when the scene calibration measures the unit `value` names:
// none for the ideal unit (the setting where the world matches the robot's model exactly), else
// the calibration scene's default (sim::CalibrationSceneOptions::tape_error_cm).
double TapeErrorFor(const std::string& value);

}  // namespace omnihouse::cli
