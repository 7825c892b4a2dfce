// SPDX-License-Identifier: MIT
#pragma once

// One simulated survey as `experiment` and `stress` run it (no session recorded): the built-in
// robot and cameras in a room, Stages 1-3 with both optimizers, each layout scored against the room.

#include <optional>
#include <string>

#include "omnihouse/eval/accuracy.h"
#include "omnihouse/io/rig_file.h"
#include "omnihouse/layout/survey_house.h"
#include "omnihouse/layout/wall_images.h"
#include "omnihouse/navigation/perception.h"
#include "omnihouse/navigation/survey.h"
#include "omnihouse/sim/renderer.h"
#include "omnihouse/sim/room.h"

namespace omnihouse::cli {

// What SurveyOnce gives: how the survey ended and both layouts' accuracy.
struct SimulatedRun {
  unsigned seed = 0;
  navigation::StopReason stop = navigation::StopReason::kNone;
  int cycles = 0;
  bool closed = false;           // back at the start, and the layouts were built
  eval::AccuracyReport thesis;   // Alg. 5.1's layout (no Stage 3)
  eval::AccuracyReport joint;    // the joint layout with Stage 3's doors, windows and ceiling
  std::string problem;           // why no layout when the loop closed but a stage failed
  std::vector<std::string> unreliable;  // the layout's failed self-checks (FloorLayout::problems)
  std::vector<std::string> notes;       // where the walls overrode the odometry (FloorLayout::notes)
};

// Surveys `room` with the unit `hardware` (its vehicle; `renderer` is built from the same unit),
// noise and slip drawn from `seed`, and builds both layouts (Stage 3 when `views` is set), scored
// by eval::Evaluate. The survey uses only `rig`, the unit's calibration.
SimulatedRun SurveyOnce(const sim::Room& room, unsigned seed, const sim::Hardware& hardware, const io::RigFile& rig,
                        const navigation::Perception& perception,
                        const std::optional<layout::RigViews>& views, const sim::Renderer& renderer,
                        const navigation::SurveyOptions& survey_options = {},
                        const layout::MopboardDepth& mopboard_depth = {});

// The worst figures (absolute values) over the layouts Add()ed; 0 before any, and for a figure a
// layout does not have.
struct WorstFigures {
  double mean_wall_percent = 0, wall_percent = 0, perimeter_percent = 0, edge_cm = 0, ceiling_percent = 0;
  void Add(const eval::AccuracyReport& a);
};

// Both layouts' width errors compared: closed, and both matched the room's walls.
inline bool Compared(const SimulatedRun& r) { return r.closed && r.thesis.walls_matched && r.joint.walls_matched; }

}  // namespace omnihouse::cli
