// SPDX-License-Identifier: MIT
#pragma once

// The joint refinement's input from a survey's cycle records (live or from a session).

#include <vector>

#include "omnihouse/layout/joint_layout.h"
#include "omnihouse/navigation/survey_record.h"
#include "omnihouse/odometry/wheel_odometry.h"

namespace omnihouse::layout {

struct SurveyStops {
  std::vector<Stop> stops;      // one per cycle: its pose and every floor point, in the VCS
  std::vector<Motion> motions;  // the measured motion from each cycle to the next, drift corrected
};

// Every cycle's floor points (CCS_local, moved by l_bias into the VCS) and pose; between cycles the
// relative pose the encoders measured, drift corrected as the survey does
// (odometry::CorrectedCycleMotion).
SurveyStops StopsFromCycles(const std::vector<navigation::CycleRecord>& cycles, const odometry::Odometer& odometer,
                            double l_bias_cm);

}  // namespace omnihouse::layout
