// SPDX-License-Identifier: MIT
#include "omnihouse/sim/room_generator.h"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "omnihouse/geometry/polygon.h"

namespace omnihouse::sim {
namespace {

constexpr int kSeeds = 200;
const int kWallCounts[] = {4, 6, 8, 12, 16, 24};

// Every field of a room, in full precision, so that rooms compare exactly.
std::string Fingerprint(const Room& r) {
  std::ostringstream s;
  s.precision(17);
  s << r.name << '|' << r.description << '|';
  for (const auto& c : r.corners) s << c.x() << ',' << c.y() << ';';
  s << '|' << r.ceiling_height_cm << '|' << r.mopboard_height_cm << '|';
  for (const Opening& o : r.openings)
    s << static_cast<int>(o.type) << ',' << o.wall << ',' << o.offset_cm << ',' << o.width_cm << ',' << o.bottom_cm
      << ',' << o.top_cm << ';';
  s << '|' << r.start.x_cm << ',' << r.start.y_cm << ',' << r.start.heading_rad;
  return s.str();
}

// The generator's promises for one room made with `o`.
void ExpectRoomAsPromised(const Room& room, unsigned seed, const RoomGeneratorOptions& o) {
  SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::to_string(o.walls) + " walls");
  const auto problem = ValidateRoom(room, o.footprint);
  ASSERT_FALSE(problem) << problem->field << ": " << problem->message;
  EXPECT_EQ(room.name, "generated-" + std::to_string(seed) + "-" + std::to_string(o.walls));
  ASSERT_EQ(room.wall_count(), o.walls);
  for (int k = 0; k < room.wall_count(); ++k) {
    EXPECT_GE(room.WallLength(k), o.min_wall_cm) << "wall " << k;
    EXPECT_LE(room.WallLength(k), o.max_wall_cm) << "wall " << k;
  }
  EXPECT_GE(room.ceiling_height_cm, o.min_ceiling_cm);
  EXPECT_LE(room.ceiling_height_cm, o.max_ceiling_cm);

  // Start: beside wall 0, wall on the left, heading opposite to wall 0, 45 cm from it, V 75 cm
  // before corner 1 along it.
  const Eigen::Vector2d d0 = (room.WallEnd(0) - room.WallStart(0)).normalized();
  const Eigen::Vector2d forward(std::cos(room.start.heading_rad), std::sin(room.start.heading_rad));
  EXPECT_NEAR(forward.dot(-d0), 1.0, 1e-12);
  EXPECT_GE(room.start.heading_rad, 0.0);
  EXPECT_LT(room.start.heading_rad, 2 * std::numbers::pi);
  const Eigen::Vector2d v(room.start.x_cm, room.start.y_cm);
  const Eigen::Vector2d left(-forward.y(), forward.x());
  const Eigen::Vector2d to_wall = room.WallStart(0) - v;
  EXPECT_NEAR(to_wall.dot(left), o.start_distance_cm, 1e-9) << "wall 0 is not 45 cm on the robot's left";
  EXPECT_NEAR((room.WallEnd(0) - v).dot(d0), o.start_from_corner_cm, 1e-9);
  EXPECT_GT((v - room.WallStart(0)).dot(d0), o.footprint.length_cm / 2) << "V is not beside wall 0";

  // Openings: sizes in range, inside their wall with margins, not overlapping.
  std::vector<std::vector<std::pair<double, double>>> spans(room.wall_count());
  for (const Opening& op : room.openings) {
    ASSERT_GE(op.wall, 0);
    ASSERT_LT(op.wall, room.wall_count());
    EXPECT_GE(op.offset_cm, o.opening_margin_cm);
    EXPECT_LE(op.offset_cm + op.width_cm, room.WallLength(op.wall) - o.opening_margin_cm);
    if (op.type == Opening::Type::kDoor) {
      EXPECT_EQ(op.bottom_cm, 0.0);
      EXPECT_GE(op.width_cm, o.door_width_min_cm);
      EXPECT_LE(op.width_cm, o.door_width_max_cm);
      EXPECT_GE(op.top_cm, o.door_top_min_cm);
      EXPECT_LE(op.top_cm, o.door_top_max_cm);
    } else {
      EXPECT_GE(op.width_cm, o.window_width_min_cm);
      EXPECT_LE(op.width_cm, o.window_width_max_cm);
      EXPECT_GE(op.bottom_cm, o.window_bottom_min_cm);
      EXPECT_LE(op.bottom_cm, o.window_bottom_max_cm);
      EXPECT_GT(op.bottom_cm, room.mopboard_height_cm);
      EXPECT_LE(op.top_cm, room.ceiling_height_cm - 20);
      EXPECT_GE(op.top_cm - op.bottom_cm, o.window_height_min_cm);
    }
    for (const auto& [begin, end] : spans[op.wall])
      EXPECT_TRUE(op.offset_cm >= end + o.opening_margin_cm || op.offset_cm + op.width_cm + o.opening_margin_cm <= begin)
          << "openings overlap on wall " << op.wall;
    spans[op.wall].emplace_back(op.offset_cm, op.offset_cm + op.width_cm);
  }
}

TEST(RoomGenerator, EveryRoomIsValidAndAsPromised) {
  for (const int walls : kWallCounts) {
    RoomGeneratorOptions options;
    options.walls = walls;
    int with_door = 0, with_opening = 0;
    std::set<int> headings_deg;
    for (unsigned seed = 0; seed < kSeeds; ++seed) {
      const Result<Room> room = GenerateRoom(seed, options);
      ASSERT_TRUE(room.ok()) << "seed " << seed << ", " << walls << " walls: " << room.error();
      ExpectRoomAsPromised(*room, seed, options);
      bool door = false;
      for (const Opening& op : room->openings) door |= op.type == Opening::Type::kDoor;
      with_door += door;
      with_opening += !room->openings.empty();
      headings_deg.insert(static_cast<int>(std::lround(room->start.heading_rad * 180 / std::numbers::pi)));
    }
    // The rule: every room gets min_doors = 1 door when some wall outside the start stretch has room
    // for one, which the default lengths nearly always allow; windows come on top (0..3).
    EXPECT_GE(with_door, kSeeds * 98 / 100) << walls << " walls";
    EXPECT_EQ(with_opening, kSeeds) << walls << " walls";
    // Wall 0 is a random wall, so the robot starts facing each of the four axis directions.
    EXPECT_EQ(headings_deg, (std::set<int>{0, 90, 180, 270})) << walls << " walls";
  }
}

TEST(RoomGenerator, SameSeedSameRoomOtherSeedOtherRoom) {
  for (const int walls : kWallCounts) {
    RoomGeneratorOptions options;
    options.walls = walls;
    std::set<std::string> seen;
    for (unsigned seed = 0; seed < 50; ++seed) {
      const Result<Room> a = GenerateRoom(seed, options);
      const Result<Room> b = GenerateRoom(seed, options);
      ASSERT_TRUE(a.ok() && b.ok());
      EXPECT_EQ(Fingerprint(*a), Fingerprint(*b)) << "seed " << seed;
      std::string shape = Fingerprint(*a);
      shape = shape.substr(shape.find('|', shape.find('|') + 1));  // without the name and description
      EXPECT_TRUE(seen.insert(shape).second) << "seed " << seed << " repeats an earlier room";
    }
  }
}

// The mapping from the engine's raw output is ours, so these values hold on every standard
// library; a change here changes every generated room and must be deliberate.
TEST(RoomGenerator, GoldenRoomIsStableAcrossPlatforms) {
  RoomGeneratorOptions options;
  options.walls = 6;
  const Result<Room> room = GenerateRoom(42, options);
  ASSERT_TRUE(room.ok()) << room.error();
  std::ostringstream corners;
  for (const auto& c : room->corners) corners << "(" << c.x() << "," << c.y() << ")";
  EXPECT_EQ(corners.str(), "(127,287)(0,287)(0,0)(487,0)(487,968)(127,968)");
  EXPECT_EQ(room->ceiling_height_cm, 276.0);
  EXPECT_EQ(room->start.x_cm, 75.0);
  EXPECT_EQ(room->start.y_cm, 242.0);
  EXPECT_EQ(room->start.heading_rad, 0.0);
  ASSERT_EQ(room->openings.size(), 2u);
  EXPECT_EQ(room->openings[0].wall, 4);
  EXPECT_EQ(room->openings[0].offset_cm, 174.0);
  EXPECT_EQ(room->openings[0].width_cm, 89.0);
  EXPECT_EQ(room->openings[0].top_cm, 201.0);
  EXPECT_EQ(room->openings[1].wall, 5);
  EXPECT_EQ(room->openings[1].offset_cm, 203.0);
}

TEST(RoomGenerator, NoOpeningsWhenNoneAreAskedFor) {
  RoomGeneratorOptions options;
  options.min_doors = options.max_doors = 0;
  options.min_windows = options.max_windows = 0;
  for (unsigned seed = 0; seed < 20; ++seed) {
    const Result<Room> room = GenerateRoom(seed, options);
    ASSERT_TRUE(room.ok()) << room.error();
    EXPECT_TRUE(room->openings.empty());
  }
}

TEST(RoomGenerator, OtherLengthRangesAreHonoured) {
  RoomGeneratorOptions options;
  options.walls = 12;
  options.min_wall_cm = 100;
  options.max_wall_cm = 800;
  options.min_clearance_cm = 100;
  for (unsigned seed = 0; seed < 50; ++seed) {
    const Result<Room> room = GenerateRoom(seed, options);
    ASSERT_TRUE(room.ok()) << room.error();
    ExpectRoomAsPromised(*room, seed, options);
  }
}

TEST(RoomGenerator, ImpossibleRequestFailsWithAReason) {
  RoomGeneratorOptions options;
  options.walls = 24;
  options.min_wall_cm = 500;
  options.max_wall_cm = 1000;  // 2 min: notches fit only on 1000 cm walls, never 10 of them
  options.min_clearance_cm = 500;
  options.max_attempts = 20;
  const Result<Room> room = GenerateRoom(1, options);
  ASSERT_FALSE(room.ok());
  EXPECT_NE(room.error().find("no valid room with 24 walls found in 20 attempts"), std::string::npos) << room.error();
}

// ---- Short walls ----------------------------------------------------------------------------

// What every room with features keeps of the generator's promises: valid, the start beside wall 0
// (45 cm from it, V 75 cm before corner 1), the walls the features add, no wall shorter than 20 cm.
void ExpectFeatureRoomAsPromised(const Room& room, unsigned seed, const RoomGeneratorOptions& o, int added_walls) {
  SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::to_string(o.walls) + " walls");
  const auto problem = ValidateRoom(room, o.footprint);
  ASSERT_FALSE(problem) << problem->field << ": " << problem->message;
  EXPECT_EQ(room.wall_count(), o.walls + added_walls);
  EXPECT_EQ(room.name.rfind("generated-" + std::to_string(seed) + "-" + std::to_string(o.walls) + "-", 0), 0u) << room.name;
  for (int k = 0; k < room.wall_count(); ++k) EXPECT_GE(room.WallLength(k), o.feature_min_wall_cm) << "wall " << k;
  const Eigen::Vector2d d0 = (room.WallEnd(0) - room.WallStart(0)).normalized();
  const Eigen::Vector2d forward(std::cos(room.start.heading_rad), std::sin(room.start.heading_rad));
  EXPECT_NEAR(forward.dot(-d0), 1.0, 1e-12);
  const Eigen::Vector2d v(room.start.x_cm, room.start.y_cm), left(-forward.y(), forward.x());
  EXPECT_NEAR((room.WallStart(0) - v).dot(left), o.start_distance_cm, 1e-9);
  EXPECT_NEAR((room.WallEnd(0) - v).dot(d0), o.start_from_corner_cm, 1e-9);
  EXPECT_GT((v - room.WallStart(0)).dot(d0), o.footprint.length_cm / 2);
}

// Walls whose length lies in [lo, hi].
int WallsWithin(const Room& room, double lo, double hi) {
  int n = 0;
  for (int k = 0; k < room.wall_count(); ++k) n += room.WallLength(k) >= lo && room.WallLength(k) <= hi;
  return n;
}

// The surveyable rooms with features asked for by `set`, over several wall counts and seeds.
template <typename Set, typename Expect>
void ForFeatureRooms(Set set, int added_walls, Expect expect) {
  for (const int walls : {4, 6, 8, 12}) {
    RoomGeneratorOptions o = SurveyableRoomOptions(walls);
    set(o);
    ASSERT_EQ(o.Check(), "");
    for (unsigned seed = 0; seed < 25; ++seed) {
      const Result<Room> room = GenerateRoom(seed, o);
      ASSERT_TRUE(room.ok()) << "seed " << seed << ", " << walls << " walls: " << room.error();
      ExpectFeatureRoomAsPromised(*room, seed, o, added_walls);
      expect(*room, o);
    }
  }
}

// The two walls next to wall k, measured along wall k's normal (positive: into the room).
std::pair<double, double> SideSteps(const Room& room, int k) {
  const int n = room.wall_count();
  const Eigen::Vector2d d = (room.WallEnd(k) - room.WallStart(k)).normalized(), in(-d.y(), d.x());
  return {(room.WallStart(k) - room.WallStart((k + n - 1) % n)).dot(in),
          (room.WallEnd((k + 1) % n) - room.WallEnd(k)).dot(in)};
}

// A wall whose neighbours both step by [lo, hi] towards the interior (positive) or away (negative):
// a breast's face, a niche's or corridor's back.
bool HasBox(const Room& room, double lo, double hi, double width_lo, double width_hi, bool into_room) {
  for (int k = 0; k < room.wall_count(); ++k) {
    const auto [before, after] = SideSteps(room, k);
    // A breast's face: the side before it comes into the room by the depth, the side after goes back.
    const double first = into_room ? before : -before, second = into_room ? -after : after;
    if (first >= lo && first <= hi && second >= lo && second <= hi && room.WallLength(k) >= width_lo &&
        room.WallLength(k) <= width_hi)
      return true;
  }
  return false;
}

TEST(RoomGeneratorShortWalls, ChimneyBreastsStandIntoTheRoom) {
  ForFeatureRooms([](RoomGeneratorOptions& o) { o.chimney_breasts = 2; }, 8, [](const Room& room, const RoomGeneratorOptions&) {
    EXPECT_GE(WallsWithin(room, 20, 60), 4);
    EXPECT_TRUE(HasBox(room, 20, 60, 80, 160, true)) << room.name;
    EXPECT_NE(room.name.find("-breasts2"), std::string::npos);
  });
}

TEST(RoomGeneratorShortWalls, NichesGoIntoTheWall) {
  ForFeatureRooms([](RoomGeneratorOptions& o) { o.niches = 2; }, 8, [](const Room& room, const RoomGeneratorOptions&) {
    EXPECT_GE(WallsWithin(room, 20, 60), 4);
    EXPECT_TRUE(HasBox(room, 20, 60, 40, 120, false)) << room.name;
  });
}

TEST(RoomGeneratorShortWalls, JogsStepAWall) {
  ForFeatureRooms([](RoomGeneratorOptions& o) { o.jogs = 1; }, 2, [](const Room& room, const RoomGeneratorOptions&) {
    // The step: a wall of 20..60 cm between two parallel walls that continue the same way.
    bool step = false;
    const int n = room.wall_count();
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d before = room.WallEnd((k + n - 1) % n) - room.WallStart((k + n - 1) % n);
      const Eigen::Vector2d after = room.WallEnd((k + 1) % n) - room.WallStart((k + 1) % n);
      step |= room.WallLength(k) >= 20 && room.WallLength(k) <= 60 && before.normalized().dot(after.normalized()) > 0.5;
    }
    EXPECT_TRUE(step) << room.name;
  });
}

TEST(RoomGeneratorShortWalls, CorridorIsAnArm80To120Wide) {
  ForFeatureRooms([](RoomGeneratorOptions& o) { o.corridor = true; }, 4, [](const Room& room, const RoomGeneratorOptions&) {
    EXPECT_TRUE(HasBox(room, 200, 400, 80, 120, false)) << room.name;
    EXPECT_NE(room.name.find("-corridor"), std::string::npos);
  });
}

TEST(RoomGeneratorShortWalls, PillarsStandFreeFromFloorToCeiling) {
  ForFeatureRooms([](RoomGeneratorOptions& o) { o.pillars = 2; }, 0, [](const Room& room, const RoomGeneratorOptions& o) {
    ASSERT_EQ(room.furniture.size(), 2u);
    for (const Furniture& f : room.furniture) {
      EXPECT_EQ(f.width_cm, f.depth_cm);
      EXPECT_GE(f.width_cm, 30.0);
      EXPECT_LE(f.width_cm, 50.0);
      EXPECT_EQ(f.height_cm, room.ceiling_height_cm);
      EXPECT_FALSE(f.legs);
      const auto corners = OrientedRectangleCorners({f.x_cm, f.y_cm}, f.width_cm, f.depth_cm, f.heading_rad);
      std::array<Eigen::Vector2d, 4> shape;
      std::copy(corners.begin(), corners.end(), shape.begin());
      const geometry::Clearance c = geometry::ShapeClearance(shape, room.corners);
      EXPECT_TRUE(c.inside);
      EXPECT_GE(c.distance, o.pillar_clearance_cm - 1e-9);
    }
  });
}

TEST(RoomGeneratorShortWalls, AllTogether) {
  ForFeatureRooms(
      [](RoomGeneratorOptions& o) {
        o.chimney_breasts = o.niches = o.jogs = o.pillars = 1;
        o.corridor = true;
      },
      14, [](const Room& room, const RoomGeneratorOptions&) {
        EXPECT_EQ(room.furniture.size(), 1u);
        EXPECT_NE(room.description.find("1 chimney breast, 1 niche, 1 jog, 1 pillar and a corridor"), std::string::npos)
            << room.description;
      });
}

TEST(RoomGeneratorShortWalls, FeaturesOffDrawTheSameRoomsAsBefore) {
  // Zeroed counts draw nothing extra: the same room as the options without the feature fields set.
  RoomGeneratorOptions o = SurveyableRoomOptions(8), zeroed = o;
  zeroed.chimney_breasts = zeroed.niches = zeroed.jogs = zeroed.pillars = 0;
  zeroed.feature_depth_max_cm = 50;  // ranges of features not asked for change nothing
  for (unsigned seed = 0; seed < 20; ++seed)
    EXPECT_EQ(Fingerprint(*GenerateRoom(seed, o)), Fingerprint(*GenerateRoom(seed, zeroed))) << "seed " << seed;
}

TEST(RoomGeneratorOptions, CheckNamesTheFirstViolatedConstraint) {
  EXPECT_EQ(RoomGeneratorOptions{}.Check(), "");
  const auto check = [](auto change) {
    RoomGeneratorOptions o;
    change(o);
    return o.Check();
  };
  for (const int walls : {4, 6, 22, 24}) EXPECT_EQ(check([&](auto& o) { o.walls = walls; }), "") << walls;
  for (const int walls : {5, 7, 23}) EXPECT_NE(check([&](auto& o) { o.walls = walls; }).find("odd"), std::string::npos);
  for (const int walls : {-4, 0, 2, 3, 25, 26})
    EXPECT_NE(check([&](auto& o) { o.walls = walls; }).find("outside 4..24"), std::string::npos) << walls;
  EXPECT_NE(check([](auto& o) { o.max_wall_cm = 50; }).find("max_wall_cm"), std::string::npos);
  EXPECT_NE(check([](auto& o) { o.max_wall_cm = 100; }).find("2 min_wall_cm"), std::string::npos);
  EXPECT_EQ(check([](auto& o) { o.walls = 4; o.max_wall_cm = 110; }), "");
  EXPECT_NE(check([](auto& o) { o.min_wall_cm = std::numeric_limits<double>::quiet_NaN(); }).find("finite"),
            std::string::npos);
  EXPECT_NE(check([](auto& o) { o.min_clearance_cm = 70; }).find("min_clearance_cm"), std::string::npos);
  EXPECT_NE(check([](auto& o) { o.min_ceiling_cm = 220; }).find("door_top_max_cm + 20"), std::string::npos);
  EXPECT_NE(check([](auto& o) { o.max_doors = 0; }).find("min_doors"), std::string::npos);
  EXPECT_NE(check([](auto& o) { o.window_bottom_min_cm = 5; }).find("mopboard_height_cm"), std::string::npos);
  EXPECT_NE(check([](auto& o) { o.start_distance_cm = 25; }).find("start_distance_cm"), std::string::npos);
  EXPECT_NE(check([](auto& o) { o.start_from_corner_cm = 30; }).find("start_from_corner_cm"), std::string::npos);
  EXPECT_NE(check([](auto& o) { o.max_attempts = 0; }).find("max_attempts"), std::string::npos);
  EXPECT_NE(check([](auto& o) { o.niches = 9; }).find("niches: 9 is outside 0..8"), std::string::npos);
  EXPECT_NE(check([](auto& o) { o.feature_min_wall_cm = 0.5; }).find("feature_min_wall_cm"), std::string::npos);
  EXPECT_NE(check([](auto& o) { o.feature_clearance_cm = 0; }).find("feature_clearance_cm"), std::string::npos);
  EXPECT_NE(check([](auto& o) { o.feature_depth_min_cm = 10; }).find("feature_depth_min_cm"), std::string::npos);
  EXPECT_NE(check([](auto& o) { o.corridor_width_max_cm = 70; }).find("corridor_width"), std::string::npos);
  EXPECT_NE(check([](auto& o) { o.pillar_size_min_cm = 0; }).find("pillar_size"), std::string::npos);

  RoomGeneratorOptions odd;
  odd.walls = 7;
  const Result<Room> room = GenerateRoom(1, odd);
  ASSERT_FALSE(room.ok());
  EXPECT_NE(room.error().find("walls: 7"), std::string::npos) << room.error();
}

}  // namespace
}  // namespace omnihouse::sim
