// SPDX-License-Identifier: MIT
#include "omnihouse/sim/room.h"

#include <cmath>
#include <algorithm>
#include <functional>
#include <limits>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "omnihouse/testing/shared_rooms.h"

namespace omnihouse::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// ../shared/rooms/box.json: 400 x 300 cm, a door on wall 2, a window on wall 1, the start pose
// beside wall 0 with the wall on the left.
Room BoxRoom() { return omnihouse::testing::SharedBox(); }

// The L-shaped room of ../shared/rooms/l-room.json (a reflex corner at corner 3).
Room LRoom() {
  Room room;
  room.name = "l-room";
  room.corners = {{0, 0}, {500, 0}, {500, 250}, {240, 250}, {240, 480}, {0, 480}};
  room.openings = {{Opening::Type::kDoor, 5, 300, 90, 0, 200, {}, 0.0, {}}};
  room.start = {380, 50, 181 * kDeg};
  return room;
}

// Expects ValidateRoom to refuse `room` at `field` with a message containing every part.
void ExpectProblem(const Room& room, const std::string& field, const std::vector<std::string>& parts,
                   const Footprint& footprint = {}) {
  const std::optional<RoomProblem> problem = ValidateRoom(room, footprint);
  ASSERT_TRUE(problem.has_value()) << "expected a problem at " << field;
  EXPECT_EQ(problem->field, field) << problem->message;
  for (const std::string& part : parts) {
    EXPECT_NE(problem->message.find(part), std::string::npos) << "missing \"" << part << "\" in: " << problem->message;
  }
}

// "valid", or the problem as "<field>: <message>" (so that a failure shows it).
std::string Verdict(const Room& room, const Footprint& footprint = {}) {
  const std::optional<RoomProblem> problem = ValidateRoom(room, footprint);
  return problem ? problem->field + ": " + problem->message : "valid";
}

Room Edited(const std::function<void(Room&)>& edit, Room room = BoxRoom()) {
  edit(room);
  return room;
}

TEST(ValidateRoom, AcceptsTheBoxAndTheLRoom) {
  EXPECT_EQ(Verdict(BoxRoom()), "valid");
  EXPECT_EQ(Verdict(LRoom()), "valid");
  Room bare = BoxRoom();
  bare.openings.clear();
  EXPECT_EQ(Verdict(bare), "valid");
}

// Fixed-seed trials: a valid room stays valid under any rigid motion of the plane (perpendicularity
// and the clearance tests do not depend on axis-aligned walls), and under renumbering of the corners.
TEST(ValidateRoom, ValidUnderRigidMotionsAndCornerRotation) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi), shift(-1e4, 1e4);
  for (int trial = 0; trial < 500; ++trial) {
    Room room = trial % 2 == 0 ? BoxRoom() : LRoom();
    const double a = angle(rng);
    const Eigen::Rotation2Dd r(a);
    const Eigen::Vector2d t(shift(rng), shift(rng));
    for (Eigen::Vector2d& c : room.corners) c = r * c + t;
    const Eigen::Vector2d v = r * Eigen::Vector2d(room.start.x_cm, room.start.y_cm) + t;
    room.start = {v.x(), v.y(), room.start.heading_rad + a};
    EXPECT_EQ(Verdict(room), "valid") << "trial " << trial;
  }
  // Renumbering the corners (wall k becomes wall k - 1) keeps the room valid.
  Room shifted = LRoom();
  std::rotate(shifted.corners.begin(), shifted.corners.begin() + 1, shifted.corners.end());
  shifted.openings[0].wall = 4;
  EXPECT_EQ(Verdict(shifted), "valid");
}

TEST(ValidateRoom, RejectsFewerThanFourCorners) {
  ExpectProblem(Edited([](Room& r) { r.corners = {{0, 0}, {400, 0}, {0, 300}}; r.openings.clear(); }), "corners",
                {"at least 4 corners", "got 3"});
  ExpectProblem(Edited([](Room& r) { r.corners.clear(); r.openings.clear(); }), "corners", {"got 0"});
}

TEST(ValidateRoom, RejectsNonFiniteNumbers) {
  ExpectProblem(Edited([](Room& r) { r.corners[2].y() = kNaN; }), "corners[2]", {"finite", "(400, nan)"});
  ExpectProblem(Edited([](Room& r) { r.ceiling_height_cm = kInf; }), "ceiling_height", {"finite", "inf"});
  ExpectProblem(Edited([](Room& r) { r.mopboard_height_cm = kNaN; }), "mopboard.height", {"finite"});
  ExpectProblem(Edited([](Room& r) { r.materials.door.albedo[1] = -kInf; }), "materials.door", {"finite", "-inf"});
  ExpectProblem(Edited([](Room& r) { r.openings[1].top_cm = kNaN; }), "openings[1].top", {"finite", "nan"});
  ExpectProblem(Edited([](Room& r) { r.openings[0].offset_cm = kInf; }), "openings[0].offset", {"finite"});
  ExpectProblem(Edited([](Room& r) { r.start.x_cm = kNaN; }), "start.x", {"finite"});
  ExpectProblem(Edited([](Room& r) { r.start.heading_rad = kInf; }), "start.heading_deg", {"finite"});
}

TEST(ValidateRoom, RejectsSelfIntersectingPolygons) {
  // Crossing: wall 4 (y = 100, x from 300 to -100) crosses wall 1 (x = 100) at (100, 100).
  Room crossing = BoxRoom();
  crossing.corners = {{0, 0}, {100, 0}, {100, 200}, {300, 200}, {300, 100}, {-100, 100}, {-100, 300}, {0, 300}};
  crossing.openings.clear();
  crossing.start = {50, 50, 180 * kDeg};
  ExpectProblem(crossing, "corners", {"walls 1 and 4", "cross or touch at (100, 100)", "simple polygon"});
  // Touching: wall 3 ends on wall 0 at (200, 0), and wall 4 runs along it.
  Room touching = BoxRoom();
  touching.corners = {{0, 0}, {300, 0}, {300, 200}, {200, 200}, {200, 0}, {100, 0}, {100, 100}, {0, 100}};
  touching.openings.clear();
  touching.start = {50, 50, 180 * kDeg};
  ExpectProblem(touching, "corners", {"walls 0 and 3", "cross or touch at (200, 0)"});
  // A single touching point: a notch whose wall 5 ends on wall 2 at (300, 300).
  Room kissing = BoxRoom();
  kissing.corners = {{0, 0}, {400, 0}, {400, 300}, {200, 300}, {200, 100}, {300, 100}, {300, 300}, {0, 300}};
  kissing.openings.clear();
  ExpectProblem(kissing, "corners", {"walls 2 and 5", "cross or touch at (300, 300)"});
}

TEST(ValidateRoom, RejectsClockwisePolygons) {
  Room room = BoxRoom();
  room.corners = {{0, 0}, {0, 300}, {400, 300}, {400, 0}};
  room.openings.clear();
  ExpectProblem(room, "corners", {"counter-clockwise", "-120000 cm^2"});
}

TEST(ValidateRoom, RejectsZeroLengthWalls) {
  Room room = BoxRoom();
  room.corners.insert(room.corners.begin() + 2, Eigen::Vector2d(400, 0.5));  // wall 1 is 0.5 cm long
  room.openings.clear();
  ExpectProblem(room, "corners[2]", {"wall 1", "0.5 cm long", "at least 1 cm"});
  // A repeated corner, at the closing wall.
  Room closing = BoxRoom();
  closing.corners.push_back({0, 0});
  closing.openings.clear();
  ExpectProblem(closing, "corners[0]", {"wall 4", "is 0 cm long"});
}

TEST(ValidateRoom, RejectsNonPerpendicularAdjacentWalls) {
  Room slanted = BoxRoom();
  slanted.corners[2] = {420, 300};  // wall 1 leans: walls 0 and 1 meet at 86.2 degrees
  slanted.openings.clear();
  ExpectProblem(slanted, "corners[1]", {"walls 0 and 1", "perpendicular", "|cos| <= 1e-06"});
  // The tolerance: a 1e-3 cm lean over 300 cm has cos 3.3e-6 (refused); 1e-4 cm, 3.3e-7 (accepted).
  Room barely = BoxRoom();
  barely.corners[2].x() += 1e-3;
  barely.corners[3].x() += 1e-3;
  ExpectProblem(barely, "corners[0]", {"walls 3 and 0", "cos -3.3"});
  Room within = BoxRoom();
  within.corners[2].x() += 1e-4;
  within.corners[3].x() += 1e-4;
  EXPECT_EQ(Verdict(within), "valid");
  // Collinear adjacent walls (a corner in the middle of a straight wall) are refused too.
  Room collinear = BoxRoom();
  collinear.corners.insert(collinear.corners.begin() + 1, Eigen::Vector2d(200, 0));
  collinear.openings.clear();
  ExpectProblem(collinear, "corners[1]", {"walls 0 and 1", "turning by 0 degrees", "cos 1"});
}

TEST(ValidateRoom, RejectsNonPositiveHeights) {
  ExpectProblem(Edited([](Room& r) { r.ceiling_height_cm = 0; }), "ceiling_height", {"positive", "got 0"});
  ExpectProblem(Edited([](Room& r) { r.mopboard_height_cm = -1; }), "mopboard.height", {"positive", "got -1"});
  ExpectProblem(Edited([](Room& r) { r.mopboard_height_cm = 250; }), "mopboard.height",
                {"below the ceiling (250 cm)", "got 250"});
}

TEST(ValidateRoom, RejectsAlbedosOutsideTheUnitInterval) {
  ExpectProblem(Edited([](Room& r) { r.materials.floor = {0.5, 1.2, 0.5}; }), "materials.floor",
                {"[0, 1]", "[0.5, 1.2, 0.5]"});
  ExpectProblem(Edited([](Room& r) { r.materials.window.albedo[2] = -0.01; }), "materials.window", {"-0.01"});
  EXPECT_EQ(Verdict(Edited([](Room& r) { r.materials.wall = {0, 1, 1}; })), "valid");
}

TEST(ValidateRoom, RejectsTextureAndGlossOutOfRangeAndAStrangeSun) {
  ExpectProblem(Edited([](Room& r) { r.materials.floor.contrast = 1.5; }), "materials.floor.contrast", {"[0, 1]", "1.5"});
  ExpectProblem(Edited([](Room& r) { r.materials.floor.gloss = -0.1; }), "materials.floor.gloss", {"[0, 1]"});
  ExpectProblem(Edited([](Room& r) { r.materials.wall.scale_cm = 0.01; }), "materials.wall.scale", {"[0.1, 1000]"});
  ExpectProblem(Edited([](Room& r) { r.sun = Sun{0.0, 0.0, 10.0}; }), "sun.elevation_deg", {"(0, 90)"});
  ExpectProblem(Edited([](Room& r) { r.sun = Sun{0.0, 0.5, -1.0}; }), "sun.intensity", {"[0, 10000]"});
  EXPECT_EQ(Verdict(Edited([](Room& r) {
              r.materials.floor.texture = Texture::kTiles;
              r.materials.floor.gloss = 0.7;
              r.sun = Sun{1.0, 0.6, 20.0};
            })),
            "valid");
  for (const Texture t : {Texture::kPlain, Texture::kPlanks, Texture::kTiles, Texture::kCarpet, Texture::kPlaster})
    EXPECT_EQ(TextureFromName(TextureName(t)), t);
  EXPECT_FALSE(TextureFromName("marble"));
}

TEST(ValidateRoom, RejectsOpeningsOnAWallThatDoesNotExist) {
  ExpectProblem(Edited([](Room& r) { r.openings[1].wall = 4; }), "openings[1].wall", {"[0, 3]", "4 walls", "got 4"});
  ExpectProblem(Edited([](Room& r) { r.openings[0].wall = -1; }), "openings[0].wall", {"got -1"});
}

TEST(ValidateRoom, RejectsNegativeOffsets) {
  ExpectProblem(Edited([](Room& r) { r.openings[0].offset_cm = -5; }), "openings[0].offset", {">= 0", "got -5"});
}

TEST(ValidateRoom, RejectsNonPositiveWidths) {
  ExpectProblem(Edited([](Room& r) { r.openings[1].width_cm = 0; }), "openings[1].width", {"positive", "got 0"});
}

TEST(ValidateRoom, RejectsOpeningsBeyondTheWallsEnd) {
  // Wall 1 is 300 cm long: 80 + 221 = 301.
  ExpectProblem(Edited([](Room& r) { r.openings[1].width_cm = 221; }), "openings[1].width",
                {"inside wall 1 (300 cm long)", "80 + 221 = 301 cm"});
  EXPECT_EQ(Verdict(Edited([](Room& r) { r.openings[1].width_cm = 220; })), "valid");  // to the corner
}

TEST(ValidateRoom, RejectsNegativeBottoms) {
  ExpectProblem(Edited([](Room& r) { r.openings[1].bottom_cm = -1; }), "openings[1].bottom", {">= 0", "got -1"});
}

TEST(ValidateRoom, RejectsTopsNotAboveTheBottom) {
  ExpectProblem(Edited([](Room& r) { r.openings[1].top_cm = 100; }), "openings[1].top",
                {"above the bottom (100 cm)", "got 100"});
}

TEST(ValidateRoom, RejectsTopsAboveTheCeiling) {
  ExpectProblem(Edited([](Room& r) { r.openings[0].top_cm = 251; }), "openings[0].top",
                {"below the ceiling (250 cm)", "got 251"});
  EXPECT_EQ(Verdict(Edited([](Room& r) { r.openings[0].top_cm = 250; })), "valid");
}

TEST(ValidateRoom, RejectsDoorsThatDoNotReachTheFloor) {
  ExpectProblem(Edited([](Room& r) { r.openings[0].bottom_cm = 2; }), "openings[0].bottom",
                {"bottom 0", "door reaches the floor", "got 2"});
}

TEST(ValidateRoom, RejectsWindowsReachingIntoTheMopboard) {
  ExpectProblem(Edited([](Room& r) { r.openings[1].bottom_cm = 5; }), "openings[1].bottom",
                {"at or above the mopboard (8 cm)", "got 5", "mopboard runs unbroken"});
  EXPECT_EQ(Verdict(Edited([](Room& r) { r.openings[1].bottom_cm = 8; })), "valid");
}

TEST(ValidateRoom, RejectsOverlappingOpeningsOnOneWall) {
  Room room = BoxRoom();
  room.openings.push_back({Opening::Type::kWindow, 2, 140, 100, 100, 200, {}, 0.0, {}});  // [140, 240) over the door's [60, 145)
  ExpectProblem(room, "openings[2].offset", {"overlaps openings[0] on wall 2", "[140, 240) and [60, 145)"});
  // Edge to edge is fine ([60, 145) and [145, 245)), and so is the same span on another wall.
  room.openings[2].offset_cm = 145;
  EXPECT_EQ(Verdict(room), "valid");
  room.openings[2] = {Opening::Type::kWindow, 0, 60, 85, 100, 200, {}, 0.0, {}};
  EXPECT_EQ(Verdict(room), "valid");
}

TEST(ValidateRoom, RejectsAStartOutsideTheRoom) {
  ExpectProblem(Edited([](Room& r) { r.start.x_cm = 450; }), "start", {"inside the room", "(450, 50)"});
  // In the L-room's missing quadrant, inside its bounding box.
  ExpectProblem(Edited([](Room& r) { r.start = {400, 400, 0}; }, LRoom()), "start", {"(400, 400)", "outside"});
}

TEST(ValidateRoom, RejectsAStartWhoseFootprintMeetsAWall) {
  // Facing +x 15 cm from wall 0: the 38 cm wide body reaches 4 cm past it.
  ExpectProblem(Edited([](Room& r) { r.start = {200, 15, 0}; }), "start",
                {"44 x 38 cm footprint", "crosses wall 0", "reaches 4 cm into it", "clearance -4 cm"});
  // Facing +y 22 cm from wall 0: the body's rear edge lies on the wall.
  ExpectProblem(Edited([](Room& r) { r.start = {200, 22, 90 * kDeg}; }), "start", {"touches wall 0", "clearance 0 cm"});
  EXPECT_EQ(Verdict(Edited([](Room& r) { r.start = {200, 22.5, 90 * kDeg}; })), "valid");
  // Near a corner, turned 45 degrees: the body's corner reaches past wall 1 (x = 400).
  ExpectProblem(Edited([](Room& r) { r.start = {380, 150, 45 * kDeg}; }), "start", {"crosses wall 1"});
  // The L-room's reflex corner (240, 250) pokes 4 cm into a body standing inside the room, 15 cm
  // to its left and below (walls 2 and 3 both reach that deep, at their shared corner).
  ExpectProblem(Edited([](Room& r) { r.start = {225, 235, 90 * kDeg}; }, LRoom()), "start",
                {"crosses wall ", "reaches 4 cm into it"});
  // A smaller footprint fits where the default one does not.
  const Room tight = Edited([](Room& r) { r.start = {200, 15, 0}; });
  EXPECT_EQ(Verdict(tight, Footprint{20, 20}), "valid");
  ExpectProblem(BoxRoom(), "footprint", {"positive"}, Footprint{0, 38});
}

}  // namespace
}  // namespace omnihouse::sim
