// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

namespace omnihouse::cli {

// `omnihouse calibrate`: landmarks file, checkerboard corners, or the built-in demo -> pano-mapping
// table(s). Sets exit_code when the command runs.
void AddCalibrateCommand(CLI::App& app, int& exit_code);

}  // namespace omnihouse::cli
