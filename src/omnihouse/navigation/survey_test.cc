// SPDX-License-Identifier: MIT
// Issue 4 §5: surveys of the shared rooms in the simulator, with the default noise, drift and slip.
// The survey sees only the rendered images, its commanded odometry and the rig calibrated from the
// rendered calibration scene; the truth (the room, the true poses) is used here only to check.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "omnihouse/geometry/polygon.h"
#include "omnihouse/navigation/survey.h"
#include "omnihouse/sim/renderer.h"
#include "omnihouse/sim/simulated_camera_pair.h"
#include "omnihouse/sim/simulated_vehicle.h"
#include "omnihouse/testing/calibrated_rig.h"
#include "omnihouse/testing/shared_rooms.h"

namespace omnihouse::navigation {
namespace {

const testing::CalibratedRig& Calibrated() {
  static const testing::CalibratedRig rig = *testing::CalibrateRigFromScene();
  return rig;
}

struct Outcome {
  SurveySummary summary;
  int collisions = 0;
  double start_distance_cm = 0.0;              // true distance from the start at the end
  std::vector<double> max_error_cm, rms_error_cm;  // per survey wall, against the true wall
};

// The survey's walls run clockwise from wall 0 (the wall on the left at the start), so survey
// wall i lies along the room's wall (n - i) mod n.
Outcome SurveyRoom(const sim::Room& room, std::uint32_t seed) {
  const auto& cal = Calibrated();
  const Perception perception(cal.lower_table, cal.rig, BodyBox{}, PerceptionOptions{});
  sim::SimulatedVehicleOptions vehicle_options;
  vehicle_options.seed = seed;
  sim::SimulatedVehicle vehicle(room, vehicle_options);
  const sim::Renderer renderer(camera::Rig(camera::RigOptions{}), sim::RenderOptions{});
  sim::SimulatedCameraPairOptions camera_options;
  camera_options.seed = seed;
  sim::SimulatedCameraPair cameras(renderer, room, vehicle, camera_options);
  SurveyLoop loop(perception, SurveyOptions{});
  Outcome o;
  geometry::Pose2 true_at_capture = vehicle.RoomFromGcs();
  o.summary = RunSurvey(loop, vehicle, cameras, [&](const CycleRecord& r, const robot::ImagePair&) {
    const geometry::Pose2 truth = vehicle.RoomFromGcs().Inverse() * true_at_capture;
    if (getenv("DIAG")) std::printf("  cycle %d: pose error %.2f cm, heading error %.3f deg\n", r.cycle, (r.pose.translation - truth.translation).norm(),
                geometry::NormalizeAngle(r.pose.rotation_rad - truth.rotation_rad) * 57.2958);
    true_at_capture = vehicle.TruePose();
    return std::string();
  });
  o.collisions = static_cast<int>(vehicle.collisions().size());
  o.start_distance_cm = (vehicle.TruePose().translation - vehicle.RoomFromGcs().translation).norm();
  const int n = static_cast<int>(room.corners.size());
  for (int i = 0; i < o.summary.walls; ++i) {
    const int k = (n - i) % n;
    const Eigen::Vector2d a = room.corners[k], b = room.corners[(k + 1) % n];
    double max = 0, sum2 = 0;
    for (const Eigen::Vector2d& p : o.summary.wall_data[i]) {
      const double d = geometry::SegmentDistance(vehicle.RoomFromGcs()(p), vehicle.RoomFromGcs()(p), a, b);
      max = std::max(max, d);
      sum2 += d * d;
    }
    const size_t m = o.summary.wall_data[i].size();
    o.max_error_cm.push_back(max);
    o.rms_error_cm.push_back(m ? std::sqrt(sum2 / m) : 0.0);
    std::printf("%s wall %d (room wall %d): %zu points, RMS %.2f cm, max %.2f cm\n", room.name.c_str(), i, k, m,
                o.rms_error_cm.back(), max);
  }
  std::printf("%s: %s after %d cycles, %d walls, %.0f cm driven, %d collisions, %.1f cm from the start\n",
              room.name.c_str(), StopReasonName(o.summary.stop), o.summary.cycles, o.summary.walls,
              o.summary.distance_cm, o.collisions, o.start_distance_cm);
  return o;
}

// The bound on every WallData point's distance from its true wall (cm), in the GCS of the
// corrected odometry: the calibrated rig's floor-point error near the robot (S_L' is within about
// a metre) plus what the corrected pose has drifted by. Measured with seed 1: max 2.1 cm, RMS at
// most 1.4 cm per wall over the three rooms (11 cm max without the Manhattan heading).
constexpr double kMaxPointErrorCm = 3.0;
constexpr double kRmsPointErrorCm = 2.0;

void ExpectCompleteSurvey(const sim::Room& room) {
  const Outcome o = SurveyRoom(room, 1);
  EXPECT_EQ(o.summary.stop, StopReason::kBackAtStart) << StopReasonName(o.summary.stop);
  EXPECT_EQ(o.summary.walls, static_cast<int>(room.corners.size()));
  EXPECT_EQ(o.collisions, 0);
  EXPECT_LT(o.start_distance_cm, 50.0);
  for (int i = 0; i < o.summary.walls; ++i) {
    EXPECT_GE(o.summary.wall_data[i].size(), 20u) << "wall " << i;
    EXPECT_LE(o.max_error_cm[i], kMaxPointErrorCm) << "wall " << i;
    EXPECT_LE(o.rms_error_cm[i], kRmsPointErrorCm) << "wall " << i;
  }
}

TEST(SurveyTest, BoxReturnsToStartWithEveryWall) { ExpectCompleteSurvey(testing::SharedBox()); }
TEST(SurveyTest, LRoomReturnsToStartWithEveryWall) { ExpectCompleteSurvey(testing::SharedLRoom()); }
TEST(SurveyTest, ThesisLabReturnsToStartWithEveryWall) { ExpectCompleteSurvey(testing::SharedThesisLab()); }

}  // namespace
}  // namespace omnihouse::navigation
