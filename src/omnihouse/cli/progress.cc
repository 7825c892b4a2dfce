// SPDX-License-Identifier: MIT
#include "omnihouse/cli/progress.h"

#include <algorithm>
#include <cmath>
#include <unistd.h>

#include <spdlog/fmt/fmt.h>

namespace omnihouse::cli {

ProgressBar::ProgressBar(bool enabled)
    : shown_(enabled && ::isatty(::fileno(stdout)) != 0), started_(std::chrono::steady_clock::now()) {}

void ProgressBar::Update(double fraction, const std::string& detail) {
  if (!shown_) return;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  constexpr int kWidth = 28;
  const int filled = static_cast<int>(std::lround(fraction * kWidth));
  const std::string eta = fraction > 0.02 ? "ETA " + FormatDuration(elapsed * (1.0 - fraction) / fraction) : "ETA --:--";
  std::printf("\r[%s%s] %3.0f%%  %s  %s\033[K", std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(),
              100.0 * fraction, eta.c_str(), detail.c_str());
  std::fflush(stdout);
  drawn_ = true;
}

void ProgressBar::Finish() {
  if (!shown_ || !drawn_) return;
  std::printf("\r\033[K");
  std::fflush(stdout);
  drawn_ = false;
}

std::string FormatDuration(double seconds) {
  const long s = std::max(0L, std::lround(seconds));
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

}  // namespace omnihouse::cli
