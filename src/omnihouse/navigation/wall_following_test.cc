// SPDX-License-Identifier: MIT
// Alg. 4.3 and Alg. 4.4 on synthetic scans: the walls found around the robot, their distances and
// the decisions, case by case (issue 4 §2).

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "omnihouse/navigation/wall_following.h"

namespace omnihouse::navigation {
namespace {

using Eigen::Vector2d;
constexpr double kDeg = std::numbers::pi / 180.0;

// Where the ray from the mast at azimuth a first meets one of the segments (CCS_local), like a
// scan line of Alg. 4.1 meeting the mopboard; nothing when it meets none within 800 cm.
std::vector<Vector2d> Scan(const std::vector<std::pair<Vector2d, Vector2d>>& walls, double noise_cm = 0.0) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, noise_cm > 0 ? noise_cm : 1.0);
  std::vector<Vector2d> points;
  for (int k = 0; k < 360; ++k) {
    const Vector2d d(std::cos(k * kDeg), std::sin(k * kDeg));
    double best = 800.0;
    for (const auto& [a, b] : walls) {
      const Vector2d e = b - a;
      const double den = d.x() * (-e.y()) - d.y() * (-e.x());
      if (std::abs(den) < 1e-12) continue;
      const Vector2d r = a;  // solve t d = a + s e
      const double t = (r.x() * (-e.y()) - r.y() * (-e.x())) / den;
      const double s = (d.x() * r.y() - d.y() * r.x()) / den;
      if (t > 1.0 && s >= 0.0 && s <= 1.0) best = std::min(best, t);
    }
    if (best < 800.0) points.push_back(best * d + (noise_cm > 0 ? Vector2d(noise(rng), noise(rng)) : Vector2d::Zero()));
  }
  return points;
}

TEST(HeadingAdjustment, TurnsTowardsTheWallsDirection) {  // Alg. 4.3 Step 3.2
  EXPECT_NEAR(HeadingAdjustmentRad(95.0), 5.0 * kDeg, 1e-12);   // theta > 90: left by theta - 90
  EXPECT_NEAR(HeadingAdjustmentRad(84.0), -6.0 * kDeg, 1e-12);  // theta < 90: right by 90 - theta
  EXPECT_EQ(HeadingAdjustmentRad(90.0), 0.0);                   // otherwise no adjustment
}

TEST(SegmentWalls, SplitsACornerIntoTwoStraightWalls) {
  // A corner ahead-left: the left wall x = -75 up to y = 120, the front wall y = 120.
  const auto points = Scan({{{-75, -300}, {-75, 120}}, {{-75, 120}, {300, 120}}}, 0.5);
  const Surroundings s = Survey(points, WallFollowingOptions{});
  ASSERT_GE(s.segments.size(), 2u);
  ASSERT_TRUE(s.left);
  EXPECT_NEAR(s.left->distance_cm, 75.0, 0.5);
  EXPECT_NEAR(s.left->direction_deg, 90.0, 0.5);
  // It ends at the corner, within one scan step: 1 degree at 141 cm meets the wall 58 degrees off
  // its normal, 4.6 cm apart along it.
  EXPECT_NEAR(s.left->y_max, 120.0, 4.7);
  ASSERT_TRUE(s.distances.left && s.distances.front);
  EXPECT_NEAR(*s.distances.front, 120.0, 1.5);
  EXPECT_FALSE(s.convex_end_ahead);  // the left wall runs into the wall ahead: a concave corner
}

// The start beside wall 0, its foot hidden beside the robot: the wall is seen 49-138 cm ahead, and
// one point of the front wall round the corner (its others hidden) ends the same run. Too few for
// the corner classifier, it turned the left wall's line by 6 degrees, and the robot veered away
// from it past the parallel tolerance (generated-9000-4 and -9023-8 of the plain suite lost the
// wall at the second stop). It belongs to another wall: the line is the wall's own.
TEST(SegmentWalls, AnEndPointOfTheNextWallRoundACornerIsNotTheWalls) {
  std::vector<Eigen::Vector2d> points;
  for (double y = 49.0; y <= 138.0; y += 3.0) points.emplace_back(-45.0 + 0.3 * std::sin(y), y);
  points.emplace_back(-23.3, 144.8);
  const Surroundings s = Survey(points, WallFollowingOptions{});
  ASSERT_TRUE(s.left);
  EXPECT_NEAR(s.left->direction_deg, 90.0, 0.5);
  EXPECT_NEAR(s.left->distance_cm, 45.0, 0.5);
  EXPECT_LT(s.left->y_max, 140.0);
}

TEST(Decide, GoesForwardByMoveDistAlongAWall) {  // Step 2.1, 2.2 i
  const auto points = Scan({{{-75, -300}, {-75, 400}}, {{-75, 400}, {300, 400}}});
  const Decision d = Decide(Survey(points, {}), ControlState{}, WallFollowingOptions{});
  EXPECT_EQ(d.forward_cm, WallFollowingOptions{}.move_dist_fix_cm);
  EXPECT_EQ(d.turn_rad, 0.0);
  EXPECT_FALSE(d.blocked);
}

TEST(Decide, StopsSafeRangeFBeforeTheWallAheadThenTurnsRight) {  // Step 2.2 ii, 3.2
  const WallFollowingOptions o;
  const auto near = Scan({{{-75, -300}, {-75, 90}}, {{-75, 90}, {300, 90}}});
  const Decision d1 = Decide(Survey(near, o), ControlState{}, o);
  EXPECT_NEAR(d1.forward_cm, 90.0 - o.safe_range_front_cm, 1.0);
  EXPECT_EQ(d1.turn_rad, 0.0);
  const auto at = Scan({{{-75, -300}, {-75, 75}}, {{-75, 75}, {300, 75}}});
  const Decision d2 = Decide(Survey(at, o), ControlState{}, o);
  EXPECT_EQ(d2.forward_cm, 0.0);
  EXPECT_NEAR(d2.turn_rad, -std::numbers::pi / 2, 1e-12);
}

TEST(Survey, AFewPointsAheadSeenOnceOnlyLimitTheStep) {
  const WallFollowingOptions o;
  // Along the wall, the wall ahead at 400 cm, and 3 points 60 cm ahead (a plank's shading taken for
  // an edge): no straight run.
  std::vector<Vector2d> points = Scan({{{-75, -300}, {-75, 400}}, {{-75, 400}, {300, 400}}});
  for (const double x : {-3.0, -1.5, 0.0}) points.emplace_back(x, 60.0);
  // Without a previous scan (the first stop) only the straight runs confirm: D_F is the wall ahead.
  const Surroundings first = Survey(points, o);
  ASSERT_TRUE(first.distances.front && first.front_any);
  EXPECT_NEAR(*first.distances.front, 400.0, 1.0);
  EXPECT_NEAR(*first.front_any, 60.0, 1e-9);
  // The previous scan (from 30 cm back, placed here) saw the walls but nothing there: D_F is the
  // wall ahead, and the speck only keeps the step unconfirmed_visible_cm short of it, where the
  // next scan still sees it. At 90 cm the step goes to 65 cm from it; at 60 cm it is already
  // nearer, and Alg. 4.4 turns at it (the survey's check after the turn tells a phantom, gone from
  // the same place, from an obstacle to go round).
  std::vector<Vector2d> previous = Scan({{{-75, -330}, {-75, 370}}, {{-75, 370}, {300, 370}}});
  for (Vector2d& p : previous) p.y() += 30.0;
  const Surroundings later = Survey(points, o, std::nullopt, &previous);
  ASSERT_TRUE(later.distances.front && later.front_any);
  EXPECT_NEAR(*later.distances.front, 400.0, 1.0);
  EXPECT_NEAR(*later.front_any, 60.0, 1e-9);
  const Decision d = Decide(later, ControlState{}, o);
  EXPECT_EQ(d.forward_cm, 0.0);
  EXPECT_EQ(d.turn_rad, -std::numbers::pi / 2);
  std::vector<Vector2d> farther = Scan({{{-75, -300}, {-75, 400}}, {{-75, 400}, {300, 400}}});
  for (const double x : {-3.0, -1.5, 0.0}) farther.emplace_back(x, 90.0);
  const Decision step = Decide(Survey(farther, o, std::nullopt, &previous), ControlState{}, o);
  EXPECT_NEAR(step.forward_cm, 90.0 - o.unconfirmed_visible_cm, 1e-9);
  EXPECT_EQ(step.turn_rad, 0.0);
  // Seen there by the previous scan too, it is an obstacle: the robot turns at it.
  previous.emplace_back(-1.0, 61.0);
  const Surroundings confirmed = Survey(points, o, std::nullopt, &previous);
  ASSERT_TRUE(confirmed.distances.front);
  EXPECT_NEAR(*confirmed.distances.front, 60.0, 1e-9);
  EXPECT_LT(Decide(confirmed, ControlState{}, o).turn_rad, 0.0);
}

TEST(Survey, AFewPointsAheadAnEarlierScanSawTheFloorBeyondAreNoObstacle) {
  const WallFollowingOptions o;
  // The scene of AFewPointsAheadSeenOnceOnlyLimitTheStep: the speck 60 cm ahead, not seen by the
  // previous scan, which saw the floor beyond it (a grout line, a glint: one view's edge).
  std::vector<Vector2d> points = Scan({{{-75, -300}, {-75, 400}}, {{-75, 400}, {300, 400}}});
  const size_t first_speck = points.size();
  for (const double x : {-3.0, -1.5, 0.0}) points.emplace_back(x, 60.0);
  std::vector<Vector2d> previous = Scan({{{-75, -330}, {-75, 370}}, {{-75, 370}, {300, 370}}});
  for (Vector2d& p : previous) p.y() += 30.0;
  auto speck_seen_through = [](const Vector2d& p) { return std::abs(p.y() - 60.0) < 1.0; };
  const Surroundings s = Survey(points, o, std::nullopt, &previous, nullptr, speck_seen_through);
  ASSERT_TRUE(s.distances.front && s.front_any);
  EXPECT_NEAR(*s.front_any, 400.0, 1.0);
  EXPECT_NEAR(*s.distances.front, 400.0, 1.0);
  ASSERT_EQ(s.seen_through_points.size(), 3u);
  EXPECT_EQ(s.seen_through_points[0], static_cast<int>(first_speck));
  const Decision d = Decide(s, ControlState{}, o);
  EXPECT_EQ(d.forward_cm, o.move_dist_fix_cm);
  EXPECT_EQ(d.turn_rad, 0.0);
  // What the scan confirms stays, whatever the predicate says: a straight run (the wall ahead), a
  // point the previous scan saw there too.
  previous.emplace_back(-1.0, 61.0);
  auto everything = [](const Vector2d&) { return true; };
  const Surroundings confirmed = Survey(points, o, std::nullopt, &previous, nullptr, everything);
  ASSERT_TRUE(confirmed.distances.front);
  EXPECT_NEAR(*confirmed.distances.front, 60.0, 1e-9);
  const Surroundings wall_only = Survey(Scan({{{-75, -300}, {-75, 400}}, {{-75, 400}, {300, 400}}}), o, std::nullopt,
                                        nullptr, nullptr, everything);
  ASSERT_TRUE(wall_only.distances.front);
  EXPECT_NEAR(*wall_only.distances.front, 400.0, 1.0);
  EXPECT_TRUE(wall_only.seen_through_points.empty());
}

// A glossy floor mirrors a far wall's ceiling edge at D x H / (H + ceiling), a straight line a
// tenth of the way there that follows the robot at nine tenths of its pace. The wall on the left,
// a far wall ahead at 600 cm and its reflection at 62 cm, seen after a 30 cm step; the scan
// before saw the walls where they are and the reflection at 65 cm ahead of where it was taken.
TEST(Survey, AMirrorImageThatFollowsTheRobotIsNoObstacle) {
  const WallFollowingOptions o;
  // Scan() sees the nearest of the walls and reflections, as a scan line takes the first boundary.
  const std::vector<Vector2d> points =
      Scan({{{-75, -300}, {-75, 600}}, {{-75, 600}, {300, 600}}, {{-30, 62}, {30, 62}}});
  std::vector<Vector2d> previous =
      Scan({{{-75, -270}, {-75, 630}}, {{-75, 630}, {300, 630}}, {{-30, 65}, {30, 65}}});
  for (Vector2d& p : previous) p.y() -= 30.0;  // placed in this scan's CCS_local
  auto mirrored = [](const std::vector<Vector2d>& scan, double y) {
    return std::count_if(scan.begin(), scan.end(), [&](const Vector2d& p) { return std::abs(p.y() - y) < 1e-6; });
  };
  const auto reflected = mirrored(points, 62.0);
  ASSERT_GE(reflected, 40);
  // From this place only, the straight run is the wall ahead: the robot would turn at it.
  const Surroundings alone = Survey(points, o);
  ASSERT_TRUE(alone.distances.front);
  EXPECT_NEAR(*alone.distances.front, 62.0, 1e-9);
  EXPECT_LT(Decide(alone, ControlState{}, o).turn_rad, 0.0);
  // With the scan before, taken 30 cm back: the run moved 27 cm with the robot, no obstacle.
  EarlierScan before{previous, Vector2d(0.0, -30.0)};
  const Surroundings seen = Survey(points, o, std::nullopt, &previous, &before);
  EXPECT_EQ(static_cast<long>(seen.moved_points.size()), reflected);
  EXPECT_GE(static_cast<long>(seen.moved_previous.size()), mirrored(previous, 35.0) - 2);
  // (The far wall is behind the reflection in those lines: nothing is ahead in the corridor.)
  EXPECT_FALSE(seen.distances.front);
  EXPECT_FALSE(seen.front_any);
  const Decision d = Decide(seen, ControlState{}, o);
  EXPECT_EQ(d.forward_cm, o.move_dist_fix_cm);
  EXPECT_EQ(d.turn_rad, 0.0);
  // Taken less than kParallaxBaselineCm away, the scan before cannot tell.
  EarlierScan near{previous, Vector2d(0.0, -10.0)};
  EXPECT_TRUE(Survey(points, o, std::nullopt, &previous, &near).moved_points.empty());
  // A wall that stands where the scan before saw it is an obstacle, whatever else that scan saw.
  std::vector<Vector2d> real = previous;
  for (const Vector2d& p : points)
    if (std::abs(p.y() - 62.0) < 1e-6) real.push_back(p);
  EarlierScan wall_before{real, Vector2d(0.0, -30.0)};
  const Surroundings wall = Survey(points, o, std::nullopt, &real, &wall_before);
  EXPECT_TRUE(wall.moved_points.empty());
  ASSERT_TRUE(wall.distances.front);
  EXPECT_NEAR(*wall.distances.front, 62.0, 1e-9);
}

TEST(Decide, PastAConvexCornerGoesOnToSafeRangeLBThenTurnsLeft) {  // Step 3.1, Fig. 4.10(b)
  const WallFollowingOptions o;
  // The left wall ended 30 cm behind the mast; the next wall runs from its end to the left; the
  // wall ahead is far.
  const auto points = Scan({{{-75, -300}, {-75, -30}}, {{-75, -30}, {-400, -30}}, {{-400, 500}, {300, 500}}});
  const Surroundings s = Survey(points, o);
  ASSERT_TRUE(s.distances.left_back);
  EXPECT_NEAR(*s.distances.left_back, 30.0, 3.0);
  EXPECT_FALSE(s.distances.left);
  const Decision d = Decide(s, ControlState{}, o);
  EXPECT_NEAR(d.forward_cm, o.safe_range_left_back_cm - 30.0, 3.0);  // ii: forward, then left
  EXPECT_NEAR(d.turn_rad, std::numbers::pi / 2, 1e-12);
}

TEST(Decide, AfterALeftTurnGoesStraightUntilTheNewWallIsBeside) {  // Step 1 (extended)
  const WallFollowingOptions o;
  // The new left wall starts 75 cm ahead.
  const auto points = Scan({{{-75, 75}, {-75, 500}}, {{-75, 75}, {-400, 75}}, {{-75, 500}, {300, 500}}});
  ControlState after_left;
  after_left.after_left_turn = true;
  const Surroundings s = Survey(points, o);
  ASSERT_TRUE(s.left);
  EXPECT_GT(s.left->y_min, 0.0);
  const Decision d = Decide(s, after_left, o);
  EXPECT_EQ(d.forward_cm, o.move_dist_fix_cm);
  EXPECT_EQ(d.turn_rad, 0.0);
}

TEST(Decide, NoWallOnTheLeftIsBlocked) {  // never drive blind
  const auto points = Scan({{{75, -300}, {75, 400}}});  // only a wall on the right
  const Decision d = Decide(Survey(points, {}), ControlState{}, WallFollowingOptions{});
  EXPECT_TRUE(d.blocked);
  EXPECT_EQ(d.forward_cm, 0.0);
  EXPECT_EQ(d.turn_rad, 0.0);
}

// A wall beside on the left nearer than the body lets the camera see its foot (Perception's
// hidden feet): on along it, not blocked, and no left turn round a corner that is not there.
TEST(Decide, AWallTooNearToSeeBesideIsGoneAlongNotTurnedRound) {
  const WallFollowingOptions o;
  Surroundings s = Survey(Scan({{{75, -300}, {75, 400}}}), o);  // only the wall on the right seen
  s.hidden_wall_left = true;
  Decision d = Decide(s, ControlState{}, o);
  EXPECT_FALSE(d.blocked);
  EXPECT_EQ(d.forward_cm, o.move_dist_fix_cm);
  EXPECT_EQ(d.turn_rad, 0.0);
  // The part of it seen ended behind (its foot hidden beside): Step 3.1 would turn left into it.
  Surroundings behind = Survey(Scan({{{-75, -300}, {-75, -30}}, {{-400, 500}, {300, 500}}}), o);
  ASSERT_TRUE(behind.distances.left_back);
  EXPECT_GT(Decide(behind, ControlState{}, o).turn_rad, 0.0);
  behind.hidden_wall_left = true;
  d = Decide(behind, ControlState{}, o);
  EXPECT_EQ(d.turn_rad, 0.0);
  EXPECT_EQ(d.forward_cm, o.move_dist_fix_cm);
}

TEST(Survey, ASegmentOffTheRoomsAxesIsNoWall) {
  const WallFollowingOptions o;
  // An open door's leaf 25 degrees off the wall it is hinged on, nearer than the wall, beside.
  const auto points = Scan({{{-95, -300}, {-95, 400}}, {{-95, 400}, {300, 400}}, {{-85, -80}, {-40, 17}}}, 0.5);
  const Surroundings without = Survey(points, o);
  ASSERT_TRUE(without.left);
  EXPECT_LT(without.left->distance_cm, 80.0);  // the leaf, taken for the wall
  const Surroundings with = Survey(points, o, 0.0);
  ASSERT_TRUE(with.left);
  EXPECT_NEAR(with.left->distance_cm, 95.0, 0.5);
  EXPECT_NEAR(with.left->direction_deg, 90.0, 0.5);
  // The room turned by 20 degrees about the mast, the robot still along its wall: its axes in
  // CCS_local at 20 degrees, so the wall (now at 110) is on them and the leaf (at 90) is not.
  std::vector<Vector2d> turned;
  const double c = std::cos(20 * kDeg), sn = std::sin(20 * kDeg);
  for (const Vector2d& p : points) turned.emplace_back(c * p.x() - sn * p.y(), sn * p.x() + c * p.y());
  const Surroundings rotated = Survey(turned, o, 20 * kDeg);
  ASSERT_TRUE(rotated.left);
  EXPECT_NEAR(rotated.left->direction_deg, 110.0, 0.5);
  EXPECT_FALSE(Survey(turned, o, -20 * kDeg).left && Survey(turned, o, -20 * kDeg).left->direction_deg > 105.0)
      << "axes of the wrong sign kept the wall";
  // Nothing on the axes at all (a heading drifted past the tolerance): segments up to twice the
  // tolerance off count, so the wall 20 degrees off does and the leaf 45 degrees off does not.
  const Surroundings drifted = Survey(points, o, 20 * kDeg);
  ASSERT_TRUE(drifted.left);
  EXPECT_NEAR(drifted.left->distance_cm, 95.0, 0.5);
  EXPECT_FALSE(Survey(points, o, 30 * kDeg).left) << "a segment 30 degrees off the axes taken for a wall";
}

TEST(Survey, AFarWallIsSteeredBackToWhenNothingNearIsOnTheLeft) {
  const WallFollowingOptions o;
  const auto points = Scan({{{-180, -300}, {-180, 400}}, {{-180, 400}, {300, 400}}});
  const Surroundings s = Survey(points, o);
  ASSERT_TRUE(s.left);
  EXPECT_TRUE(s.left->far);
  ASSERT_TRUE(s.distances.left);
  EXPECT_NEAR(*s.distances.left, 180.0, 0.5);
  const Decision d = Decide(s, ControlState{}, o);
  EXPECT_FALSE(d.blocked);
  EXPECT_GT(AdjustmentRad(*s.left, o), 0.0);  // towards it
  WallFollowingOptions off = o;
  off.reacquire_far_cm = off.pass_length_far_cm;
  EXPECT_TRUE(Decide(Survey(points, off), ControlState{}, off).blocked);
}

// Just after turning right at an open door's leaf in a corner, as at the corner itself: the wall
// that stood ahead is on the left now, 130 cm off, and the leaf (from its hinge at the foot of that
// wall, 31 degrees off the axes) hides it from 23 cm behind to 60 cm ahead; the wall followed until
// now is behind.
// Nothing on the left is beside: the far wall beginning ahead is steered back to, not a lost wall.
TEST(Survey, AFarWallBeginningAheadIsSteeredBackTo) {
  const WallFollowingOptions o;
  const auto points = Scan({{{-130, -78}, {-130, 400}},       // the wall ahead before the turn
                            {{-130, 60}, {-85, -15}},        // the leaf
                            {{-300, -78}, {300, -78}},       // the wall followed before the turn
                            {{200, -300}, {200, 400}}});     // the far side of the room
  const Surroundings s = Survey(points, o, 0.0);
  ASSERT_TRUE(s.left);
  EXPECT_TRUE(s.left->far);
  EXPECT_NEAR(s.left->distance_cm, 130.0, 1.0);  // its piece ends at the hinge
  EXPECT_GT(s.left->y_min, 0.0);  // it begins ahead
  EXPECT_FALSE(s.distances.left);
  const Decision d = Decide(s, ControlState{}, o);
  EXPECT_FALSE(d.blocked);
  EXPECT_GT(d.forward_cm, 0.0);
  EXPECT_GT(AdjustmentRad(*s.left, o), 0.0);  // towards it
  // One that begins farther ahead than a step or three is not the wall to steer to.
  const auto farther = Scan({{{-130, 150}, {-130, 400}}, {{-300, -78}, {300, -78}}, {{200, -300}, {200, 400}}});
  EXPECT_TRUE(Decide(Survey(farther, o, 0.0), ControlState{}, o).blocked);
}

TEST(Decide, DoesNotTurnBackLeftJustAfterTurningRightOnTheSpot) {
  const WallFollowingOptions o;
  // A wall on the left that ended 90 cm behind; 200 cm of room ahead.
  const auto points = Scan({{{-75, -300}, {-75, -90}}, {{-75, -90}, {-400, -90}}, {{-400, 200}, {300, 200}}});
  const Surroundings s = Survey(points, o);
  ASSERT_TRUE(s.distances.left_back);
  EXPECT_GT(Decide(s, ControlState{}, o).turn_rad, 0.0);  // Step 3.1: left
  ControlState just_turned;
  just_turned.turned_right_in_place = true;
  const Decision d = Decide(s, just_turned, o);
  EXPECT_EQ(d.turn_rad, 0.0);
  EXPECT_EQ(d.forward_cm, o.move_dist_fix_cm);
}

TEST(AdjustmentRad, HoldsTheDistanceToTheLeftWall) {
  const WallFollowingOptions o;
  LeftWall far;
  far.distance_cm = o.hold_distance_cm + 20.0;
  far.direction_deg = 90.0;
  EXPECT_GT(AdjustmentRad(far, o), 0.0);  // too far: steer left, towards it
  LeftWall near = far;
  near.distance_cm = o.pass_length_near_cm - 1.0;
  EXPECT_NEAR(AdjustmentRad(near, o), -o.hold_max_deg * kDeg, 1e-12);  // too near to see: away at full rate
  WallFollowingOptions thesis = o;
  thesis.hold_distance_cm = 0.0;  // Alg. 4.3 alone
  EXPECT_EQ(AdjustmentRad(far, thesis), 0.0);
}

}  // namespace
}  // namespace omnihouse::navigation
