// SPDX-License-Identifier: MIT
// The joint refinement on a synthetic survey: a 400 x 300 cm room driven round at 75 cm from its
// walls, every stop's floor points exact but for a little noise, and the odometry exact but where
// a test makes it slip. Where the odometry and the walls disagree, the walls win and the
// disagreement is reported (issue 13 §4).

#include "omnihouse/layout/joint_layout.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "omnihouse/layout/survey_house.h"

namespace omnihouse::layout {
namespace {

struct Synthetic {
  FloorLayout preliminary;
  std::vector<Stop> stops;
  std::vector<Motion> motions;
};

Synthetic DriveRound() {
  const std::vector<Eigen::Vector2d> room = {{0, 0}, {400, 0}, {400, 300}, {0, 300}};  // counter-clockwise
  const std::vector<Eigen::Vector2d> path = {{75, 75}, {325, 75}, {325, 225}, {75, 225}, {75, 75}};
  std::vector<geometry::Pose2> poses;
  for (size_t leg = 0; leg + 1 < path.size(); ++leg) {
    const Eigen::Vector2d a = path[leg], b = path[leg + 1];
    const double heading = std::atan2(b.y() - a.y(), b.x() - a.x());
    const int steps = static_cast<int>(std::round((b - a).norm() / 25.0));
    // Each leg from its start to its end; the next leg starts where it ended, turned on the spot.
    for (int k = 0; k <= steps; ++k) poses.push_back(geometry::Pose2{a + (b - a) * k / steps, heading});
  }
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.2);
  Synthetic s;
  for (const geometry::Pose2& pose : poses) {
    Stop stop;
    stop.pose = pose;
    const geometry::Pose2 vcs_from_gcs = pose.Inverse();
    for (size_t w = 0; w < room.size(); ++w) {
      const Eigen::Vector2d a = room[w], b = room[(w + 1) % room.size()];
      for (double t = 0; t <= 1.0; t += 2.0 / (b - a).norm()) {
        const Eigen::Vector2d p = vcs_from_gcs(a + t * (b - a));
        if (p.norm() < 110.0) stop.points_in_vcs.push_back(p + Eigen::Vector2d(noise(rng), noise(rng)));
      }
    }
    s.stops.push_back(std::move(stop));
  }
  for (size_t k = 0; k + 1 < poses.size(); ++k) {
    Motion m;
    m.relative = poses[k].Inverse() * poses[k + 1];
    m.distance_cm = m.relative.translation.norm();
    m.turned_rad = std::abs(m.relative.rotation_rad);
    s.motions.push_back(m);
  }
  s.preliminary.optimizer = "thesis";
  for (const Eigen::Vector2d& c : room) s.preliminary.corners.push_back(c + Eigen::Vector2d(1.5, -1.0));
  return s;
}

TEST(JointRefine, ExactOdometryAgreesWithTheWalls) {
  const Synthetic s = DriveRound();
  const auto joint = JointRefine(s.preliminary, s.stops, s.motions);
  ASSERT_TRUE(joint);
  EXPECT_NEAR(joint->layout.perimeter_cm, 1400.0, 0.5);
  EXPECT_TRUE(joint->disagreements.empty()) << joint->disagreements.size() << " reported";
}

TEST(JointRefine, ASlipIsOvercomeByTheWallsAndReported) {
  Synthetic s = DriveRound();
  // The encoders counted 15 cm more than the robot moved after stop 11, where the wall behind it
  // is in view before and after (up the right-hand leg, 75 and 100 cm from the bottom wall; in the
  // middle of a leg, with one wall beside and none ahead or behind within the points' 110 cm, a
  // slip along the wall cannot be told from a longer room), and 3 degrees less heading change on the
  // straight move after stop 14.
  s.motions[11].relative.translation.x() += 15.0;
  s.motions[14].relative.rotation_rad -= 3.0 * std::numbers::pi / 180;
  const auto joint = JointRefine(s.preliminary, s.stops, s.motions);
  ASSERT_TRUE(joint);
  // The walls won: measured 1399.98 cm and 14.80 of the 15 cm taken out. The odometry's robust
  // loss caps the slipped motion's pull as the points' caps theirs (without it, in quadrature,
  // the perimeter kept 1.1 cm of the slip; with the sigmas summed, 0.56 cm).
  EXPECT_NEAR(joint->layout.perimeter_cm, 1400.0, 0.3);
  ASSERT_EQ(joint->disagreements.size(), 2u);
  const OdometryDisagreement& along = joint->disagreements[0];
  EXPECT_EQ(along.from_stop, 11);
  EXPECT_NEAR(along.position_cm, 15.0, 0.5);
  EXPECT_GT(along.sigmas, 5.0);
  const OdometryDisagreement& turn = joint->disagreements[1];
  EXPECT_EQ(turn.from_stop, 14);
  // Measured 2.88 deg: the neighbouring motions take the rest of the 3 degrees within their own
  // sigmas.
  EXPECT_GT(turn.heading_deg, 2.7);
  EXPECT_LT(turn.heading_deg, 3.1);
}

// A camera tilted a little moves every floor point near the robot by about the same amount in the
// VCS. The poses alone would take it up (p' = R (p + o) + t is R p + t' for t' = t + R o), but a
// turn on the spot then moves the robot by (R' - R) o, which the odometry says it did not: the
// shift is solved for. Held at zero, each of the four turns disagrees with the odometry.
TEST(JointRefine, ASharedShiftOfTheFloorPointsIsSolvedFor) {
  Synthetic s = DriveRound();
  const Eigen::Vector2d shift(1.2, -0.8);
  for (Stop& stop : s.stops)
    for (Eigen::Vector2d& p : stop.points_in_vcs) p -= shift;  // the points seen are off by -shift
  const auto joint = JointRefine(s.preliminary, s.stops, s.motions);
  ASSERT_TRUE(joint);
  EXPECT_NEAR(joint->shift_cm.x(), shift.x(), 0.1);
  EXPECT_NEAR(joint->shift_cm.y(), shift.y(), 0.1);
  EXPECT_NEAR(joint->layout.perimeter_cm, 1400.0, 0.5);
  EXPECT_TRUE(joint->disagreements.empty());
  for (const WallEstimate& w : joint->layout.walls) EXPECT_TRUE(w.sigma_cm);
  JointOptions held;
  held.shift_prior_cm = 0.0;
  const auto fixed = JointRefine(s.preliminary, s.stops, s.motions, held);
  ASSERT_TRUE(fixed);
  EXPECT_EQ(fixed->shift_cm, Eigen::Vector2d::Zero());
  std::printf("held at zero: perimeter %.2f cm, %zu disagreements\n", fixed->layout.perimeter_cm, fixed->disagreements.size());
  EXPECT_GE(fixed->disagreements.size(), 3u);
  for (const WallEstimate& w : fixed->layout.walls) EXPECT_TRUE(w.sigma_cm);  // the covariance without it
}

// However many points a wall has, its offset carries the floor's error, and its length the
// distance scale's: each length's variance is the covariance's plus twice the floor's square plus
// (scale sigma x length)^2. Neither moves a wall.
TEST(JointRefine, EveryWallsSigmaCarriesTheOffsetFloorAndTheDistanceScale) {
  const Synthetic s = DriveRound();
  JointOptions none;
  none.wall_offset_floor_cm = 0.0;
  none.odometry.distance_scale_sigma = 0.0;
  const auto bare = JointRefine(s.preliminary, s.stops, s.motions, none);
  const JointOptions defaults;
  const auto full = JointRefine(s.preliminary, s.stops, s.motions, defaults);
  ASSERT_TRUE(bare && full);
  ASSERT_GT(defaults.wall_offset_floor_cm, 0.0);
  ASSERT_GT(defaults.odometry.distance_scale_sigma, 0.0);
  for (size_t k = 0; k < 4; ++k) {
    ASSERT_TRUE(bare->layout.walls[k].sigma_cm && full->layout.walls[k].sigma_cm);
    const double with = *full->layout.walls[k].sigma_cm, without = *bare->layout.walls[k].sigma_cm;
    const double length = full->layout.walls[k].length_cm;
    std::printf("wall %zu: sigma %.3f cm from the points and odometry, %.3f cm in all\n", k, without, with);
    EXPECT_NEAR(with * with - without * without,
                2.0 * std::pow(defaults.wall_offset_floor_cm, 2) + std::pow(defaults.odometry.distance_scale_sigma * length, 2), 1e-9);
    EXPECT_EQ(length, bare->layout.walls[k].length_cm);
  }
}

// Each disagreement becomes one sentence naming the cycles (the records' own numbers: a resumed
// session's may not start at 0) and the figures.
TEST(DisagreementNotes, NameTheCyclesAndTheFigures) {
  std::vector<navigation::CycleRecord> cycles(3);
  for (int k = 0; k < 3; ++k) cycles[static_cast<size_t>(k)].cycle = 40 + k;
  const std::vector<std::string> notes =
      DisagreementNotes({OdometryDisagreement{1, 14.84, 0.21, 31.2}}, cycles);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0], "cycle 41 to 42: the walls put the robot 14.8 cm and +0.2 deg away from its odometry (31 sigma: a "
                      "slip or a bump); the layout follows the walls");
  EXPECT_TRUE(DisagreementNotes({}, cycles).empty());
}

}  // namespace
}  // namespace omnihouse::layout
