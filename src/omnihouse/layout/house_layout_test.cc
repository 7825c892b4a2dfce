// SPDX-License-Identifier: MIT
// Stage 3: the cover ranges of Alg. 5.2, and doors, windows, the ceiling and the mopboard of
// simulated surveys of the shared rooms against the truth.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "omnihouse/eval/accuracy.h"
#include "omnihouse/layout/house_layout.h"
#include "omnihouse/layout/house_layout_internal.h"
#include "omnihouse/layout/wall_images.h"
#include "omnihouse/testing/shared_rooms.h"
#include "omnihouse/testing/simulated_house.h"

namespace omnihouse::layout {
namespace {

TEST(CoverRanges, SpotsSplitTheWallAtTheirMidpoints) {
  // Spots in survey order (the survey runs along a layout wall from its end to its start).
  const std::vector<CoverRange> r = CoverRanges(300.0, {250.0, 190.0, 130.0, 40.0});
  ASSERT_EQ(r.size(), 4u);
  EXPECT_DOUBLE_EQ(r[0].begin_cm, 220.0);
  EXPECT_DOUBLE_EQ(r[0].end_cm, 300.0);  // the first spot reaches the wall's nearer end
  EXPECT_DOUBLE_EQ(r[1].begin_cm, 160.0);
  EXPECT_DOUBLE_EQ(r[1].end_cm, 220.0);
  EXPECT_DOUBLE_EQ(r[2].begin_cm, 85.0);
  EXPECT_DOUBLE_EQ(r[2].end_cm, 160.0);
  EXPECT_DOUBLE_EQ(r[3].begin_cm, 0.0);
  EXPECT_DOUBLE_EQ(r[3].end_cm, 85.0);
}

TEST(CoverRanges, OneSpotCoversTheWallAndRangesAreClipped) {
  const std::vector<CoverRange> one = CoverRanges(120.0, {60.0});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_DOUBLE_EQ(one[0].begin_cm, 0.0);
  EXPECT_DOUBLE_EQ(one[0].end_cm, 120.0);
  // A spot beyond the wall's end (after the turn at a corner) still leaves the range on the wall.
  const std::vector<CoverRange> r = CoverRanges(100.0, {-30.0, 50.0, 130.0});
  EXPECT_DOUBLE_EQ(r[0].begin_cm, 0.0);
  EXPECT_DOUBLE_EQ(r[0].end_cm, 10.0);
  EXPECT_DOUBLE_EQ(r[2].begin_cm, 90.0);
  EXPECT_DOUBLE_EQ(r[2].end_cm, 100.0);
  EXPECT_TRUE(CoverRanges(100.0, {}).empty());
}

// Issue 5's targets for doors, windows and the ceiling on the shared rooms (default noise, drift
// and slip), 3 seeds each: every door and window found and typed right with every edge within
// 3 cm, nothing else found, the ceiling within 1 %; beyond them the mopboard within 1 cm, and
// each edge's error within 3 of its sigma.
TEST(HouseLayout, DoorsWindowsCeilingAndMopboardOfTheSharedRooms) {
  double worst_edge = 0.0, worst_ceiling = 0.0, worst_z = 0.0;
  for (const sim::Room& room : {testing::SharedBox(), testing::SharedLRoom(), testing::SharedThesisLab()}) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const std::string what = room.name + " seed " + std::to_string(seed);
      const testing::SimulatedHouse h = testing::RunIdealUnitHouse(room, seed);
      ASSERT_TRUE(h.joint) << what;
      const eval::AccuracyReport a = eval::Evaluate(room, h.layout);
      ASSERT_TRUE(a.walls_matched) << what;
      ASSERT_EQ(a.shift, 0) << what;
      std::printf("%s: ceiling %.2f +- %.2f cm (%+.2f %%), mopboard %.2f cm, %d/%d openings typed right, %zu extra, max edge "
                  "error %.2f cm\n",
                  what.c_str(), h.layout.ceiling_height_cm.value_or(-1), h.layout.ceiling_sigma_cm.value_or(-1),
                  a.ceiling_error_percent.value_or(99), h.layout.mopboard_height_cm.value_or(-1), a.openings_typed_correctly,
                  a.openings_real, a.unmatched_estimated.size(), a.opening_max_abs_edge_error_cm.value_or(-1));
      for (const eval::OpeningAccuracy& o : a.openings) {
        std::printf("  opening %d: left %+.2f right %+.2f bottom %+.2f top %+.2f cm\n", o.room_opening, o.left_error_cm,
                    o.right_error_cm, o.bottom_error_cm, o.top_error_cm);
        EXPECT_TRUE(o.layout_opening && o.type_correct) << what << " opening " << o.room_opening;
        EXPECT_LE(o.max_abs_edge_error_cm, 3.0) << what << " opening " << o.room_opening;
        for (const auto& z : {o.offset_error_sigmas, o.width_error_sigmas, o.bottom_error_sigmas, o.top_error_sigmas}) {
          if (!z) continue;
          worst_z = std::max(worst_z, std::abs(*z));
          EXPECT_LE(std::abs(*z), 3.0) << what << " opening " << o.room_opening;
        }
        worst_edge = std::max(worst_edge, o.max_abs_edge_error_cm);
      }
      EXPECT_TRUE(a.openings_target_met) << what;
      EXPECT_EQ(a.openings_estimated, a.openings_real) << what;
      ASSERT_TRUE(a.ceiling_error_percent) << what;
      EXPECT_LE(std::abs(*a.ceiling_error_percent), 1.0) << what;
      worst_ceiling = std::max(worst_ceiling, std::abs(*a.ceiling_error_percent));
      ASSERT_TRUE(a.ceiling_error_sigmas) << what;
      EXPECT_LE(std::abs(*a.ceiling_error_sigmas), 3.0) << what;
      ASSERT_TRUE(h.layout.mopboard_height_cm) << what;
      EXPECT_NEAR(*h.layout.mopboard_height_cm, room.mopboard_height_cm, 1.0) << what;
    }
  }
  std::printf("worst opening edge error %.2f cm (%.2f sigma), worst ceiling error %.2f %%\n", worst_edge, worst_z, worst_ceiling);
}

// A door 20 cm from a corner of a short wall whose far end is lit to white by a lamp: above the
// door the wall is barely above the threshold (0.7 of the lamp-lit part), and the band's top is
// seen only from stops 1.7 m or more away (the 55 degree limit), at about 5 cm per image pixel, where
// the ceiling's blurred edge reaches 10 cm down. With a band margin of 2 cm those samples were
// black, the two-way scan of six of the door's columns started there and failed the black ratio,
// and the door, split without an edge between its parts, was lost to the upper camera (found as a
// low window). The room is `omnihouse gen-room --walls 12 --seed 246`.
TEST(HouseLayout, DoorUnderALampLitWallBelowABlurredCeilingEdge) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  sim::Room room;
  room.name = "generated-246-12";
  room.corners = {{723, 0},   {723, 180}, {496, 180}, {496, 504}, {334, 504}, {334, 674},
                  {183, 674}, {183, 430}, {0, 430},   {0, 260},   {338, 260}, {338, 0}};
  room.ceiling_height_cm = 297;
  room.openings = {{sim::Opening::Type::kDoor, 3, 20, 92, 0, 209, {}, 0.0, {}}};
  room.start = {678, 105, 270 * kDeg};
  const testing::SimulatedHouse h = testing::RunIdealUnitHouse(room, 246);
  ASSERT_TRUE(h.joint);
  const eval::AccuracyReport a = eval::Evaluate(room, h.layout);
  ASSERT_TRUE(a.walls_matched);
  ASSERT_EQ(a.openings.size(), 1u);
  const eval::OpeningAccuracy& o = a.openings[0];
  std::printf("door: found %d typed right %d, left %+.2f right %+.2f bottom %+.2f top %+.2f cm\n", o.layout_opening.has_value(),
              o.type_correct, o.left_error_cm, o.right_error_cm, o.bottom_error_cm, o.top_error_cm);
  EXPECT_TRUE(o.layout_opening && o.type_correct);
  EXPECT_LE(o.max_abs_edge_error_cm, 3.0);
  EXPECT_TRUE(a.openings_target_met);
  EXPECT_EQ(a.openings_estimated, a.openings_real);
}

// The shared box's window with daylight behind it, 2.5 times as bright as a white wall there
// (a bright overcast day): it is lighter than its wall, which the thesis' black objects never are,
// and its light pulls the darker objects' reference up so that the wall beside it went dark. Found
// by the lighter pass (HouseLayoutOptions::find_lighter), typed and measured as the night window is;
// without it, missed.
TEST(HouseLayout, ADaylightWindowIsLighterThanItsWall) {
  sim::Room room = testing::SharedBox();
  for (sim::Opening& o : room.openings)
    if (o.type == sim::Opening::Type::kWindow) o.daylight = 2.5;
  const testing::SimulatedHouse h = testing::RunIdealUnitHouse(room, 1);
  ASSERT_TRUE(h.joint);
  const eval::AccuracyReport a = eval::Evaluate(room, h.layout);
  ASSERT_TRUE(a.walls_matched);
  for (const eval::OpeningAccuracy& o : a.openings)
    std::printf("opening %d: found %d typed right %d, left %+.2f right %+.2f bottom %+.2f top %+.2f cm\n", o.room_opening,
                o.layout_opening.has_value(), o.type_correct, o.left_error_cm, o.right_error_cm, o.bottom_error_cm,
                o.top_error_cm);
  EXPECT_TRUE(a.openings_target_met);  // every opening typed right, every edge within 3 cm, none extra
  EXPECT_EQ(a.openings_estimated, a.openings_real);

  HouseLayoutOptions darker_only;
  darker_only.find_lighter = false;
  const testing::SimulatedHouse thesis = testing::RunIdealUnitHouse(room, 1, darker_only);
  const eval::AccuracyReport b = eval::Evaluate(room, thesis.layout);
  ASSERT_TRUE(b.walls_matched);
  int windows_found = 0;
  for (const eval::OpeningAccuracy& o : b.openings)
    windows_found += o.type == sim::Opening::Type::kWindow && o.layout_opening.has_value();
  EXPECT_EQ(windows_found, 0);
}

// A profile across an edge, i samples from the coarse boundary (i < 0 outside): the wall, then
// (frame_width > 0) a frame, then the object; each step blurred linearly over `blur` samples and
// placed at `phase` of a sample, so that a step may fall on a sample or between two.
std::function<float(int)> Profile(double wall, double frame, double object, int frame_width, double blur, double phase) {
  return [=](int i) {
    const auto ramp = [&](double at) { return std::clamp((i + 0.5 - at) / blur + 0.5, 0.0, 1.0); };
    const double outer = phase, inner = phase + frame_width;
    if (frame_width <= 0) return static_cast<float>(wall + (object - wall) * ramp(outer));
    return static_cast<float>(wall + (frame - wall) * ramp(outer) + (object - frame) * ramp(inner));
  };
}

// The edge's position along a profile, to a fraction of a sample, whichever way the object
// differs from the wall; and with a frame between them (a white frame round a daylight window, a
// grey one round a dark door) the opening's edge is the frame's inner one, however the inner step
// is blurred and wherever it falls between samples.
TEST(EdgeOffset, TheOpeningsEdgeEvenInsideAFrame) {
  for (const double phase : {0.0, 0.25, 0.5, 0.75}) {
    for (const double blur : {1.0, 2.0, 3.0}) {
      const std::string what = "phase " + std::to_string(phase) + " blur " + std::to_string(blur);
      // A step sharper than two samples is placed to within an eighth of a sample only (the
      // samples' linear interpolation), a blurred one exactly.
      const double tolerance = blur < 2.0 ? 0.13 : 0.02;
      // Darker and lighter objects with no frame: the edge at the step's middle.
      const auto dark = internal::EdgeOffset(Profile(200, 0, 60, 0, blur, phase), 20, Polarity::kDarker);
      ASSERT_TRUE(dark) << what;
      EXPECT_NEAR(dark->position, phase, tolerance) << what;
      EXPECT_NEAR(dark->contrast, 1.0 - 60.0 / 200.0, 0.01) << what;
      const auto light = internal::EdgeOffset(Profile(150, 0, 250, 0, blur, phase), 20, Polarity::kLighter);
      ASSERT_TRUE(light) << what;
      EXPECT_NEAR(light->position, phase, tolerance) << what;
      EXPECT_NEAR(light->contrast, 1.0 - 150.0 / 250.0, 0.01) << what;
      // A 6-sample frame between: wall 150, frame 200, glass 250 (both steps 50). The frame's
      // level is read between the two steps, where the widest blur still reaches (0.07 sample).
      const auto framed = internal::EdgeOffset(Profile(150, 200, 250, 6, blur, phase), 20, Polarity::kLighter);
      ASSERT_TRUE(framed) << what;
      EXPECT_NEAR(framed->position, phase + 6, blur < 3.0 ? tolerance : 0.07) << what;
      // The wrong way round for the polarity: a lighter frame round a dark door is no frame step;
      // the door's edge is its strongest step, its outside level partly the frame's and partly
      // the wall's 4-6 samples out (a fifth of a sample off with the widest blur).
      const auto door = internal::EdgeOffset(Profile(150, 220, 40, 6, blur, phase), 20, Polarity::kDarker);
      ASSERT_TRUE(door) << what;
      EXPECT_NEAR(door->position, phase + 6, 0.2) << what;
      // A weak second step (the object's own shading) is not a frame: the edge stays outside.
      const auto shaded = internal::EdgeOffset(Profile(150, 230, 250, 6, blur, phase), 20, Polarity::kLighter);
      ASSERT_TRUE(shaded) << what;
      EXPECT_NEAR(shaded->position, phase, 0.3) << what;
    }
  }
  // Nothing steps the object's way: no edge.
  EXPECT_FALSE(internal::EdgeOffset(Profile(100, 0, 200, 0, 1.0, 0.0), 20, Polarity::kDarker));
}

TEST(LongestRun, TheLongestRunOfObjectSamples) {
  const std::vector<std::uint8_t> line = {0, 1, 1, 0, 1, 1, 1, 1, 1, 0, 0, 1, 1, 1};
  const auto run = internal::LongestRun(line, 5);
  ASSERT_TRUE(run);
  EXPECT_EQ(run->first, 4);
  EXPECT_EQ(run->last, 8);
  EXPECT_FALSE(internal::LongestRun(line, 6));
  EXPECT_FALSE(internal::LongestRun({}, 1));
}

// An open door's leaf shows on the upper camera's wall image beside its doorway and higher: the
// pieces over the door's foot are one object, as wide as they all are, as high as the widest.
TEST(JoinedOverDoors, PiecesOverADoorsFootAreOneObject) {
  const auto object = [](camera::CameraId camera, double left, double right, double bottom, double top, bool foot) {
    WallObject o;
    o.wall = 3;
    o.camera = camera;
    o.left_cm = left, o.right_cm = right, o.bottom_cm = bottom, o.top_cm = top;
    o.touches_bottom = foot;
    return o;
  };
  const WallObject foot = object(camera::CameraId::kLower, 15, 106, 8, 47, true);
  const std::vector<WallObject> upper = {object(camera::CameraId::kUpper, 16, 34, 65, 243, true),  // the leaf
                                         object(camera::CameraId::kUpper, 48, 108, 63, 204, true),  // the doorway
                                         object(camera::CameraId::kUpper, 200, 340, 90, 160, false)};  // a window
  const std::vector<WallObject> joined = internal::JoinedOverDoors(upper, {foot});
  ASSERT_EQ(joined.size(), 2u);
  EXPECT_DOUBLE_EQ(joined[0].left_cm, 16);
  EXPECT_DOUBLE_EQ(joined[0].right_cm, 108);
  EXPECT_DOUBLE_EQ(joined[0].top_cm, 204);
  EXPECT_DOUBLE_EQ(joined[1].left_cm, 200);
  // Of another kind (a lighter foot), or on another wall, nothing is joined.
  WallObject lighter = foot;
  lighter.polarity = Polarity::kLighter;
  EXPECT_EQ(internal::JoinedOverDoors(upper, {lighter}).size(), 3u);
}

// A wall image 200 columns wide from 50 to 400 cm (1 cm samples) of one stop, its grey level and
// chromaticity given by height.
template <typename Grey, typename Chroma>
WallImage SyntheticWall(Grey grey_at, Chroma chroma_at) {
  WallImage w;
  w.camera = camera::CameraId::kUpper;
  w.z0_cm = 50.0;
  w.length_cm = 200.0;
  w.gray = cv::Mat(350, 200, CV_32F);
  w.chroma = cv::Mat(350, 200, CV_32FC2);
  w.stop = cv::Mat(350, 200, CV_32S, cv::Scalar(0));
  w.cm_per_px = cv::Mat(350, 200, CV_32F, cv::Scalar(1.0));
  for (int r = 0; r < w.gray.rows; ++r)
    for (int c = 0; c < w.gray.cols; ++c) {
      const double z = w.Z(r);
      w.gray.at<float>(r, c) = static_cast<float>(grey_at(z, c) + 2.0 * ((r * 7 + c * 13) % 5 - 2) / 2.0);  // a little texture
      w.chroma.at<cv::Vec2f>(r, c) = chroma_at(z);
    }
  return w;
}

// A mopboard standing 2 cm proud of the plaster: the walls are found at its face, and the ceiling's
// edge is on the plaster. The upper camera's wall images there (HouseLayoutOptions::
// plaster_behind_face_cm, from the user's --mopboard-depth) put it at its height; on the face
// they put it about 2.5 cm low (the edge 2 m above the upper focal point, seen from 1.5-2 m).
TEST(HouseLayout, TheCeilingsEdgeIsOnThePlasterBehindADeepMopboard) {
  sim::Room room = testing::SharedBox();
  room.mopboard_depth_cm = 2.0;
  const testing::SimulatedHouse at_plaster = testing::RunIdealUnitHouse(room, 1, {}, {}, MopboardDepth{2.0, 0.1});
  const testing::SimulatedHouse at_face = testing::RunIdealUnitHouse(room, 1);
  ASSERT_TRUE(at_plaster.layout.ceiling_height_cm && at_face.layout.ceiling_height_cm);
  const double plaster_error = *at_plaster.layout.ceiling_height_cm - room.ceiling_height_cm;
  const double face_error = *at_face.layout.ceiling_height_cm - room.ceiling_height_cm;
  std::printf("ceiling error: %+.2f cm on the plaster, %+.2f cm on the mopboard's face\n", plaster_error, face_error);
  EXPECT_LE(std::abs(plaster_error), 1.0);
  EXPECT_LE(face_error, plaster_error - 1.5);
}

// The ceiling's edge at 250 cm however it shows: the grey level rising across it (a dark wall under
// a white ceiling), falling (a wall lit by the lamps), or only the colour changing (a pink wall as
// bright as the ceiling); and not at the joins of two stops' images above it, where the grey level
// jumps further than at the edge (their exposures and views of the ceiling differ).
TEST(FindCeilingEdge, RisingFallingOrOnlyTheColourChanging) {
  const HouseLayoutOptions o;
  auto neutral = [](double) { return cv::Vec2f(0, 0); };
  auto check = [&](const WallImage& w, const char* what) {
    const EdgeHeight e = FindCeilingEdge({w, w}, o);
    ASSERT_TRUE(e.z_cm) << what;
    EXPECT_NEAR(*e.z_cm, 250.0, 0.6) << what;
    EXPECT_GE(e.columns, 380) << what;
    ASSERT_TRUE(e.spread_cm) << what;
    EXPECT_LT(*e.spread_cm, 1.0) << what;
  };
  check(SyntheticWall([](double z, int) { return z < 250 ? 100.0 : 180.0; }, neutral), "rising");
  check(SyntheticWall([](double z, int) { return z < 250 ? 210.0 : 130.0; }, neutral), "falling");
  check(SyntheticWall([](double, int) { return 170.0; },
                      [](double z) { return z < 250 ? cv::Vec2f(0.07f, 0.03f) : cv::Vec2f(0, 0); }),
        "the colour only");
  // From 262-279 cm up (varying from column to column, as the joins of a survey's images are
  // jagged) the samples come from two other stops in turn, 9 cm each.
  auto band = [](double z, int c) {
    const double above = z - 262 - (c * 7) % 18;
    return above < 0 ? 0 : 1 + static_cast<int>(above) / 9 % 2;
  };
  WallImage seams = SyntheticWall([&](double z, int c) { return z < 250 ? 210.0 : (band(z, c) == 1 ? 250.0 : 120.0); }, neutral);
  for (int r = 0; r < seams.stop.rows; ++r)
    for (int c = 0; c < seams.stop.cols; ++c) seams.stop.at<int>(r, c) = band(seams.Z(r), c);
  check(seams, "joins of images above the edge");
  // A grey wall as grey as a grey ceiling: no edge at all.
  EXPECT_FALSE(FindCeilingEdge({SyntheticWall([](double, int) { return 170.0; }, neutral)}, o).z_cm);
}

}  // namespace
}  // namespace omnihouse::layout
