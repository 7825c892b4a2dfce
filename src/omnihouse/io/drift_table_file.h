// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "omnihouse/geometry/result.h"
#include "omnihouse/odometry/drift.h"

namespace omnihouse::io {

// The format tag of drift tables: a user's tape measurements of the odometer's drift (§3.3,
// Alg. 3.1, Table 3.2), docs/formats.md.
inline constexpr std::string_view kDriftTableFormat = "omnihouse.drift_table/1";

// A straight move whose length a tape measured: what was commanded, how far the robot went.
struct TapedMove {
  double commanded_cm = 0.0;
  double travelled_cm = 0.0;
};

struct DriftTable {
  std::vector<odometry::DriftSample> rows;  // each row's mean deviation (a Table 3.2 row)
  std::vector<TapedMove> taped;             // every row's optional `travelled` readings, in order
};

// Reads a drift table: rows of a commanded straight distance, the leftward deviations measured
// after it (one per trial) and optionally how far the robot went (`travelled`, one per taped
// trial). Never throws. Errors name the file and the field: unknown format, missing field, wrong
// type, unknown key, non-finite number, a distance outside (0, 1000] cm or repeated, a deviation
// beyond half its distance, a travelled length more than 10 % off its distance, a row without
// trials, fewer than 3 rows.
Result<DriftTable> ReadDriftTableFile(const std::string& path);
Result<DriftTable> ParseDriftTableFile(std::string_view text, std::string_view source);

}  // namespace omnihouse::io
