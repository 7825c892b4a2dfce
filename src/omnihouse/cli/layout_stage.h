// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "omnihouse/io/rig_file.h"
#include "omnihouse/navigation/survey.h"

namespace omnihouse::cli {

// Stage 2 for `survey` and `rebuild`: the floor layout from a closed survey's WallData (Alg. 5.1),
// refined jointly with every cycle's points and the odometry when optimizer is "joint", written
// to out_dir/layout.json and out_dir/floorplan.svg and summarized on stdout. Returns the exit code; errors go to stderr
// prefixed with `command`.
int BuildFloorLayout(const navigation::SurveySummary& summary, const std::vector<navigation::CycleRecord>& cycles,
                     const io::RigFile& rig, const std::string& optimizer, const std::string& out_dir,
                     const std::string& command);

}  // namespace omnihouse::cli
