// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

namespace omnihouse::cli {

// `omnihouse gen-room`: a random valid rectilinear room (sim::GenerateRoom, optionally with short
// walls), as it looks plain or as homes look (sim::DrawRealism), written as an omnihouse.room/2
// file. Sets exit_code when the command runs.
void AddGenRoomCommand(CLI::App& app, int& exit_code);

}  // namespace omnihouse::cli
