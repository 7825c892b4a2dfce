// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

namespace omnihouse::cli {

// `omnihouse experiment --room R --runs 9`: the thesis' Table 6.1 experiment in simulation, the
// thesis' and the joint optimizer side by side on the same surveys.
void AddExperimentCommand(CLI::App& app, int& exit_code);

}  // namespace omnihouse::cli
