// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

namespace omnihouse::cli {

// `omnihouse calibrate-odometry`: the odometer's drift curve (3.32) fitted to a user's tape
// measurements (--table) or measured by the simulated unit itself beside a wall (--scene wall),
// written into a rig file. Sets exit_code when the command runs.
void AddCalibrateOdometryCommand(CLI::App& app, int& exit_code);

}  // namespace omnihouse::cli
