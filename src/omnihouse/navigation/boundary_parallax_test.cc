// SPDX-License-Identifier: MIT
#include "omnihouse/navigation/boundary_parallax.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "omnihouse/geometry/frames.h"

namespace omnihouse::navigation {
namespace {

// A wall across the path at `range` cm (from x = -120 to 120, one point per 2 cm) and one along it
// on the left at 75 cm, in scan order (increasing azimuth from X_local).
std::vector<Eigen::Vector2d> Scan(double range) {
  std::vector<Eigen::Vector2d> pts;
  for (double x = 120; x >= -120; x -= 2) pts.emplace_back(x, range);
  for (double y = range - 10; y >= -100; y -= 2) pts.emplace_back(-75, y);
  return pts;
}

TEST(BoundaryParallax, TheWallAheadAcrossThePath) {
  const BoundaryParallaxOptions o;
  const std::optional<SegmentSeen> seen = WallAhead(Scan(140), SegmentOptions{}, o);
  ASSERT_TRUE(seen);
  EXPECT_NEAR(std::abs(seen->line.c), 140.0, 1e-6);
  EXPECT_NEAR(std::max(seen->a.x(), seen->b.x()), 120.0, 1e-6);
  EXPECT_NEAR(std::min(seen->a.x(), seen->b.x()), -120.0, 1e-6);
  // Farther than max_range_cm, or only beside the path: none.
  EXPECT_FALSE(WallAhead(Scan(450), SegmentOptions{}, o));
  std::vector<Eigen::Vector2d> aside;
  for (double x = -30; x >= -120; x -= 2) aside.emplace_back(x, 100);
  EXPECT_FALSE(WallAhead(aside, SegmentOptions{}, o));
}

TEST(BoundaryParallax, AMopboardsTopApproachesFasterThanTheRobot) {
  const BoundaryParallaxOptions o;
  // The top of a 14 cm mopboard under a 35 cm focal height: k = 35 / 21. The true wall 90 cm
  // ahead; the robot turns 8 degrees and its mast moves 30 cm along its new heading.
  const double k = 35.0 / 21.0, turn = 8.0 * std::acos(-1.0) / 180.0;
  geometry::Pose2 after_in_before;
  after_in_before.rotation_rad = turn;
  after_in_before.translation = 30.0 * Eigen::Vector2d(-std::sin(turn), std::cos(turn));
  const geometry::Line2 before = *geometry::Line2::FromCoefficients(0, 1, -k * 90.0);
  // The wall in the second capture's frame, its points seen k times too far.
  const Eigen::Vector2d a = after_in_before.Inverse()(Eigen::Vector2d(-50, 90)) * k;
  const Eigen::Vector2d b = after_in_before.Inverse()(Eigen::Vector2d(50, 90)) * k;
  const std::optional<double> r = ParallaxRatio(before, *geometry::Line2::ThroughPoints(a, b), after_in_before, o);
  ASSERT_TRUE(r);
  EXPECT_NEAR(*r, k, 1e-9);
  geometry::Pose2 short_move;
  short_move.translation = Eigen::Vector2d(0, 10);
  EXPECT_FALSE(ParallaxRatio(before, before, short_move, o));  // too short a move
  geometry::Pose2 move;
  move.translation = Eigen::Vector2d(0, 30);
  EXPECT_FALSE(ParallaxRatio(before, *geometry::Line2::FromCoefficients(0, 1, -k * 90.0 + 2.0), move, o));  // another wall
  EXPECT_FALSE(ParallaxRatio(before, *geometry::Line2::FromCoefficients(1, 1, -100), move, o));  // another direction
}

TEST(BoundaryParallax, EstablishedOnlyWhenSeveralAgreeAndOutnumberTheFloor) {
  const BoundaryParallaxOptions o;
  EXPECT_FALSE(EstablishedRatio({1.46}, o));
  EXPECT_TRUE(EstablishedRatio({1.46, 1.44}, o));
  const std::optional<double> k = EstablishedRatio({1.46, 1.44, 1.45}, o);
  ASSERT_TRUE(k);
  EXPECT_NEAR(*k, 1.45, 1e-9);
  // The foot seen on other walls as often: no established height (a room of both).
  EXPECT_FALSE(EstablishedRatio({1.66, 1.70, 1.04, 1.00}, o));
  EXPECT_TRUE(EstablishedRatio({1.66, 1.70, 1.04}, o));
  // Outliers of a changed wall, or beyond any mopboard's height, do not agree.
  EXPECT_FALSE(EstablishedRatio({1.0, 3.03, 3.03, 0.99}, o));
  EXPECT_FALSE(EstablishedRatio({1.2, 1.5, 1.8, 2.1}, o));
  // The floor's own boundary: nothing to establish.
  EXPECT_FALSE(EstablishedRatio({0.99, 1.02, 1.0}, o));
}

TEST(BoundaryParallax, OneMeasurementAboveTheFloorMakesTheRangesProvisional) {
  const BoundaryParallaxOptions o;
  EXPECT_FALSE(ProvisionalRatio({}, o));
  EXPECT_FALSE(ProvisionalRatio({0.99, 1.02}, o));  // the foot seen
  // generated-1048-10: 1.98 after the first step; the walls ahead may be half as far as they look.
  const std::optional<double> one = ProvisionalRatio({1.984}, o);
  ASSERT_TRUE(one);
  EXPECT_NEAR(*one, 1.984, 1e-9);
  // generated-1001-6: a wall's foot seen after a 14 cm mopboard's top: still provisional (the foot
  // of one wall seen says nothing of the next's).
  const std::optional<double> mixed = ProvisionalRatio({1.676, 1.005}, o);
  ASSERT_TRUE(mixed);
  EXPECT_NEAR(*mixed, 1.676, 1e-9);
  EXPECT_NEAR(*ProvisionalRatio({1.66, 1.70, 1.04}, o), 1.68, 1e-9);
  EXPECT_FALSE(ProvisionalRatio({3.03, 0.5}, o));  // beyond any mopboard, below the floor
}

// A wall beside at 75 cm as located on the floor with a door in it (x = -45: its foot is on the
// floor, at its true range) from y = 0 to 80; the mopboard's top elsewhere, 75 = 45 / 0.6.
std::vector<Eigen::Vector2d> WallWithADoor() {
  std::vector<Eigen::Vector2d> pts;
  for (double y = 150; y >= -150; y -= 3) pts.emplace_back(y >= 0 && y <= 80 ? -45.0 : -75.0, y);
  return pts;
}

TEST(BoundaryParallax, ADoorsFootStaysWhereItIs) {
  const std::vector<Eigen::Vector2d> raw = WallWithADoor();
  std::vector<Eigen::Vector2d> placed = raw;
  for (Eigen::Vector2d& p : placed) p *= 0.6;
  const std::vector<char> floor_level = FloorLevelInAWallsPlane(placed, raw, SegmentOptions{});
  int door = 0, wrong = 0;
  for (size_t i = 0; i < raw.size(); ++i) {
    const bool in_door = raw[i].x() == -45.0;
    door += in_door && floor_level[i];
    wrong += !in_door && floor_level[i];
  }
  EXPECT_EQ(door, 27);  // y = 0, 3, ..., 78
  EXPECT_EQ(wrong, 0);
  // Nothing is scaled: nothing to keep.
  for (const char f : FloorLevelInAWallsPlane(raw, raw, SegmentOptions{})) EXPECT_FALSE(f);
}

TEST(BoundaryParallax, TheWallsDrivenAtSayWhichBoundaryTheyShow) {
  std::vector<Eigen::Vector2d> raw;
  for (double y = 150; y >= -150; y -= 3) raw.emplace_back(-75.0, y);
  geometry::Pose2 gcs_from_local;
  gcs_from_local.translation = Eigen::Vector2d(100, 50);
  auto all = [](const std::vector<Shown>& shown, Shown s) {
    return std::all_of(shown.begin(), shown.end(), [s](Shown x) { return x == s; });
  };
  // The wall measured on the floor when it stood ahead: where its raw points lie.
  const std::vector<BoundaryWall> floor_wall = {{Eigen::Vector2d(25, -300), Eigen::Vector2d(25, 100), true}};
  EXPECT_TRUE(all(WhatTheWallsShow(raw, 0.6, gcs_from_local, floor_wall, SegmentOptions{}), Shown::kFloor));
  // Measured at the top: where its scaled points lie (x = 100 - 45).
  const std::vector<BoundaryWall> top_wall = {{Eigen::Vector2d(55, -300), Eigen::Vector2d(55, 100), false}};
  EXPECT_TRUE(all(WhatTheWallsShow(raw, 0.6, gcs_from_local, top_wall, SegmentOptions{}), Shown::kTop));
  // Both: no say. Another wall, or one 300 cm away along the line: no say either.
  const std::vector<BoundaryWall> both = {floor_wall[0], top_wall[0]};
  EXPECT_TRUE(all(WhatTheWallsShow(raw, 0.6, gcs_from_local, both, SegmentOptions{}), Shown::kUnknown));
  const std::vector<BoundaryWall> elsewhere = {{Eigen::Vector2d(25, 500), Eigen::Vector2d(25, 700), true},
                                               {Eigen::Vector2d(-100, 0), Eigen::Vector2d(-100, 200), true}};
  EXPECT_TRUE(all(WhatTheWallsShow(raw, 0.6, gcs_from_local, elsewhere, SegmentOptions{}), Shown::kUnknown));
}

TEST(BoundaryParallax, TheCyclesBeforeTheHeightWasKnownAreBroughtToIt) {
  std::vector<CycleRecord> cycles(4);
  FloorPoint p;
  p.p_in_local = Eigen::Vector2d(-75, 10);
  for (CycleRecord& c : cycles) c.points = {p};
  cycles[1].range_scale = 0.61;
  cycles[2].range_scale = 0.6;  // refined
  // cycles[3]: the floor the default again (the walls whose foot was seen outnumber the others)
  std::vector<CycleRecord> never = cycles;
  for (CycleRecord& c : never) c.range_scale = 1.0;
  EXPECT_FALSE(ToEstablishedRangeScale(never, 5.0));
  EXPECT_EQ(ToEstablishedRangeScale(cycles, 5.0), 0.6);
  EXPECT_NEAR(cycles[0].points[0].p_in_local.x(), -45.0, 1e-9);
  EXPECT_NEAR(cycles[0].points[0].p_in_local.y(), 6.0, 1e-9);
  EXPECT_EQ(cycles[0].range_scale, 0.6);
  const Eigen::Vector2d g = geometry::GcsFromCcsLocal(Eigen::Vector2d(-45, 6), cycles[0].pose, 5.0);
  EXPECT_NEAR((cycles[0].points[0].p_in_gcs - g).norm(), 0.0, 1e-9);
  for (size_t k = 1; k < 4; ++k) EXPECT_NEAR(cycles[k].points[0].p_in_local.x(), -75.0, 1e-9) << k;  // as placed
  EXPECT_EQ(cycles[3].range_scale, 1.0);
}

}  // namespace
}  // namespace omnihouse::navigation
