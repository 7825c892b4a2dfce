// SPDX-License-Identifier: MIT
#include "omnihouse/layout/reliability.h"

#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace omnihouse::layout {
namespace {

using Eigen::Vector2d;

// A 400 x 300 cm rectangle, counter-clockwise, walls of the given RMS.
FloorLayout Rectangle(double rms_cm = 0.5) {
  FloorLayout l;
  l.corners = {{0, 0}, {400, 0}, {400, 300}, {0, 300}};
  for (int k = 0; k < 4; ++k) {
    WallEstimate w;
    w.length_cm = (l.corners[(k + 1) % 4] - l.corners[k]).norm();
    w.points = 50;
    w.rms_cm = rms_cm;
    l.walls.push_back(w);
    l.perimeter_cm += w.length_cm;
  }
  l.optimizer = "thesis";
  return l;
}

// WallData along each wall of the rectangle, from `from` to `to` of its length, 1 cm inside.
std::vector<std::vector<Vector2d>> Seen(const FloorLayout& l, double from = 0.1, double to = 0.9) {
  std::vector<std::vector<Vector2d>> walls;
  for (int k = 0; k < 4; ++k) {
    const Vector2d a = l.corners[k], b = l.corners[(k + 1) % 4];
    const Vector2d inward = Vector2d(-(b - a).y(), (b - a).x()).normalized();
    std::vector<Vector2d> points;
    for (double t = from; t <= to + 1e-9; t += 0.02) points.push_back(a + t * (b - a) + inward);
    walls.push_back(points);
  }
  return walls;
}

bool Mentions(const std::vector<std::string>& problems, const std::string& text) {
  for (const std::string& p : problems)
    if (p.find(text) != std::string::npos) return true;
  return false;
}

TEST(ReliabilityProblems, AWellSeenLayoutHasNone) {
  const FloorLayout l = Rectangle();
  EXPECT_TRUE(ReliabilityProblems(l, l, Seen(l)).empty());
}

TEST(ReliabilityProblems, AScatteredWallIsFlagged) {
  FloorLayout l = Rectangle();
  l.walls[2].rms_cm = 4.2;
  const std::vector<std::string> p = ReliabilityProblems(l, l, Seen(l));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(Mentions(p, "wall 2: its points lie 4.2 cm RMS")) << p[0];
}

// A jog of 40 cm in wall 0 that the layout does not have (its last 250 cm recessed): those points lie
// 40 cm from every wall.
TEST(ReliabilityProblems, PointsFarFromEveryWallAreTwoWallsTakenForOne) {
  const FloorLayout l = Rectangle();
  std::vector<std::vector<Vector2d>> seen = Seen(l);
  for (Vector2d& p : seen[0])
    if (p.x() > 150) p.y() -= 40;
  const std::vector<std::string> p = ReliabilityProblems(l, l, seen);
  EXPECT_TRUE(Mentions(p, "of the wall points lie more than 15 cm from every wall")) << (p.empty() ? "" : p[0]);
}

TEST(ReliabilityProblems, AWallHardlySeenHasAGuessedLength) {
  const FloorLayout l = Rectangle();
  std::vector<std::vector<Vector2d>> seen = Seen(l);
  seen[1] = {l.corners[1] + Vector2d(-1, 20), l.corners[1] + Vector2d(-1, 40)};  // 20 cm of wall 1's 300
  const std::vector<std::string> p = ReliabilityProblems(l, l, seen);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(Mentions(p, "wall 1: seen along 7 % of its 300 cm")) << p[0];
  // Points far from every wall count for none.
  seen[1] = {Vector2d(200, 150), Vector2d(210, 150)};
  EXPECT_TRUE(Mentions(ReliabilityProblems(l, l, seen), "wall 1: seen along 0 %"));
}

TEST(ReliabilityProblems, AStretchOfWallNeverSeenIsAPassageMissed) {
  const FloorLayout l = Rectangle();
  std::vector<std::vector<Vector2d>> seen = Seen(l);  // points every 8 cm along wall 0's 400
  EXPECT_TRUE(ReliabilityProblems(l, l, seen).empty());
  // A corridor's mouth on wall 0, from 160 to 260 cm, passed by.
  std::vector<Vector2d> kept;
  for (const Vector2d& p : seen[0])
    if (p.x() < 160 || p.x() > 260) kept.push_back(p);
  seen[0] = kept;
  const std::vector<std::string> p = ReliabilityProblems(l, l, seen);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(Mentions(p, "wall 0: not seen over 112 cm, from 152 cm along it (at most 40)")) << p[0];
  ReliabilityOptions o;
  o.max_unseen_cm = 0.0;
  EXPECT_NE(o.Check().find("max_unseen_cm"), std::string::npos);
}

TEST(ReliabilityProblems, OptimizersThatDisagreeFlagTheLoop) {
  const FloorLayout thesis = Rectangle();
  FloorLayout joint = thesis;
  joint.optimizer = "joint";
  joint.perimeter_cm *= 1.05;
  const std::vector<std::string> p = ReliabilityProblems(thesis, joint, Seen(thesis));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(Mentions(p, "5.00 % apart")) << p[0];
  joint.perimeter_cm = thesis.perimeter_cm * 1.02;
  EXPECT_TRUE(ReliabilityProblems(thesis, joint, Seen(thesis)).empty());
}

TEST(SightProblems, FloorSeenFarBeyondTheLayoutIsARoomNotGoneRound) {
  // One stop in the rectangle's middle seeing its walls: nothing outside.
  const FloorLayout l = Rectangle();
  navigation::CycleRecord c;
  auto see = [&](const Vector2d& gcs) {
    navigation::FloorPoint p;
    p.p_in_gcs = gcs;
    p.p_in_local = gcs - Vector2d(200, 150);
    c.points.push_back(p);
  };
  for (int i = 0; i < 40; ++i) see(Vector2d(10.0 * i, 300.0));
  EXPECT_TRUE(SightProblems(l, {c}).empty());
  // The room's real wall 80 cm beyond the layout's wall 1, seen along 10 of its points (20 %).
  for (int i = 0; i < 10; ++i) see(Vector2d(480.0, 100.0 + 10.0 * i));
  const std::vector<std::string> p = SightProblems(l, {c});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("20 % of the floor points"), std::string::npos) << p[0];
  // Beyond the sight range the points do not count; within the gate they are the walls' own.
  ReliabilityOptions near;
  near.sight_range_cm = 250.0;
  EXPECT_TRUE(SightProblems(l, {c}, near).empty());
  ReliabilityOptions wide;
  wide.outside_gate_cm = 90.0;
  EXPECT_TRUE(SightProblems(l, {c}, wide).empty());
  // The bound is 2 %: a little floor seen through an open door (3 of 153 points) passes, a wall
  // missed along 4 of 154 does not.
  navigation::CycleRecord door;
  c = door;
  for (int i = 0; i < 150; ++i) see(Vector2d(2.5 * i, 300.0));
  for (int i = 0; i < 3; ++i) see(Vector2d(480.0, 100.0 + 10.0 * i));
  EXPECT_TRUE(SightProblems(l, {c}).empty());
  see(Vector2d(480.0, 130.0));
  EXPECT_EQ(SightProblems(l, {c}).size(), 1u);
}

TEST(UnexplainedProblems, SomethingLongBesideAWallThatTheLayoutLacksIsFlagged) {
  const FloorLayout l = Rectangle();
  // Stops along the middle of the rectangle, each seeing wall 0 (y = 0) and, 30 cm inside it, a
  // straight run from x = 100 to x = 100 + length: a wall the layout lacks (a jog fitted over), or
  // something standing beside the wall.
  auto stops = [&](double length, int count) {
    std::vector<navigation::CycleRecord> cycles(static_cast<size_t>(count));
    for (int k = 0; k < count; ++k) {
      const Vector2d robot(120.0 + 40.0 * k, 120.0);
      auto see = [&](const Vector2d& gcs) {
        navigation::FloorPoint p;
        p.p_in_gcs = gcs;
        p.p_in_local = gcs - robot;
        cycles[static_cast<size_t>(k)].points.push_back(p);
      };
      for (double x = 0; x <= 400; x += 2) see(Vector2d(x, 0.5));
      for (double x = 100; x <= 100 + length; x += 2) see(Vector2d(x, 30.0));
    }
    return cycles;
  };
  EXPECT_TRUE(UnexplainedProblems(l, stops(0.0, 4)).empty());     // the wall's own points only
  EXPECT_TRUE(UnexplainedProblems(l, stops(80.0, 4)).empty());    // 85 cm long: within 100
  const std::vector<std::string> p = UnexplainedProblems(l, stops(200.0, 4));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("something 205 cm long"), std::string::npos) << p[0];
  EXPECT_TRUE(UnexplainedProblems(l, stops(200.0, 2)).empty());   // seen from 2 stops only
  // Placed with poses given (the joint refinement's), not at the records' p_in_gcs: the robot
  // faced +y at each stop, so CCS_local is the GCS moved to the robot.
  std::vector<navigation::CycleRecord> moved = stops(200.0, 4);
  std::vector<geometry::Pose2> poses;
  for (size_t k = 0; k < moved.size(); ++k) {
    poses.push_back(geometry::GcsFromVehicle(120.0 + 40.0 * static_cast<double>(k), 120.0, std::numbers::pi / 2));
    for (navigation::FloorPoint& p : moved[k].points) p.p_in_gcs = Vector2d(200, 150);  // the middle: explained by nothing, flagged by nothing
  }
  EXPECT_TRUE(UnexplainedProblems(l, moved).empty());
  EXPECT_EQ(UnexplainedProblems(l, moved, poses, 0.0), p);
  // Within 8 cm of the wall it is the wall's own (a frame, a mopboard standing proud).
  ReliabilityOptions far_from_wall;
  far_from_wall.unexplained_near_cm = 35.0;
  EXPECT_TRUE(UnexplainedProblems(l, stops(200.0, 4), {}, 0.0, far_from_wall).empty());
  ReliabilityOptions bad;
  bad.unexplained_far_cm = bad.unexplained_near_cm;
  EXPECT_NE(bad.Check().find("unexplained_near_cm"), std::string::npos);
}

TEST(BeyondProblems, AnArmWhoseMouthTheLayoutClosesIsFlagged) {
  // Stops along the rectangle's middle (facing +y: CCS_local is the GCS moved to the robot), each
  // seeing wall 0 and, 80 cm beyond wall 1 (x = 400), a wall from y = 100 to y = 100 + length: the
  // far wall of an arm whose mouth the layout closed (generated-9011-12 of the plain suite with the
  // floor detector: 10 walls of 12 laid out, perimeter -15.9 %).
  FloorLayout l = Rectangle();
  auto stops = [&](double length, int count) {
    std::vector<navigation::CycleRecord> cycles(static_cast<size_t>(count));
    for (int k = 0; k < count; ++k) {
      const Vector2d robot(120.0 + 40.0 * k, 150.0);
      navigation::CycleRecord& c = cycles[static_cast<size_t>(k)];
      c.pose = geometry::GcsFromVehicle(robot.x(), robot.y(), std::numbers::pi / 2);
      auto see = [&](const Vector2d& gcs) {
        navigation::FloorPoint p;
        p.p_in_gcs = gcs;
        p.p_in_local = gcs - robot;
        c.points.push_back(p);
      };
      for (double x = 0; x <= 400; x += 2) see(Vector2d(x, 0.5));
      for (double y = 100; y <= 100 + length; y += 2) see(Vector2d(480.0, y));
    }
    return cycles;
  };
  EXPECT_TRUE(BeyondProblems(l, stops(0.0, 4)).empty());
  EXPECT_TRUE(BeyondProblems(l, stops(30.0, 4)).empty());  // 40 cm of cells: within the bound
  EXPECT_EQ(BeyondProblems(l, stops(50.0, 4)).size(), 1u);  // 60 cm
  const std::vector<std::string> p = BeyondProblems(l, stops(160.0, 4));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("something 180 cm long, seen from 3 stops or more, lies more than 50 cm outside "
                      "the layout (at most 40 cm)"),
            std::string::npos)
      << p[0];
  EXPECT_TRUE(BeyondProblems(l, stops(160.0, 2)).empty());  // seen from 2 stops only: a glint, a reflection
  // Within the gate it is the wall's own; farther than the range from every stop, not looked at.
  ReliabilityOptions gate;
  gate.outside_gate_cm = 90.0;
  EXPECT_TRUE(BeyondProblems(l, stops(160.0, 4), {}, 0.0, gate).empty());
  ReliabilityOptions range;
  range.beyond_range_cm = 200.0;
  EXPECT_TRUE(BeyondProblems(l, stops(160.0, 4), {}, 0.0, range).empty());
  // Placed with poses given (the joint refinement's), not at the records' p_in_gcs.
  std::vector<navigation::CycleRecord> moved = stops(160.0, 4);
  std::vector<geometry::Pose2> poses;
  for (navigation::CycleRecord& c : moved) {
    poses.push_back(c.pose);
    for (navigation::FloorPoint& q : c.points) q.p_in_gcs = Vector2d(200, 150);
  }
  EXPECT_TRUE(BeyondProblems(l, moved).empty());
  EXPECT_EQ(BeyondProblems(l, moved, poses, 0.0), p);
  // Seen through a door of wall 1 (y = 80 to 280 along it): the floor of the room beyond.
  l.openings.push_back({OpeningEstimate::Type::kDoor, 1, 80.0, 200.0, 0.0, 205.0, std::nullopt});
  EXPECT_TRUE(BeyondProblems(l, stops(160.0, 4)).empty());
  l.openings.back().type = OpeningEstimate::Type::kWindow;  // no floor shows through a window
  EXPECT_EQ(BeyondProblems(l, stops(160.0, 4)).size(), 1u);
  ReliabilityOptions bad;
  bad.beyond_min_stops = 0;
  EXPECT_NE(bad.Check().find("beyond_min_stops"), std::string::npos);
}

TEST(HouseProblems, ACeilingEdgeTheColumnsDisagreeOnIsFlagged) {
  HouseLayoutResult house;
  EXPECT_TRUE(HouseProblems(house).empty());  // no ceiling found: nothing claimed
  house.ceiling_cm = 274.0;
  house.ceiling_columns = 570;
  house.ceiling_spread_cm = 5.5;  // the widest of 16 rooms whose ceiling came out right
  EXPECT_TRUE(HouseProblems(house).empty());
  house.ceiling_spread_cm = 13.35;  // generated-1003-10: the ceiling 18 cm high
  const std::vector<std::string> p = HouseProblems(house);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("scatters 13.3 cm between the 570 columns"), std::string::npos) << p[0];
  EXPECT_NE(p[0].find("274.0 cm is not measured"), std::string::npos) << p[0];
  ReliabilityOptions bad;
  bad.max_ceiling_spread_cm = 0.0;
  EXPECT_NE(bad.Check().find("max_ceiling_spread_cm"), std::string::npos);
}

// generated-1066-6 (varied): the ceiling's edge found at 208.2 cm, a window's top found at
// 210.1 cm; the ceiling is 269 cm. The edge was the openings' tops.
TEST(HouseProblems, ACeilingNoHigherThanTheOpeningsIsFlagged) {
  HouseLayoutResult house;
  house.ceiling_cm = 208.2;
  house.ceiling_columns = 300;
  house.ceiling_spread_cm = 3.0;
  OpeningEstimate door, window;
  door.type = OpeningEstimate::Type::kDoor;
  door.wall = 5, door.width_cm = 88, door.top_cm = 190.0;
  window.type = OpeningEstimate::Type::kWindow;
  window.wall = 1, window.width_cm = 66, window.bottom_cm = 115.0, window.top_cm = 210.1;
  house.openings = {door, window};
  const std::vector<std::string> p = HouseProblems(house);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("the ceiling's edge at 208.2 cm is not 5 cm above the top of the window found on wall 1 (210.1 cm)"),
            std::string::npos)
      << p[0];
  house.ceiling_cm = 216.0;  // 5.9 cm above it: a ceiling may be that low
  EXPECT_TRUE(HouseProblems(house).empty());
  house.ceiling_cm = 214.0;
  EXPECT_EQ(HouseProblems(house).size(), 1u);
  house.openings.clear();  // no openings: nothing to compare
  EXPECT_TRUE(HouseProblems(house).empty());
  ReliabilityOptions bad;
  bad.min_ceiling_above_openings_cm = -1.0;
  EXPECT_NE(bad.Check().find("min_ceiling_above_openings_cm"), std::string::npos);
}

TEST(ReliabilityOptions, CheckNamesTheViolatedRule) {
  EXPECT_EQ(ReliabilityOptions{}.Check(), "");
  ReliabilityOptions o;
  o.min_wall_coverage = 1.5;
  EXPECT_NE(o.Check().find("min_wall_coverage"), std::string::npos);
  o = {};
  o.max_wall_rms_cm = 0;
  EXPECT_NE(o.Check().find("max_wall_rms_cm"), std::string::npos);
  EXPECT_THROW(ReliabilityProblems(Rectangle(), Rectangle(), {}, o), std::invalid_argument);
}

}  // namespace
}  // namespace omnihouse::layout
