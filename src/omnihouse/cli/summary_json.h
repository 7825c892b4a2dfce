// SPDX-License-Identifier: MIT
#pragma once

// Pieces of the commands' --json summaries (docs/formats.md, "Command summaries").

#include <string>

#include "omnihouse/io/json_fields.h"
#include "omnihouse/layout/floor_layout.h"

namespace omnihouse::cli {

// A layout's headline figures: walls, perimeter, area, ceiling, doors and windows.
io::Json LayoutSummaryJson(const layout::FloorLayout& layout);

// Sets summary["layout"] (LayoutSummaryJson of out_dir/layout.json) and summary["files"] (what a
// closed survey or a rebuild writes to out_dir) when out_dir holds a readable layout.json.
void AddOutputSummary(const std::string& out_dir, io::Json& summary);

}  // namespace omnihouse::cli
