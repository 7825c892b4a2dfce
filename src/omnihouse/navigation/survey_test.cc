// SPDX-License-Identifier: MIT
// Issue 4 §5: surveys of the shared rooms in the simulator, with the default noise, drift and slip.
// The survey sees only the rendered images, its commanded odometry and the rig calibrated from the
// rendered calibration scene; the truth (the room, the true poses) is used here only to check.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "omnihouse/navigation/survey.h"
#include "omnihouse/sim/room.h"
#include "omnihouse/testing/simulated_survey.h"
#include "omnihouse/testing/shared_rooms.h"

namespace omnihouse::navigation {
namespace {

// Surveys the room with seed 1 and prints what it found (DIAG=1: the pose error of every cycle).
testing::SimulatedSurvey SurveyRoom(const sim::Room& room) {
  const testing::SimulatedSurvey o = testing::RunIdealUnitSurvey(
      room, 1, SurveyOptions{}, [](const CycleRecord& r, const geometry::Pose2& truth, const sim::SimulatedVehicle&) {
        if (std::getenv("DIAG"))
          std::printf("  cycle %d: pose error %.2f cm, heading error %.3f deg\n", r.cycle,
                      (r.pose.translation - truth.translation).norm(),
                      geometry::NormalizeAngle(r.pose.rotation_rad - truth.rotation_rad) * 57.2958);
      });
  for (size_t i = 0; i < o.walls.size(); ++i)
    std::printf("%s wall %zu (room wall %d): %zu points, RMS %.2f cm, max %.2f cm\n", room.name.c_str(), i,
                o.walls[i].room_wall, o.walls[i].errors_cm.size(), o.walls[i].rms_cm, o.walls[i].max_cm);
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
  const testing::SimulatedSurvey o = SurveyRoom(room);
  EXPECT_EQ(o.summary.stop, StopReason::kBackAtStart) << StopReasonName(o.summary.stop);
  EXPECT_EQ(o.summary.walls, static_cast<int>(room.corners.size()));
  EXPECT_EQ(o.collisions, 0);
  EXPECT_LT(o.start_distance_cm, 50.0);
  for (int i = 0; i < o.summary.walls; ++i) {
    EXPECT_GE(o.summary.wall_data[i].size(), 20u) << "wall " << i;
    EXPECT_LE(o.walls[i].max_cm, kMaxPointErrorCm) << "wall " << i;
    EXPECT_LE(o.walls[i].rms_cm, kRmsPointErrorCm) << "wall " << i;
  }
}

TEST(SurveyTest, BoxReturnsToStartWithEveryWall) { ExpectCompleteSurvey(testing::SharedBox()); }

// Issue 13 §1, §5: the box's door open 45 degrees into the room, its leaf across the path along
// wall 2 (tip 57 cm out, the robot following 75 cm out with its body's corridor 34 cm either side).
// The robot goes round it (a detour: four turns that make no new wall) and closes with 4 walls.
TEST(SurveyTest, GoesRoundAnOpenDoorsLeaf) {
  sim::Room room = testing::SharedBox();
  ASSERT_EQ(room.openings[0].type, sim::Opening::Type::kDoor);
  room.openings[0].offset_cm = 150.0;
  room.openings[0].open_deg = 45.0;
  int detour_turns = 0, last_wall = 0;
  bool last_turned = false;
  const testing::SimulatedSurvey o = testing::RunIdealUnitSurvey(
      room, 1, SurveyOptions{}, [&](const CycleRecord& r, const geometry::Pose2&, const sim::SimulatedVehicle&) {
        if (last_turned && r.wall_index == last_wall) ++detour_turns;
        if (std::getenv("DIAG"))
          std::printf("  cycle %d wall %d F %.1f turn %.0f fwd %.1f\n", r.cycle, r.wall_index, r.distances.front.value_or(-1),
                      r.command.turn_rad * 57.2958, r.command.forward_cm);
        last_turned = r.command.turn_rad != 0.0;
        last_wall = r.wall_index;
      });
  EXPECT_EQ(o.summary.stop, StopReason::kBackAtStart) << StopReasonName(o.summary.stop);
  EXPECT_EQ(o.summary.walls, 4);
  EXPECT_EQ(o.collisions, 0);
  EXPECT_EQ(detour_turns, 4);
  // Without the detour Alg. 4.4 turns at the leaf as at a corner and the survey does not close with 4.
  SurveyOptions without;
  without.detour.enabled = false;
  const testing::SimulatedSurvey w = testing::RunIdealUnitSurvey(room, 1, without);
  EXPECT_FALSE(w.summary.stop == StopReason::kBackAtStart && w.summary.walls == 4)
      << StopReasonName(w.summary.stop) << " with " << w.summary.walls << " walls";
}
TEST(SurveyTest, LRoomReturnsToStartWithEveryWall) { ExpectCompleteSurvey(testing::SharedLRoom()); }
TEST(SurveyTest, ThesisLabReturnsToStartWithEveryWall) { ExpectCompleteSurvey(testing::SharedThesisLab()); }

// The thesis' perception (Alg. 4.1 as written with T = 120, between the default floor's and
// mopboard's grey levels at a fixed exposure of 0.9; the nearest-entry look-up (4.18)) in the same
// loop, same seed, both at that fixed exposure (the thesis' threshold is one for its camera's
// setting; with auto-exposure its grey levels move, and in the thesis lab it happens to do better:
// 1.36 cm): it closes the loop too, with less accurate WallData.
TEST(SurveyTest, ThesisPerceptionClosesTheLoopWithLessAccurateWallData) {
  PerceptionOptions thesis;
  thesis.edge_detector = EdgeDetector::kThesis;
  thesis.detector.threshold = 120;
  thesis.lookup = camera::LookupMethod::kNearestEntry;
  sim::RenderOptions fixed;
  fixed.auto_exposure = false;
  for (const sim::Room& room : {testing::SharedBox(), testing::SharedLRoom(), testing::SharedThesisLab()}) {
    const testing::SimulatedSurvey t = testing::RunIdealUnitSurvey(room, 1, SurveyOptions{}, nullptr, thesis, nullptr, fixed);
    const testing::SimulatedSurvey i = testing::RunIdealUnitSurvey(room, 1, SurveyOptions{}, nullptr, {}, nullptr, fixed);
    const double rms_t = testing::OverallRmsCm(t.walls), rms_i = testing::OverallRmsCm(i.walls);
    std::printf("%s: WallData RMS %.2f cm with the thesis' perception, %.2f cm improved\n", room.name.c_str(), rms_t, rms_i);
    EXPECT_EQ(t.summary.stop, StopReason::kBackAtStart) << room.name;
    EXPECT_EQ(t.summary.walls, room.wall_count()) << room.name;
    EXPECT_EQ(t.collisions, 0) << room.name;
    EXPECT_LT(rms_t, 2.0) << room.name;
    EXPECT_LT(rms_i, 0.6 * rms_t) << room.name;
  }
}

// Issue 13 §1: a dark mopboard on glossy light tiles, and a white one on dark glossy planks. The
// floor model drives round the first as Otsu's rule does. In the second Otsu's rule (a dark
// mopboard on a light floor) loses the wall at the first cycle; the floor model follows three
// walls with WallData on the true walls, and then (measured: cycle 15, after the third corner) a
// glint where two planks meet near the body reads as a wall ahead: work left for issue 13.
TEST(SurveyTest, TheFloorModelFollowsMopboardsOfEitherPolarity) {
  PerceptionOptions floor_model;
  floor_model.edge_detector = EdgeDetector::kFloor;
  sim::Material planks(Eigen::Vector3d(0.12, 0.06, 0.03));
  planks.texture = sim::Texture::kPlanks;
  planks.scale_cm = 15;
  planks.contrast = 0.3;
  planks.gloss = 0.3;
  sim::Material tiles(Eigen::Vector3d(0.70, 0.67, 0.60));
  tiles.texture = sim::Texture::kTiles;
  tiles.scale_cm = 30;
  tiles.contrast = 0.1;
  tiles.gloss = 0.6;
  struct Look {
    const char* name;
    sim::Material floor, mopboard;
  };
  for (const Look& look : {Look{"dark mopboard on glossy tiles", tiles, sim::Material(0.08, 0.08, 0.08)},
                           Look{"white mopboard on dark planks", planks, sim::Material(0.84, 0.84, 0.84)}}) {
    sim::Room room = testing::SharedBox();
    room.materials.floor = look.floor;
    room.materials.mopboard = look.mopboard;
    const testing::SimulatedSurvey f = testing::RunIdealUnitSurvey(room, 1, SurveyOptions{}, nullptr, floor_model);
    const testing::SimulatedSurvey o = testing::RunIdealUnitSurvey(room, 1, SurveyOptions{}, nullptr, {});
    std::printf("%s: floor model %s after %d cycles, %d walls, WallData RMS %.2f cm; Otsu %s after %d cycles\n", look.name,
                StopReasonName(f.summary.stop), f.summary.cycles, f.summary.walls, testing::OverallRmsCm(f.walls),
                StopReasonName(o.summary.stop), o.summary.cycles);
    EXPECT_EQ(f.collisions, 0) << look.name;
    for (size_t i = 0; i < f.walls.size(); ++i) EXPECT_LE(f.walls[i].max_cm, kMaxPointErrorCm) << look.name << " wall " << i;
    if (look.floor == tiles) {
      EXPECT_EQ(f.summary.stop, StopReason::kBackAtStart) << look.name;
      EXPECT_EQ(f.summary.walls, room.wall_count()) << look.name;
    } else {
      EXPECT_LE(o.summary.cycles, 2) << look.name;
      EXPECT_GE(f.summary.cycles, 12) << look.name;
      EXPECT_GE(f.summary.walls, 3) << look.name;
    }
  }
}

// Issue 13 §1-2: a white mopboard 12 cm tall on a plain light grey floor, under a cream wall (as in
// generated-1010-4 of `stress --realism varied`). The horizontal floor takes more of the lamps'
// light than the mopboard's face, so the floor model's boundary is the mopboard's top, located on
// the floor about H / (H - 12) times too far. Without the parallax every WallData point lies
// 20 cm or more behind its wall; with it, the survey measures the height on the walls it drives at
// and its WallData lies on the true walls. Measured (seed 1): scale 0.656 against 1 - 12 / H =
// 0.657, the WallData within 1.8 cm of the walls; without, 36 cm.
TEST(SurveyTest, AMopboardTheFloorsShadeIsMeasuredByParallax) {
  PerceptionOptions floor_model;
  floor_model.edge_detector = EdgeDetector::kFloor;
  sim::Room room = testing::SharedBox();
  room.materials.floor = sim::Material(Eigen::Vector3d(0.6, 0.6, 0.6));
  room.materials.mopboard = sim::Material(Eigen::Vector3d(0.8, 0.8, 0.8));
  room.materials.wall = sim::Material(Eigen::Vector3d(0.81, 0.76, 0.65));
  room.mopboard_height_cm = 12.0;
  const double ideal_focal_cm = sim::IdealHardware().lower.focal_height_cm;  // the truth, for the check
  double last_scale = 1.0;
  int measured = 0;
  const testing::SimulatedSurvey with = testing::RunIdealUnitSurvey(
      room, 1, SurveyOptions{},
      [&](const CycleRecord& r, const geometry::Pose2&, const sim::SimulatedVehicle&) {
        last_scale = r.range_scale;
        measured += r.parallax_ratio.has_value();
      },
      floor_model);
  SurveyOptions off;
  off.parallax.enabled = false;
  const testing::SimulatedSurvey without = testing::RunIdealUnitSurvey(room, 1, off, nullptr, floor_model);
  double with_max = 0.0, without_max = 0.0;
  for (const testing::WallCheck& w : with.walls) {
    with_max = std::max(with_max, w.max_cm);
    std::printf("  wall (room wall %d): %zu points, RMS %.2f cm, max %.2f cm\n", w.room_wall, w.errors_cm.size(), w.rms_cm, w.max_cm);
  }
  for (const testing::WallCheck& w : without.walls) without_max = std::max(without_max, w.max_cm);
  std::printf("parallax: %s after %d cycles, %d walls, %d measurements, scale %.3f (1 - h / H = %.3f), WallData max %.2f "
              "cm; without: %s after %d cycles, WallData max %.2f cm\n",
              StopReasonName(with.summary.stop), with.summary.cycles, with.summary.walls, measured, last_scale,
              1.0 - room.mopboard_height_cm / ideal_focal_cm, with_max, StopReasonName(without.summary.stop),
              without.summary.cycles, without_max);
  EXPECT_GT(without_max, 15.0);
  EXPECT_EQ(with.summary.stop, StopReason::kBackAtStart);
  EXPECT_EQ(with.summary.walls, room.wall_count());
  EXPECT_EQ(with.collisions, 0);
  EXPECT_NEAR(last_scale, 1.0 - room.mopboard_height_cm / ideal_focal_cm, 0.01);
  EXPECT_LE(with_max, kMaxPointErrorCm);
}

// Issue 13 §1: a sun patch across the path (navigation/floor_parallax.h). A long room, a window in
// the end wall with the sun low behind it: a bright patch on the floor 70-290 cm from that wall,
// across the path 75 cm from wall 0. From near, the floor model takes the patch's near edge for
// the floor's end; the plane parallax of the captures on the way shows the floor going on beyond
// it. So do, without the parallax, the sight lines of the captures from farther back: their floor
// model passed the edge (a patch on the floor) and saw the floor on to the end wall's foot, too far
// off to locate (DetectFloorBoundary's clear_ends), and what they saw through is no obstacle.
TEST(SurveyTest, TheEdgeOfASunPatchAcrossThePathIsNoWall) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  PerceptionOptions floor_model;
  floor_model.edge_detector = EdgeDetector::kFloor;
  sim::Room room;
  room.name = "sunlit";
  room.corners = {{0, 0}, {700, 0}, {700, 300}, {0, 300}};
  room.materials.floor = sim::Material(Eigen::Vector3d(0.7, 0.6, 0.5));
  room.openings = {{sim::Opening::Type::kWindow, 3, 150, 120, 40, 170, {}, 0.0, 3.0}};
  room.sun = sim::Sun{180.0 * kDeg, 30.0 * kDeg, 10.0};
  room.start = {600, 75, 180.0 * kDeg};
  ASSERT_FALSE(sim::ValidateRoom(room));
  // How far the robot has truly come from its start when it first turns right.
  size_t on_the_floor = 0;  // points the records mark as found on the floor
  auto first_right_turn_cm = [&](const SurveyOptions& options) {
    double reached = -1.0;
    on_the_floor = 0;
    testing::RunIdealUnitSurvey(
        room, 1, options,
        [&](const CycleRecord& r, const geometry::Pose2& truth, const sim::SimulatedVehicle&) {
          if (std::getenv("DIAG"))
            std::printf("  cycle %d from start %.0f F %.1f turn %.0f fwd %.1f\n", r.cycle, truth.translation.norm(),
                        r.distances.front.value_or(-1), r.command.turn_rad / kDeg, r.command.forward_cm);
          if (reached < 0.0 && r.command.turn_rad < 0.0) reached = truth.translation.norm();
          on_the_floor += r.floor_edge_points.size();
        },
        floor_model);
    return reached;
  };
  SurveyOptions without;
  without.floor_parallax.enabled = false;
  const double with = first_right_turn_cm(SurveyOptions{});
  const size_t marked = on_the_floor;
  const double with_out = first_right_turn_cm(without);
  std::printf("first right turn %.0f cm from the start (%zu points recorded on the floor); without the floor's "
              "parallax %.0f cm\n", with, marked, with_out);
  EXPECT_GT(marked, 0u);
  EXPECT_EQ(on_the_floor, 0u);
  // The patch's near edge lies 306 cm ahead of the start, the end wall 600 cm: the robot stops
  // about safeRange_F (75 cm) short of the end wall. Measured: 518 cm, and 518 cm without the
  // parallax (219 cm when the lines that ended at the end wall's too-thin foot said nothing).
  EXPECT_GT(with_out, 480.0);
  EXPECT_LT(with_out, 540.0);
  EXPECT_GT(with, 480.0);
  EXPECT_LT(with, 540.0);
}

}  // namespace
}  // namespace omnihouse::navigation
