// SPDX-License-Identifier: MIT
#include "omnihouse/eval/accuracy.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "omnihouse/geometry/polygon.h"
#include "omnihouse/testing/shared_rooms.h"

namespace omnihouse::eval {
namespace {

using Eigen::Vector2d;
using omnihouse::testing::SharedBox;
using omnihouse::testing::SharedLRoom;
using omnihouse::testing::SharedThesisLab;

// The room as a perfect layout seen in a frame gcs_from_room away, its corner list rotated so that
// layout wall (k + shift) mod n is room wall k.
layout::FloorLayout LayoutOf(const sim::Room& room, const geometry::Pose2& gcs_from_room, int shift = 0) {
  const int n = room.wall_count();
  layout::FloorLayout layout;
  layout.corners.resize(n);
  layout.walls.resize(n);
  for (int k = 0; k < n; ++k) {
    layout.corners[(k + shift) % n] = gcs_from_room(room.corners[k]);
    layout.walls[(k + shift) % n].length_cm = room.WallLength(k);
    layout.perimeter_cm += room.WallLength(k);
  }
  layout.area_cm2 = geometry::SignedArea(layout.corners);
  layout.optimizer = "joint";
  return layout;
}

// The survey's nominal frame (GCS origin at the start pose) and a pose near it, as a survey with
// some drift would end in.
geometry::Pose2 NominalRoomFromGcs(const sim::Room& room) {
  return geometry::GcsFromVehicle(room.start.x_cm, room.start.y_cm, room.start.heading_rad);
}
geometry::Pose2 RoomFromGcsNear(const sim::Room& room) {
  return NominalRoomFromGcs(room) * geometry::Pose2{Vector2d(-12.5, 4.25), 0.07};
}
// An arbitrary motion, for rooms with no symmetry to confuse.
geometry::Pose2 SomeMotion() { return geometry::Pose2{Vector2d(-120.5, 45.25), 0.7}; }

TEST(Accuracy, RigidMotionOfTheRoomHasNoError) {
  for (const sim::Room& room : {SharedBox(), SharedLRoom(), SharedThesisLab()}) {
    SCOPED_TRACE(room.name);
    const AccuracyReport r = Evaluate(room, LayoutOf(room, RoomFromGcsNear(room).Inverse()));
    ASSERT_TRUE(r.walls_matched);
    EXPECT_TRUE(r.aligned_by_corners);
    EXPECT_EQ(r.room_walls, room.wall_count());
    ASSERT_EQ(r.walls.size(), static_cast<size_t>(room.wall_count()));
    for (const WallAccuracy& w : r.walls) {
      EXPECT_EQ(w.layout_wall, w.room_wall);
      EXPECT_NEAR(w.error_cm, 0.0, 1e-9);
      EXPECT_NEAR(w.error_percent, 0.0, 1e-9);
    }
    EXPECT_NEAR(*r.mean_abs_error_percent, 0.0, 1e-9);
    EXPECT_NEAR(*r.max_abs_error_percent, 0.0, 1e-9);
    EXPECT_NEAR(r.perimeter_error_percent, 0.0, 1e-9);
    EXPECT_NEAR(r.area_error_percent, 0.0, 1e-9);
    EXPECT_NEAR(*r.corner_rms_cm, 0.0, 1e-9);
    EXPECT_NEAR(r.iou_2d, 1.0, 1e-9);
    const geometry::Pose2 expected = RoomFromGcsNear(room);
    EXPECT_NEAR(geometry::NormalizeAngle(r.room_from_gcs.rotation_rad - expected.rotation_rad), 0.0, 1e-12);
    EXPECT_NEAR((r.room_from_gcs.translation - expected.translation).norm(), 0.0, 1e-9);
    EXPECT_FALSE(r.ceiling_error_cm.has_value());  // the layout does not know its ceiling
    EXPECT_EQ(r.openings_real, static_cast<int>(room.openings.size()));
    EXPECT_FALSE(r.opening_recall.has_value());
  }
}

TEST(Accuracy, OneWallOnePercentLonger) {
  const sim::Room room = SharedThesisLab();
  layout::FloorLayout layout = LayoutOf(room, SomeMotion());
  layout.walls[3].length_cm *= 1.01;
  const AccuracyReport r = Evaluate(room, layout);
  ASSERT_TRUE(r.walls_matched);
  for (const WallAccuracy& w : r.walls) EXPECT_NEAR(w.error_percent, w.room_wall == 3 ? 1.0 : 0.0, 1e-9) << w.room_wall;
  EXPECT_NEAR(r.walls[3].error_cm, 0.01 * room.WallLength(3), 1e-9);
  EXPECT_NEAR(*r.mean_abs_error_percent, 1.0 / 8, 1e-9);
  EXPECT_NEAR(*r.max_abs_error_percent, 1.0, 1e-9);
  EXPECT_EQ(r.worst_wall, 3);
  EXPECT_NEAR(r.perimeter_error_percent, 100 * 0.01 * room.WallLength(3) / r.perimeter_real_cm, 1e-9);
  EXPECT_NEAR(r.iou_2d, 1.0, 1e-9);  // the corners did not move
}

TEST(Accuracy, WiderRoomAfterAlignment) {
  // The box surveyed 404 x 300: walls 0 and 2 one percent long, every corner 2 cm off after the
  // centring alignment, IoU 300 * 400 / (300 * 404).
  sim::Room wide = SharedBox();
  wide.corners = {{0, 0}, {404, 0}, {404, 300}, {0, 300}};
  const AccuracyReport r = Evaluate(SharedBox(), LayoutOf(wide, SomeMotion()));
  ASSERT_TRUE(r.walls_matched);
  EXPECT_NEAR(r.walls[0].error_percent, 1.0, 1e-9);
  EXPECT_NEAR(r.walls[1].error_percent, 0.0, 1e-9);
  EXPECT_NEAR(r.walls[2].error_percent, 1.0, 1e-9);
  EXPECT_NEAR(*r.corner_rms_cm, 2.0, 1e-9);
  EXPECT_NEAR(r.area_error_percent, 1.0, 1e-9);
  EXPECT_NEAR(r.iou_2d, 400.0 / 404.0, 1e-6);
}

TEST(Accuracy, CyclicShiftIsMatched) {
  const sim::Room room = SharedLRoom();
  for (int shift = 0; shift < room.wall_count(); ++shift) {
    SCOPED_TRACE(shift);
    const AccuracyReport r = Evaluate(room, LayoutOf(room, SomeMotion(), shift));
    ASSERT_TRUE(r.walls_matched);
    EXPECT_EQ(r.shift, shift);
    for (const WallAccuracy& w : r.walls) {
      EXPECT_EQ(w.layout_wall, (w.room_wall + shift) % room.wall_count());
      EXPECT_NEAR(w.error_percent, 0.0, 1e-9);
    }
    EXPECT_NEAR(*r.corner_rms_cm, 0.0, 1e-9);
    EXPECT_NEAR(r.iou_2d, 1.0, 1e-9);
  }
}

TEST(Accuracy, SymmetricRoomPrefersTheAlignmentNearTheStartPose) {
  // A rectangle fits equally well turned by 180 degrees (shift 2); the survey's nominal frame
  // (GCS origin at the start pose) decides.
  const sim::Room room = SharedBox();
  const geometry::Pose2 room_from_gcs = NominalRoomFromGcs(room);
  for (int shift : {0, 2}) {
    SCOPED_TRACE(shift);
    const AccuracyReport r = Evaluate(room, LayoutOf(room, room_from_gcs.Inverse(), shift));
    EXPECT_EQ(r.shift, shift);
    EXPECT_NEAR(geometry::NormalizeAngle(r.room_from_gcs.rotation_rad - room_from_gcs.rotation_rad), 0.0, 1e-9);
  }
}

TEST(Accuracy, DifferentWallCountsAreReportedNotMatched) {
  // The thesis lab surveyed as its bounding box, 4 walls for 8, placed by the start pose.
  const sim::Room room = SharedThesisLab();
  const geometry::Pose2 room_from_gcs = NominalRoomFromGcs(room);
  sim::Room bbox;
  bbox.corners = {{0, 0}, {323, 0}, {323, 459.6}, {0, 459.6}};
  const AccuracyReport r = Evaluate(room, LayoutOf(bbox, room_from_gcs.Inverse()));
  EXPECT_FALSE(r.walls_matched);
  EXPECT_FALSE(r.aligned_by_corners);
  EXPECT_EQ(r.room_walls, 8);
  EXPECT_EQ(r.layout_walls, 4);
  EXPECT_TRUE(r.walls.empty());
  EXPECT_FALSE(r.mean_abs_error_percent.has_value());
  EXPECT_FALSE(r.corner_rms_cm.has_value());
  EXPECT_NEAR(r.perimeter_estimated_cm, 2 * (323 + 459.6), 1e-9);
  EXPECT_NEAR(r.perimeter_real_cm, 2 * (323 + 459.6) + 2 * (252.6 - 173), 1e-9);  // the notch runs back 79.6 cm
  const double lab_area = geometry::SignedArea(room.corners);
  EXPECT_NEAR(r.iou_2d, lab_area / (323 * 459.6), 1e-6);
  // An explicit guess is used instead of the start pose: far away, no overlap.
  EvaluateOptions options;
  options.room_from_gcs_guess = geometry::Pose2{Vector2d(5000, 0), 0};
  EXPECT_EQ(Evaluate(room, LayoutOf(bbox, room_from_gcs.Inverse()), options).iou_2d, 0.0);
  // A degenerate layout does not crash either.
  layout::FloorLayout empty;
  const AccuracyReport e = Evaluate(room, empty);
  EXPECT_FALSE(e.walls_matched);
  EXPECT_EQ(e.iou_2d, 0.0);
  EXPECT_EQ(e.perimeter_estimated_cm, 0.0);
}

TEST(Accuracy, CeilingHeightError) {
  const sim::Room room = SharedBox();
  layout::FloorLayout layout = LayoutOf(room, SomeMotion());
  layout.ceiling_height_cm = 252.5;
  const AccuracyReport r = Evaluate(room, layout);
  EXPECT_EQ(r.ceiling_real_cm, 250.0);
  EXPECT_NEAR(*r.ceiling_error_cm, 2.5, 1e-12);
  EXPECT_NEAR(*r.ceiling_error_percent, 1.0, 1e-12);
}

TEST(PolygonIou, KnownOverlaps) {
  const std::vector<Vector2d> square = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  const std::vector<Vector2d> shifted = {{50, 0}, {150, 0}, {150, 100}, {50, 100}};
  EXPECT_NEAR(PolygonIou(square, shifted, 0.1), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(PolygonIou(square, square, 0.1), 1.0, 1e-12);
  // The same square turned 45 degrees about its centre: the overlap is a regular octagon and the
  // IoU is 1 / sqrt(2).
  std::vector<Vector2d> turned;
  const geometry::Pose2 turn{Vector2d(50, 50), std::numbers::pi / 4};
  for (const Vector2d& p : square) turned.push_back(turn(p - Vector2d(50, 50)));
  EXPECT_NEAR(PolygonIou(square, turned, 0.1), 1.0 / std::sqrt(2.0), 1e-5);
  // Orientation does not matter; an L inside its bounding box.
  const std::vector<Vector2d> l_cw = {{0, 0}, {0, 100}, {50, 100}, {50, 50}, {100, 50}, {100, 0}};
  EXPECT_NEAR(PolygonIou(square, l_cw, 0.1), 0.75, 1e-12);
  EXPECT_EQ(PolygonIou({}, {}, 0.1), 0.0);
}

TEST(EvaluateOptions, Check) {
  EXPECT_EQ(EvaluateOptions{}.Check(), "");
  EvaluateOptions o;
  o.iou_row_cm = 0;
  EXPECT_EQ(o.Check(), "iou_row_cm must be positive and finite");
  EXPECT_THROW(Evaluate(SharedBox(), {}, o), std::invalid_argument);
}

}  // namespace
}  // namespace omnihouse::eval
