// SPDX-License-Identifier: MIT
#pragma once

// report.html for `survey` and `rebuild` (issue 6 §1): gathers what the page shows — the result
// files just written, the stops and their floor points, one lower and one upper image with what
// was found in them, the accuracy when the room's truth is known — and writes it.

#include <optional>
#include <string>
#include <vector>

#include "omnihouse/geometry/pose2.h"
#include "omnihouse/layout/floor_layout.h"
#include "omnihouse/layout/wall_images.h"
#include "omnihouse/navigation/survey_record.h"
#include "omnihouse/sim/room.h"

namespace omnihouse::cli {

struct ReportContext {
  std::string title, subtitle;
  std::optional<sim::Room> truth;  // a simulated survey's room
};

// Writes out_dir/report.html from out_dir's layout.json, house.glb and floorplan.svg (already
// written) and the survey's stops. `views` may be nullopt (no upper table): no images then.
// Returns "" or the error.
std::string WriteReport(const ReportContext& context, const layout::FloorLayout& floor,
                        const std::vector<navigation::CycleRecord>& cycles, const std::vector<layout::StopImages>& stops,
                        const std::optional<layout::RigViews>& views, double l_bias_cm, const std::string& out_dir);

}  // namespace omnihouse::cli
