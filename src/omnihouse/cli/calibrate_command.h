// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace omnihouse::cli {

// `omnihouse calibrate`: landmarks file, checkerboard corners, or the built-in demo -> pano-mapping
// table(s). Sets exit_code when the command runs.
void AddCalibrateCommand(CLI::App& app, int& exit_code);

// `omnihouse calibrate --scene default --out out_path` with the default table options, for
// commands that calibrate first (survey). Returns its exit code; prints as it does.
int CalibrateSceneInto(const std::string& out_path);

}  // namespace omnihouse::cli
