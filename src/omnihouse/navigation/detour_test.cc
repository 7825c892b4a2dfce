// SPDX-License-Identifier: MIT
// The detour round an obstacle off the room's axes (navigation/detour.h), driven leg by leg on
// synthetic scans of a wall with an open door's leaf standing out of it (issue 13 §1, §5).

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "omnihouse/geometry/pose2.h"
#include "omnihouse/navigation/detour.h"
#include "omnihouse/navigation/wall_following.h"

namespace omnihouse::navigation {
namespace {

using Eigen::Vector2d;
constexpr double kDeg = std::numbers::pi / 180.0;
using Segment = std::pair<Vector2d, Vector2d>;

// The world (GCS, cm): a wall along y = 0 seen from y < 0, followed in +x with the wall on the
// left; a leaf hinged at (300, 0), 80 cm long, swung 45 degrees back towards the robot; the next
// wall, across the path, at x = x_end.
std::vector<Segment> World(double leaf_deg, double x_end) {
  const double a = (180.0 + leaf_deg) * kDeg;
  const Vector2d hinge(300, 0), tip = hinge + 80.0 * Vector2d(std::cos(a), std::sin(a));
  return {{{-500, 0}, {x_end, 0}}, {{x_end, 0}, {x_end, -600}}, {hinge, tip}};
}

// What the mast sees at a pose: the nearest wall on each of 720 rays, in CCS_local.
std::vector<Vector2d> Scan(const std::vector<Segment>& world, const geometry::Pose2& gcs_from_local) {
  std::vector<Vector2d> points;
  const Vector2d o = gcs_from_local.translation;
  for (int k = 0; k < 720; ++k) {
    const double az = gcs_from_local.rotation_rad + 0.5 * k * kDeg;
    const Vector2d d(std::cos(az), std::sin(az));
    double best = 800.0;
    for (const auto& [a, b] : world) {
      const Vector2d e = b - a, r = a - o;
      const double den = d.x() * (-e.y()) + d.y() * e.x();
      if (std::abs(den) < 1e-12) continue;
      const double t = (r.x() * (-e.y()) + r.y() * e.x()) / den;
      const double s = (d.x() * r.y() - d.y() * r.x()) / den;
      if (t > 1.0 && s >= 0.0 && s <= 1.0) best = std::min(best, t);
    }
    if (best < 800.0) points.push_back(gcs_from_local.Inverse()(o + best * d));
  }
  return points;
}

// The robot at (x, y) facing heading_deg: CCS_local's Y forward, X right.
geometry::Pose2 At(double x, double y, double heading_deg) {
  return geometry::GcsFromVehicle(x, y, heading_deg * kDeg);
}

// The room's axis in CCS_local for a robot at heading_deg in a room on the GCS axes.
double AxesLocal(const geometry::Pose2& p) { return -p.rotation_rad; }

TEST(Detour, ALeafAheadIsAnObstacleNotAWall) {
  const std::vector<Segment> world = World(45.0, 900.0);
  WallFollowingOptions f;
  // Following the wall 75 cm away, the leaf's tip (243, -57) crosses the corridor ahead.
  const geometry::Pose2 pose = At(140, -75, 0);
  const Surroundings s = Survey(Scan(world, pose), f, AxesLocal(pose));
  ASSERT_TRUE(s.left);
  EXPECT_NEAR(s.left->distance_cm, 75.0, 0.5);
  EXPECT_TRUE(s.obstacle_ahead);
  EXPECT_FALSE(s.off_axis_points.empty());
  // Without the axes nothing is off them: the leaf is what stops the robot, a wall as far as
  // Alg. 4.4 can tell.
  EXPECT_FALSE(Survey(Scan(world, pose), f).obstacle_ahead);
}

TEST(Detour, AWallAheadIsNoObstacle) {
  const std::vector<Segment> world = World(45.0, 240.0);  // the corner before the leaf
  WallFollowingOptions f;
  const geometry::Pose2 pose = At(150, -75, 0);
  const Surroundings s = Survey(Scan(world, pose), f, AxesLocal(pose));
  ASSERT_TRUE(s.distances.front);
  EXPECT_FALSE(s.obstacle_ahead);
}

// Drives the detour on exact motion from the pose where Alg. 4.4 turns right at the leaf, and
// returns the poses it passes through, the turns it makes and whether it ended by itself.
struct Drive {
  std::vector<geometry::Pose2> poses;
  std::vector<double> turns_deg;
  bool finished = false;
  double min_clearance_cm = 1e9;  // of the mast from the leaf's segment
};
Drive DriveDetour(double leaf_deg, double x_end) {
  const std::vector<Segment> world = World(leaf_deg, x_end);
  const WallFollowingOptions f;
  const DetourOptions o;
  geometry::Pose2 pose = At(140, -75, 0);
  // Forward until Alg. 4.4 turns (right, at the leaf).
  std::optional<Detour> detour;
  Drive out;
  for (int i = 0; i < 20 && !detour; ++i) {
    const std::vector<Vector2d> local = Scan(world, pose);
    const Surroundings s = Survey(local, f, AxesLocal(pose));
    const Decision d = Decide(s, ControlState{}, f);
    if (d.turn_rad < 0) {
      EXPECT_TRUE(s.obstacle_ahead);
      detour = StartDetour(s, local, pose, AxesLocal(pose), f, o);
      EXPECT_TRUE(detour);
      if (!detour) return out;
    }
    pose = geometry::AdvanceVehicle(pose, d.forward_cm, 0.0, d.turn_rad);
    out.poses.push_back(pose);
    if (d.turn_rad != 0) out.turns_deg.push_back(d.turn_rad / kDeg);
  }
  const auto [hinge, tip] = world[2];
  for (int i = 0; i < 40; ++i) {
    const std::vector<Vector2d> local = Scan(world, pose);
    const Surroundings s = Survey(local, f, AxesLocal(pose));
    const std::optional<DetourMove> m = StepDetour(*detour, s, local, pose, f, o);
    if (!m) return out;
    pose = geometry::AdvanceVehicle(pose, 0.0, 0.0, m->adjust_rad);
    pose = geometry::AdvanceVehicle(pose, m->decision.forward_cm, 0.0, m->decision.turn_rad);
    out.poses.push_back(pose);
    const Vector2d e = tip - hinge;
    const double t = std::clamp((pose.translation - hinge).dot(e) / e.squaredNorm(), 0.0, 1.0);
    out.min_clearance_cm = std::min(out.min_clearance_cm, (pose.translation - (hinge + t * e)).norm());
    if (m->decision.turn_rad != 0) out.turns_deg.push_back(m->decision.turn_rad / kDeg);
    if (m->finished) {
      out.finished = true;
      return out;
    }
  }
  return out;
}

TEST(Detour, GoesRoundALeafAndComesBackToTheWall) {
  for (const double leaf_deg : {35.0, 45.0, 60.0, 75.0}) {
    SCOPED_TRACE(leaf_deg);
    const Drive d = DriveDetour(leaf_deg, 900.0);
    ASSERT_TRUE(d.finished);
    // Right, left, left, right: the same heading, the same wall.
    ASSERT_EQ(d.turns_deg.size(), 4u);
    EXPECT_NEAR(d.turns_deg[0], -90.0, 1e-9);
    EXPECT_NEAR(d.turns_deg[1], 90.0, 1e-9);
    EXPECT_NEAR(d.turns_deg[2], 90.0, 1e-9);
    EXPECT_NEAR(d.turns_deg[3], -90.0, 1e-9);
    const geometry::Pose2& end = d.poses.back();
    EXPECT_NEAR(geometry::HeadingRad(end) / kDeg, 0.0, 0.5);
    // Past the hinge by more than the corridor's half-width (the leaf's points next to the wall
    // go with the wall's segment, so the box ends a few cm short of the hinge), 75 cm from the
    // wall again.
    EXPECT_GE(end.translation.x(), 300.0 + 34.0);
    EXPECT_NEAR(end.translation.y(), -75.0, 2.0);
    // The body's corridor never met the leaf.
    EXPECT_GE(d.min_clearance_cm, 34.0);
  }
}

TEST(Detour, EndsAtAWallBeyondTheLeaf) {
  // The room's corner 60 cm past the hinge: no way back to the wall; Alg. 4.4 takes over.
  const Drive d = DriveDetour(60.0, 360.0);
  EXPECT_FALSE(d.finished);
  ASSERT_EQ(d.turns_deg.size(), 2u);  // out, then along until the wall ahead
}

// A post 2 cm square, 61-63 cm out from the wall followed, and the room's far side 250 cm out:
// what Alg. 4.4 turns right at, too short to be the left wall after the turn.
std::vector<Segment> PostWorld() {
  const Vector2d a(300, -61), b(302, -61), c(302, -63), d(300, -63);
  return {{{-500, 0}, {900, 0}}, {{900, 0}, {900, -250}}, {{-500, -250}, {900, -250}},
          {a, b}, {b, c}, {c, d}, {d, a}};
}

TEST(Detour, GoesRoundWhatItTurnedAtWhenNoWallIsBesideAfterTheTurn) {
  const std::vector<Segment> world = PostWorld();
  const WallFollowingOptions f;
  const DetourOptions o;
  // Following the wall 75 cm away, the post ahead in the corridor: a wall ahead to Alg. 4.4.
  const geometry::Pose2 before = At(227, -75, 0);
  const std::vector<Vector2d> seen = Scan(world, before);
  const Surroundings s = Survey(seen, f, AxesLocal(before), &seen);
  ASSERT_TRUE(s.distances.front);
  EXPECT_LT(*s.distances.front, f.safe_range_front_cm + 1.0);
  EXPECT_NEAR(Decide(s, ControlState{}, f).turn_rad, -std::numbers::pi / 2, 1e-12);
  const std::optional<TurnedAt> turned_at = WhatWasTurnedAt(s, seen, before, AxesLocal(before), f, o);
  ASSERT_TRUE(turned_at);
  ASSERT_FALSE(turned_at->points_gcs.empty());
  for (const Vector2d& p : turned_at->points_gcs) EXPECT_NEAR(p.x(), 300.0, 1.0);

  // After the turn no wall is on the left: Alg. 4.4 is blocked.
  geometry::Pose2 pose = At(227, -75, -90);
  std::vector<Vector2d> local = Scan(world, pose);
  Surroundings after = Survey(local, f, AxesLocal(pose), &local);
  ASSERT_FALSE(after.left);
  ASSERT_TRUE(Decide(after, ControlState{.turned_right_in_place = true}, f).blocked);
  std::vector<Vector2d> gcs;
  for (const Vector2d& p : local) gcs.push_back(pose(p));
  std::optional<Detour> detour = DetourRoundWhatWasTurnedAt(*turned_at, after, gcs, pose, f, o);
  ASSERT_TRUE(detour);
  // The box is the post as seen, its face towards the robot (in the frame of the wall left:
  // out = -y, along = +x); the way out ends out_front_cm short of the far side, 175 cm ahead.
  EXPECT_NEAR(detour->out_min, 61.0, 1.0);
  EXPECT_NEAR(detour->out_max, 63.0, 1.0);
  EXPECT_NEAR(detour->along_min, 300.0, 1.0);
  EXPECT_NEAR(detour->along_max, 300.0, 1.0);
  ASSERT_TRUE(detour->out_limit);
  EXPECT_NEAR(*detour->out_limit, 250.0 - o.out_front_cm, 1.0);

  // Out, past, back: three turns (left, left, right) and the same wall followed on, the post
  // never within the corridor's half-width of the mast.
  std::vector<double> turns_deg;
  double clearance = 1e9;
  bool finished = false;
  for (int i = 0; i < 40 && !finished; ++i) {
    local = Scan(world, pose);
    after = Survey(local, f, AxesLocal(pose), &local);
    const std::optional<DetourMove> m = StepDetour(*detour, after, local, pose, f, o);
    ASSERT_TRUE(m) << "cycle " << i;
    pose = geometry::AdvanceVehicle(pose, 0.0, 0.0, m->adjust_rad);
    pose = geometry::AdvanceVehicle(pose, m->decision.forward_cm, 0.0, m->decision.turn_rad);
    const Vector2d nearest = pose.translation.cwiseMax(Vector2d(300, -63)).cwiseMin(Vector2d(302, -61));
    clearance = std::min(clearance, (pose.translation - nearest).norm());
    if (m->decision.turn_rad != 0) turns_deg.push_back(m->decision.turn_rad / kDeg);
    finished = m->finished;
  }
  ASSERT_TRUE(finished);
  ASSERT_EQ(turns_deg.size(), 3u);
  EXPECT_NEAR(turns_deg[0], 90.0, 1e-9);
  EXPECT_NEAR(turns_deg[1], 90.0, 1e-9);
  EXPECT_NEAR(turns_deg[2], -90.0, 1e-9);
  EXPECT_NEAR(geometry::HeadingRad(pose) / kDeg, 0.0, 0.5);
  EXPECT_NEAR(pose.translation.y(), -75.0, 2.0);
  EXPECT_GE(pose.translation.x(), 302.0 + f.corridor_half_width_cm);
  EXPECT_GE(clearance, f.corridor_half_width_cm);
}

TEST(Detour, WhatIsNotSeenAgainAfterTheTurnWasNothing) {
  TurnedAt t;
  t.points_gcs = {{300, -61}, {300, -62}};
  const Eigen::Vector2d mast(227, -75);
  // Seen from the mast beyond 55 cm (the body's mask, as a circle here).
  auto sees = [](const Eigen::Vector2d& from) {
    return [from](const Eigen::Vector2d& p) { return (p - from).norm() >= 55.0; };
  };
  // The scan after the turn sees the wall behind and the far side; not the post.
  const std::vector<Vector2d> elsewhere = {{227, 0}, {227, -250}, {400, -250}};
  EXPECT_TRUE(TurnedAtNothing(t, elsewhere, 10.0, sees(mast)));
  // One of its points seen again (within 10 cm): something is there.
  std::vector<Vector2d> again = elsewhere;
  again.push_back({303, -68});
  EXPECT_FALSE(TurnedAtNothing(t, again, 10.0, sees(mast)));
  // Where the body hides the floor nothing can be seen again: no verdict.
  EXPECT_FALSE(TurnedAtNothing(t, elsewhere, 10.0, sees(Eigen::Vector2d(260, -75))));
  EXPECT_FALSE(TurnedAtNothing(TurnedAt{}, elsewhere, 10.0, sees(mast)));
}

TEST(Detour, NothingToGoRoundWhenAHiddenFootStoppedTheRobot) {
  // The nearest point in the corridor is farther than safeRange_F: no point of the scan was what
  // Alg. 4.4 turned at.
  const std::vector<Segment> world = PostWorld();
  const WallFollowingOptions f;
  const geometry::Pose2 far_back = At(150, -75, 0);
  const std::vector<Vector2d> seen = Scan(world, far_back);
  const Surroundings s = Survey(seen, f, AxesLocal(far_back), &seen);
  EXPECT_FALSE(WhatWasTurnedAt(s, seen, far_back, AxesLocal(far_back), f, DetourOptions{}));
}

TEST(Detour, OptionsAreChecked) {
  DetourOptions o;
  EXPECT_EQ(o.Check(), "");
  o.grow_cm = 0.0;
  EXPECT_NE(o.Check(), "");
  o = DetourOptions{};
  o.out_front_cm = 0.0;
  EXPECT_NE(o.Check(), "");
}

}  // namespace
}  // namespace omnihouse::navigation
