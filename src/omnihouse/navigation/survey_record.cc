// SPDX-License-Identifier: MIT
#include "omnihouse/navigation/survey_record.h"

#include <array>
#include <utility>

namespace omnihouse::navigation {
namespace {

// The names as they appear in session files (docs/formats.md): changing one breaks old sessions.
constexpr std::array<std::pair<StopReason, const char*>, 8> kStopReasonNames = {{
    {StopReason::kNone, "none"},
    {StopReason::kBackAtStart, "back_at_start"},
    {StopReason::kCollision, "collision"},
    {StopReason::kCaptureFailed, "capture_failed"},
    {StopReason::kWallLost, "wall_lost"},
    {StopReason::kCycleLimit, "cycle_limit"},
    {StopReason::kLooping, "looping"},
    {StopReason::kBlocked, "blocked"},
}};

}  // namespace

const char* StopReasonName(StopReason reason) {
  for (const auto& [r, name] : kStopReasonNames) {
    if (r == reason) return name;
  }
  return "unknown";  // only for a value outside the enum
}

std::optional<StopReason> StopReasonFromName(const std::string& name) {
  for (const auto& [r, n] : kStopReasonNames) {
    if (name == n) return r;
  }
  return std::nullopt;
}

}  // namespace omnihouse::navigation
