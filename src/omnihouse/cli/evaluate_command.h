// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

namespace omnihouse::cli {

// `omnihouse evaluate`: the accuracy of a layout file against its room's ground truth
// (eval::Evaluate), printed as a table and, with --out, written as JSON (omnihouse.accuracy/1).
// Sets exit_code when the command runs.
void AddEvaluateCommand(CLI::App& app, int& exit_code);

}  // namespace omnihouse::cli
