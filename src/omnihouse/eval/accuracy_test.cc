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
    EXPECT_FALSE(r.iou_3d.has_value());
    // The layout has no openings: every one of the room's is missed, none is claimed wrongly.
    EXPECT_EQ(r.openings_real, static_cast<int>(room.openings.size()));
    EXPECT_EQ(r.openings_estimated, 0);
    EXPECT_TRUE(r.openings_compared);
    ASSERT_EQ(r.openings.size(), room.openings.size());
    for (const OpeningAccuracy& o : r.openings) EXPECT_FALSE(o.layout_opening.has_value());
    EXPECT_EQ(r.opening_recall, 0.0);
    EXPECT_EQ(r.opening_precision, 1.0);
    EXPECT_FALSE(r.opening_max_abs_edge_error_cm.has_value());
    EXPECT_FALSE(r.openings_target_met);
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
  // Without matched walls an opening's wall index means nothing: counted, not compared.
  EXPECT_FALSE(r.openings_compared);
  EXPECT_EQ(r.openings_real, 2);
  EXPECT_TRUE(r.openings.empty());
  EXPECT_FALSE(r.opening_recall.has_value());
  EXPECT_FALSE(r.opening_precision.has_value());
  EXPECT_FALSE(r.openings_target_met);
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

// Each matched wall carries its layout wall's sigma, also where the error is nil (the ratio alone
// would not give it back).
TEST(Accuracy, WallsCarryTheirSigma) {
  const sim::Room room = SharedBox();
  layout::FloorLayout layout = LayoutOf(room, SomeMotion());
  ASSERT_EQ(layout.walls.size(), layout.corners.size());
  for (layout::WallEstimate& w : layout.walls) w.sigma_cm = 0.7;
  const AccuracyReport r = Evaluate(room, layout);
  ASSERT_TRUE(r.walls_matched);
  for (const WallAccuracy& w : r.walls) {
    EXPECT_EQ(w.sigma_cm, 0.7);
    EXPECT_NEAR(*w.error_sigmas, w.error_cm / 0.7, 1e-12);
    EXPECT_LT(std::abs(w.error_cm), 1e-6);
  }
  layout.walls[0].sigma_cm.reset();  // one wall without: exactly one matched wall has none
  int without = 0;
  for (const WallAccuracy& w : Evaluate(room, layout).walls) without += !w.sigma_cm && !w.error_sigmas;
  EXPECT_EQ(without, 1);
}

TEST(Accuracy, CeilingHeightError) {
  const sim::Room room = SharedBox();
  layout::FloorLayout layout = LayoutOf(room, SomeMotion());
  layout.ceiling_height_cm = 252.5;
  AccuracyReport r = Evaluate(room, layout);
  EXPECT_EQ(r.ceiling_real_cm, 250.0);
  EXPECT_EQ(r.ceiling_estimated_cm, 252.5);
  EXPECT_NEAR(*r.ceiling_error_cm, 2.5, 1e-12);
  EXPECT_NEAR(*r.ceiling_error_percent, 1.0, 1e-12);
  EXPECT_FALSE(r.ceiling_sigma_cm.has_value());
  EXPECT_FALSE(r.ceiling_error_sigmas.has_value());
  layout.ceiling_sigma_cm = 1.25;
  r = Evaluate(room, layout);
  EXPECT_EQ(r.ceiling_sigma_cm, 1.25);
  EXPECT_NEAR(*r.ceiling_error_sigmas, 2.0, 1e-12);
  layout.ceiling_height_cm = 247.5;
  EXPECT_NEAR(*Evaluate(room, layout).ceiling_error_sigmas, -2.0, 1e-12);
  layout.ceiling_sigma_cm = 0.0;  // a zero sigma gives no ratio
  EXPECT_FALSE(Evaluate(room, layout).ceiling_error_sigmas.has_value());
}

TEST(Accuracy, MopboardHeightError) {
  sim::Room room = SharedBox();
  room.mopboard_height_cm = 8.0;
  layout::FloorLayout layout = LayoutOf(room, SomeMotion());
  AccuracyReport r = Evaluate(room, layout);
  EXPECT_EQ(r.mopboard_real_cm, 8.0);
  EXPECT_FALSE(r.mopboard_estimated_cm.has_value());
  EXPECT_FALSE(r.mopboard_error_cm.has_value());
  layout.mopboard_height_cm = 7.5;
  r = Evaluate(room, layout);
  EXPECT_EQ(r.mopboard_estimated_cm, 7.5);
  EXPECT_NEAR(*r.mopboard_error_cm, -0.5, 1e-12);
  EXPECT_NEAR(*r.mopboard_error_percent, -6.25, 1e-12);
}

TEST(Accuracy, Iou3dOfTheRoomVolumes) {
  const sim::Room room = SharedBox();  // ceiling 250
  layout::FloorLayout layout = LayoutOf(room, SomeMotion());
  EXPECT_FALSE(Evaluate(room, layout).iou_3d.has_value());  // no ceiling, no volume
  layout.ceiling_height_cm = 250.0;
  EXPECT_NEAR(*Evaluate(room, layout).iou_3d, 1.0, 1e-9);
  // The same floor, a lower ceiling: the layout's prism lies inside the room's.
  layout.ceiling_height_cm = 200.0;
  EXPECT_NEAR(*Evaluate(room, layout).iou_3d, 0.8, 1e-9);
  // 404 x 300 under 260 cm, centred over the 400 x 300 room under 250 cm: the floors share 400 x 300
  // up to 250 cm, and the layout's prism holds the room's.
  sim::Room wide = SharedBox();
  wide.corners = {{0, 0}, {404, 0}, {404, 300}, {0, 300}};
  layout = LayoutOf(wide, SomeMotion());
  layout.ceiling_height_cm = 260.0;
  const AccuracyReport r = Evaluate(room, layout);
  EXPECT_NEAR(r.iou_2d, 400.0 / 404.0, 1e-6);
  EXPECT_NEAR(*r.iou_3d, (400.0 * 300 * 250) / (404.0 * 300 * 260), 1e-6);
}

// The L room (no symmetry, so every shift is told apart) as a perfect layout with its wall
// numbering shifted by 2 and its GCS moved; openings are given by room wall and moved to the
// layout's numbering here.
constexpr int kShift = 2;
layout::OpeningEstimate OnLayoutWall(const sim::Room& room, layout::OpeningEstimate o) {
  o.wall = (o.wall + kShift) % room.wall_count();
  return o;
}
layout::OpeningEstimate EstimateOf(const sim::Opening& o) {
  return {o.type == sim::Opening::Type::kDoor ? layout::OpeningEstimate::Type::kDoor : layout::OpeningEstimate::Type::kWindow,
          o.wall, o.offset_cm, o.width_cm, o.bottom_cm, o.top_cm, std::nullopt};
}
constexpr auto kDoor = layout::OpeningEstimate::Type::kDoor;
constexpr auto kWindow = layout::OpeningEstimate::Type::kWindow;

TEST(AccuracyOpenings, PerfectOpeningsAreFoundAfterShiftAndMotion) {
  const sim::Room room = SharedLRoom();
  layout::FloorLayout layout = LayoutOf(room, SomeMotion(), kShift);
  // In reverse order, so that an index-by-index comparison would fail.
  for (int i = static_cast<int>(room.openings.size()) - 1; i >= 0; --i)
    layout.openings.push_back(OnLayoutWall(room, EstimateOf(room.openings[i])));
  const AccuracyReport r = Evaluate(room, layout);
  ASSERT_EQ(r.shift, kShift);
  ASSERT_TRUE(r.openings_compared);
  ASSERT_EQ(r.openings.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(i);
    const OpeningAccuracy& o = r.openings[i];
    EXPECT_EQ(o.room_opening, i);
    EXPECT_EQ(o.room_wall, room.openings[i].wall);
    EXPECT_EQ(o.layout_opening, 2 - i);
    EXPECT_EQ(o.layout_wall, (room.openings[i].wall + kShift) % 6);
    EXPECT_TRUE(o.type_correct);
    EXPECT_EQ(o.overlap_cm, room.openings[i].width_cm);
    EXPECT_EQ(o.max_abs_edge_error_cm, 0.0);
    EXPECT_EQ(o.width_error_cm, 0.0);
    EXPECT_FALSE(o.offset_error_sigmas.has_value());
  }
  EXPECT_TRUE(r.unmatched_estimated.empty());
  EXPECT_EQ(r.openings_matched, 3);
  EXPECT_EQ(r.openings_typed_correctly, 3);
  EXPECT_EQ(r.opening_recall, 1.0);
  EXPECT_EQ(r.opening_precision, 1.0);
  EXPECT_EQ(r.opening_max_abs_edge_error_cm, 0.0);
  EXPECT_EQ(r.opening_edge_target_cm, 3.0);
  EXPECT_TRUE(r.openings_target_met);
}

TEST(AccuracyOpenings, OffMistypedMissingAndExtra) {
  // L room: door 0 on wall 5 [300, 390] x [0, 200], window 1 on wall 0 [150, 290] x [95, 185],
  // window 2 on wall 3 [60, 160] x [110, 190].
  const sim::Room room = SharedLRoom();
  layout::FloorLayout layout = LayoutOf(room, SomeMotion(), kShift);
  layout.openings = {
      // 0: a second, smaller door on the door's wall: overlaps it by 40, loses to estimate 2 (87).
      OnLayoutWall(room, {kDoor, 5, 350, 60, 0, 200, std::nullopt}),
      // 1: a window where the room has none (room wall 1).
      OnLayoutWall(room, {kWindow, 1, 50, 100, 100, 180, std::nullopt}),
      // 2: the door, off by known amounts, with sigmas (top's 0: no ratio).
      OnLayoutWall(room, {kDoor, 5, 301.5, 87, 0.5, 197.5, layout::OpeningEstimate::Sigma{0.5, 1.5, 0.25, 0.0}}),
      // 3: window 1 in the right place, typed as a door.
      OnLayoutWall(room, {kDoor, 0, 150, 140, 95, 185, std::nullopt}),
      // (window 2 is missing)
  };
  const AccuracyReport r = Evaluate(room, layout);
  ASSERT_EQ(r.shift, kShift);
  ASSERT_EQ(r.openings.size(), 3u);

  const OpeningAccuracy& door = r.openings[0];
  EXPECT_EQ(door.type, sim::Opening::Type::kDoor);
  EXPECT_EQ(door.layout_opening, 2);
  EXPECT_EQ(door.layout_wall, 1);  // (5 + 2) mod 6
  EXPECT_TRUE(door.type_correct);
  EXPECT_NEAR(door.overlap_cm, 87.0, 1e-12);
  EXPECT_NEAR(door.left_error_cm, 1.5, 1e-12);
  EXPECT_NEAR(door.right_error_cm, -1.5, 1e-12);  // 388.5 for 390
  EXPECT_NEAR(door.bottom_error_cm, 0.5, 1e-12);
  EXPECT_NEAR(door.top_error_cm, -2.5, 1e-12);
  EXPECT_NEAR(door.width_error_cm, -3.0, 1e-12);
  EXPECT_NEAR(door.max_abs_edge_error_cm, 2.5, 1e-12);  // the width is not an edge
  EXPECT_NEAR(*door.offset_error_sigmas, 3.0, 1e-12);
  EXPECT_NEAR(*door.width_error_sigmas, -2.0, 1e-12);
  EXPECT_NEAR(*door.bottom_error_sigmas, 2.0, 1e-12);
  EXPECT_FALSE(door.top_error_sigmas.has_value());

  const OpeningAccuracy& mistyped = r.openings[1];
  EXPECT_EQ(mistyped.type, sim::Opening::Type::kWindow);
  EXPECT_EQ(mistyped.layout_opening, 3);
  EXPECT_FALSE(mistyped.type_correct);
  EXPECT_EQ(mistyped.max_abs_edge_error_cm, 0.0);

  EXPECT_FALSE(r.openings[2].layout_opening.has_value());
  EXPECT_FALSE(r.openings[2].type_correct);

  EXPECT_EQ(r.unmatched_estimated, (std::vector<int>{0, 1}));
  EXPECT_EQ(r.openings_real, 3);
  EXPECT_EQ(r.openings_estimated, 4);
  EXPECT_EQ(r.openings_matched, 2);
  EXPECT_EQ(r.openings_typed_correctly, 1);
  EXPECT_NEAR(*r.opening_recall, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(*r.opening_precision, 1.0 / 4.0, 1e-15);
  EXPECT_NEAR(*r.opening_max_abs_edge_error_cm, 2.5, 1e-12);
  EXPECT_FALSE(r.openings_target_met);
}

TEST(AccuracyOpenings, GreedyByLargestOverlapIsOneToOne) {
  // Two windows side by side on wall 0, [150, 290] and [300, 400]; estimate 0 [280, 380] overlaps
  // them by 10 and 80, estimate 1 [200, 310] by 90 and 10. Largest first: 1 to the first window,
  // then 0 to the second (taking the estimates in order would give 0 to the first).
  sim::Room room = SharedLRoom();
  room.openings = {{sim::Opening::Type::kWindow, 0, 150, 140, 95, 185, {}, 0.0, {}}, {sim::Opening::Type::kWindow, 0, 300, 100, 95, 185, {}, 0.0, {}}};
  layout::FloorLayout layout = LayoutOf(room, SomeMotion(), kShift);
  layout.openings = {OnLayoutWall(room, {kWindow, 0, 280, 100, 95, 185, std::nullopt}),
                     OnLayoutWall(room, {kWindow, 0, 200, 110, 95, 185, std::nullopt})};
  const AccuracyReport r = Evaluate(room, layout);
  EXPECT_EQ(r.openings[0].layout_opening, 1);
  EXPECT_NEAR(r.openings[0].overlap_cm, 90.0, 1e-12);
  EXPECT_NEAR(r.openings[0].left_error_cm, 50.0, 1e-12);
  EXPECT_NEAR(r.openings[0].right_error_cm, 20.0, 1e-12);
  EXPECT_EQ(r.openings[1].layout_opening, 0);
  EXPECT_NEAR(r.openings[1].overlap_cm, 80.0, 1e-12);
  EXPECT_NEAR(r.openings[1].left_error_cm, -20.0, 1e-12);
  EXPECT_EQ(r.opening_recall, 1.0);
  EXPECT_EQ(r.opening_precision, 1.0);
  EXPECT_NEAR(*r.opening_max_abs_edge_error_cm, 50.0, 1e-12);
  EXPECT_FALSE(r.openings_target_met);  // found and typed, but 50 cm off
}

TEST(AccuracyOpenings, SameIntervalOnAnotherWallIsNotAMatch) {
  // The window's numbers on the wrong wall: layout wall 0 is room wall 4 under the shift, and
  // unshifted numbering (room wall 0 as layout wall 0) must not be mistaken for it.
  sim::Room room = SharedLRoom();
  room.openings = {{sim::Opening::Type::kWindow, 0, 150, 140, 95, 185, {}, 0.0, {}}};
  layout::FloorLayout layout = LayoutOf(room, SomeMotion(), kShift);
  layout.openings = {{kWindow, 0, 150, 140, 95, 185, std::nullopt}};
  const AccuracyReport r = Evaluate(room, layout);
  EXPECT_FALSE(r.openings[0].layout_opening.has_value());
  EXPECT_EQ(r.unmatched_estimated, (std::vector<int>{0}));
  EXPECT_EQ(r.opening_recall, 0.0);
  EXPECT_EQ(r.opening_precision, 0.0);
  // Touching intervals share no length: [290, 390] after [150, 290] is no match either.
  layout.openings = {OnLayoutWall(room, {kWindow, 0, 290, 100, 95, 185, std::nullopt})};
  EXPECT_FALSE(Evaluate(room, layout).openings[0].layout_opening.has_value());
}

TEST(AccuracyOpenings, NothingToFindReadsAsFoundAndNoneClaimed) {
  sim::Room room = SharedLRoom();
  room.openings.clear();
  layout::FloorLayout layout = LayoutOf(room, SomeMotion(), kShift);
  AccuracyReport r = Evaluate(room, layout);
  EXPECT_TRUE(r.openings_compared);
  EXPECT_TRUE(r.openings.empty());
  EXPECT_EQ(r.opening_recall, 1.0);
  EXPECT_EQ(r.opening_precision, 1.0);
  EXPECT_FALSE(r.opening_max_abs_edge_error_cm.has_value());
  EXPECT_TRUE(r.openings_target_met);
  // A door where there is none: nothing missed, but the only claim is wrong.
  layout.openings = {OnLayoutWall(room, {kDoor, 1, 20, 90, 0, 200, std::nullopt})};
  r = Evaluate(room, layout);
  EXPECT_EQ(r.opening_recall, 1.0);
  EXPECT_EQ(r.opening_precision, 0.0);
  EXPECT_EQ(r.unmatched_estimated, (std::vector<int>{0}));
  EXPECT_FALSE(r.openings_target_met);
}

TEST(AccuracyOpenings, EdgeTargetIsInclusive) {
  sim::Room room = SharedLRoom();
  room.openings = {{sim::Opening::Type::kDoor, 5, 300, 90, 0, 200, {}, 0.0, {}}};
  layout::FloorLayout layout = LayoutOf(room, SomeMotion(), kShift);
  layout.openings = {OnLayoutWall(room, {kDoor, 5, 303, 87, 0, 200, std::nullopt})};  // left +3, right 0
  AccuracyReport r = Evaluate(room, layout);
  EXPECT_EQ(r.opening_max_abs_edge_error_cm, 3.0);
  EXPECT_TRUE(r.openings_target_met);
  layout.openings[0].top_cm = 203.25;
  r = Evaluate(room, layout);
  EXPECT_EQ(r.opening_max_abs_edge_error_cm, 3.25);
  EXPECT_FALSE(r.openings_target_met);
  EvaluateOptions options;
  options.opening_edge_target_cm = 3.25;
  EXPECT_TRUE(Evaluate(room, layout, options).openings_target_met);
}

TEST(AccuracyTargets, MissedTargetsNameEachFigure) {
  const sim::Room room = SharedLRoom();  // walls 500, 250, 260, 230, 240, 480 cm; ceiling 250 cm; 3 openings
  layout::FloorLayout layout = LayoutOf(room, SomeMotion());
  for (const sim::Opening& o : room.openings) layout.openings.push_back(EstimateOf(o));
  layout.ceiling_height_cm = 250.0;
  EXPECT_TRUE(MissedTargets(Evaluate(room, layout)).empty());
  layout.ceiling_height_cm.reset();
  EXPECT_EQ(MissedTargets(Evaluate(room, layout)), std::vector<std::string>{"no ceiling height"});
  layout.ceiling_height_cm = 253.0;  // +1.2 %
  EXPECT_EQ(MissedTargets(Evaluate(room, layout)), std::vector<std::string>{"ceiling +1.20 % beyond 1 %"});
  layout.ceiling_height_cm = 250.0;
  // Wall 0 (500 cm) said 4 % long: mean 0.667 %, worst 4 %, perimeter +1.020 % (20 of 1960 cm).
  layout.walls[0].length_cm *= 1.04;
  const std::vector<std::string> missed = MissedTargets(Evaluate(room, layout));
  ASSERT_EQ(missed.size(), 3u);
  EXPECT_EQ(missed[0], "mean wall 0.667 % > 0.5 %");
  EXPECT_EQ(missed[1], "worst wall 4.000 % > 2 %");
  EXPECT_EQ(missed[2], "perimeter +1.020 % beyond 0.1 %");
  AccuracyTargets loose;
  loose.mean_wall_percent = 1.0;
  loose.worst_wall_percent = 4.0;
  loose.perimeter_percent = 1.1;
  EXPECT_TRUE(MissedTargets(Evaluate(room, layout), loose).empty());  // 4 % is within 4 %
}

TEST(AccuracyTargets, UnmatchedWallsAndOpeningsAreMisses) {
  const sim::Room room = SharedThesisLab();  // one door, one window
  layout::FloorLayout layout = LayoutOf(room, SomeMotion());
  layout.ceiling_height_cm = room.ceiling_height_cm;
  EXPECT_EQ(MissedTargets(Evaluate(room, layout)), std::vector<std::string>{"openings: 0 of 2 typed right, 0 extra, worst edge —"});
  // Both found, one 3.5 cm off at an edge (the target is 3 cm).
  for (const sim::Opening& o : room.openings) layout.openings.push_back(EstimateOf(o));
  layout.openings[0].width_cm += 3.5;
  EXPECT_EQ(MissedTargets(Evaluate(room, layout)), std::vector<std::string>{"openings: 2 of 2 typed right, 0 extra, worst edge 3.50 cm"});
  // Unmatched walls: the wall targets at once, and the openings are not compared; the perimeter
  // (a wall short) and the ceiling still are.
  layout.corners.pop_back();
  layout.walls.pop_back();
  const std::vector<std::string> missed = MissedTargets(Evaluate(room, layout));
  ASSERT_EQ(missed.size(), 2u);
  EXPECT_EQ(missed[0], "walls not matched (8 in the room, 7 in the layout)");
  EXPECT_EQ(missed[1].rfind("perimeter ", 0), 0u) << missed[1];
}

TEST(AccuracyTargets, ANanFigureIsAMiss) {
  AccuracyReport r;
  r.walls_matched = true;
  r.mean_abs_error_percent = std::nan("");
  r.max_abs_error_percent = 0.1;
  r.ceiling_error_percent = 0.1;
  EXPECT_EQ(MissedTargets(r), std::vector<std::string>{"mean wall nan % > 0.5 %"});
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

TEST(PolygonIou, OverlapAreas) {
  const std::vector<Vector2d> square = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  const std::vector<Vector2d> shifted = {{50, 0}, {150, 0}, {150, 100}, {50, 100}};
  const PolygonOverlap o = PolygonOverlapAreas(square, shifted, 0.1);
  EXPECT_NEAR(o.area_a, 1e4, 1e-8);
  EXPECT_NEAR(o.area_b, 1e4, 1e-8);
  EXPECT_NEAR(o.intersection, 5e3, 1e-8);
  EXPECT_NEAR(o.Iou(), 1.0 / 3.0, 1e-12);
  const PolygonOverlap one = PolygonOverlapAreas(square, {}, 0.1);
  EXPECT_NEAR(one.area_a, 1e4, 1e-8);
  EXPECT_EQ(one.area_b, 0.0);
  EXPECT_EQ(one.Iou(), 0.0);
}

TEST(EvaluateOptions, Check) {
  EXPECT_EQ(EvaluateOptions{}.Check(), "");
  EvaluateOptions o;
  o.iou_row_cm = 0;
  EXPECT_EQ(o.Check(), "iou_row_cm must be positive and finite");
  o = {};
  o.opening_edge_target_cm = -1;
  EXPECT_EQ(o.Check(), "opening_edge_target_cm must be non-negative and finite");
  EXPECT_THROW(Evaluate(SharedBox(), {}, o), std::invalid_argument);
}

}  // namespace
}  // namespace omnihouse::eval
