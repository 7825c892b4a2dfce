// SPDX-License-Identifier: MIT
#include "omnihouse/navigation/seen_floor.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace omnihouse::navigation {
namespace {

using Eigen::Vector2d;
constexpr double kDeg = std::numbers::pi / 180.0;

// A scan from the origin (CCS_local = GCS) whose lines, one per degree, show the floor from 51 cm
// out to `far(bearing)`, bounded there.
template <typename Far>
std::vector<FloorSpan> Spans(Far far) {
  std::vector<FloorSpan> spans;
  for (int k = 0; k < 360; ++k) {
    const double a = (k + 0.5) * kDeg;
    const Vector2d d(std::cos(a), std::sin(a));
    spans.push_back({51.0 * d, far(a) * d, true});
  }
  return spans;
}

TEST(SeenFloor, AScanSawTheFloorBetweenTheMaskAndTheBoundary) {
  const SeenFloorScan s = MakeSeenFloorScan(Spans([](double) { return 200.0; }), geometry::Pose2{});
  EXPECT_TRUE(SawFloorAt(s, Vector2d(0, 100), 5.0));
  EXPECT_TRUE(SawFloorAt(s, Vector2d(-120, -60), 5.0));
  EXPECT_FALSE(SawFloorAt(s, Vector2d(0, 40), 5.0));   // the body hid it
  EXPECT_FALSE(SawFloorAt(s, Vector2d(0, 197), 5.0));  // within the margin of the boundary
  EXPECT_FALSE(SawFloorAt(s, Vector2d(0, 250), 5.0));  // beyond it
  // Placed elsewhere: the same floor round the new origin.
  const geometry::Pose2 moved{Vector2d(300, 0), 0.0};
  const SeenFloorScan t = MakeSeenFloorScan(Spans([](double) { return 200.0; }), moved);
  EXPECT_TRUE(SawFloorAt(t, Vector2d(300, 100), 5.0));
  EXPECT_FALSE(SawFloorAt(t, Vector2d(0, 100), 5.0));
}

TEST(SeenFloor, ALineMissingBetweenTwoIsFilledFromTheNearerNeighbour) {
  std::vector<FloorSpan> spans = Spans([](double a) { return a < 90.5 * kDeg ? 150.0 : 180.0; });
  spans.erase(spans.begin() + 90);  // the line at 90.5 degrees
  const SeenFloorScan s = MakeSeenFloorScan(spans, geometry::Pose2{});
  const Vector2d at(std::cos(90.5 * kDeg), std::sin(90.5 * kDeg));
  EXPECT_TRUE(SawFloorAt(s, 140.0 * at, 5.0));
  EXPECT_FALSE(SawFloorAt(s, 170.0 * at, 5.0));
  // Two missing side by side: not filled.
  spans.erase(spans.begin() + 200, spans.begin() + 202);
  const SeenFloorScan u = MakeSeenFloorScan(spans, geometry::Pose2{});
  const Vector2d gap(std::cos(201.5 * kDeg), std::sin(201.5 * kDeg));
  EXPECT_FALSE(SawFloorAt(u, 100.0 * gap, 5.0));
}

TEST(SeenFloor, TheStepEndsWhereNoScanSawTheFloor) {
  const BodyBox body;  // 44 x 38 cm
  const SeenFloorOptions o;
  const geometry::Pose2 here;  // V at the origin, facing +Y
  auto nothing = [](const Vector2d&) { return false; };
  // A scan taken 90 cm behind saw the floor up to a wall 150 cm ahead of it (60 cm ahead of V).
  const geometry::Pose2 back{Vector2d(0, -90), 0.0};
  const std::vector<SeenFloorScan> scans = {MakeSeenFloorScan(Spans([](double a) {
                                                                  return std::abs(std::cos(a)) < 0.5 ? 150.0 / std::abs(std::sin(a)) : 120.0;
                                                                }),
                                                                back)};
  // The front (22 cm ahead of V) plus the 5 cm margin may reach 5 cm short of the wall, on the
  // sampling grid: 60 - 5 (boundary margin) - 22 - 5 (front margin), rounded down to 5 cm.
  const double allowed = SeenFloorAhead(scans, {}, body, here, 30.0, nothing, o);
  EXPECT_GE(allowed, 20.0);
  EXPECT_LE(allowed, 28.0);
  EXPECT_DOUBLE_EQ(SeenFloorAhead(scans, {}, body, here, 10.0, nothing, o), 10.0);
  // No scan at all: only the trail and what is assumed.
  EXPECT_DOUBLE_EQ(SeenFloorAhead({}, {}, body, here, 30.0, nothing, o), 0.0);
  EXPECT_DOUBLE_EQ(SeenFloorAhead({}, {}, body, here, 30.0, [](const Vector2d&) { return true; }, o), 30.0);
  // Where the body stood it may go again: a footprint 40 cm ahead covers the first rows (its
  // sides, not the margin beyond them).
  const std::vector<geometry::Pose2> trail = {geometry::Pose2{Vector2d(0, 40), 0.0}};
  EXPECT_DOUBLE_EQ(SeenFloorAhead({}, trail, body, here, 60.0, nothing, o), 0.0);
  SeenFloorOptions no_side = o;
  no_side.side_margin_cm = 0.0;
  EXPECT_DOUBLE_EQ(SeenFloorAhead({}, trail, body, here, 60.0, nothing, no_side), 35.0);
}

}  // namespace
}  // namespace omnihouse::navigation
