// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

namespace omnihouse::cli {

// `omnihouse survey`: calibrate (or load --rig), then Stage 1 in a simulated room, recording the
// session; `--resume OUT` continues an interrupted one. Sets exit_code when the command runs.
void AddSurveyCommand(CLI::App& app, int& exit_code);

}  // namespace omnihouse::cli
