// SPDX-License-Identifier: MIT
#pragma once

// For tests only: a whole survey of a room in the simulator, as `omnihouse survey` runs it (the
// rig calibrated from the rendered scene, the simulated vehicle and cameras seeded alike), and
// its WallData checked against the truth. The survey itself sees only what a real robot would;
// the truth is used here to check, after the fact.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "omnihouse/geometry/polygon.h"
#include "omnihouse/geometry/pose2.h"
#include "omnihouse/navigation/survey.h"
#include "omnihouse/sim/renderer.h"
#include "omnihouse/sim/simulated_camera_pair.h"
#include "omnihouse/sim/simulated_vehicle.h"
#include "omnihouse/testing/calibrated_rig.h"

namespace omnihouse::testing {

// The ideal unit calibrated in the scene with an exact tape (ExactTapeScene), once per process.
inline const CalibratedRig& IdealUnitCalibratedRig() {
  static const CalibratedRig rig = *CalibrateRigFromScene(sim::IdealHardware(), ExactTapeScene());
  return rig;
}

// One survey wall against the room's wall it runs along.
struct WallCheck {
  int room_wall = 0;
  std::vector<Eigen::Vector2d> points_in_room;  // the WallData points, through the true start pose
  std::vector<double> errors_cm;                // each point's distance to the true wall segment
  double max_cm = 0.0, rms_cm = 0.0;
};

// The RMS of every WallData point's error over all walls.
inline double OverallRmsCm(const std::vector<WallCheck>& walls) {
  double sum2 = 0.0;
  size_t n = 0;
  for (const WallCheck& w : walls)
    for (const double e : w.errors_cm) sum2 += e * e, ++n;
  return n ? std::sqrt(sum2 / n) : 0.0;
}

struct SimulatedSurvey {
  navigation::SurveySummary summary;
  int collisions = 0;
  double start_distance_cm = 0.0;  // the true distance from the start pose at the end
  std::vector<WallCheck> walls;    // one per survey wall
};

// Called after every cycle with the record, the true pose at its capture (GCS from VCS) and the
// vehicle (its true pose now).
using CycleObserver = std::function<void(const navigation::CycleRecord&, const geometry::Pose2& true_at_capture,
                                         const sim::SimulatedVehicle&)>;

// A survey of the ideal unit (IdealUnitCalibratedRig) in `room`. The survey's walls run clockwise
// from wall 0 (the wall on the left at the start), so survey wall i lies along the room's wall
// (n - i) mod n.
inline SimulatedSurvey RunIdealUnitSurvey(const sim::Room& room, std::uint32_t seed,
                                          const navigation::SurveyOptions& options = {},
                                          const CycleObserver& observe = nullptr,
                                          const navigation::PerceptionOptions& perception_options = {},
                                          std::vector<robot::ImagePair>* images = nullptr,
                                          const sim::RenderOptions& render_options = {}) {
  const CalibratedRig& cal = IdealUnitCalibratedRig();
  const navigation::Perception perception(cal.lower_table, cal.rig, navigation::BodyBox{}, perception_options);
  const sim::Hardware unit = sim::IdealHardware();
  sim::SimulatedVehicleOptions vehicle_options;
  vehicle_options.hardware = unit.vehicle;
  vehicle_options.seed = seed;
  sim::SimulatedVehicle vehicle(room, vehicle_options);
  const sim::Renderer renderer(unit, render_options);
  sim::SimulatedCameraPairOptions camera_options;
  camera_options.seed = seed;
  sim::SimulatedCameraPair cameras(renderer, room, vehicle, camera_options);
  navigation::SurveyLoop loop(perception, options);
  SimulatedSurvey out;
  geometry::Pose2 room_at_capture = vehicle.TruePose();
  out.summary = navigation::RunSurvey(loop, vehicle, cameras, [&](const navigation::CycleRecord& r, const robot::ImagePair& pair) {
    if (images) images->push_back(pair);
    if (observe) observe(r, vehicle.RoomFromGcs().Inverse() * room_at_capture, vehicle);
    room_at_capture = vehicle.TruePose();
    return std::string();
  });
  out.collisions = static_cast<int>(vehicle.collisions().size());
  out.start_distance_cm = (vehicle.TruePose().translation - vehicle.RoomFromGcs().translation).norm();
  const int n = room.wall_count();
  for (int i = 0; i < out.summary.walls; ++i) {
    WallCheck w;
    w.room_wall = (n - i % n) % n;
    double sum2 = 0.0;
    for (const Eigen::Vector2d& p : out.summary.wall_data[i]) {
      const Eigen::Vector2d q = vehicle.RoomFromGcs()(p);
      const double d = geometry::SegmentDistance(q, q, room.WallStart(w.room_wall), room.WallEnd(w.room_wall));
      w.points_in_room.push_back(q);
      w.errors_cm.push_back(d);
      w.max_cm = std::max(w.max_cm, d);
      sum2 += d * d;
    }
    if (!w.errors_cm.empty()) w.rms_cm = std::sqrt(sum2 / w.errors_cm.size());
    out.walls.push_back(std::move(w));
  }
  return out;
}

}  // namespace omnihouse::testing
