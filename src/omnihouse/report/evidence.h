// SPDX-License-Identifier: MIT
#pragma once

// The evidence report.html shows beside the result: where each door and window of the layout lies
// in a stop's omni-images, and which stop shows the most of them.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "omnihouse/camera/rig.h"
#include "omnihouse/layout/floor_layout.h"
#include "omnihouse/layout/house_layout.h"
#include "omnihouse/layout/wall_images.h"
#include "omnihouse/navigation/survey_record.h"

namespace omnihouse::report {

// The outline of opening `o` as stop `stop` sees it through `camera` (the pieces of its edge in
// view, each of >= 2 pixels; the upper camera's from 50 cm up, where it sees walls).
std::vector<std::vector<Eigen::Vector2d>> OpeningOutline(const layout::FloorLayout& floor, const layout::OpeningEstimate& o,
                                                         const layout::StopImages& stop, const layout::RigViews& views,
                                                         camera::CameraId camera);

// The stop whose image pair shows the most of the doors' and windows' outlines, both cameras'
// pixels added up (without `views` or openings: the one with the most floor points); stops
// without both images are skipped. nullopt when none has both. cycles[i] is stop i's record.
std::optional<int> BestEvidenceStop(const layout::FloorLayout& floor, const std::vector<navigation::CycleRecord>& cycles,
                                    const std::vector<layout::StopImages>& stops, const std::optional<layout::RigViews>& views);

}  // namespace omnihouse::report
