// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

namespace omnihouse::cli {

// `omnihouse rebuild --session DIR --out OUT`: the later stages offline, from a recorded session.
void AddRebuildCommand(CLI::App& app, int& exit_code);

}  // namespace omnihouse::cli
