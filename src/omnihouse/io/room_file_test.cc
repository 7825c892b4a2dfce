// SPDX-License-Identifier: MIT
#include "omnihouse/io/room_file.h"

#include <cstdlib>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "omnihouse/testing/shared_dir.h"

#include "omnihouse/io/io_test_support.h"
#include "omnihouse/io/json_fields.h"

namespace omnihouse::io {
namespace {

using namespace testing;  // io_test_support.h

using omnihouse::testing::SharedDir;

constexpr double kDeg = std::numbers::pi / 180.0;

// ../shared/rooms/box.json with its materials changed and a description.
sim::Room BoxRoom() {
  sim::Room room;
  room.name = "box";
  room.description = "A plain 4-wall rectangular room, 400 x 300 cm.";
  room.corners = {{0, 0}, {400, 0}, {400, 300}, {0, 300}};
  room.openings = {{sim::Opening::Type::kDoor, 2, 60, 85, 0, 205, {}, 0.0, {}}, {sim::Opening::Type::kWindow, 1, 80, 120, 100, 180, {}, 0.0, {}}};
  room.start = {300, 50, 178 * kDeg};
  room.materials.floor = {0.7, 0.6, 0.5};
  return room;
}

TEST(RoomFile, Room2RoundTripsAndRefusesWhatIsNotRenderedYet) {
  TempDir dir;
  sim::Room room = BoxRoom();
  room.mopboard_depth_cm = 1.5;
  room.materials.frame = {0.4, 0.3, 0.2};
  room.openings[0].frame = sim::OpeningFrame{8, 2};
  room.openings[0].open_deg = 40;
  room.openings[1].daylight = 3;
  room.lights = {sim::RoomLight{{200, 150, 240}, 2.5}};
  sim::Furniture sofa;
  sofa.x_cm = 150, sofa.y_cm = 200, sofa.width_cm = 160, sofa.depth_cm = 80, sofa.height_cm = 80;
  sofa.heading_rad = 0.5;
  sofa.legs = sim::Furniture::Legs{10, 5};
  room.furniture = {sofa};
  ASSERT_FALSE(sim::ValidateRoom(room)) << sim::ValidateRoom(room)->message;
  const std::string path = dir.File("room2.json");
  ASSERT_TRUE(WriteRoomFile(path, room).ok());
  EXPECT_CONTAINS(Slurp(path), "\"format\": \"omnihouse.room/2\"");
  const Result<sim::Room> back = ReadRoomFile(path);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->mopboard_depth_cm, 1.5);
  EXPECT_EQ(back->materials.frame, room.materials.frame);
  ASSERT_TRUE(back->openings[0].frame);
  EXPECT_EQ(back->openings[0].frame->width_cm, 8);
  EXPECT_EQ(back->openings[0].open_deg, 40);
  EXPECT_EQ(back->openings[1].daylight, 3);
  ASSERT_EQ(back->lights.size(), 1u);
  EXPECT_EQ(back->lights[0].position_cm, room.lights[0].position_cm);
  ASSERT_EQ(back->furniture.size(), 1u);
  EXPECT_EQ(back->furniture[0].width_cm, 160);
  EXPECT_NEAR(back->furniture[0].heading_rad, 0.5, 1e-15);
  ASSERT_TRUE(back->furniture[0].legs);
  EXPECT_EQ(back->furniture[0].legs->clearance_cm, 10);
  // A material object is read with every field; what it leaves out keeps its default.
  Json doc = *ReadStrictJsonFile(path);
  doc["materials"]["floor"] = {{"albedo", {0.3, 0.2, 0.1}}, {"texture", "plain"}, {"gloss", 0}};
  Result<sim::Room> object = ParseRoomFile(FormatJson(doc), "r.json");
  ASSERT_TRUE(object.ok()) << object.error();
  EXPECT_EQ(object->materials.floor, sim::Material(Eigen::Vector3d(0.3, 0.2, 0.1)));
  doc["materials"]["floor"] = {{"albedo", {0.3, 0.2, 0.1}}, {"texture", "planks"}, {"scale", 12}, {"contrast", 0.5}, {"gloss", 0.4}};
  doc["sun"] = {{"azimuth_deg", 30}, {"elevation_deg", 40}, {"intensity", 5}};
  object = ParseRoomFile(FormatJson(doc), "r.json");
  ASSERT_TRUE(object.ok()) << object.error();
  EXPECT_EQ(object->materials.floor.texture, sim::Texture::kPlanks);
  EXPECT_EQ(object->materials.floor.scale_cm, 12);
  EXPECT_EQ(object->materials.floor.contrast, 0.5);
  EXPECT_EQ(object->materials.floor.gloss, 0.4);
  ASSERT_TRUE(object->sun);
  EXPECT_NEAR(object->sun->elevation_rad, 40 * std::numbers::pi / 180, 1e-15);
  // ... and written back as it was read.
  const std::string textured = ::testing::TempDir() + "/textured.room.json";
  ASSERT_TRUE(WriteRoomFile(textured, *object).ok());
  Result<sim::Room> again = ReadRoomFile(textured);
  ASSERT_TRUE(again.ok()) << again.error();
  EXPECT_EQ(again->materials.floor, object->materials.floor);
  EXPECT_EQ(again->sun, object->sun);
  doc["materials"]["floor"]["texture"] = "marble";
  EXPECT_CONTAINS(ParseRoomFile(FormatJson(doc), "r.json").error(),
                  "r.json: materials.floor.texture: expected \"plain\", \"planks\", \"tiles\", \"carpet\" or \"plaster\", got \"marble\"");
  doc["materials"]["floor"]["texture"] = "plain";
  doc["materials"]["floor"]["gloss"] = 2;
  EXPECT_CONTAINS(ParseRoomFile(FormatJson(doc), "r.json").error(), "r.json: materials.floor.gloss: expected a gloss in [0, 1]");
  doc["materials"]["floor"]["gloss"] = 0;
  doc["sun"]["elevation_deg"] = 95;
  EXPECT_CONTAINS(ParseRoomFile(FormatJson(doc), "r.json").error(), "r.json: sun.elevation_deg: expected an elevation in (0, 90)");
  doc.erase("sun");
  doc["openings"][1]["open_deg"] = 30;
  EXPECT_CONTAINS(ParseRoomFile(FormatJson(doc), "r.json").error(), "openings[1].open_deg: only a door opens");
  doc["openings"][1].erase("open_deg");
  doc["furniture"][0]["x"] = 390;
  EXPECT_CONTAINS(ParseRoomFile(FormatJson(doc), "r.json").error(), "r.json: furniture[0]: expected the piece inside the room");
  // room/1 keeps its old schema: the new keys are unknown there.
  doc["furniture"][0]["x"] = 150;
  doc["format"] = "omnihouse.room/1";
  EXPECT_CONTAINS(ParseRoomFile(FormatJson(doc), "r.json").error(), "unknown key");
}

TEST(RoomFile, SharedRoomsReadAndValidate) {
  const std::filesystem::path dir = SharedDir() / "rooms";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << dir << " is absent";
  for (const char* name : {"box", "l-room", "thesis-lab"}) {
    SCOPED_TRACE(name);
    Result<sim::Room> room = ReadRoomFile((dir / (std::string(name) + ".json")).string());
    ASSERT_TRUE(room.ok()) << room.error();
    EXPECT_EQ(room->name, name);
    EXPECT_FALSE(room->description.empty());
    EXPECT_EQ(room->ceiling_height_cm, 250.0);
    EXPECT_EQ(room->mopboard_height_cm, 8.0);
    EXPECT_FALSE(room->openings.empty());
    // Materials are absent: the defaults.
    EXPECT_EQ(room->materials.wall, sim::Materials{}.wall);
  }
  Result<sim::Room> lab = ReadRoomFile((dir / "thesis-lab.json").string());
  ASSERT_TRUE(lab.ok()) << lab.error();
  EXPECT_EQ(lab->wall_count(), 8);
  EXPECT_DOUBLE_EQ(lab->WallLength(6), 252.6);
  EXPECT_DOUBLE_EQ(lab->start.heading_rad, 184 * kDeg);
  ASSERT_EQ(lab->openings.size(), 2u);
  EXPECT_EQ(lab->openings[0].type, sim::Opening::Type::kDoor);
  EXPECT_EQ(lab->openings[0].wall, 7);
  EXPECT_EQ(lab->openings[1].type, sim::Opening::Type::kWindow);
  EXPECT_EQ(lab->openings[1].bottom_cm, 120.0);
}

TEST(RoomFile, RoundTripIsExact) {
  TempDir dir;
  sim::Room room = BoxRoom();
  room.corners[2] = {400.1, 300.3};  // numbers that are not short decimals in binary
  room.corners[1].x() = 400.1;
  room.corners[3].y() = 300.3;
  room.start.heading_rad = 177.123456789 * kDeg;  // any heading read from decimal degrees
  room.start.x_cm = 300.0 / 7.0 + 250;
  const std::string path = dir.File("room.json");
  Result<bool> w = WriteRoomFile(path, room);
  ASSERT_TRUE(w.ok()) << w.error();
  Result<sim::Room> r = ReadRoomFile(path);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->name, room.name);
  EXPECT_EQ(r->description, room.description);
  EXPECT_EQ(r->corners, room.corners);
  EXPECT_EQ(r->ceiling_height_cm, room.ceiling_height_cm);
  EXPECT_EQ(r->mopboard_height_cm, room.mopboard_height_cm);
  EXPECT_EQ(r->materials.floor, room.materials.floor);
  EXPECT_EQ(r->materials.window, room.materials.window);
  ASSERT_EQ(r->openings.size(), room.openings.size());
  for (size_t k = 0; k < room.openings.size(); ++k) {
    EXPECT_EQ(r->openings[k].type, room.openings[k].type);
    EXPECT_EQ(r->openings[k].wall, room.openings[k].wall);
    EXPECT_EQ(r->openings[k].offset_cm, room.openings[k].offset_cm);
    EXPECT_EQ(r->openings[k].width_cm, room.openings[k].width_cm);
    EXPECT_EQ(r->openings[k].bottom_cm, room.openings[k].bottom_cm);
    EXPECT_EQ(r->openings[k].top_cm, room.openings[k].top_cm);
  }
  EXPECT_EQ(r->start.x_cm, room.start.x_cm);
  EXPECT_EQ(r->start.y_cm, room.start.y_cm);
  EXPECT_EQ(r->start.heading_rad, room.start.heading_rad);
  // A heading in radians that no decimal degree converts to exactly comes back within rounding.
  room.start.heading_rad = 3.0;
  ASSERT_TRUE(WriteRoomFile(path, room).ok());
  r = ReadRoomFile(path);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_NEAR(r->start.heading_rad, 3.0, 1e-15);
  // Writing what was read gives the same bytes.
  const std::string again = dir.File("again.json");
  ASSERT_TRUE(WriteRoomFile(again, *r).ok());
  EXPECT_EQ(Slurp(again), Slurp(path));
}

TEST(RoomFile, OptionalFieldsMayBeOmitted) {
  const std::string text = R"({"format": "omnihouse.room/1", "name": "bare", "units": "cm",
    "corners": [[0, 0], [400, 0], [400, 300], [0, 300]], "ceiling_height": 240, "mopboard": {"height": 10},
    "materials": {"door": [0.3, 0.2, 0.1]},
    "start": {"x": 300, "y": 50, "heading_deg": 180}})";
  Result<sim::Room> r = ParseRoomFile(text, "bare.json");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_TRUE(r->description.empty());
  EXPECT_TRUE(r->openings.empty());
  EXPECT_EQ(r->materials.door.albedo, Eigen::Vector3d(0.3, 0.2, 0.1));
  EXPECT_EQ(r->materials.floor, sim::Materials{}.floor);
  EXPECT_EQ(r->mopboard_height_cm, 10.0);
  EXPECT_DOUBLE_EQ(r->start.heading_rad, std::numbers::pi);
}

TEST(RoomFile, FootprintIsTheCallers) {
  // 30 cm from wall 0, facing +x: the 38 cm wide body clears it, a 70 cm wide one does not.
  const std::string text = R"({"format": "omnihouse.room/1", "name": "narrow", "units": "cm",
    "corners": [[0, 0], [400, 0], [400, 300], [0, 300]], "ceiling_height": 250, "mopboard": {"height": 8},
    "start": {"x": 200, "y": 30, "heading_deg": 0}})";
  EXPECT_TRUE(ParseRoomFile(text, "narrow.json").ok());
  Result<sim::Room> wide = ParseRoomFile(text, "narrow.json", sim::Footprint{44, 70});
  ASSERT_FALSE(wide.ok());
  EXPECT_CONTAINS(wide.error(), "narrow.json: start: expected the 44 x 70 cm footprint");
}

TEST(RoomFile, WriterRefusesWhatTheReaderRefuses) {
  TempDir dir;
  const std::string path = dir.File("bad.json");
  sim::Room room = BoxRoom();
  room.openings[1].bottom_cm = 4;
  Result<bool> w = WriteRoomFile(path, room);
  ASSERT_FALSE(w.ok());
  EXPECT_CONTAINS(w.error(), "cannot write " + path + ": openings[1].bottom: expected a window's bottom");
  EXPECT_FALSE(std::filesystem::exists(path));
  room = BoxRoom();
  room.corners[1].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_CONTAINS(WriteRoomFile(path, room).error(), "cannot write " + path + ": corners[1]: expected finite");
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(RoomFile, BrokenFilesNameTheFileAndTheField) {
  TempDir dir;
  ASSERT_TRUE(WriteRoomFile(dir.File("valid.json"), BoxRoom()).ok());
  const Json valid = *ReadStrictJsonFile(dir.File("valid.json"));
  const std::vector<BrokenCase> cases = {
      {"format", [](Json& j) { j["format"] = "omnihouse.room/3"; }, nullptr,
       {": format: expected one of \"omnihouse.room/1\", \"omnihouse.room/2\", got a string \"omnihouse.room/3\""}},
      {"units", [](Json& j) { j["units"] = "mm"; }, nullptr, {": units: expected \"cm\""}},
      {"no_units", [](Json& j) { j.erase("units"); }, nullptr, {": units: ", "the key is missing"}},
      {"unknown_key", [](Json& j) { j["colour"] = "red"; }, nullptr, {": colour: unknown key"}},
      {"unknown_opening_key", [](Json& j) { j["openings"][1]["glass"] = true; }, nullptr, {": openings[1].glass: unknown key"}},
      {"unknown_material", [](Json& j) { j["materials"]["rug"] = {0.1, 0.1, 0.1}; }, nullptr, {": materials.rug: unknown key"}},
      {"unknown_start_key", [](Json& j) { j["start"]["heading"] = 3; }, nullptr, {": start.heading: unknown key"}},
      {"missing_corners", [](Json& j) { j.erase("corners"); }, nullptr, {": corners: expected", "the key is missing"}},
      {"missing_heading", [](Json& j) { j["start"].erase("heading_deg"); }, nullptr, {": start.heading_deg: ", "the key is missing"}},
      {"missing_mopboard", [](Json& j) { j.erase("mopboard"); }, nullptr, {": mopboard: ", "the key is missing"}},
      {"corner_length", [](Json& j) { j["corners"][2] = {400}; }, nullptr, {": corners[2]: expected a corner [x, y] in cm"}},
      {"corner_string", [](Json& j) { j["corners"][1][0] = "400"; }, nullptr, {": corners[1][0]: expected a finite number"}},
      {"overflow", nullptr, [](std::string& t) { Replace(t, "\"ceiling_height\": 250", "\"ceiling_height\": 1e999"); },
       {": ceiling_height: expected a finite number, got 1e999"}},
      {"opening_type", [](Json& j) { j["openings"][0]["type"] = "hatch"; }, nullptr, {": openings[0].type: expected one of \"door\", \"window\""}},
      {"opening_wall_type", [](Json& j) { j["openings"][0]["wall"] = 1.5; }, nullptr, {": openings[0].wall: expected an integer"}},
      {"albedo_length", [](Json& j) { j["materials"]["wall"] = {0.5}; }, nullptr, {": materials.wall: expected a linear RGB albedo"}},
      // The rules of sim::ValidateRoom, reported at their field.
      {"three_corners", [](Json& j) { j["corners"].erase(3); j.erase("openings"); }, nullptr, {": corners: expected at least 4 corners", "got 3"}},
      {"clockwise", [](Json& j) { j["corners"] = Json::parse("[[0,0],[0,300],[400,300],[400,0]]"); j.erase("openings"); }, nullptr,
       {": corners: expected the corners counter-clockwise"}},
      {"slanted", [](Json& j) { j["corners"][2] = {420, 300}; j.erase("openings"); }, nullptr, {": corners[1]: walls 0 and 1", "perpendicular"}},
      {"zero_length", [](Json& j) { j["corners"].insert(j["corners"].begin() + 1, Json::array({0, 0.25})); }, nullptr,
       {": corners[1]: wall 0", "0.25 cm long"}},
      {"ceiling", [](Json& j) { j["ceiling_height"] = -250; }, nullptr, {": ceiling_height: expected a positive height in cm, got -250"}},
      {"albedo", [](Json& j) { j["materials"]["ceiling"] = {0.9, 0.9, 1.5}; }, nullptr, {": materials.ceiling: expected", "[0.9, 0.9, 1.5]"}},
      {"opening_wall", [](Json& j) { j["openings"][0]["wall"] = 7; }, nullptr, {": openings[0].wall: expected a wall index in [0, 3]"}},
      {"opening_outside", [](Json& j) { j["openings"][0]["offset"] = 350; }, nullptr,
       {": openings[0].width: expected the opening inside wall 2 (400 cm long)"}},
      {"opening_overlap", [](Json& j) { j["openings"][1]["wall"] = 2; j["openings"][1]["offset"] = 100; }, nullptr,
       {": openings[1].offset: overlaps openings[0] on wall 2"}},
      {"door_bottom", [](Json& j) { j["openings"][0]["bottom"] = 1; }, nullptr, {": openings[0].bottom: expected bottom 0"}},
      {"start_outside", [](Json& j) { j["start"]["y"] = -10; }, nullptr, {": start: expected the start position inside the room"}},
      {"start_collides", [](Json& j) { j["start"]["y"] = 10; }, nullptr, {": start: expected the 44 x 38 cm footprint", "wall 0"}},
      {"truncated", nullptr, [](std::string& t) { t.resize(t.find("\"window\"")); }, {"invalid JSON", "in materials"}},
  };
  ASSERT_NO_FATAL_FAILURE(ExpectBrokenFilesFail(dir, valid, cases, [](const std::string& path) { return ReadRoomFile(path); }));
}

}  // namespace
}  // namespace omnihouse::io
