// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

namespace omnihouse::cli {

// `omnihouse render`: the two omni-images the rig sees at one pose in a room.
void AddRenderCommand(CLI::App& app, int& exit_code);

}  // namespace omnihouse::cli
