// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "omnihouse/sim/hardware.h"

namespace omnihouse::cli {

// `omnihouse calibrate`: landmarks file, checkerboard corners, or the built-in demo -> pano-mapping
// table(s). Sets exit_code when the command runs.
void AddCalibrateCommand(CLI::App& app, int& exit_code);

// `omnihouse calibrate --scene default --out out_path --tape-error ...` of the simulated unit
// `hardware` with the default table options, for commands that calibrate first (survey). Returns its exit code;
// prints as it does. `seed` draws the session's chance: the person's tape readings in the scene and
// the drift run's slip and noise (a unit of its own is measured by its own hand: `stress
// --hardware per-room` gives each unit its seed; 1 elsewhere).
int CalibrateSceneInto(const std::string& out_path, const sim::Hardware& hardware, double tape_error_cm,
                       unsigned seed = 1);

}  // namespace omnihouse::cli
