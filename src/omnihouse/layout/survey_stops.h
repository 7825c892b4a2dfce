// SPDX-License-Identifier: MIT
#pragma once

// The joint refinement's input from a survey's cycle records (live or from a session).

#include <vector>

#include "omnihouse/layout/joint_layout.h"
#include "omnihouse/navigation/survey_record.h"
#include "omnihouse/odometry/drift.h"

namespace omnihouse::layout {

struct SurveyStops {
  std::vector<Stop> stops;      // one per cycle: its pose and every floor point, in the VCS
  std::vector<Motion> motions;  // the commanded motion from each cycle to the next, drift corrected
};

// Every cycle's floor points (CCS_local, moved by l_bias into the VCS) and pose; between cycles the
// relative pose of the cycle's command: the heading adjustment, the straight move corrected by
// `drift` as the survey does (odometry::CorrectedPose), the turn.
SurveyStops StopsFromCycles(const std::vector<navigation::CycleRecord>& cycles, const odometry::DriftCurve& drift,
                            double l_bias_cm);

}  // namespace omnihouse::layout
