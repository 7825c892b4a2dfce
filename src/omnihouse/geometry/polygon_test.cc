// SPDX-License-Identifier: MIT
#include "omnihouse/geometry/polygon.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <limits>
#include <random>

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

TEST(Polygon, EvenOddInsideAgreesWithPointInPolygonOffTheBoundary) {
  const std::vector<Eigen::Vector2d> l{{0, 0}, {300, 0}, {300, 100}, {100, 100}, {100, 300}, {0, 300}};
  EXPECT_TRUE(EvenOddInside({50, 250}, l));
  EXPECT_FALSE(EvenOddInside({200, 200}, l));  // in the notch
  EXPECT_FALSE(EvenOddInside({-1, 50}, l));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-50.0, 350.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector2d p(coord(rng), coord(rng));
    EXPECT_EQ(EvenOddInside(p, l), PointInPolygon(p, l)) << p.transpose();
  }
}

TEST(Polygon, SegmentMeetingPointNamedCases) {
  const auto crossing = SegmentMeetingPoint({0, 0}, {10, 0}, {4, -5}, {4, 5});
  ASSERT_TRUE(crossing.has_value());
  EXPECT_DOUBLE_EQ(crossing->x(), 4.0);
  EXPECT_DOUBLE_EQ(crossing->y(), 0.0);
  const auto t_junction = SegmentMeetingPoint({0, 0}, {10, 0}, {6, 0}, {6, 5});  // c on ab
  ASSERT_TRUE(t_junction.has_value());
  EXPECT_EQ(*t_junction, Eigen::Vector2d(6, 0));
  const auto end_to_end = SegmentMeetingPoint({0, 0}, {10, 0}, {10, 5}, {10, 0});  // d == b
  ASSERT_TRUE(end_to_end.has_value());
  EXPECT_EQ(*end_to_end, Eigen::Vector2d(10, 0));
  const auto a_on_cd = SegmentMeetingPoint({3, 0}, {3, 7}, {0, 0}, {10, 0});  // a on cd
  ASSERT_TRUE(a_on_cd.has_value());
  EXPECT_EQ(*a_on_cd, Eigen::Vector2d(3, 0));
  const auto overlap = SegmentMeetingPoint({0, 0}, {10, 0}, {5, 0}, {20, 0});  // collinear: c first
  ASSERT_TRUE(overlap.has_value());
  EXPECT_EQ(*overlap, Eigen::Vector2d(5, 0));
  EXPECT_FALSE(SegmentMeetingPoint({0, 0}, {10, 0}, {11, 0}, {20, 0}).has_value());  // collinear, apart
  EXPECT_FALSE(SegmentMeetingPoint({0, 0}, {10, 0}, {0, 3}, {10, 3}).has_value());   // parallel
  EXPECT_FALSE(SegmentMeetingPoint({0, 0}, {10, 0}, {5, 1}, {5, 9}).has_value());    // would meet beyond c
}

TEST(Polygon, SegmentMeetingPointLiesOnBothAndAgreesWithSegmentDistance) {
  // Integer coordinates keep the orientation tests exact, so "meet" and "distance 0" must agree.
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coord(-6, 6);
  const auto point = [&] { return Eigen::Vector2d(coord(rng), coord(rng)); };
  int met = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Eigen::Vector2d a = point(), b = point(), c = point(), d = point();
    const auto at = SegmentMeetingPoint(a, b, c, d);
    ASSERT_EQ(at.has_value(), SegmentDistance(a, b, c, d) == 0.0) << a.transpose() << " " << b.transpose() << " "
                                                                  << c.transpose() << " " << d.transpose();
    if (!at) continue;
    ++met;
    EXPECT_NEAR(SegmentDistance(*at, *at, a, b), 0.0, 1e-12);
    EXPECT_NEAR(SegmentDistance(*at, *at, c, d), 0.0, 1e-12);
  }
  EXPECT_GT(met, 300);  // the trials exercise both outcomes
  EXPECT_LT(met, 2700);
}

TEST(Polygon, RectangleSegmentClearanceNamedCases) {
  const Eigen::Vector2d half(19, 22);  // a 38 x 44 body
  EXPECT_DOUBLE_EQ(RectangleSegmentClearance(half, {-100, 30}, {100, 30}), 8.0);    // apart, parallel
  EXPECT_DOUBLE_EQ(RectangleSegmentClearance(half, {-100, 22}, {100, 22}), 0.0);    // touching an edge
  EXPECT_DOUBLE_EQ(RectangleSegmentClearance(half, {22, 26}, {30, 40}), 5.0);       // nearest a corner
  EXPECT_DOUBLE_EQ(RectangleSegmentClearance(half, {-100, 18}, {100, 18}), -4.0);   // 4 cm into the body
  EXPECT_DOUBLE_EQ(RectangleSegmentClearance(half, {0, -100}, {0, 100}), -19.0);    // through the centre
  EXPECT_DOUBLE_EQ(RectangleSegmentClearance(half, {15, 0}, {15, 0}), -4.0);        // a point inside
  EXPECT_DOUBLE_EQ(RectangleSegmentClearance(half, {19, 22}, {40, 50}), 0.0);       // touching a corner
  EXPECT_DOUBLE_EQ(RectangleSegmentClearance(half, {0, 10}, {40, 10}), -12.0);      // ends inside: depth at t = 0
}

TEST(Polygon, RectangleSegmentClearanceMatchesDistanceAndDepth) {
  // Apart: the distance to the rectangle's edges. Inside: minus the largest depth of a sampled point.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coord(-80.0, 80.0), size(1.0, 50.0);
  int inside = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector2d half(size(rng), size(rng));
    const Eigen::Vector2d a(coord(rng), coord(rng)), b(coord(rng), coord(rng));
    const double clearance = RectangleSegmentClearance(half, a, b);
    const std::vector<Eigen::Vector2d> box{{-half.x(), -half.y()}, {half.x(), -half.y()}, {half.x(), half.y()},
                                           {-half.x(), half.y()}};
    double to_edges = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < box.size(); ++k) to_edges = std::min(to_edges, SegmentDistance(a, b, box[k], box[(k + 1) % 4]));
    if (clearance > 0.0) {
      EXPECT_NEAR(clearance, to_edges, 1e-9);
      EXPECT_FALSE(PointInPolygon(a, box));
      continue;
    }
    ++inside;
    double sampled = 0.0;
    for (int s = 0; s <= 1000; ++s) {
      const Eigen::Vector2d p = a + (s / 1000.0) * (b - a);
      sampled = std::max(sampled, std::min(half.x() - std::abs(p.x()), half.y() - std::abs(p.y())));
    }
    EXPECT_GE(-clearance, sampled - 1e-9);             // never shallower than a sampled point
    EXPECT_LE(-clearance, sampled + (b - a).norm() / 1000.0 + 1e-9);  // and within a sample step of it
  }
  EXPECT_GT(inside, 200);
}

TEST(Polygon, DistanceToBoundary) {
  EXPECT_DOUBLE_EQ(DistanceToBoundary({250, 45}, kBox), 45.0);
  EXPECT_DOUBLE_EQ(DistanceToBoundary({390, 295}, kBox), 5.0);
  EXPECT_DOUBLE_EQ(DistanceToBoundary({400, 100}, kBox), 0.0);
  EXPECT_DOUBLE_EQ(DistanceToBoundary({403, 304}, kBox), 5.0);  // outside, nearest the corner
}

TEST(Polygon, BoundingBoxHoldsEveryPoint) {
  const Eigen::AlignedBox2d box = BoundingBox({{3, -2}, {-1, 5}, {2, 2}});
  EXPECT_EQ(box.min(), Eigen::Vector2d(-1, -2));
  EXPECT_EQ(box.max(), Eigen::Vector2d(3, 5));
  EXPECT_TRUE(BoundingBox({}).isEmpty());
}

}  // namespace
}  // namespace omnihouse::geometry
