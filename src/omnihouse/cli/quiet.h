// SPDX-License-Identifier: MIT
#pragma once

// --quiet for the commands that report as they go: while `run` runs, what the stages print on
// stdout goes nowhere; errors (stderr) still show.

#include <functional>
#include <iostream>
#include <sstream>

namespace omnihouse::cli {

inline int RunQuietly(bool quiet, const std::function<int()>& run) {
  if (!quiet) return run();
  std::ostringstream discarded;
  std::streambuf* saved = std::cout.rdbuf(discarded.rdbuf());
  const int code = run();
  std::cout.rdbuf(saved);
  return code;
}

}  // namespace omnihouse::cli
