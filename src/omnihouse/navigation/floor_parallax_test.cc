// SPDX-License-Identifier: MIT
// navigation/floor_parallax.h on rendered captures: the wall ahead stands, the tiled floor before it
// lies on the floor, and FloorRuns keeps only runs of neighbours.
//
// Estimation side (honesty rules): the rig and the lower table are the ideal unit's as calibrated
// in the rendered scene (testing::IdealUnitCalibratedRig); the truth only renders and scores.

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "omnihouse/geometry/frames.h"
#include "omnihouse/geometry/polygon.h"
#include "omnihouse/geometry/pose2.h"
#include "omnihouse/navigation/floor_parallax.h"
#include "omnihouse/navigation/perception.h"
#include "omnihouse/sim/renderer.h"
#include "omnihouse/sim/room.h"
#include "omnihouse/testing/mast_pose.h"
#include "omnihouse/testing/shared_rooms.h"
#include "omnihouse/testing/simulated_survey.h"

namespace omnihouse::navigation {
namespace {

using Eigen::Vector2d;
constexpr double kDeg = std::numbers::pi / 180.0;

struct Counts {
  int floor = 0, standing = 0, unknown = 0;
  void Add(Beyond b) { ++(b == Beyond::kFloor ? floor : b == Beyond::kStanding ? standing : unknown); }
  int total() const { return floor + standing + unknown; }
};

// A long room with a tiled floor (its joints are the texture the test sees beyond a point), and a
// lower capture before and after a straight move of 30 cm along it.
struct TwoCaptures {
  cv::Mat before, now;
  geometry::Pose2 now_pose;
  geometry::Pose2 before_from_now;  // CCS_local
  sim::Room room;
};

TwoCaptures Capture(double mast_x_before, const testing::CalibratedRig& cal, bool sunlit = false) {
  TwoCaptures t;
  t.room.name = "tiled";
  t.room.corners = {{0, 0}, {700, 0}, {700, 300}, {0, 300}};
  t.room.materials.floor.albedo = Eigen::Vector3d(0.7, 0.6, 0.5);
  t.room.materials.floor.texture = sim::Texture::kTiles;
  t.room.materials.floor.scale_cm = 30.0;
  t.room.materials.floor.contrast = 0.3;
  if (sunlit) {
    // A window in the wall ahead with the sun low behind it: a bright patch on the floor from about
    // 400 to 630 cm along the room, its near edge a boundary of the floor's look across the path.
    t.room.openings.push_back({sim::Opening::Type::kWindow, 1, 90, 120, 40, 170, {}, 0.0, 3.0});
    t.room.sun = sim::Sun{0.0, 30.0 * kDeg, 10.0};
  }
  const double l_bias = camera::RigOptions{}.l_bias_cm;  // the true rig's, for the renderer
  const geometry::Pose2 before = testing::PoseWithMastAt(l_bias, {mast_x_before, 150}, 0.0);
  t.now_pose = testing::PoseWithMastAt(l_bias, {mast_x_before + 30.0, 150}, 0.0);
  t.room.start = {before.translation.x(), before.translation.y(), 0.0};
  const sim::Renderer renderer(sim::IdealHardware(), sim::RenderOptions{});
  t.before = renderer.Render(t.room, before, 1).lower;
  t.now = renderer.Render(t.room, t.now_pose, 2).lower;
  // The survey would use its own poses (the odometry's); here the true ones.
  t.before_from_now = geometry::GcsFromCcsLocalTransform(before, cal.rig.l_bias_cm).Inverse() *
                      geometry::GcsFromCcsLocalTransform(t.now_pose, cal.rig.l_bias_cm);
  return t;
}

Perception FloorModelPerception(const testing::CalibratedRig& cal) {
  PerceptionOptions po;
  po.edge_detector = EdgeDetector::kFloor;
  return Perception(cal.lower_table, cal.rig, BodyBox{}, po);
}

TEST(FloorParallax, TheWallAheadIsNeverFoundOnTheFloor) {
  const testing::CalibratedRig& cal = testing::IdealUnitCalibratedRig();
  const Perception perception = FloorModelPerception(cal);
  const TwoCaptures t = Capture(550.0, cal);  // the wall ahead 150, then 120 cm from the mast
  const FloorParallaxOptions options;
  Counts wall;
  for (const FloorPoint& p : perception.LocateLocal(t.now)) {
    const Vector2d& q = p.p_in_local;
    if (q.y() <= 0.0 || std::abs(q.x()) > options.max_side_cm || q.norm() > options.max_range_cm) continue;
    const Vector2d in_room = t.now_pose(geometry::VcsFromCcsLocal(q, camera::RigOptions{}.l_bias_cm));
    if (geometry::DistanceToBoundary(in_room, t.room.corners) > 3.0) continue;
    wall.Add(WhatLiesBeyond(perception, t.now, t.before, t.before_from_now, q, options).verdict);
  }
  std::printf("wall's foot: %d points, %d standing, %d floor, %d unknown\n", wall.total(), wall.standing, wall.floor,
              wall.unknown);
  // Measured: 53 points, 4 standing, none on the floor, 49 without a verdict (a plain wall over a
  // plain mopboard: beyond the foot little to tell the two hypotheses apart).
  ASSERT_GE(wall.total(), 30);
  EXPECT_EQ(wall.floor, 0);
}

// The tiles' joints seen from 70-140 cm: too faint at that range for a verdict mostly (measured: 13
// of 99 found on the floor, the rest without one), and never found standing.
TEST(FloorParallax, TheTiledFloorAheadIsNeverFoundStanding) {
  const testing::CalibratedRig& cal = testing::IdealUnitCalibratedRig();
  const Perception perception = FloorModelPerception(cal);
  const TwoCaptures t = Capture(200.0, cal);  // the wall ahead 470 cm away
  const FloorParallaxOptions options;
  Counts floor;
  for (double y = 70.0; y <= 140.0; y += 7.0)
    for (double x = -40.0; x <= 40.0; x += 10.0)
      floor.Add(WhatLiesBeyond(perception, t.now, t.before, t.before_from_now, {x, y}, options).verdict);
  std::printf("floor: %d points, %d standing, %d floor, %d unknown\n", floor.total(), floor.standing, floor.floor,
              floor.unknown);
  EXPECT_EQ(floor.standing, 0);
  EXPECT_GE(floor.floor, 1);
}

TEST(FloorParallax, TheEdgeOfASunPatchAheadLiesOnTheFloor) {
  const testing::CalibratedRig& cal = testing::IdealUnitCalibratedRig();
  const Perception perception = FloorModelPerception(cal);
  const TwoCaptures t = Capture(200.0, cal, /*sunlit=*/true);
  const FloorParallaxOptions options;
  std::vector<Vector2d> points;
  std::vector<Beyond> verdicts;
  std::vector<double> off_wall;
  for (const FloorPoint& p : perception.LocateLocal(t.now)) {
    const Vector2d& q = p.p_in_local;
    if (q.y() <= 0.0 || std::abs(q.x()) > options.max_side_cm || q.norm() > options.max_range_cm) continue;
    points.push_back(q);
    verdicts.push_back(WhatLiesBeyond(perception, t.now, t.before, t.before_from_now, q, options).verdict);
    const Vector2d in_room = t.now_pose(geometry::VcsFromCcsLocal(q, camera::RigOptions{}.l_bias_cm));
    off_wall.push_back(geometry::DistanceToBoundary(in_room, t.room.corners));
  }
  const std::vector<char> runs = FloorRuns(points, verdicts, options);
  int patch = 0, patch_on_floor = 0, wall_on_floor = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (off_wall[i] > 10.0) ++patch, patch_on_floor += runs[i];
    else wall_on_floor += runs[i];
  }
  std::printf("%zu points ahead: %d off the walls (the patch's edge), %d of them found on the floor; %d of the walls'\n",
              points.size(), patch, patch_on_floor, wall_on_floor);
  // Measured: 19 points ahead, all the patch's edge, all 19 found on the floor (13 without the
  // exposure's gain, max_gain 1), no wall's.
  ASSERT_GE(patch, 15);  // the floor model takes the patch's edge for the floor's end
  EXPECT_GE(patch_on_floor, 3 * patch / 4);
  EXPECT_EQ(wall_on_floor, 0);
}

TEST(FloorParallax, NoVerdictWithoutABaselineToTellTheHypothesesApart) {
  // Both captures from one place: each hypothesis predicts the same pixel, nothing to choose.
  const testing::CalibratedRig& cal = testing::IdealUnitCalibratedRig();
  const Perception perception = FloorModelPerception(cal);
  sim::Room room = testing::SharedBox();
  room.materials.floor.texture = sim::Texture::kTiles;
  const geometry::Pose2 pose = testing::PoseWithMastAt(cal.rig.l_bias_cm, {150, 100}, 90 * kDeg);
  room.start = {pose.translation.x(), pose.translation.y(), 90 * kDeg};
  const sim::Renderer renderer(sim::IdealHardware(), sim::RenderOptions{});
  const cv::Mat a = renderer.Render(room, pose, 1).lower, b = renderer.Render(room, pose, 2).lower;
  for (double y = 70.0; y <= 180.0; y += 10.0)
    EXPECT_EQ(WhatLiesBeyond(perception, a, b, geometry::Pose2::Identity(), {0.0, y}, {}).verdict, Beyond::kUnknown) << y;
}

TEST(FloorParallax, OnlyRunsOfNeighboursFoundOnTheFloorCount) {
  FloorParallaxOptions o;
  o.min_run = 3;
  o.max_gap_cm = 6.0;
  o.grow_cm = 0.0;
  std::vector<Vector2d> points;
  for (int k = 0; k < 14; ++k) points.emplace_back(2.0 * k, 100.0);
  points.emplace_back(60.0, 100.0);  // 34 cm on
  points.emplace_back(62.0, 100.0);
  constexpr Beyond F = Beyond::kFloor, U = Beyond::kUnknown, S = Beyond::kStanding;
  //                              0  1  2  3  4  5  6  7  8  9 10 11 12 13 14 15
  const std::vector<Beyond> v = {F, F, S, F, U, F, F, U, U, F, F, S, F, F, F, F};
  // 3-6: three found on the floor, 4 bridged; 7-8 two without a verdict end it. 9-10: two, and 11
  // stands. 12-13 and 14-15: two each, 34 cm apart.
  EXPECT_EQ(FloorRuns(points, v, o), (std::vector<char>{0, 0, 0, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
  o.max_gap_cm = 40.0;  // now 12-15 is one run
  EXPECT_EQ(FloorRuns(points, v, o), (std::vector<char>{0, 0, 0, 1, 1, 1, 1, 0, 0, 0, 0, 0, 1, 1, 1, 1}));
}

TEST(FloorParallax, ARunGoesOnAlongItsLineThroughPointsWithoutAVerdict) {
  FloorParallaxOptions o;
  o.min_run = 3;
  o.grow_cm = 2.5;
  constexpr Beyond F = Beyond::kFloor, U = Beyond::kUnknown, S = Beyond::kStanding;
  std::vector<Vector2d> points;
  for (int k = 0; k < 12; ++k) points.emplace_back(2.0 * k, 100.0 - 0.5 * k);  // one sloping line
  //                              0  1  2  3  4  5  6  7  8  9 10 11
  const std::vector<Beyond> v = {U, U, S, U, U, F, F, F, U, U, U, U};
  EXPECT_EQ(FloorRuns(points, v, o), (std::vector<char>{0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1}));  // not past 2
  // The line turns at 10 (a wall's foot met at a corner): the run stops there.
  points[10] += Eigen::Vector2d(0.0, 6.0);
  points[11] += Eigen::Vector2d(0.0, 10.0);
  EXPECT_EQ(FloorRuns(points, v, o), (std::vector<char>{0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 0, 0}));
}

}  // namespace
}  // namespace omnihouse::navigation
