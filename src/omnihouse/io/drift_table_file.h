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

// Reads a drift table: rows of a commanded straight distance and the leftward deviations measured
// after it (one per trial); each row becomes its mean (a Table 3.2 row). Never throws. Errors name
// the file and the field: unknown format, missing field, wrong type, unknown key, non-finite
// number, a distance outside (0, 1000] cm or repeated, a deviation beyond half its distance, a row
// without trials, fewer than 3 rows.
Result<std::vector<odometry::DriftSample>> ReadDriftTableFile(const std::string& path);
Result<std::vector<odometry::DriftSample>> ParseDriftTableFile(std::string_view text, std::string_view source);

}  // namespace omnihouse::io
