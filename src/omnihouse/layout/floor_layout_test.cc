// SPDX-License-Identifier: MIT
// Alg. 5.1 on synthetic wall points: the rectilinear layout that fits them.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "omnihouse/layout/floor_layout.h"

namespace omnihouse::layout {
namespace {

using Eigen::Vector2d;
constexpr double kDeg = std::numbers::pi / 180.0;

// The L-room of ../shared/rooms/l-room.json, turned by `turn` about the origin and shifted.
std::vector<Vector2d> Corners(double turn_rad) {
  const std::vector<Vector2d> c = {{0, 0}, {500, 0}, {500, 250}, {240, 250}, {240, 480}, {0, 480}};
  const Eigen::Rotation2Dd r(turn_rad);
  std::vector<Vector2d> out;
  for (const Vector2d& p : c) out.push_back(r * p + Vector2d(-120, 40));
  return out;
}

// Points along each wall (counter-clockwise order), 20 cm from its ends, noisy across it.
std::vector<std::vector<Vector2d>> WallPoints(const std::vector<Vector2d>& corners, double sigma_cm, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_cm);
  std::vector<std::vector<Vector2d>> walls;
  const int n = static_cast<int>(corners.size());
  for (int k = 0; k < n; ++k) {
    const Vector2d a = corners[k], b = corners[(k + 1) % n];
    const Vector2d d = (b - a).normalized(), normal(-d.y(), d.x());
    std::vector<Vector2d> w;
    for (double s = 20; s <= (b - a).norm() - 20; s += 2.0) w.push_back(a + s * d + noise(rng) * normal);
    walls.push_back(w);
  }
  return walls;
}

TEST(ThesisOptimize, RecoversAnExactRectilinearLayout) {
  const auto corners = Corners(3.0 * kDeg);
  const auto walls = WallPoints(corners, 0.0, 1);
  const auto lines = ThesisOptimize(walls);
  ASSERT_TRUE(lines);
  const auto layout = LayoutFromLines(*lines, walls, "thesis");
  ASSERT_TRUE(layout);
  // The 0.1-degree grid contains the true 3 degrees up to rounding of the fitted start angle.
  for (size_t k = 0; k < corners.size(); ++k) EXPECT_LT((layout->corners[k] - corners[k]).norm(), 0.6) << k;
  EXPECT_NEAR(layout->perimeter_cm, 1960.0, 1.0);
  EXPECT_NEAR(layout->area_cm2, 500.0 * 250 + 240.0 * 230, 200.0);
  EXPECT_GT(layout->area_cm2, 0.0);
}

TEST(ThesisOptimize, NoisyPointsGiveWallLengthsWithinACentimetre) {
  // 1 cm of noise across the walls, as a survey's floor points near the robot.
  const auto corners = Corners(-7.3 * kDeg);
  const auto walls = WallPoints(corners, 1.0, 2);
  const auto layout = LayoutFromLines(*ThesisOptimize(walls), walls, "thesis");
  ASSERT_TRUE(layout);
  const int n = static_cast<int>(corners.size());
  for (int k = 0; k < n; ++k) {
    const double truth = (corners[(k + 1) % n] - corners[k]).norm();
    EXPECT_NEAR(layout->walls[k].length_cm, truth, 1.0) << "wall " << k;
    EXPECT_NEAR(layout->walls[k].rms_cm, 1.0, 0.15) << "wall " << k;
  }
}

TEST(ThesisOptimize, EveryNeighbourIsPerpendicular) {
  const auto walls = WallPoints(Corners(0.4), 2.0, 3);
  const auto lines = ThesisOptimize(walls);
  ASSERT_TRUE(lines);
  for (size_t k = 0; k < walls.size(); ++k)
    EXPECT_NEAR(lines->directions[k].dot(lines->directions[(k + 1) % walls.size()]), 0.0, 1e-12);
}

TEST(ThesisFloorLayout, TakesTheSurveysClockwiseOrder) {
  const auto corners = Corners(0.0);
  const auto ccw = WallPoints(corners, 0.5, 4);
  // The survey's order: wall 0, then clockwise round the room.
  std::vector<std::vector<Vector2d>> survey;
  const int n = static_cast<int>(ccw.size());
  for (int i = 0; i < n; ++i) survey.push_back(ccw[(n - i) % n]);
  const auto layout = ThesisFloorLayout(survey);
  ASSERT_TRUE(layout);
  for (int k = 0; k < n; ++k) EXPECT_LT((layout->corners[k] - corners[k]).norm(), 1.0) << k;
  EXPECT_EQ(layout->optimizer, "thesis");
}

TEST(MergeWallsTurnedRoundNothing, JoinsAWallTheSurveyLeftAndCameBackTo) {
  const auto corners = Corners(0.0);
  const auto ccw = WallPoints(corners, 0.5, 6);
  // The survey's order and direction of travel (clockwise), with its wall 2 broken by a false
  // corner: its first half, a wall of 2 points (a left turn, then a right one), its second half.
  std::vector<std::vector<Vector2d>> survey;
  const int n = static_cast<int>(ccw.size());
  for (int i = 0; i < n; ++i) survey.emplace_back(ccw[(n - i) % n].rbegin(), ccw[(n - i) % n].rend());
  const std::vector<Vector2d> whole = survey[2];
  const size_t half = whole.size() / 2;
  std::vector<std::vector<Vector2d>> broken(survey.begin(), survey.begin() + 2);
  broken.emplace_back(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(half));
  broken.push_back({0.5 * (whole[half - 2] + whole[half - 1]), 0.5 * (whole[half - 1] + whole[half])});
  broken.emplace_back(whole.begin() + static_cast<std::ptrdiff_t>(half), whole.end());
  broken.insert(broken.end(), survey.begin() + 3, survey.end());
  ASSERT_FALSE(ThesisFloorLayout(broken) && ThesisFloorLayout(broken)->walls.size() == corners.size());

  const MergedWalls m = MergeWallsTurnedRoundNothing(broken);
  ASSERT_EQ(m.walls.size(), survey.size());
  EXPECT_EQ(m.index, (std::vector<int>{0, 1, 2, 2, 2, 3, 4, 5}));
  ASSERT_EQ(m.notes.size(), 1u);
  EXPECT_NE(m.notes[0].find("survey walls 2 to 4 are one wall"), std::string::npos) << m.notes[0];
  const auto layout = ThesisFloorLayout(m.walls);
  ASSERT_TRUE(layout);
  for (int k = 0; k < n; ++k) EXPECT_LT((layout->corners[k] - corners[k]).norm(), 1.0) << k;

  // A real step of 30 cm between the two halves (a chimney breast's face unseen) is no false
  // corner; nor is a U-turn (the next wall back along the first: both faces of a thin leaf).
  std::vector<std::vector<Vector2d>> stepped = broken;
  for (Vector2d& p : stepped[4]) p += Vector2d(0, 30);  // the top wall: 30 cm out
  EXPECT_EQ(MergeWallsTurnedRoundNothing(stepped).walls.size(), broken.size());
  std::vector<std::vector<Vector2d>> back = broken;
  back[4] = std::vector<Vector2d>(back[2].rbegin(), back[2].rend());
  for (Vector2d& p : back[4]) p += Vector2d(0, -4);  // the leaf's other face, 4 cm off
  EXPECT_EQ(MergeWallsTurnedRoundNothing(back).walls.size(), broken.size());
  // Unchanged where nothing needs merging.
  EXPECT_EQ(MergeWallsTurnedRoundNothing(survey).walls.size(), survey.size());
  EXPECT_TRUE(MergeWallsTurnedRoundNothing(survey).notes.empty());
}

// The L-room measured at the face of a 2 cm deep mopboard, and where its plaster is.
TEST(AtPlaster, MovesEveryWallOutByTheDepthAndKeepsTheOpeningsWhereTheyAre) {
  FloorLayout face;
  face.corners = {{2, 2}, {498, 2}, {498, 248}, {238, 248}, {238, 478}, {2, 478}};
  for (size_t k = 0; k < face.corners.size(); ++k) {
    WallEstimate w;
    w.length_cm = (face.corners[(k + 1) % face.corners.size()] - face.corners[k]).norm();
    w.sigma_cm = 0.5;
    face.walls.push_back(w);
  }
  face.openings = {{OpeningEstimate::Type::kDoor, 0, 100, 80, 0, 200, std::nullopt},
                   {OpeningEstimate::Type::kWindow, 3, 50, 100, 90, 200, std::nullopt}};
  const FloorLayout plaster = AtPlaster(face, 2.0, 0.3);
  const std::vector<Vector2d> truth = {{0, 0}, {500, 0}, {500, 250}, {240, 250}, {240, 480}, {0, 480}};
  ASSERT_EQ(plaster.corners.size(), truth.size());
  for (size_t k = 0; k < truth.size(); ++k) EXPECT_NEAR((plaster.corners[k] - truth[k]).norm(), 0.0, 1e-9) << k;
  const std::vector<double> lengths = {500, 250, 260, 230, 240, 480};
  for (size_t k = 0; k < lengths.size(); ++k) EXPECT_NEAR(plaster.walls[k].length_cm, lengths[k], 1e-9) << k;
  // Two inside corners: 4 cm longer, and the depth's sigma twice over; one of each: unchanged.
  EXPECT_NEAR(*plaster.walls[0].sigma_cm, std::hypot(0.5, 0.6), 1e-9);
  EXPECT_NEAR(*plaster.walls[2].sigma_cm, 0.5, 1e-9);
  EXPECT_NEAR(plaster.perimeter_cm, 1960.0, 1e-9);
  EXPECT_NEAR(plaster.area_cm2, 500 * 250 + 240 * 230, 1e-6);
  // The door 102 cm from the room's corner, the window 298 cm up the wall from y = 0.
  EXPECT_NEAR(plaster.openings[0].offset_cm, 102.0, 1e-9);
  EXPECT_NEAR(plaster.openings[1].offset_cm, 48.0, 1e-9);
  EXPECT_DOUBLE_EQ(plaster.openings[1].width_cm, 100.0);
  // No depth: the layout as it was.
  EXPECT_EQ(AtPlaster(face, 0.0, 0.3).corners, face.corners);
}

TEST(ThesisOptimize, RefusesTooFewWalls) {
  EXPECT_FALSE(ThesisOptimize({{{0, 0}, {1, 0}}, {{0, 0}, {0, 1}}, {{1, 1}, {2, 1}}}));
  ThesisOptimizerOptions bad;
  bad.step_deg = 0;
  EXPECT_FALSE(ThesisOptimize(WallPoints(Corners(0), 0.5, 5), bad));
}

}  // namespace
}  // namespace omnihouse::layout
