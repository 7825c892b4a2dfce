// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

namespace omnihouse::cli {

// `omnihouse view OUT`: serves the output folder OUT on 127.0.0.1 (report.html at /), only files
// inside it (report::ResolveServedFile), until interrupted. Sets exit_code when the command runs.
void AddViewCommand(CLI::App& app, int& exit_code);

}  // namespace omnihouse::cli
