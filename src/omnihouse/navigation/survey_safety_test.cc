// SPDX-License-Identifier: MIT
// Issue 4 §2: when perception fails the robot stops or re-captures; it never drives blind, and it
// never drives on after a contact.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "omnihouse/geometry/frames.h"
#include "omnihouse/geometry/line2.h"
#include "omnihouse/geometry/pose2.h"
#include "omnihouse/navigation/survey.h"
#include "omnihouse/sim/renderer.h"
#include "omnihouse/testing/simulated_survey.h"
#include "omnihouse/testing/shared_rooms.h"

namespace omnihouse::navigation {
namespace {

// A vehicle that only counts the motions it is given.
class CountingVehicle : public robot::Vehicle {
 public:
  robot::MotionStatus MoveForward(double) override { return {++motions > bump_after}; }
  robot::MotionStatus Turn(double) override { return {++motions > bump_after}; }
  robot::WheelTicks Odometry() const override { return {}; }
  int motions = 0;
  int bump_after = 1 << 30;
};

// Cameras that fail `failures` times, then deliver a uniform image (no mopboard anywhere).
class FlatCameras : public robot::OmniCameraPair {
 public:
  FlatCameras(int failures, int grey) : failures_(failures), grey_(grey) {}
  std::optional<robot::ImagePair> Capture() override {
    ++captures;
    if (failures_-- > 0) return std::nullopt;
    robot::ImagePair p;
    p.lower = cv::Mat(480, 640, CV_8UC1, cv::Scalar(grey_));
    p.upper = p.lower.clone();
    return p;
  }
  int captures = 0;

 private:
  int failures_;
  int grey_;
};

const Perception& TestPerception() {
  const testing::CalibratedRig& rig = testing::IdealUnitCalibratedRig();
  static const Perception perception(rig.lower_table, rig.rig, BodyBox{}, PerceptionOptions{});
  return perception;
}

TEST(SurveySafety, ALostFrameIsCapturedAgain) {
  CountingVehicle vehicle;
  FlatCameras cameras(2, 200);  // two lost frames, then an image
  SurveyLoop loop(TestPerception(), SurveyOptions{});
  robot::ImagePair images;
  const CycleRecord r = loop.Step(vehicle, cameras, &images);
  EXPECT_EQ(r.capture_failures, 2);
  EXPECT_EQ(cameras.captures, 3);
  EXPECT_FALSE(images.lower.empty());
}

TEST(SurveySafety, StopsWithoutMovingWhenTheCamerasKeepFailing) {
  CountingVehicle vehicle;
  SurveyOptions options;
  FlatCameras cameras(1000, 200);
  SurveyLoop loop(TestPerception(), options);
  const SurveySummary s = RunSurvey(loop, vehicle, cameras, nullptr);
  EXPECT_EQ(s.stop, StopReason::kCaptureFailed);
  EXPECT_EQ(cameras.captures, options.capture_retries + 1);
  EXPECT_EQ(vehicle.motions, 0);
}

TEST(SurveySafety, DoesNotDriveBlindWithoutAWall) {
  for (const int grey : {0, 200}) {  // all dark (lights out), all bright (no mopboard in view)
    CountingVehicle vehicle;
    FlatCameras cameras(0, grey);
    SurveyLoop loop(TestPerception(), SurveyOptions{});
    const SurveySummary s = RunSurvey(loop, vehicle, cameras, nullptr);
    EXPECT_EQ(s.stop, StopReason::kWallLost) << "grey " << grey;
    EXPECT_EQ(vehicle.motions, 0) << "grey " << grey;
  }
}

// Cameras that always deliver the same pair.
class FixedCameras : public robot::OmniCameraPair {
 public:
  explicit FixedCameras(robot::ImagePair pair) : pair_(std::move(pair)) {}
  std::optional<robot::ImagePair> Capture() override { return pair_; }

 private:
  robot::ImagePair pair_;
};

TEST(SurveySafety, NeverDrivesOnAfterAContact) {
  const sim::Room room = testing::SharedBox();
  const sim::Renderer renderer(sim::IdealHardware(), sim::RenderOptions{});
  const auto rendered = renderer.Render(room, geometry::GcsFromVehicle(room.start.x_cm, room.start.y_cm, room.start.heading_rad));
  robot::ImagePair pair;
  pair.lower = rendered.lower;
  pair.upper = rendered.upper;
  CountingVehicle vehicle;
  vehicle.bump_after = 0;  // the first motion touches something
  FixedCameras cameras(pair);
  SurveyLoop loop(TestPerception(), SurveyOptions{});
  const SurveySummary s = RunSurvey(loop, vehicle, cameras, nullptr);
  EXPECT_EQ(s.stop, StopReason::kCollision);
  EXPECT_EQ(s.cycles, 1);
  EXPECT_EQ(vehicle.motions, 1);
}

TEST(SurveySafety, GoingRoundInCirclesIsCounted) {
  // A 150 cm square driven clockwise twice in 30 cm steps with right turns on the spot: every
  // corner and side is passed the same way again.
  const SurveyOptions o;
  std::vector<geometry::Pose2> path;
  geometry::Pose2 pose = geometry::GcsFromVehicle(0, 0, 0);
  int most = 0;
  for (int lap = 0; lap < 2; ++lap)
    for (int side = 0; side < 4; ++side) {
      for (int step = 0; step < 5; ++step) {
        most = std::max(most, PathRevisits(path, pose, o));
        path.push_back(pose);
        pose = geometry::AdvanceVehicle(pose, 30.0, 0.0, 0.0);
      }
      pose = geometry::AdvanceVehicle(pose, 0.0, 0.0, -std::numbers::pi / 2);
    }
  EXPECT_EQ(most, 1);  // the second lap passes each place once before
  EXPECT_EQ(PathRevisits(path, pose, o), 2);  // the first corner, a third time
  // The same place facing another way (a corridor driven back), or within the last few cycles (a
  // turn on the spot), is no revisit.
  EXPECT_EQ(PathRevisits(path, geometry::AdvanceVehicle(pose, 0.0, 0.0, std::numbers::pi), o), 0);
  SurveyOptions recent = o;
  recent.looping_recent_cycles = static_cast<int>(path.size());
  EXPECT_EQ(PathRevisits(path, pose, recent), 0);
}

TEST(SurveySafety, WallZeroBesideAgainClosesTheLoop) {
  // Wall 0 measured along GCS x = -45 from the start (the origin, facing +y) onwards. Back near its
  // start 80 cm from it, facing +y, with a left wall seen 80 cm to the left (CCS_local x = -80):
  // that is wall 0 again. 20 cm off its line, or at 15 degrees to it, it is another wall.
  std::vector<Eigen::Vector2d> wall0;
  for (int k = 0; k <= 40; ++k) wall0.emplace_back(-45.0 + 0.3 * ((k % 3) - 1), 5.0 * k);
  auto left_at = [](double x_local, double angle_deg) {
    const double a = angle_deg * std::numbers::pi / 180.0;
    return LeftWall{{}, false, *geometry::Line2::FromPointAndDirection({x_local, 0.0}, {std::sin(a), std::cos(a)}), -x_local};
  };
  const geometry::Pose2 there = geometry::GcsFromCcsLocalTransform(geometry::GcsFromVehicle(35, -90, std::numbers::pi / 2), 0.0);
  EXPECT_TRUE(BackOnFirstWall(wall0, left_at(-80, 0), there, 15.0, 10.0));
  EXPECT_TRUE(BackOnFirstWall(wall0, left_at(-80, 180), there, 15.0, 10.0));  // a line's direction is either way
  EXPECT_TRUE(BackOnFirstWall(wall0, left_at(-90, 5), there, 15.0, 10.0));
  EXPECT_FALSE(BackOnFirstWall(wall0, left_at(-60, 0), there, 15.0, 10.0));  // a jog's wall, 20 cm nearer
  EXPECT_FALSE(BackOnFirstWall(wall0, left_at(-80, 15), there, 15.0, 10.0));
  // Seen from elsewhere, the same local wall lies elsewhere.
  const geometry::Pose2 inside = geometry::GcsFromCcsLocalTransform(geometry::GcsFromVehicle(135, -90, std::numbers::pi / 2), 0.0);
  EXPECT_FALSE(BackOnFirstWall(wall0, left_at(-80, 0), inside, 15.0, 10.0));
  // Too little of wall 0 to know its line.
  EXPECT_FALSE(BackOnFirstWall({wall0.begin(), wall0.begin() + 9}, left_at(-80, 0), there, 15.0, 10.0));
}

TEST(SurveySafety, TheStartsHiddenWallBesideAgainClosesTheLoop) {
  // generated-1056-6 of `stress --realism varied`: started 45 cm from a 150 cm wall 0 whose foot the
  // body hid (the first floor the camera saw on the left was 52 cm out), the robot turned at the
  // corner 70 cm ahead at once and recorded no point of wall 0. After the whole turn it came back
  // along wall 0 at its following distance, 48 cm to the right of the start, facing as it started,
  // and saw the wall 90 cm to its left: where the start's hidden wall stood. It went on to turn at
  // the first corner again (a loop taken for a circle).
  const geometry::Pose2 start = geometry::GcsFromCcsLocalTransform(geometry::GcsFromVehicle(0, 0, std::numbers::pi / 2), 5.0);
  const double reach = 52.0;
  auto left_at = [](double x_local, double angle_deg) {
    const double a = angle_deg * std::numbers::pi / 180.0;
    return LeftWall{{}, false, *geometry::Line2::FromPointAndDirection({x_local, 0.0}, {std::sin(a), std::cos(a)}), -x_local};
  };
  const geometry::Pose2 back = geometry::GcsFromCcsLocalTransform(geometry::GcsFromVehicle(48, 1, std::numbers::pi / 2), 5.0);
  EXPECT_TRUE(BackBesideHiddenStartWall(start, reach, left_at(-93, 0), back, 15.0, 10.0));
  EXPECT_TRUE(BackBesideHiddenStartWall(start, reach, left_at(-93, 180), back, 15.0, 10.0));
  EXPECT_TRUE(BackBesideHiddenStartWall(start, reach, left_at(-110, 3), back, 15.0, 10.0));  // 60 cm from the start, its drift
  // A wall the start's camera would have seen (70 cm or more to its left), one across the start's
  // heading, one on its right: not the start's.
  EXPECT_FALSE(BackBesideHiddenStartWall(start, reach, left_at(-120, 0), back, 15.0, 10.0));
  EXPECT_FALSE(BackBesideHiddenStartWall(start, reach, left_at(-93, 15), back, 15.0, 10.0));
  EXPECT_FALSE(BackBesideHiddenStartWall(start, reach, left_at(-40, 0), back, 15.0, 10.0));
  // Facing the other way (a corridor driven back), the same local wall lies on the start's right.
  const geometry::Pose2 reversed = geometry::GcsFromCcsLocalTransform(geometry::GcsFromVehicle(48, 1, -std::numbers::pi / 2), 5.0);
  EXPECT_FALSE(BackBesideHiddenStartWall(start, reach, left_at(-93, 0), reversed, 15.0, 10.0));
}

TEST(SurveySafety, WhatTheBodyDroveThroughLiesOnTheFloor) {
  // From (0, 0) facing +y: two steps of 30 cm, a right turn on the spot, a step of 30 cm along +x.
  // The body (44 x 38 cm, centred on V) swept a band 38 cm wide along the path; 5 cm inside its
  // outline, what a scan saw there was driven through: a lamp's shadow, a reflection, not a leaf.
  const BodyBox body{44.0, 38.0, 22.0};
  const double up = std::numbers::pi / 2;
  const geometry::Pose2 start = geometry::GcsFromVehicle(0, 0, up);
  const std::vector<geometry::Pose2> path = {geometry::GcsFromVehicle(0, 30, up), geometry::GcsFromVehicle(0, 60, up),
                                             geometry::GcsFromVehicle(0, 60, 0.0), geometry::GcsFromVehicle(30, 60, 0.0)};
  auto through = [&](double x, double y) { return DrivenThrough(start, path, body, {x, y}, 5.0); };
  EXPECT_TRUE(through(0, 45));
  EXPECT_TRUE(through(13, 45));
  EXPECT_FALSE(through(16, 45));  // within 5 cm of the body's side
  EXPECT_TRUE(through(0, -15));   // under the body at the start
  EXPECT_FALSE(through(0, -20));
  EXPECT_TRUE(through(0, 75));    // ahead of the mast at the turn, under the front of the body
  EXPECT_FALSE(through(0, 80));
  EXPECT_TRUE(through(45, 60));   // under the front after the last step
  EXPECT_FALSE(through(50, 60));
  EXPECT_FALSE(through(30, 30));  // inside the turn, never under the body
  // A body too small for the margin sweeps nothing.
  EXPECT_FALSE(DrivenThrough(start, path, BodyBox{8.0, 8.0, 22.0}, {0, 45}, 5.0));
}

// After a right turn on the spot, a wall beside on the left says the turn was at a corner. A wall
// that only begins ahead (a plank's speck turned at, now seen ahead-left: generated-1025-4 of the
// varied suite, surveyed with the eleventh session's calibration, turned so and lost the wall at
// the next stop), a far one, or none, says it was not.
TEST(SurveySafety, AWallThatBeginsAheadIsNoneBeside) {
  auto left = [](bool far, double y_min, std::optional<double> beside) {
    Surroundings s;
    s.left = LeftWall{};
    s.left->far = far;
    s.left->y_min = y_min;
    s.left->y_max = y_min + 80.0;
    s.distances.left = beside;
    return s;
  };
  Decision blocked;
  blocked.blocked = true;
  EXPECT_TRUE(NoWallBesideOnTheLeft(Surroundings{}, blocked));
  EXPECT_FALSE(NoWallBesideOnTheLeft(left(false, -40.0, 70.0), Decision{}));  // the wall turned at, beside now
  EXPECT_TRUE(NoWallBesideOnTheLeft(left(false, 35.0, std::nullopt), Decision{}));
  EXPECT_TRUE(NoWallBesideOnTheLeft(left(true, -40.0, std::nullopt), Decision{}));
  EXPECT_FALSE(NoWallBesideOnTheLeft(left(false, -40.0, std::nullopt), Decision{}));  // ended behind: Step 3.1's
}

// The last steps to the start pass where the first ones began (generated-1001-6 of the plain
// suite, back at wall 0 but 27 cm aside, was stopped as looping 31 cm before its start): that is
// the loop closing, not a circle. Before the whole turn, farther off, or facing elsewhere it is.
TEST(SurveySafety, TheLastStepsToTheStartAreNoCircle) {
  const SurveyOptions o;
  const double whole = 2.0 * std::numbers::pi;
  auto at = [](double x, double y, double heading_deg) {
    return geometry::Pose2{Eigen::Vector2d(x, y), heading_deg * std::numbers::pi / 180.0};
  };
  EXPECT_TRUE(ClosingOnStart(at(26.6, -30.8, -0.9), whole, o));
  EXPECT_TRUE(ClosingOnStart(at(26.6, -30.8, -0.9), -whole, o));  // round the other way
  EXPECT_FALSE(ClosingOnStart(at(26.6, -30.8, -0.9), whole - 0.5, o));
  EXPECT_FALSE(ClosingOnStart(at(26.6, -70.0, -0.9), whole, o));  // more than two steps before it
  EXPECT_FALSE(ClosingOnStart(at(60.0, -30.8, -0.9), whole, o));  // beside it, too far
  EXPECT_FALSE(ClosingOnStart(at(26.6, -30.8, 180.0), whole, o));  // facing away
}

TEST(SurveySafety, WhatALaterScanSeesThroughIsForgotten) {
  // The robot at the origin facing +x (CCS_local's Y), l_bias 0. Remembered: a speck 100 cm ahead,
  // a post 100 cm to the left, a point 40 cm ahead (where the body hides the floor) and one 200 cm
  // to the right. Now: a wall 300 cm ahead seen on every line within 10 degrees of the forward
  // direction, the post seen again, and nothing to the right.
  const geometry::Pose2 pose = geometry::GcsFromVehicle(0, 0, 0);
  auto gcs = [&](double x_local, double y_local) { return geometry::GcsFromCcsLocalTransform(pose, 0.0)(Eigen::Vector2d(x_local, y_local)); };
  std::vector<std::vector<Eigen::Vector2d>> scans = {{gcs(0, 100), gcs(-100, 0)}, {gcs(0, 40), gcs(200, 0)}};
  std::vector<Eigen::Vector2d> now;
  for (int k = -20; k <= 20; ++k) {
    const double az = std::numbers::pi / 2 + 0.5 * k * std::numbers::pi / 180.0;
    now.push_back(300.0 / std::sin(az) * Eigen::Vector2d(std::cos(az), std::sin(az)));
  }
  now.push_back({-100, 0.5});
  ForgetSeenThrough(scans, SightLines(now), pose, 0.0, 60.0);
  ASSERT_EQ(scans[0].size(), 1u);  // the speck is gone, the post kept
  EXPECT_NEAR((scans[0][0] - gcs(-100, 0)).norm(), 0.0, 1e-9);
  EXPECT_EQ(scans[1].size(), 2u);  // too near to be seen, and where nothing is seen now: kept
  // A wall only 10 cm beyond the speck does not refute it (a thing at the wall's foot).
  std::vector<std::vector<Eigen::Vector2d>> near_wall = {{gcs(0, 100)}};
  std::vector<Eigen::Vector2d> wall;
  for (const Eigen::Vector2d& p : now) wall.push_back(p * 110.0 / 300.0);
  ForgetSeenThrough(near_wall, SightLines(wall), pose, 0.0, 60.0);
  EXPECT_EQ(near_wall[0].size(), 1u);
}

TEST(SurveySafety, WhatTheBodyHidesAheadStandsWhereTwoScansOrALineSawIt) {
  // The robot at the origin facing +x (CCS_local's Y), l_bias 0. generated-1088-10 of `stress
  // --realism varied`: one scan saw a leaf's foot 38 cm to the left, seven points along it; the robot
  // turned left, and the next scans, nearer, saw none of it (the body hid it). It drove into it.
  const geometry::Pose2 pose = geometry::GcsFromVehicle(0, 0, 0);
  auto gcs = [&](double x_local, double y_local) { return geometry::GcsFromCcsLocalTransform(pose, 0.0)(Eigen::Vector2d(x_local, y_local)); };
  std::vector<Eigen::Vector2d> leaf;
  for (int k = 0; k < 7; ++k) leaf.push_back(gcs(-10.0 + 2.0 * k, 38.0));
  const std::vector<Eigen::Vector2d> speck = {gcs(-2, 30), gcs(-1, 30.5), gcs(0, 30)};  // seen once
  const std::vector<Eigen::Vector2d> nothing;
  std::vector<std::vector<Eigen::Vector2d>> scans = {leaf, nothing, nothing};
  EXPECT_NEAR(NearestSeenAhead(scans, pose, 0.0, 34.0, 60.0), 38.0, 1e-9);
  scans = {speck, nothing, nothing};
  EXPECT_TRUE(std::isinf(NearestSeenAhead(scans, pose, 0.0, 34.0, 60.0)));
  // The speck seen again by another scan (within 10 cm) is something standing there.
  scans = {speck, {gcs(3, 33)}, nothing};
  EXPECT_NEAR(NearestSeenAhead(scans, pose, 0.0, 34.0, 60.0), 30.0, 1e-9);
  // Six points of one scan bunched within 8 cm are no line (a glint), nor is a line out of the
  // corridor or beyond ahead_cm.
  std::vector<Eigen::Vector2d> glint;
  for (int k = 0; k < 6; ++k) glint.push_back(gcs(1.0 * k, 30.0 + 0.5 * k));
  scans = {glint};
  EXPECT_TRUE(std::isinf(NearestSeenAhead(scans, pose, 0.0, 34.0, 60.0)));
  std::vector<Eigen::Vector2d> beside, far;
  for (int k = 0; k < 7; ++k) beside.push_back(gcs(-40.0, 20.0 + 2.0 * k)), far.push_back(gcs(-6.0 + 2.0 * k, 70.0));
  scans = {beside, far};
  EXPECT_TRUE(std::isinf(NearestSeenAhead(scans, pose, 0.0, 34.0, 60.0)));
}

TEST(SurveySafety, WhatThreeScansSawFromApartStandsUntilSeenThrough) {
  // generated-1055-4 of `stress --realism varied`: a door's leaf open square to the robot showed
  // 2-13 points per scan at one place, seen from 11 stops; each time too few for a wall, and where
  // the last scan had seen the floor beyond them (a speck, not remembered). The robot drove into it.
  std::vector<Landmark> landmarks;
  const Eigen::Vector2d leaf(100.0, 20.0);
  // Seen from three stops 30 cm apart: established.
  for (int cycle = 0; cycle < 3; ++cycle)
    UpdateLandmarks(landmarks, {leaf + Eigen::Vector2d(0.5 * cycle, -0.5 * cycle)}, Eigen::Vector2d(30.0 * cycle, 0.0), cycle);
  ASSERT_EQ(landmarks.size(), 1u);
  EXPECT_TRUE(Established(landmarks[0]));
  // A glint seen three times from one place (a turn on the spot) is not.
  const Eigen::Vector2d glint(0.0, 200.0);
  for (int cycle = 3; cycle < 6; ++cycle) UpdateLandmarks(landmarks, {glint}, Eigen::Vector2d(60.0, 0.0), cycle);
  ASSERT_EQ(landmarks.size(), 2u);
  EXPECT_FALSE(Established(landmarks[1]));
  // Nor does one scan's several points near one place count more than once.
  std::vector<Landmark> once;
  UpdateLandmarks(once, {leaf, leaf + Eigen::Vector2d(1, 0), leaf + Eigen::Vector2d(2, 0)}, Eigen::Vector2d::Zero(), 0);
  UpdateLandmarks(once, {leaf}, Eigen::Vector2d(30, 0), 1);
  EXPECT_FALSE(std::any_of(once.begin(), once.end(), Established));
  // Unseen for more than six cycles, a landmark not yet established is forgotten; an established one stays.
  UpdateLandmarks(landmarks, {}, Eigen::Vector2d::Zero(), 12);
  ASSERT_EQ(landmarks.size(), 1u);
  EXPECT_TRUE(Established(landmarks[0]));
  // Ahead of a robot 40 cm short of it (facing +x, l_bias 0), where the body hides the floor.
  const geometry::Pose2 pose = geometry::GcsFromVehicle(60.0, 20.0, 0.0);
  EXPECT_NEAR(NearestLandmarkAhead(landmarks, pose, 0.0, 34.0, 60.0), 40.0, 1e-9);
  EXPECT_TRUE(std::isinf(NearestLandmarkAhead(landmarks, geometry::GcsFromVehicle(60.0, 80.0, 0.0), 0.0, 34.0, 60.0)));
  // A scan from 200 cm short of it that sees the floor 100 cm beyond it drops it.
  std::vector<Eigen::Vector2d> beyond;
  for (int k = -10; k <= 10; ++k) {
    const double az = std::numbers::pi / 2 + 0.5 * k * std::numbers::pi / 180.0;
    beyond.push_back(300.0 / std::sin(az) * Eigen::Vector2d(std::cos(az), std::sin(az)));
  }
  std::vector<Landmark> kept = landmarks;
  ForgetLandmarksSeenThrough(kept, SightLines(beyond), geometry::GcsFromVehicle(-100.0, 20.0, 0.0), 0.0, 60.0);
  EXPECT_TRUE(kept.empty());
  // From 40 cm short of it the body hides it: kept.
  kept = landmarks;
  ForgetLandmarksSeenThrough(kept, SightLines(beyond), pose, 0.0, 60.0);
  EXPECT_EQ(kept.size(), 1u);
}

TEST(SurveySafety, WhatAScanConfirmedAheadStandsUntilTheFloorIsSeenBeyondIt) {
  // The robot at the origin facing +x (CCS_local's Y), l_bias 0. Kept from the last scan: a leaf's
  // foot 76 cm ahead, a point now behind the robot. This scan found nothing ahead.
  const geometry::Pose2 to_gcs = geometry::GcsFromCcsLocalTransform(geometry::GcsFromVehicle(0, 0, 0), 0.0);
  const std::vector<Eigen::Vector2d> kept = {to_gcs({5, 76}), to_gcs({0, -20})};
  auto never = [](const Eigen::Vector2d&) { return false; };
  Surroundings s;
  std::vector<Eigen::Vector2d> now = KeepWhatWasConfirmedAhead(kept, to_gcs, never, 34.0, {}, s);
  ASSERT_TRUE(s.distances.front && s.front_any);
  EXPECT_NEAR(*s.distances.front, 76.0, 1e-9);
  EXPECT_NEAR(*s.front_any, 76.0, 1e-9);
  ASSERT_EQ(now.size(), 1u);  // the leaf, not the point passed
  EXPECT_NEAR((now[0] - kept[0]).norm(), 0.0, 1e-9);
  // Seen through now (the floor seen beyond it): gone, D_F as the scan found it.
  Surroundings clear;
  auto through_the_leaf = [](const Eigen::Vector2d& p) { return std::abs(p.y() - 76.0) < 1.0; };
  EXPECT_TRUE(KeepWhatWasConfirmedAhead(kept, to_gcs, through_the_leaf, 34.0, {}, clear).empty());
  EXPECT_FALSE(clear.distances.front);
  // A wall this scan confirms 120 cm ahead, nothing kept: the wall's points within 5 cm of D_F are
  // kept for the next cycle (not those 10 cm beyond, nor those off the corridor).
  const std::vector<Eigen::Vector2d> wall_points = {{0, 120}, {3, 122}, {10, 130}, {50, 120}};
  Surroundings wall;
  wall.distances.front = 120.0;
  now = KeepWhatWasConfirmedAhead({}, to_gcs, never, 34.0, wall_points, wall);
  EXPECT_EQ(now.size(), 2u);
  now = KeepWhatWasConfirmedAhead(now, to_gcs, never, 34.0, {}, wall);
  EXPECT_NEAR(*wall.distances.front, 120.0, 1e-9);
  EXPECT_EQ(now.size(), 2u);
  // With the leaf kept too: it is nearer and stands, D_F is the leaf's, and the wall's points
  // (115 cm beyond D_F now) are not kept.
  Surroundings both;
  both.distances.front = 120.0;
  now = KeepWhatWasConfirmedAhead(kept, to_gcs, never, 34.0, wall_points, both);
  EXPECT_NEAR(*both.distances.front, 76.0, 1e-9);
  ASSERT_EQ(now.size(), 1u);
  EXPECT_NEAR((now[0] - kept[0]).norm(), 0.0, 1e-9);
}

TEST(SurveySafety, ALoopClosesOnlyWithEveryWallBetweenSeen) {
  const std::vector<Eigen::Vector2d> ten(10, Eigen::Vector2d::Zero()), nine(9, Eigen::Vector2d::Zero());
  // The first and the last stretch (wall 0 at both ends of the loop) may be empty: the start's wall
  // too near to see, the last step onto the start.
  EXPECT_TRUE(EveryWallBetweenSeen({{}, ten, ten, ten, {}}, 10));
  EXPECT_FALSE(EveryWallBetweenSeen({ten, ten, nine, ten, ten}, 10));
  // Four turns on the spot at things that were no corner: a whole turn, no wall between.
  EXPECT_FALSE(EveryWallBetweenSeen({ten, {}, {}, {}, {}}, 10));
  EXPECT_TRUE(EveryWallBetweenSeen({ten}, 10));
}

TEST(SurveySafety, AWallTooNearToSeeIsTurnedAwayFromByTheHoldsAngleOffItsAxis) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  const double hold = 20.0 * kDeg;
  const double axes = 30.0 * kDeg;  // the first wall's GCS direction (modulo 90 degrees)
  EXPECT_NEAR(AwayFromHiddenWallRad(120.0 * kDeg, axes, false, hold), -20.0 * kDeg, 1e-12);  // along an axis
  EXPECT_NEAR(AwayFromHiddenWallRad(100.0 * kDeg, axes, true, hold), 0.0, 1e-12);    // already 20 off: straight on
  EXPECT_NEAR(AwayFromHiddenWallRad(85.0 * kDeg, axes, true, hold), 15.0 * kDeg, 1e-12);  // 35 off: back to 20
  EXPECT_NEAR(AwayFromHiddenWallRad(-150.0 * kDeg, axes, false, hold), -20.0 * kDeg, 1e-12);  // any axis
  EXPECT_NEAR(AwayFromHiddenWallRad(130.0 * kDeg, axes, false, hold), -20.0 * kDeg, 1e-12);  // at most the hold's
  // Without the axes: once.
  EXPECT_NEAR(AwayFromHiddenWallRad(90.0 * kDeg, std::nullopt, false, hold), -20.0 * kDeg, 1e-12);
  EXPECT_EQ(AwayFromHiddenWallRad(70.0 * kDeg, std::nullopt, true, hold), 0.0);
}

TEST(SurveySafety, SightLinesTellWhereAScanSawTheFloorBeyondAPoint) {
  // One line every 0.8 degrees (a line a degree apart in the image lands unevenly on CCS_local's
  // degrees): a wall 300 cm ahead over 20 degrees, a lone post at 100 cm on the left.
  std::vector<Eigen::Vector2d> lines;
  for (int k = -12; k <= 12; ++k) {
    const double az = std::numbers::pi / 2 + 0.8 * k * std::numbers::pi / 180.0;
    lines.push_back(300.0 / std::sin(az) * Eigen::Vector2d(std::cos(az), std::sin(az)));
  }
  lines.push_back({-100, 0.0});
  const SightLines sight(lines);
  EXPECT_TRUE(sight.SawFloorThrough({0, 100}));    // the floor seen to the wall, 200 cm beyond
  EXPECT_TRUE(sight.SawFloorThrough({-5, 280}));   // 20 cm before the wall
  EXPECT_FALSE(sight.SawFloorThrough({0, 295}));   // at the wall's foot: not beyond it
  EXPECT_FALSE(sight.SawFloorThrough({-80, 0}));   // one line only, and it ends at the post
  EXPECT_FALSE(sight.SawFloorThrough({100, 0}));   // nothing seen there: unknown
  EXPECT_FALSE(sight.SawFloorThrough({0, -100}));
}

}  // namespace
}  // namespace omnihouse::navigation
