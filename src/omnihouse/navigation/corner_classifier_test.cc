// SPDX-License-Identifier: MIT
#include "omnihouse/navigation/corner_classifier.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace omnihouse::navigation {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Mopboard points in front of the vehicle as the scan finds them, by increasing azimuth: first
// the right-hand wall x = 80 (ahead of it), then the front wall y = 120, meeting at (80, 120).
std::vector<Eigen::Vector2d> CornerAhead(double sigma_cm, unsigned seed, int* corner_index) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_cm);
  std::vector<Eigen::Vector2d> points;
  const double corner_az = std::atan2(120.0, 80.0);
  *corner_index = -1;
  for (double az = 30 * kDeg; az <= 150 * kDeg + 1e-9; az += 2 * kDeg) {
    Eigen::Vector2d p;
    if (az < corner_az) p = {80.0, 80.0 * std::tan(az)};
    else p = {120.0 / std::tan(az), 120.0};
    if (*corner_index < 0 && az >= corner_az) *corner_index = static_cast<int>(points.size());
    points.push_back(p + Eigen::Vector2d(noise(rng), noise(rng)));
  }
  return points;
}

TEST(ClassifyCorner, FindsTheCornerBetweenPerpendicularWalls) {
  int corner = 0;
  const auto points = CornerAhead(0.0, 1, &corner);
  const auto split = ClassifyCorner(points);
  ASSERT_TRUE(split);
  EXPECT_TRUE(split->has_corner);
  // The corner lies between the last point of the first wall and the first of the second.
  EXPECT_GE(split->split_index, corner - 1);
  EXPECT_LE(split->split_index, corner);
  // The split point is the sample nearest the true corner (80, 120): samples are ~5 cm apart there.
  EXPECT_LT((points[split->split_index] - Eigen::Vector2d(80, 120)).norm(), 5.0);
}

TEST(ClassifyCorner, FindsItUnderNoise) {
  for (unsigned seed = 1; seed <= 50; ++seed) {
    int corner = 0;
    const auto split = ClassifyCorner(CornerAhead(0.5, seed, &corner));
    ASSERT_TRUE(split);
    EXPECT_TRUE(split->has_corner) << seed;
    EXPECT_LE(std::abs(split->split_index - corner), 1) << seed;
  }
}

TEST(ClassifyCorner, OneWallHasNoCorner) {
  std::vector<Eigen::Vector2d> wall;
  for (double az = 145 * kDeg; az <= 225 * kDeg; az += 2 * kDeg) wall.push_back({-45.0, -45.0 * std::tan(az)});
  const auto split = ClassifyCorner(wall);
  ASSERT_TRUE(split);
  EXPECT_FALSE(split->has_corner);
  EXPECT_TRUE(split->split_index == 1 || split->split_index == static_cast<int>(wall.size()) - 2);
  EXPECT_FALSE(ClassifyCorner({{0, 0}, {1, 0}, {2, 0}}));
}

TEST(SplitIntoRegions, ThesisRangesInScanOrder) {
  std::vector<EdgeFloorPoint> points;
  for (int deg = 0; deg < 360; deg += 5) {
    const double az = deg * kDeg;
    points.push_back({az, Eigen::Vector2d(std::cos(az), std::sin(az)) * 100});
  }
  const RegionSets sets = SplitIntoRegions(points);
  EXPECT_EQ(sets.left.size(), 17u);   // 145 .. 225
  EXPECT_EQ(sets.right.size(), 9u);   // -20 .. 20, through 0
  EXPECT_EQ(sets.front.size(), 25u);  // 30 .. 150
  EXPECT_NEAR(sets.right.front().azimuth_rad, 340 * kDeg, 1e-12);  // scan order from the range's start
  EXPECT_NEAR(sets.right.back().azimuth_rad, 20 * kDeg, 1e-12);
  EXPECT_NEAR(sets.left.front().azimuth_rad, 145 * kDeg, 1e-12);
  RegionOptions bad;
  bad.front_to_deg = 10;
  EXPECT_NE(bad.Check().find("front region"), std::string::npos);
}

}  // namespace
}  // namespace omnihouse::navigation
