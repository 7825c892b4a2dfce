// SPDX-License-Identifier: MIT
#include "omnihouse/io/landmarks_file.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "omnihouse/camera/mirror.h"
#include "omnihouse/io/io_test_support.h"
#include "omnihouse/io/json_fields.h"

namespace omnihouse::io {
namespace {

using namespace testing;  // io_test_support.h

// Eight landmarks in the CCS seen through the default mirror; L0 and L1 lie on one ray.
LandmarksFile CcsLandmarks() {
  const camera::HyperboloidalMirror mirror{camera::MirrorOptions{}};
  LandmarksFile file;
  file.camera = camera::CameraId::kLower;
  const std::vector<Eigen::Vector3d> points = {{60, 20, -35},  {120, 40, -70}, {-80, 30, -20}, {10, -90, -30},
                                               {-50, -50, -10}, {150, 10, 5},  {-30, 100, -60}, {70, -70, -2}};
  for (size_t k = 0; k < points.size(); ++k) {
    const std::optional<Eigen::Vector2d> pixel = mirror.Project(points[k]);
    EXPECT_TRUE(pixel.has_value()) << k;
    std::string id = "L";  // (appended: "L" + to_string trips a GCC 12 -Wrestrict false positive)
    id += std::to_string(k);
    file.landmarks.push_back({id, points[k], pixel.value_or(Eigen::Vector2d(320, 240))});
  }
  return file;
}

TEST(LandmarksFile, CcsRoundTripIsExact) {
  TempDir dir;
  const LandmarksFile file = CcsLandmarks();
  const std::string path = dir.File("lower.landmarks.json");
  Result<bool> w = WriteLandmarksFile(path, file);
  ASSERT_TRUE(w.ok()) << w.error();
  Result<LandmarksFile> r = ReadLandmarksFile(path);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->camera, camera::CameraId::kLower);
  EXPECT_EQ(r->width_px, 640);
  EXPECT_EQ(r->height_px, 480);
  EXPECT_FALSE(r->focal_pair.has_value());
  EXPECT_FALSE(r->focal_height_above_reference_cm.has_value());
  ASSERT_EQ(r->landmarks.size(), file.landmarks.size());
  for (size_t k = 0; k < file.landmarks.size(); ++k) {
    EXPECT_EQ(r->landmarks[k].id, file.landmarks[k].id);
    EXPECT_EQ(r->landmarks[k].p_in_ccs_cm, file.landmarks[k].p_in_ccs_cm);
    EXPECT_EQ(r->landmarks[k].pixel, file.landmarks[k].pixel);
  }
}

TEST(LandmarksFile, AxisFrameIsShiftedIntoTheCcsByTheFocalPair) {
  TempDir dir;
  LandmarksFile file = CcsLandmarks();
  file.focal_pair = std::array<std::string, 2>{"L0", "L1"};
  file.focal_height_above_reference_cm = 12.5;
  const std::string path = dir.File("axis.json");
  Result<bool> w = WriteLandmarksFile(path, file);
  ASSERT_TRUE(w.ok()) << w.error();
  Result<LandmarksFile> r = ReadLandmarksFile(path);
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_TRUE(r->focal_height_above_reference_cm.has_value());
  EXPECT_NEAR(*r->focal_height_above_reference_cm, 12.5, 1e-9);
  EXPECT_EQ(r->focal_pair, file.focal_pair);
  for (size_t k = 0; k < file.landmarks.size(); ++k) {
    EXPECT_LE((r->landmarks[k].p_in_ccs_cm - file.landmarks[k].p_in_ccs_cm).norm(), 1e-9);
  }
}

TEST(LandmarksFile, HandWrittenAxisFile) {
  // (3.12)-(3.13): L1 and L2 on one ray through O_m, 20 cm above O_w: D = 10, 20; H = 15, 10.
  std::string text = R"({"format": "omnihouse.landmarks/1", "camera": "upper", "image_size": [640, 480],
    "frame": "axis", "focal_pair": ["L1", "L2"], "landmarks": [
    {"id": "L1", "position": [10, 0, 15], "pixel": [400.2, 239.5]},
    {"id": "L2", "position": [20, 0, 10], "pixel": [400.7, 239.9]},
    {"id": "L3", "position": [0, 30, 20], "pixel": [319.5, 400]},
    {"id": "L4", "position": [-30, 0, 0], "pixel": [200, 239.5]},
    {"id": "L5", "position": [0, -40, 0], "pixel": [319.5, 100]},
    {"id": "L6", "position": [25, 25, 5], "pixel": [410, 330]}]})";
  Result<LandmarksFile> r = ParseLandmarksFile(text, "hand.json");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->camera, camera::CameraId::kUpper);
  EXPECT_DOUBLE_EQ(*r->focal_height_above_reference_cm, 20.0);
  EXPECT_DOUBLE_EQ(r->landmarks[0].p_in_ccs_cm.z(), -5.0);
  EXPECT_DOUBLE_EQ(r->landmarks[2].p_in_ccs_cm.z(), 0.0);
}

TEST(LandmarksFile, WriterRefusesWhatTheReaderRefuses) {
  TempDir dir;
  LandmarksFile file = CcsLandmarks();
  file.landmarks.resize(4);
  const std::string path = dir.File("few.json");
  Result<bool> w = WriteLandmarksFile(path, file);
  ASSERT_FALSE(w.ok());
  EXPECT_CONTAINS(w.error(), "cannot write " + path + ": landmarks: 4 given, at least 6 needed");
  EXPECT_FALSE(std::filesystem::exists(path));
  // A focal pair not on one ray through O_m cannot give the focal height it claims.
  LandmarksFile off_ray = CcsLandmarks();
  off_ray.focal_pair = std::array<std::string, 2>{"L0", "L1"};
  off_ray.focal_height_above_reference_cm = 12.5;
  off_ray.landmarks[1].p_in_ccs_cm.z() += 3;
  EXPECT_CONTAINS(WriteLandmarksFile(path, off_ray).error(), "focal_pair: the landmarks \"L0\" and \"L1\" give a focal height");
}

TEST(LandmarksFile, BrokenFilesNameTheFileAndTheField) {
  TempDir dir;
  LandmarksFile axis = CcsLandmarks();
  axis.focal_pair = std::array<std::string, 2>{"L0", "L1"};
  axis.focal_height_above_reference_cm = 12.5;
  ASSERT_TRUE(WriteLandmarksFile(dir.File("valid.json"), axis).ok());
  const Json valid = *ReadStrictJsonFile(dir.File("valid.json"));
  const std::vector<BrokenCase> cases = {
      {"format", [](Json& j) { j["format"] = "omnihouse.landmark/1"; }, nullptr,
       {": format: expected \"omnihouse.landmarks/1\", got a string \"omnihouse.landmark/1\""}},
      {"unknown_key", [](Json& j) { j["landmarks"][2]["colour"] = "red"; }, nullptr,
       {": landmarks[2].colour: unknown key; expected only id, position, pixel"}},
      {"missing_pixel", [](Json& j) { j["landmarks"][3].erase("pixel"); }, nullptr,
       {": landmarks[3].pixel: expected the pixel [u, v] in px, the key is missing"}},
      {"pixel_length", [](Json& j) { j["landmarks"][1]["pixel"] = {300}; }, nullptr,
       {": landmarks[1].pixel: expected the pixel [u, v] in px, an array of 2 finite numbers, got an array of 1 element"}},
      {"position_string", [](Json& j) { j["landmarks"][0]["position"][2] = "-35"; }, nullptr,
       {": landmarks[0].position[2]: expected a finite number, got a string \"-35\""}},
      {"id_type", [](Json& j) { j["landmarks"][4]["id"] = 4; }, nullptr, {": landmarks[4].id: expected a string, got the number 4"}},
      {"overflow", nullptr, [](std::string& t) { Replace(t, "\"position\": [", "\"position\": [1e999, "); },
       {": landmarks[0].position[0]: expected a finite number, got 1e999"}},
      {"too_few", [](Json& j) { j["landmarks"].erase(7); j["landmarks"].erase(6); j["landmarks"].erase(5); j["landmarks"].erase(4); },
       nullptr, {": landmarks: 4 given, at least 6 needed"}},
      {"outside", [](Json& j) { j["landmarks"][7]["pixel"] = {640, 12}; }, nullptr,
       {": landmarks[7].pixel: landmark \"L7\" at (640, 12) lies outside the 640x480 image"}},
      {"outside_size", [](Json& j) { j["image_size"] = {320, 240}; }, nullptr, {"lies outside the 320x240 image"}},
      {"duplicate_id", [](Json& j) { j["landmarks"][4]["id"] = "L1"; }, nullptr,
       {": landmarks[4].id: duplicate id \"L1\" (also landmarks[1])"}},
      {"camera", [](Json& j) { j["camera"] = "front"; }, nullptr, {": camera: expected one of \"lower\", \"upper\""}},
      {"frame", [](Json& j) { j["frame"] = "world"; }, nullptr, {": frame: expected one of \"ccs\", \"axis\""}},
      {"no_pair", [](Json& j) { j.erase("focal_pair"); }, nullptr, {": focal_pair: expected the ids of two landmarks", "the key is missing"}},
      {"pair_with_ccs", [](Json& j) { j["frame"] = "ccs"; }, nullptr, {": focal_pair: only allowed with frame \"axis\""}},
      {"pair_unknown", [](Json& j) { j["focal_pair"][1] = "L99"; }, nullptr, {": focal_pair[1]: expected the id of a landmark, no landmark has id \"L99\""}},
      {"pair_same", [](Json& j) { j["focal_pair"][1] = "L0"; }, nullptr, {": focal_pair: expected two different landmarks"}},
      {"pair_pixels", [](Json& j) { j["focal_pair"][1] = "L2"; }, nullptr,
       {": focal_pair: expected two landmarks seen at the same pixel (within 1 px), but \"L0\" is at", "and \"L2\" at"}},
      {"pair_distance", [](Json& j) { j["landmarks"][1]["position"] = {60, 20, 0}; j["landmarks"][1]["pixel"] = j["landmarks"][0]["pixel"]; },
       nullptr, {": focal_pair: expected two landmarks at different distances from the mirror axis"}},
      {"units", [](Json& j) { j["units"] = "m"; }, nullptr, {": units: expected \"cm\""}},
      {"truncated", nullptr, [](std::string& t) { t.resize(t.find("\"L3\"")); }, {"invalid JSON", "in landmarks[3]"}},
  };
  ASSERT_NO_FATAL_FAILURE(ExpectBrokenFilesFail(dir, valid, cases, [](const std::string& path) { return ReadLandmarksFile(path); }));
}

}  // namespace
}  // namespace omnihouse::io
