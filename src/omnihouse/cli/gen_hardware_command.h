// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

namespace omnihouse::cli {

// `omnihouse gen-hardware`: one simulated robot unit drawn from the design and its tolerances
// (sim::DrawHardware), written as an omnihouse.hardware/1 file. Sets exit_code when it runs.
void AddGenHardwareCommand(CLI::App& app, int& exit_code);

}  // namespace omnihouse::cli
