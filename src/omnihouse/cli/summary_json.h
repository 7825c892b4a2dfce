// SPDX-License-Identifier: MIT
#pragma once

// Pieces of the commands' --json summaries (docs/formats.md, "Command summaries").

#include <optional>
#include <string>

#include "omnihouse/eval/accuracy.h"
#include "omnihouse/io/json_fields.h"
#include "omnihouse/layout/floor_layout.h"

namespace omnihouse::cli {

// x, or null when there is none.
io::Json Nullable(const std::optional<double>& x);

// A scored layout's wall-width figures: mean_abs_error_percent, max_abs_error_percent (null when
// the walls were not matched), perimeter_error_percent.
io::Json WidthFiguresJson(const eval::AccuracyReport& a);

// WidthFiguresJson and the doors, windows and ceiling: openings_real, openings_typed_correctly,
// openings_extra, worst_edge_cm, ceiling_error_percent (null when unknown).
io::Json HouseFiguresJson(const eval::AccuracyReport& a);

// A layout's headline figures: walls, perimeter, area, ceiling, doors and windows.
io::Json LayoutSummaryJson(const layout::FloorLayout& layout);

// Sets summary["layout"] (LayoutSummaryJson of out_dir/layout.json) and summary["files"] (what a
// closed survey or a rebuild writes to out_dir) when out_dir holds a readable layout.json.
void AddOutputSummary(const std::string& out_dir, io::Json& summary);

}  // namespace omnihouse::cli
