// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <string_view>

#include "omnihouse/geometry/result.h"
#include "omnihouse/sim/hardware.h"

namespace omnihouse::io {

// The format tag of hardware files: the truth of one simulated unit (docs/formats.md).
inline constexpr std::string_view kHardwareFormat = "omnihouse.hardware/1";

// Reads a hardware file. Never throws. Errors name the file, the field as a JSON path and what
// was expected (unknown format, missing field, wrong type, unknown key, non-finite number, a bad
// mount name, c != sqrt(a^2 + b^2), values sim::Hardware::Check() refuses).
Result<sim::Hardware> ReadHardwareFile(const std::string& path);
// As ReadHardwareFile, from text; `source` names it in messages.
Result<sim::Hardware> ParseHardwareFile(std::string_view text, std::string_view source);
// Writes `hardware` so that ReadHardwareFile reads it back identically. Refuses, writing nothing,
// what the reader would refuse. Returns true or the error.
Result<bool> WriteHardwareFile(const std::string& path, const sim::Hardware& hardware);
// The text WriteHardwareFile writes.
std::string HardwareJson(const sim::Hardware& hardware);

}  // namespace omnihouse::io
