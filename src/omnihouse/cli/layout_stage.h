// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "omnihouse/cli/report_stage.h"
#include "omnihouse/io/rig_file.h"
#include "omnihouse/layout/survey_house.h"
#include "omnihouse/navigation/survey.h"
#include "omnihouse/robot/omni_camera_pair.h"

namespace omnihouse::cli {

// Stages 2 and 3 for `survey` and `rebuild`: the floor layout from a closed survey's WallData
// (Alg. 5.1), refined jointly with every cycle's points and the odometry when optimizer is "joint",
// its walls moved from the mopboard's face to the plaster by mopboard_depth;
// then the ceiling, the mopboard, the doors and windows from every cycle's image pair (`images`,
// one per cycle; Stage 3 is left out, with a note, when the rig has no upper camera table).
// Written to out_dir/layout.json, floorplan.svg, house.glb, house.obj, house.mtl and report.html
// (titled, and with the accuracy when the truth is known, from `report`), and summarized on
// stdout. Returns the exit code (kExitUnreliable when everything is written but the layout failed
// its self-checks, layout/reliability.h); errors go to stderr prefixed with `command`.
int BuildFloorLayout(const navigation::SurveySummary& summary, const std::vector<navigation::CycleRecord>& cycles,
                     std::vector<robot::ImagePair> images, const io::RigFile& rig, const std::string& optimizer,
                     const layout::MopboardDepth& mopboard_depth, const std::string& out_dir,
                     const std::string& command, const ReportContext& report);

}  // namespace omnihouse::cli
