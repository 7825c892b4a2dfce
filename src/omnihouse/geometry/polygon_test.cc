// SPDX-License-Identifier: MIT
#include "omnihouse/geometry/polygon.h"

#include <numbers>

#include <gtest/gtest.h>

namespace omnihouse::geometry {
namespace {

const std::vector<Eigen::Vector2d> kBox{{0, 0}, {400, 0}, {400, 300}, {0, 300}};

TEST(Polygon, SignedAreaIsPositiveCounterClockwise) {
  EXPECT_DOUBLE_EQ(SignedArea(kBox), 120000.0);
  const std::vector<Eigen::Vector2d> cw(kBox.rbegin(), kBox.rend());
  EXPECT_DOUBLE_EQ(SignedArea(cw), -120000.0);
}

TEST(Polygon, PointInPolygon) {
  EXPECT_TRUE(PointInPolygon({200, 150}, kBox));
  EXPECT_FALSE(PointInPolygon({500, 150}, kBox));
  EXPECT_FALSE(PointInPolygon({400, 150}, kBox));  // on an edge
  const std::vector<Eigen::Vector2d> l{{0, 0}, {300, 0}, {300, 100}, {100, 100}, {100, 300}, {0, 300}};
  EXPECT_TRUE(PointInPolygon({50, 250}, l));
  EXPECT_FALSE(PointInPolygon({200, 200}, l));  // in the notch
}

TEST(Polygon, SegmentDistance) {
  EXPECT_DOUBLE_EQ(SegmentDistance({0, 0}, {10, 0}, {5, -5}, {5, 5}), 0.0);   // crossing
  EXPECT_DOUBLE_EQ(SegmentDistance({0, 0}, {10, 0}, {10, 0}, {10, 5}), 0.0);  // touching
  EXPECT_DOUBLE_EQ(SegmentDistance({0, 0}, {10, 0}, {0, 3}, {10, 3}), 3.0);   // parallel
  EXPECT_DOUBLE_EQ(SegmentDistance({0, 0}, {10, 0}, {13, 4}, {20, 4}), 5.0);  // end to end
}

TEST(Polygon, RectangleClearanceAgainstTheWalls) {
  // A 44 x 38 footprint heading along -x, 45 cm from wall 0 (y = 0).
  const auto rect = OrientedRectangle({250, 45}, std::numbers::pi, 44, 38);
  const Clearance c = ShapeClearance(rect, kBox);
  EXPECT_TRUE(c.inside);
  EXPECT_NEAR(c.distance, 45 - 19, 1e-9);
  EXPECT_EQ(c.nearest_edge, 0);
  const Clearance touching = ShapeClearance(OrientedRectangle({250, 19}, std::numbers::pi, 44, 38), kBox);
  EXPECT_FALSE(touching.inside);
  EXPECT_DOUBLE_EQ(touching.distance, 0.0);
  const Clearance outside = ShapeClearance(OrientedRectangle({600, 150}, 0, 44, 38), kBox);
  EXPECT_FALSE(outside.inside);
  EXPECT_EQ(outside.nearest_edge, 1);
}

}  // namespace
}  // namespace omnihouse::geometry
