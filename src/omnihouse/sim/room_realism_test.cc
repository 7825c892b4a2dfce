// SPDX-License-Identifier: MIT
#include "omnihouse/sim/room_realism.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "omnihouse/geometry/polygon.h"
#include "omnihouse/sim/room_generator.h"

namespace omnihouse::sim {
namespace {

constexpr int kSeeds = 200;

void Put(std::ostringstream& s, const Material& m) {
  s << m.albedo.transpose() << ',' << static_cast<int>(m.texture) << ',' << m.scale_cm << ',' << m.contrast << ','
    << m.gloss << ';';
}

// Every field of a room, in full precision, so that rooms compare exactly.
std::string Fingerprint(const Room& r) {
  std::ostringstream s;
  s.precision(17);
  s << r.name << '|' << r.description << '|';
  for (const auto& c : r.corners) s << c.x() << ',' << c.y() << ';';
  s << '|' << r.ceiling_height_cm << '|' << r.mopboard_height_cm << ',' << r.mopboard_depth_cm << '|';
  for (const Material* m : {&r.materials.floor, &r.materials.wall, &r.materials.ceiling, &r.materials.mopboard,
                            &r.materials.door, &r.materials.window, &r.materials.frame})
    Put(s, *m);
  s << '|';
  for (const Opening& o : r.openings) {
    s << static_cast<int>(o.type) << ',' << o.wall << ',' << o.offset_cm << ',' << o.width_cm << ',' << o.bottom_cm
      << ',' << o.top_cm << ',' << o.open_deg << ',' << (o.daylight ? *o.daylight : -1.0);
    if (o.frame) s << ",frame " << o.frame->width_cm << ' ' << o.frame->depth_cm;
    s << ';';
  }
  s << '|';
  for (const RoomLight& l : r.lights) s << l.position_cm.transpose() << ' ' << l.intensity << ';';
  s << '|';
  for (const Furniture& f : r.furniture) {
    s << f.x_cm << ',' << f.y_cm << ',' << f.width_cm << ',' << f.depth_cm << ',' << f.height_cm << ',' << f.heading_rad
      << ',' << (f.legs ? f.legs->clearance_cm : -1.0) << ',';
    Put(s, f.material);
  }
  s << '|';
  if (r.sun) s << r.sun->azimuth_rad << ',' << r.sun->elevation_rad << ',' << r.sun->intensity;
  s << '|' << r.start.x_cm << ',' << r.start.y_cm << ',' << r.start.heading_rad;
  return s.str();
}

// Generated room `seed` made with `options`.
Room Generated(unsigned seed, const RoomGeneratorOptions& options) {
  const Result<Room> room = GenerateRoom(seed, options);
  EXPECT_TRUE(room.ok()) << "seed " << seed << ": " << room.error();
  return room.ok() ? *room : Room{};
}
// Generated room `seed` of 4 to 12 walls, the surveyable defaults (gen-room's and stress's).
Room Generated(unsigned seed) { return Generated(seed, SurveyableRoomOptions(4 + 2 * static_cast<int>(seed % 5))); }

double Luminance(const Eigen::Vector3d& rgb) { return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]; }

TEST(RoomRealism, NamesRoundTrip) {
  for (const RoomRealism r : {RoomRealism::kPlain, RoomRealism::kVaried})
    EXPECT_EQ(RoomRealismFromName(RoomRealismName(r)), r);
  EXPECT_EQ(RoomRealismName(RoomRealism::kVaried), "varied");
  EXPECT_FALSE(RoomRealismFromName("fancy"));
}

TEST(RoomRealism, PlainLeavesTheRoomExactlyAsGenerated) {
  for (unsigned seed = 0; seed < 50; ++seed) {
    const Room room = Generated(seed);
    const Result<Room> plain = DrawRealism(RoomRealism::kPlain, seed, room);
    ASSERT_TRUE(plain.ok()) << plain.error();
    EXPECT_EQ(Fingerprint(*plain), Fingerprint(room)) << "seed " << seed;
    // And a generated room is today's: DESIGN.md's materials, a flush 8 cm mopboard, nothing of room/2.
    EXPECT_EQ(Fingerprint(room).find("frame"), std::string::npos);
    EXPECT_EQ(room.mopboard_height_cm, 8.0);
    EXPECT_EQ(room.mopboard_depth_cm, 0.0);
    EXPECT_TRUE(room.lights.empty() && room.furniture.empty() && !room.sun);
    EXPECT_TRUE(room.materials.floor.IsPlainMatte() && room.materials.wall.IsPlainMatte());
  }
}

TEST(RoomRealism, VariedRoomsAreValidAndKeepTheirShape) {
  for (unsigned seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Room room = Generated(seed);
    const Result<Room> varied = DrawRealism(RoomRealism::kVaried, seed, room);
    ASSERT_TRUE(varied.ok()) << varied.error();
    const auto problem = ValidateRoom(*varied);
    ASSERT_FALSE(problem) << problem->field << ": " << problem->message;
    EXPECT_EQ(varied->name, room.name);
    EXPECT_EQ(varied->corners, room.corners);
    EXPECT_EQ(varied->ceiling_height_cm, room.ceiling_height_cm);
    ASSERT_EQ(varied->openings.size(), room.openings.size());
    for (size_t k = 0; k < room.openings.size(); ++k) {
      const Opening &a = varied->openings[k], &b = room.openings[k];
      EXPECT_TRUE(a.type == b.type && a.wall == b.wall && a.offset_cm == b.offset_cm && a.width_cm == b.width_cm &&
                  a.bottom_cm == b.bottom_cm && a.top_cm == b.top_cm);
    }
    EXPECT_EQ(varied->start.x_cm, room.start.x_cm);
    EXPECT_EQ(varied->start.y_cm, room.start.y_cm);
    EXPECT_EQ(varied->start.heading_rad, room.start.heading_rad);
  }
}

// Every case of docs/simulator.md's table turns up among 200 rooms, each value in its range.
TEST(RoomRealism, VariedRoomsDrawEveryCaseWithinItsRange) {
  std::set<Texture> floor_textures, wall_textures;
  int light_floors = 0, dark_floors = 0, white_mopboards = 0, dark_mopboards = 0, flush = 0, proud = 0;
  int coloured_walls = 0, glossy_floors = 0, light_doors = 0, dark_doors = 0;
  int doors = 0, open_doors = 0, framed = 0, unframed = 0, day_windows = 0, night_windows = 0, suns = 0;
  int with_lamps = 0, default_lights = 0, pendants = 0, floor_lamps = 0;
  double lowest_mopboard = 1e9, highest_mopboard = 0, widest_open = 0;
  for (unsigned seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Result<Room> r = DrawRealism(RoomRealism::kVaried, seed, Generated(seed));
    ASSERT_TRUE(r.ok()) << r.error();
    const Materials& m = r->materials;
    floor_textures.insert(m.floor.texture);
    wall_textures.insert(m.wall.texture);
    const double floor_y = Luminance(m.floor.albedo);
    light_floors += floor_y > 0.3;
    dark_floors += floor_y < 0.1;
    glossy_floors += m.floor.gloss >= 0.3;
    coloured_walls += m.wall.albedo.maxCoeff() - m.wall.albedo.minCoeff() > 0.15;
    const double mopboard_y = Luminance(m.mopboard.albedo);
    white_mopboards += mopboard_y > 0.75;
    dark_mopboards += mopboard_y < 0.15;
    light_doors += Luminance(m.door.albedo) > 0.3;
    dark_doors += Luminance(m.door.albedo) < 0.15;
    EXPECT_GE(r->mopboard_height_cm, 5.0);
    EXPECT_LE(r->mopboard_height_cm, 20.0);
    EXPECT_EQ(r->mopboard_height_cm, std::round(r->mopboard_height_cm));
    lowest_mopboard = std::min(lowest_mopboard, r->mopboard_height_cm);
    highest_mopboard = std::max(highest_mopboard, r->mopboard_height_cm);
    EXPECT_LE(r->mopboard_depth_cm, 2.5);
    if (r->mopboard_depth_cm == 0.0) {
      ++flush;
    } else {
      ++proud;
      EXPECT_GE(r->mopboard_depth_cm, 1.0);
    }
    EXPECT_LE(Luminance(m.ceiling.albedo), 0.9 + 1e-9);
    EXPECT_GE(Luminance(m.ceiling.albedo), 0.82 - 1e-9);
    bool day = false;
    for (const Opening& o : r->openings) {
      if (o.frame) {
        ++framed;
        EXPECT_GE(o.frame->width_cm, 5.0);
        EXPECT_LE(o.frame->width_cm, 10.0);
        EXPECT_GE(o.frame->depth_cm, 1.0);
        EXPECT_LE(o.frame->depth_cm, 2.0);
      } else {
        ++unframed;
      }
      if (o.type == Opening::Type::kDoor) {
        ++doors;
        EXPECT_FALSE(o.daylight);
        if (o.open_deg > 0) {
          ++open_doors;
          EXPECT_GE(o.open_deg, 15.0);
          EXPECT_LE(o.open_deg, 90.0);
          widest_open = std::max(widest_open, o.open_deg);
        }
      } else {
        ASSERT_TRUE(o.daylight);
        EXPECT_EQ(o.open_deg, 0.0);
        if (*o.daylight == 0.0) {
          ++night_windows;
        } else {
          ++day_windows;
          day = true;
          EXPECT_GE(*o.daylight, 1.0);
          EXPECT_LE(*o.daylight, 6.0);
        }
      }
    }
    if (r->sun) {
      ++suns;
      EXPECT_TRUE(day) << "a sun in a room with no daylight window";
      EXPECT_GE(r->sun->elevation_rad, 10 * std::numbers::pi / 180 - 1e-12);
      EXPECT_LE(r->sun->elevation_rad, 60 * std::numbers::pi / 180 + 1e-12);
      EXPECT_GE(r->sun->intensity, 5.0);
      EXPECT_LE(r->sun->intensity, 30.0);
    }
    (r->lights.empty() ? default_lights : with_lamps)++;
    for (const RoomLight& l : r->lights) {
      EXPECT_TRUE(geometry::PointInPolygon(l.position_cm.head<2>(), r->corners));
      EXPECT_LT(l.position_cm.z(), r->ceiling_height_cm);
      (l.position_cm.z() >= r->ceiling_height_cm - 60 ? pendants : floor_lamps)++;
    }
  }
  EXPECT_EQ(floor_textures, (std::set<Texture>{Texture::kPlain, Texture::kPlanks, Texture::kTiles, Texture::kCarpet}));
  EXPECT_EQ(wall_textures, (std::set<Texture>{Texture::kPlain, Texture::kPlaster}));
  EXPECT_GT(light_floors, 20);
  EXPECT_GT(dark_floors, 20);
  EXPECT_GT(glossy_floors, 10);
  EXPECT_GT(coloured_walls, 10);
  EXPECT_GT(white_mopboards, 20);
  EXPECT_GT(dark_mopboards, 20);
  EXPECT_GT(light_doors, 20);
  EXPECT_GT(dark_doors, 20);
  EXPECT_EQ(lowest_mopboard, 5.0);
  EXPECT_EQ(highest_mopboard, 20.0);
  EXPECT_GT(flush, 5);
  EXPECT_GT(proud, 100);
  EXPECT_GT(framed, 50);
  EXPECT_GT(unframed, 20);
  EXPECT_GT(open_doors, doors / 5) << "of " << doors << " doors";
  EXPECT_LT(open_doors, doors);
  EXPECT_GE(widest_open, 80.0);
  EXPECT_GT(day_windows, 20);
  EXPECT_GT(night_windows, 10);
  EXPECT_GT(suns, 10);
  EXPECT_GT(with_lamps, 20);
  EXPECT_GT(default_lights, 20);
  EXPECT_GT(pendants, 10);
  EXPECT_GT(floor_lamps, 5);
}

TEST(RoomRealism, SameSeedSameLookOtherSeedOtherLook) {
  std::set<std::string> seen;
  for (unsigned seed = 0; seed < 50; ++seed) {
    const Room room = Generated(seed);
    const Result<Room> a = DrawRealism(RoomRealism::kVaried, seed, room);
    const Result<Room> b = DrawRealism(RoomRealism::kVaried, seed, room);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(Fingerprint(*a), Fingerprint(*b)) << "seed " << seed;
    // The look alone (one room, many seeds): no two alike.
    const Result<Room> look = DrawRealism(RoomRealism::kVaried, seed, Generated(3));
    ASSERT_TRUE(look.ok());
    std::ostringstream s;
    Put(s, look->materials.floor);
    Put(s, look->materials.wall);
    s << look->mopboard_height_cm << ',' << look->mopboard_depth_cm;
    EXPECT_TRUE(seen.insert(s.str()).second) << "seed " << seed << " repeats an earlier look";
  }
}

// The mapping from the engine's raw output is ours, so this room looks the same on every
// standard library; a change here changes every varied room and must be deliberate.
TEST(RoomRealism, GoldenLookIsStableAcrossPlatforms) {
  const Result<Room> r = DrawRealism(RoomRealism::kVaried, 42, Generated(42, SurveyableRoomOptions(6)));
  ASSERT_TRUE(r.ok()) << r.error();
  const Material& floor = r->materials.floor;
  EXPECT_EQ(floor.albedo, Eigen::Vector3d(0.7, 0.67, 0.6));
  EXPECT_EQ(floor.texture, Texture::kTiles);
  EXPECT_EQ(floor.scale_cm, 25.0);
  EXPECT_EQ(floor.contrast, 0.05);
  EXPECT_EQ(floor.gloss, 0.51);
  EXPECT_EQ(r->materials.wall.albedo, Eigen::Vector3d(0.86, 0.86, 0.86));
  EXPECT_TRUE(r->materials.wall.IsPlainMatte());
  EXPECT_EQ(r->materials.mopboard.albedo, Eigen::Vector3d(0.13, 0.06, 0.03));
  EXPECT_EQ(r->mopboard_height_cm, 20.0);
  EXPECT_EQ(r->mopboard_depth_cm, 2.3);
  EXPECT_TRUE(r->lights.empty());
  EXPECT_FALSE(r->sun);
}

TEST(RoomRealism, OpenLeavesStayInTheRoomAndClearOfTheStart) {
  int open = 0;
  for (unsigned seed = 0; seed < kSeeds; ++seed) {
    const Result<Room> r = DrawRealism(RoomRealism::kVaried, seed, Generated(seed));
    ASSERT_TRUE(r.ok());
    for (const Opening& o : r->openings) {
      if (o.open_deg == 0) continue;
      ++open;
      const Eigen::Vector2d a = r->WallStart(o.wall), d = (r->WallEnd(o.wall) - a).normalized(), n(-d.y(), d.x());
      const double swing = o.open_deg * std::numbers::pi / 180;
      const Eigen::Vector2d tip = a + o.offset_cm * d + o.width_cm * (std::cos(swing) * d + std::sin(swing) * n);
      EXPECT_TRUE(geometry::PointInPolygon(tip, r->corners)) << "seed " << seed;
      EXPECT_GT(geometry::DistanceToBoundary(tip, r->corners), r->mopboard_depth_cm) << "seed " << seed;
      const Eigen::Vector2d v(r->start.x_cm, r->start.y_cm);
      EXPECT_GT((tip - v).norm(), 19.0) << "seed " << seed;
    }
  }
  EXPECT_GT(open, 30);
}

TEST(RoomRealism, PillarsTakeTheWallsMaterial) {
  RoomGeneratorOptions options = SurveyableRoomOptions(6);
  options.pillars = 2;
  for (unsigned seed = 0; seed < 20; ++seed) {
    const Result<Room> r = DrawRealism(RoomRealism::kVaried, seed, Generated(seed, options));
    ASSERT_TRUE(r.ok()) << r.error();
    ASSERT_EQ(r->furniture.size(), 2u);
    for (const Furniture& f : r->furniture) {
      std::ostringstream a, b;
      Put(a, f.material);
      Put(b, r->materials.wall);
      EXPECT_EQ(a.str(), b.str()) << "seed " << seed;
    }
  }
}

TEST(RoomRealism, RefusesAnInvalidRoomAndBadOptions) {
  Room room = Generated(1);
  room.ceiling_height_cm = -1;
  const Result<Room> bad = DrawRealism(RoomRealism::kVaried, 1, room);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("ceiling_height"), std::string::npos) << bad.error();

  EXPECT_EQ(RoomRealismOptions{}.Check(), "");
  RoomRealismOptions o;
  o.mopboard_depth_max_cm = 6;
  EXPECT_NE(o.Check().find("mopboard_depth"), std::string::npos) << o.Check();
  o = {};
  o.night_percent = 101;
  EXPECT_NE(o.Check().find("night_percent"), std::string::npos) << o.Check();
  o = {};
  o.sun_elevation_max_deg = 90;
  EXPECT_NE(o.Check().find("sun_elevation"), std::string::npos) << o.Check();
  const Result<Room> refused = DrawRealism(RoomRealism::kVaried, 1, Generated(1), o);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().find("room realism options"), std::string::npos) << refused.error();
}

}  // namespace
}  // namespace omnihouse::sim
