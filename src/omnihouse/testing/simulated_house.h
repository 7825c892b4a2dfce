// SPDX-License-Identifier: MIT
#pragma once

// For tests only: Stages 1-3 of a simulated survey as `omnihouse survey` runs them with the
// default optimizer: the survey, Alg. 5.1 and the joint refinement, then the doors, windows,
// ceiling and mopboard from every stop's image pair.

#include <cstdint>
#include <optional>
#include <vector>

#include "omnihouse/layout/floor_layout.h"
#include "omnihouse/layout/house_layout.h"
#include "omnihouse/layout/joint_layout.h"
#include "omnihouse/layout/survey_house.h"
#include "omnihouse/navigation/perception.h"
#include "omnihouse/testing/simulated_survey.h"

namespace omnihouse::testing {

struct SimulatedHouse {
  SimulatedSurvey survey;
  std::optional<layout::FloorLayout> thesis;  // Alg. 5.1
  std::optional<layout::JointLayout> joint;
  layout::HouseLayoutResult house;            // Stage 3 on the joint layout
  layout::FloorLayout layout;                 // the joint layout with Stage 3's results
};

// The ideal unit's calibrated rig as Stage 3 sees it.
inline layout::RigViews IdealUnitRigViews() {
  const CalibratedRig& cal = IdealUnitCalibratedRig();
  const navigation::Perception perception(cal.lower_table, cal.rig, navigation::BodyBox{}, navigation::PerceptionOptions{});
  return layout::RigViews{cal.lower_table, cal.upper_table, cal.rig, perception.vehicle_mask()};
}

// A failed stage leaves the later fields empty (the caller asserts on them).
// Stages 1-3 of a survey of the ideal unit (RunIdealUnitSurvey).
inline SimulatedHouse RunIdealUnitHouse(const sim::Room& room, std::uint32_t seed,
                                        const layout::HouseLayoutOptions& options = {},
                                        const navigation::SurveyOptions& survey_options = {}) {
  SimulatedHouse out;
  std::vector<navigation::CycleRecord> cycles;
  std::vector<robot::ImagePair> images;
  out.survey = RunIdealUnitSurvey(
      room, seed, survey_options,
      [&](const navigation::CycleRecord& r, const geometry::Pose2&, const sim::SimulatedVehicle&) { cycles.push_back(r); },
      {}, &images);
  Result<layout::SurveyHouse> built =
      layout::BuildSurveyHouse(out.survey.summary.wall_data, cycles, std::move(images), odometry::Odometer{},
                               camera::RigOptions{}.l_bias_cm, /*refine_jointly=*/true, IdealUnitRigViews(), options);
  if (!built) return out;
  out.thesis = std::move(built->thesis);
  out.joint = std::move(built->joint);
  out.house = std::move(*built->house);
  out.layout = std::move(built->layout);
  return out;
}

}  // namespace omnihouse::testing
