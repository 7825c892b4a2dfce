// SPDX-License-Identifier: MIT
#pragma once

// Stages 2 and 3 after a closed survey, as `survey`, `rebuild` and `experiment` run them: Alg. 5.1
// on WallData, the joint refinement when asked, then the ceiling, mopboard, doors and windows
// from every cycle's image pair when the rig has both tables.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "omnihouse/geometry/result.h"
#include "omnihouse/layout/floor_layout.h"
#include "omnihouse/layout/house_layout.h"
#include "omnihouse/layout/joint_layout.h"
#include "omnihouse/navigation/survey_record.h"
#include "omnihouse/odometry/drift.h"
#include "omnihouse/robot/omni_camera_pair.h"

namespace omnihouse::layout {

struct SurveyHouse {
  FloorLayout thesis;                      // Alg. 5.1 on WallData
  std::optional<JointLayout> joint;        // when refined jointly
  std::vector<StopImages> stops;           // every cycle at the pose the result used, with its images
  std::optional<HouseLayoutResult> house;  // Stage 3, when the rig's views are given
  FloorLayout layout;                      // the result: the joint (or Alg. 5.1's) layout with Stage 3's
};

// One note (FloorLayout::notes) per disagreement of the odometry with the walls, naming the cycles.
std::vector<std::string> DisagreementNotes(const std::vector<OdometryDisagreement>& disagreements,
                                           const std::vector<navigation::CycleRecord>& cycles);

// How far the mopboard's face stands proud of the plaster, as the user measured it (a ruler on
// its top edge), cm, with its 1-sigma: the walls are found at the face and reported at the plaster
// (AtPlaster). 0: the walls as found, at the face.
struct MopboardDepth {
  double cm = 0.0;
  double sigma_cm = 0.0;
};

// `images` holds one pair per cycle. Errors: "the floor layout could not be built from the walls
// found", "the joint refinement of the floor layout failed".
Result<SurveyHouse> BuildSurveyHouse(const std::vector<std::vector<Eigen::Vector2d>>& wall_data,
                                     const std::vector<navigation::CycleRecord>& cycles,
                                     std::vector<robot::ImagePair> images, const odometry::Odometer& odometer,
                                     double l_bias_cm, bool refine_jointly, const std::optional<RigViews>& views,
                                     const MopboardDepth& mopboard_depth = {}, const HouseLayoutOptions& options = {});

}  // namespace omnihouse::layout
