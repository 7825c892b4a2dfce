// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

namespace omnihouse::cli {

// `omnihouse stress`: surveys many generated rooms and checks each against DESIGN.md's targets.
void AddStressCommand(CLI::App& app, int& exit_code);

}  // namespace omnihouse::cli
