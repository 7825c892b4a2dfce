// SPDX-License-Identifier: MIT
#include "omnihouse/io/layout_file.h"

#include <filesystem>
#include <limits>

#include <gtest/gtest.h>

#include "omnihouse/io/io_test_support.h"
#include "omnihouse/io/json_fields.h"

namespace omnihouse::io {
namespace {

using namespace testing;  // io_test_support.h
using layout::FloorLayout;
using layout::OpeningEstimate;
using layout::WallEstimate;

// A box-like layout with numbers that are not short decimals in binary, one unknown sigma.
FloorLayout BoxLayout() {
  FloorLayout layout;
  layout.corners = {{0.1, -0.2}, {400.0 / 3.0 + 266, 0.3}, {399.7, 300.0 / 7.0 + 257}, {-0.4, 300.1}};
  layout.walls = {{400.1, 0.4, 812, 0.6}, {299.9, std::nullopt, 500, 0.55}, {400.2, 0.35, 790, 0.61}, {300.05, 1.0 / 3.0, 0, 0}};
  layout.ceiling_height_cm = 249.2;
  layout.ceiling_sigma_cm = 0.1 + 0.2;
  layout.mopboard_height_cm = 8.0 / 3.0 + 5;
  layout.openings = {{OpeningEstimate::Type::kWindow, 1, 80.2, 119.5, 100.4, 179.8, OpeningEstimate::Sigma{0.5, 1.0 / 3.0, 0.25, 0.7}},
                     {OpeningEstimate::Type::kDoor, 2, 60.1, 84.9, 0, 205.3, std::nullopt}};
  layout.perimeter_cm = 1400.25;
  layout.area_cm2 = 120012.345;
  layout.optimizer = "joint";
  return layout;
}

void ExpectSame(const FloorLayout& a, const FloorLayout& b) {
  EXPECT_EQ(a.corners, b.corners);
  EXPECT_EQ(a.problems, b.problems);
  EXPECT_EQ(a.notes, b.notes);
  ASSERT_EQ(a.walls.size(), b.walls.size());
  for (size_t k = 0; k < a.walls.size(); ++k) {
    EXPECT_EQ(a.walls[k].length_cm, b.walls[k].length_cm);
    EXPECT_EQ(a.walls[k].sigma_cm, b.walls[k].sigma_cm);
    EXPECT_EQ(a.walls[k].points, b.walls[k].points);
    EXPECT_EQ(a.walls[k].rms_cm, b.walls[k].rms_cm);
  }
  EXPECT_EQ(a.ceiling_height_cm, b.ceiling_height_cm);
  EXPECT_EQ(a.ceiling_sigma_cm, b.ceiling_sigma_cm);
  EXPECT_EQ(a.mopboard_height_cm, b.mopboard_height_cm);
  ASSERT_EQ(a.openings.size(), b.openings.size());
  for (size_t k = 0; k < a.openings.size(); ++k) {
    EXPECT_EQ(a.openings[k].type, b.openings[k].type);
    EXPECT_EQ(a.openings[k].wall, b.openings[k].wall);
    EXPECT_EQ(a.openings[k].offset_cm, b.openings[k].offset_cm);
    EXPECT_EQ(a.openings[k].width_cm, b.openings[k].width_cm);
    EXPECT_EQ(a.openings[k].bottom_cm, b.openings[k].bottom_cm);
    EXPECT_EQ(a.openings[k].top_cm, b.openings[k].top_cm);
    ASSERT_EQ(a.openings[k].sigma.has_value(), b.openings[k].sigma.has_value());
    if (a.openings[k].sigma) {
      EXPECT_EQ(a.openings[k].sigma->offset_cm, b.openings[k].sigma->offset_cm);
      EXPECT_EQ(a.openings[k].sigma->width_cm, b.openings[k].sigma->width_cm);
      EXPECT_EQ(a.openings[k].sigma->bottom_cm, b.openings[k].sigma->bottom_cm);
      EXPECT_EQ(a.openings[k].sigma->top_cm, b.openings[k].sigma->top_cm);
    }
  }
  EXPECT_EQ(a.perimeter_cm, b.perimeter_cm);
  EXPECT_EQ(a.area_cm2, b.area_cm2);
  EXPECT_EQ(a.optimizer, b.optimizer);
}

TEST(LayoutFile, RoundTripIsExact) {
  TempDir dir;
  const FloorLayout layout = BoxLayout();
  const std::string path = dir.File("layout.json");
  Result<bool> w = WriteLayoutFile(path, layout);
  ASSERT_TRUE(w.ok()) << w.error();
  EXPECT_CONTAINS(Slurp(path), "\"format\": \"omnihouse.layout/1\"");
  EXPECT_CONTAINS(Slurp(path), "\"sigma\": null");
  EXPECT_CONTAINS(Slurp(path), "\"sigma\": {\"offset\": 0.5, \"width\": 0.3333333333333333, \"bottom\": 0.25, \"top\": 0.7}");
  EXPECT_CONTAINS(Slurp(path), "\"ceiling_sigma\": 0.30000000000000004");
  Result<FloorLayout> r = ReadLayoutFile(path);
  ASSERT_TRUE(r.ok()) << r.error();
  ExpectSame(*r, layout);
  // Writing what was read gives the same bytes.
  const std::string again = dir.File("again.json");
  ASSERT_TRUE(WriteLayoutFile(again, *r).ok());
  EXPECT_EQ(Slurp(again), Slurp(path));
}

// Issue 13 §6: an unreliable layout keeps its problems; a layout written before the self-checks
// (no status, no problems) still reads, as one without problems.
TEST(LayoutFile, TheSelfChecksVerdictRoundTrips) {
  TempDir dir;
  FloorLayout layout = BoxLayout();
  layout.problems = {"wall 1: seen along 7 % of its 300 cm (at least 25 %): its length is guessed", "a \"quoted\" one"};
  layout.notes = {"cycle 4 to 5: the walls put the robot 15.0 cm from its odometry"};
  const std::string path = dir.File("layout.json");
  ASSERT_TRUE(WriteLayoutFile(path, layout).ok());
  EXPECT_CONTAINS(Slurp(path), "\"status\": \"unreliable\"");
  Result<FloorLayout> r = ReadLayoutFile(path);
  ASSERT_TRUE(r.ok()) << r.error();
  ExpectSame(*r, layout);
  Json old = *ReadStrictJsonFile(path);
  old.erase("status");
  old.erase("problems");
  old.erase("notes");
  ASSERT_TRUE(WriteTextFile(dir.File("old.json"), old.dump(2)).empty());
  Result<FloorLayout> o = ReadLayoutFile(dir.File("old.json"));
  ASSERT_TRUE(o.ok()) << o.error();
  EXPECT_TRUE(o->problems.empty());
  EXPECT_TRUE(o->notes.empty());
}

TEST(LayoutFile, UnknownCeilingAndNoOpenings) {
  TempDir dir;
  FloorLayout layout = BoxLayout();
  layout.ceiling_height_cm.reset();
  layout.ceiling_sigma_cm.reset();
  layout.mopboard_height_cm.reset();
  layout.openings.clear();
  layout.optimizer = "thesis";
  const std::string path = dir.File("layout.json");
  ASSERT_TRUE(WriteLayoutFile(path, layout).ok());
  EXPECT_CONTAINS(Slurp(path), "\"ceiling_height\": null");
  EXPECT_CONTAINS(Slurp(path), "\"ceiling_sigma\": null");
  EXPECT_CONTAINS(Slurp(path), "\"mopboard_height\": null");
  Result<FloorLayout> r = ReadLayoutFile(path);
  ASSERT_TRUE(r.ok()) << r.error();
  ExpectSame(*r, layout);
}

TEST(LayoutFile, ParsesTheDesignExample) {
  const std::string text = R"({"format": "omnihouse.layout/1", "units": "cm", "frame": "gcs",
    "corners": [[0, 0], [400, 0], [400, 300], [0, 300]],
    "walls": [{"length": 400, "sigma": 0.4, "points": 812, "rms": 0.6}, {"length": 300, "sigma": null, "points": 10, "rms": 0.5},
              {"length": 400, "sigma": 0.4, "points": 812, "rms": 0.6}, {"length": 300, "sigma": 0.4, "points": 812, "rms": 0.6}],
    "ceiling_height": 249.2, "ceiling_sigma": 0.3, "mopboard_height": 8,
    "openings": [{"type": "window", "wall": 0, "offset": 110.2, "width": 99.5, "bottom": 120.4, "top": 189.8,
                  "sigma": {"offset": 0.8, "width": 1.1, "bottom": 0.6, "top": 0.5}},
                 {"type": "door", "wall": 2, "offset": 60, "width": 85, "bottom": 0, "top": 205, "sigma": null}],
    "perimeter": 1400, "area": 120000, "optimizer": "thesis"})";
  Result<FloorLayout> r = ParseLayoutFile(text, "layout.json");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->walls[0].sigma_cm, 0.4);
  EXPECT_FALSE(r->walls[1].sigma_cm.has_value());
  EXPECT_EQ(r->ceiling_height_cm, 249.2);
  EXPECT_EQ(r->ceiling_sigma_cm, 0.3);
  EXPECT_EQ(r->mopboard_height_cm, 8);
  ASSERT_EQ(r->openings.size(), 2u);
  EXPECT_EQ(r->openings[0].type, OpeningEstimate::Type::kWindow);
  ASSERT_TRUE(r->openings[0].sigma.has_value());
  EXPECT_EQ(r->openings[0].sigma->offset_cm, 0.8);
  EXPECT_EQ(r->openings[0].sigma->width_cm, 1.1);
  EXPECT_EQ(r->openings[0].sigma->bottom_cm, 0.6);
  EXPECT_EQ(r->openings[0].sigma->top_cm, 0.5);
  EXPECT_FALSE(r->openings[1].sigma.has_value());
  EXPECT_EQ(r->optimizer, "thesis");
}

TEST(LayoutFile, WriterRefusesWhatTheReaderRefuses) {
  TempDir dir;
  const std::string path = dir.File("bad.json");
  FloorLayout layout = BoxLayout();
  layout.walls.pop_back();
  EXPECT_CONTAINS(WriteLayoutFile(path, layout).error(), "cannot write " + path + ": walls: expected one wall per corner (4), got 3");
  layout = BoxLayout();
  layout.openings[0].wall = 4;
  EXPECT_CONTAINS(WriteLayoutFile(path, layout).error(), "cannot write " + path + ": openings[0].wall: expected a wall index in [0, 3]");
  layout = BoxLayout();
  layout.walls[2].sigma_cm = std::numeric_limits<double>::quiet_NaN();
  EXPECT_CONTAINS(WriteLayoutFile(path, layout).error(), "cannot write " + path + ": walls[2].sigma: expected a finite number");
  layout = BoxLayout();
  layout.corners[1].y() = std::numeric_limits<double>::infinity();
  EXPECT_CONTAINS(WriteLayoutFile(path, layout).error(), "cannot write " + path + ": corners[1][1]: expected a finite number");
  layout = BoxLayout();
  layout.openings[0].sigma->bottom_cm = std::numeric_limits<double>::quiet_NaN();
  EXPECT_CONTAINS(WriteLayoutFile(path, layout).error(), "cannot write " + path + ": openings[0].sigma.bottom: expected a finite number");
  layout = BoxLayout();
  layout.openings[0].sigma->width_cm = -0.5;
  EXPECT_CONTAINS(WriteLayoutFile(path, layout).error(), "cannot write " + path + ": openings[0].sigma.width: expected a non-negative");
  layout = BoxLayout();
  layout.ceiling_sigma_cm = std::numeric_limits<double>::infinity();
  EXPECT_CONTAINS(WriteLayoutFile(path, layout).error(), "cannot write " + path + ": ceiling_sigma: expected a finite number");
  layout = BoxLayout();
  layout.mopboard_height_cm = 0;
  EXPECT_CONTAINS(WriteLayoutFile(path, layout).error(), "cannot write " + path + ": mopboard_height: expected a positive height");
  layout = BoxLayout();
  layout.optimizer = "";
  EXPECT_CONTAINS(WriteLayoutFile(path, layout).error(), "cannot write " + path + ": optimizer: expected one of \"thesis\", \"joint\"");
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(LayoutFile, BrokenFilesNameTheFileAndTheField) {
  TempDir dir;
  ASSERT_TRUE(WriteLayoutFile(dir.File("valid.json"), BoxLayout()).ok());
  const Json valid = *ReadStrictJsonFile(dir.File("valid.json"));
  const std::vector<BrokenCase> cases = {
      {"format", [](Json& j) { j["format"] = "omnihouse.layout/2"; }, nullptr,
       {": format: expected \"omnihouse.layout/1\", got a string \"omnihouse.layout/2\""}},
      {"units", [](Json& j) { j["units"] = "mm"; }, nullptr, {": units: expected \"cm\""}},
      {"frame", [](Json& j) { j["frame"] = "room"; }, nullptr, {": frame: expected \"gcs\""}},
      {"unknown_key", [](Json& j) { j["colour"] = "red"; }, nullptr, {": colour: unknown key"}},
      {"unknown_wall_key", [](Json& j) { j["walls"][1]["angle"] = 3; }, nullptr, {": walls[1].angle: unknown key"}},
      {"unknown_opening_key", [](Json& j) { j["openings"][1]["glass"] = true; }, nullptr, {": openings[1].glass: unknown key"}},
      {"missing_walls", [](Json& j) { j.erase("walls"); }, nullptr, {": walls: expected", "the key is missing"}},
      {"missing_sigma", [](Json& j) { j["walls"][0].erase("sigma"); }, nullptr, {": walls[0].sigma: expected a finite number or null, the key is missing"}},
      {"missing_ceiling", [](Json& j) { j.erase("ceiling_height"); }, nullptr, {": ceiling_height: expected a finite number or null"}},
      {"missing_optimizer", [](Json& j) { j.erase("optimizer"); }, nullptr, {": optimizer: expected one of", "the key is missing"}},
      {"status_unknown", [](Json& j) { j["status"] = "fine"; }, nullptr, {": status: expected one of \"reliable\", \"unreliable\""}},
      {"note_not_a_string", [](Json& j) { j["notes"] = Json::array({3}); }, nullptr, {": notes[0]: expected a string"}},
      {"status_without_problems", [](Json& j) { j["status"] = "unreliable"; }, nullptr,
       {": problems: expected at least one problem with \"status\": \"unreliable\", got none"}},
      {"problems_without_status", [](Json& j) { j["problems"] = {"wall 0: odd"}; }, nullptr,
       {": problems: expected none with \"status\": \"reliable\", got 1"}},
      {"problem_number", [](Json& j) { j["status"] = "unreliable"; j["problems"] = {3}; }, nullptr, {": problems[0]: expected a string"}},
      {"corner_length", [](Json& j) { j["corners"][2] = {400}; }, nullptr, {": corners[2]: expected a corner [x, y] in cm"}},
      {"corner_string", [](Json& j) { j["corners"][1][0] = "400"; }, nullptr, {": corners[1][0]: expected a finite number"}},
      {"two_corners", [](Json& j) { j["corners"].erase(3); j["corners"].erase(2); }, nullptr, {": corners: expected at least 3 corners, got 2"}},
      {"walls_count", [](Json& j) { j["walls"].erase(3); }, nullptr, {": walls: expected one wall per corner (4), got 3"}},
      {"sigma_string", [](Json& j) { j["walls"][2]["sigma"] = "0.4"; }, nullptr, {": walls[2].sigma: expected a finite number or null, got a string"}},
      {"sigma_negative", [](Json& j) { j["walls"][2]["sigma"] = -1; }, nullptr, {": walls[2].sigma: expected a non-negative", "got -1"}},
      {"length_null", [](Json& j) { j["walls"][0]["length"] = nullptr; }, nullptr, {": walls[0].length: expected a finite number, got null"}},
      {"points_fraction", [](Json& j) { j["walls"][0]["points"] = 1.5; }, nullptr, {": walls[0].points: expected an integer"}},
      {"points_negative", [](Json& j) { j["walls"][0]["points"] = -3; }, nullptr, {": walls[0].points: expected a non-negative point count, got -3"}},
      {"ceiling_string", [](Json& j) { j["ceiling_height"] = "250"; }, nullptr, {": ceiling_height: expected a finite number or null, got a string"}},
      {"ceiling_zero", [](Json& j) { j["ceiling_height"] = 0; }, nullptr, {": ceiling_height: expected a positive height in cm or null, got 0"}},
      {"overflow", nullptr, [](std::string& t) { Replace(t, "\"ceiling_height\": 249.2", "\"ceiling_height\": 1e999"); },
       {": ceiling_height: expected a finite number, got 1e999"}},
      {"opening_type", [](Json& j) { j["openings"][0]["type"] = "hatch"; }, nullptr, {": openings[0].type: expected one of \"door\", \"window\""}},
      {"opening_wall", [](Json& j) { j["openings"][1]["wall"] = 4; }, nullptr, {": openings[1].wall: expected a wall index in [0, 3], got 4"}},
      {"opening_wall_negative", [](Json& j) { j["openings"][0]["wall"] = -1; }, nullptr, {": openings[0].wall: expected a wall index in [0, 3], got -1"}},
      {"missing_ceiling_sigma", [](Json& j) { j.erase("ceiling_sigma"); }, nullptr, {": ceiling_sigma: expected a finite number or null, the key is missing"}},
      {"missing_mopboard", [](Json& j) { j.erase("mopboard_height"); }, nullptr, {": mopboard_height: expected a finite number or null, the key is missing"}},
      {"ceiling_sigma_negative", [](Json& j) { j["ceiling_sigma"] = -0.1; }, nullptr, {": ceiling_sigma: expected a non-negative", "got -0.1"}},
      {"ceiling_sigma_string", [](Json& j) { j["ceiling_sigma"] = "0.3"; }, nullptr, {": ceiling_sigma: expected a finite number or null, got a string"}},
      {"mopboard_zero", [](Json& j) { j["mopboard_height"] = 0; }, nullptr, {": mopboard_height: expected a positive height in cm or null, got 0"}},
      {"mopboard_bool", [](Json& j) { j["mopboard_height"] = true; }, nullptr, {": mopboard_height: expected a finite number or null, got"}},
      {"missing_opening_sigma", [](Json& j) { j["openings"][1].erase("sigma"); }, nullptr, {": openings[1].sigma: expected an object", "or null, the key is missing"}},
      {"opening_sigma_number", [](Json& j) { j["openings"][0]["sigma"] = 0.5; }, nullptr, {": openings[0].sigma: expected an object {\"offset\", \"width\", \"bottom\", \"top\"}", "got the number 0.5"}},
      {"opening_sigma_missing_top", [](Json& j) { j["openings"][0]["sigma"].erase("top"); }, nullptr, {": openings[0].sigma.top: expected a finite number, the key is missing"}},
      {"opening_sigma_unknown", [](Json& j) { j["openings"][0]["sigma"]["depth"] = 1; }, nullptr, {": openings[0].sigma.depth: unknown key"}},
      {"opening_sigma_negative", [](Json& j) { j["openings"][0]["sigma"]["offset"] = -2; }, nullptr, {": openings[0].sigma.offset: expected a non-negative 1-sigma offset uncertainty in cm, got -2"}},
      {"opening_sigma_null_width", [](Json& j) { j["openings"][0]["sigma"]["width"] = nullptr; }, nullptr, {": openings[0].sigma.width: expected a finite number, got null"}},
      {"perimeter_negative", [](Json& j) { j["perimeter"] = -5; }, nullptr, {": perimeter: expected a non-negative perimeter in cm, got -5"}},
      {"optimizer", [](Json& j) { j["optimizer"] = "magic"; }, nullptr, {": optimizer: expected one of \"thesis\", \"joint\", got a string \"magic\""}},
      {"truncated", nullptr, [](std::string& t) { t.resize(t.find("\"door\"")); }, {"invalid JSON", "in openings[1]"}},
  };
  ASSERT_NO_FATAL_FAILURE(ExpectBrokenFilesFail(dir, valid, cases, [](const std::string& path) { return ReadLayoutFile(path); }));
}

}  // namespace
}  // namespace omnihouse::io
