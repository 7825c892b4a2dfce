// SPDX-License-Identifier: MIT
#pragma once

// For tests only: Stages 1-3 of a simulated survey as `omnihouse survey` runs them with the
// default optimizer: the survey, Alg. 5.1 and the joint refinement, then the doors, windows,
// ceiling and mopboard from every stop's image pair.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

#include "omnihouse/layout/floor_layout.h"
#include "omnihouse/layout/house_layout.h"
#include "omnihouse/layout/joint_layout.h"
#include "omnihouse/layout/survey_house.h"
#include "omnihouse/navigation/drift_calibration.h"
#include "omnihouse/navigation/perception.h"
#include "omnihouse/sim/calibration_scene.h"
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

// The ideal unit's odometer as `omnihouse calibrate` leaves it: the drift curve, the wheel base,
// the heading and the turn noise it measured itself in the drift hall (navigation::CalibrateDrift, the ideal unit's
// cameras as calibrated), once per process; its distance scale the rig's nominal one (the ideal
// unit's wheels are, and nobody tapes them: cli::CalibrateDriftInScene) and its distance noise the
// robot's own guess (odometry::OdometerNoise). Throws when the run fails.
inline const odometry::Odometer& IdealUnitCalibratedOdometer() {
  static const odometry::Odometer odometer = [] {
    const sim::Hardware unit = sim::IdealHardware();
    const sim::Room room = sim::DriftCalibrationRoom();
    sim::SimulatedVehicleOptions options;
    options.hardware = unit.vehicle;
    std::optional<sim::SimulatedVehicle> vehicle(std::in_place, room, options);
    const sim::Renderer renderer(unit, sim::RenderOptions{});
    sim::SimulatedCameraPair cameras(renderer, room, *vehicle);
    sim::PlacedVehicle placed(vehicle);
    const CalibratedRig& cal = IdealUnitCalibratedRig();
    const navigation::Perception perception(cal.lower_table, cal.rig, navigation::BodyBox{}, navigation::PerceptionOptions{});
    std::uint32_t trial = 0;
    const auto run = navigation::CalibrateDrift(placed, cameras, perception, [&] {
      options.seed = 1000 + trial++;
      vehicle.emplace(room, options);
    });
    if (!run) throw std::runtime_error("the ideal unit's drift calibration failed: " + run.error());
    odometry::Odometer o;
    o.drift = run->fit.curve;
    o.noise = navigation::WithMeasuredNoise(*run, o.noise);
    o.wheels = navigation::WithMeasuredWheels(*run, o.wheels);
    return o;
  }();
  return odometer;
}

// A failed stage leaves the later fields empty (the caller asserts on them).
// Stages 1-3 of a survey of the ideal unit (RunIdealUnitSurvey), with its calibrated odometer
// (IdealUnitCalibratedOdometer) in the survey and in Stage 2, whatever survey_options.odometer says.
inline SimulatedHouse RunIdealUnitHouse(const sim::Room& room, std::uint32_t seed,
                                        const layout::HouseLayoutOptions& options = {},
                                        navigation::SurveyOptions survey_options = {},
                                        const layout::MopboardDepth& mopboard_depth = {}) {
  survey_options.odometer = IdealUnitCalibratedOdometer();
  SimulatedHouse out;
  std::vector<navigation::CycleRecord> cycles;
  std::vector<robot::ImagePair> images;
  out.survey = RunIdealUnitSurvey(
      room, seed, survey_options,
      [&](const navigation::CycleRecord& r, const geometry::Pose2&, const sim::SimulatedVehicle&) { cycles.push_back(r); },
      {}, &images);
  Result<layout::SurveyHouse> built =
      layout::BuildSurveyHouse(out.survey.summary.wall_data, cycles, std::move(images), survey_options.odometer,
                               camera::RigOptions{}.l_bias_cm, /*refine_jointly=*/true, IdealUnitRigViews(), mopboard_depth,
                               options);
  if (!built) return out;
  out.thesis = std::move(built->thesis);
  out.joint = std::move(built->joint);
  out.house = std::move(*built->house);
  out.layout = std::move(built->layout);
  return out;
}

}  // namespace omnihouse::testing
