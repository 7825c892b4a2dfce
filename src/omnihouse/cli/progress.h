// SPDX-License-Identifier: MIT
#pragma once

// A progress bar with an ETA for long work, on a terminal only (nothing into a pipe or a file,
// where the commands print their plain summary lines instead).

#include <chrono>
#include <cstdio>
#include <string>

namespace omnihouse::cli {

class ProgressBar {
 public:
  // Shown when stdout is a terminal and `enabled`.
  explicit ProgressBar(bool enabled = true);
  // fraction in [0, 1] of the work done; `detail` follows the bar (e.g. "cycle 12, wall 3").
  void Update(double fraction, const std::string& detail);
  // Clears the bar's line (before the command prints its summary).
  void Finish();

 private:
  bool shown_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point started_;
};

// "1:05" for 65 s, "1:02:03" past an hour.
std::string FormatDuration(double seconds);

}  // namespace omnihouse::cli
