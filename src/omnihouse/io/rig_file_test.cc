// SPDX-License-Identifier: MIT
#include "omnihouse/io/rig_file.h"

#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "omnihouse/io/io_test_support.h"
#include "omnihouse/io/json_fields.h"
#include "omnihouse/io/table_file.h"

namespace omnihouse::io {
namespace {

using namespace testing;  // io_test_support.h

constexpr double kDeg = std::numbers::pi / 180.0;

// A small table (36 x 8) for a camera with image radius 90..210 px over its range.
camera::PanoTable SmallTable(double min_deg, double max_deg) {
  camera::RadialCamera cam;
  cam.center_px = {319.5, 239.5};
  cam.radial.rho_center_rad = 0.5 * (min_deg + max_deg) * kDeg;
  cam.radial.rho_scale_rad = 0.5 * (max_deg - min_deg) * kDeg;
  cam.radial.coeffs = {150.0, 60.0, -2.0, 0.5, 0.0, 0.0};
  cam.width_px = 640;
  cam.height_px = 480;
  camera::PanoTableOptions options;
  options.azimuth_samples = 36;
  options.elevation_samples = 8;
  options.min_elevation_rad = min_deg * kDeg;
  options.max_elevation_rad = max_deg * kDeg;
  return camera::PanoTable::Build(cam, options);
}

void ExpectSameRig(const RigFile& a, const RigFile& b) {
  EXPECT_EQ(a.rig.lower_focal_height_cm, b.rig.lower_focal_height_cm);
  EXPECT_EQ(a.rig.upper_focal_height_cm, b.rig.upper_focal_height_cm);
  EXPECT_EQ(a.rig.lower_mount, b.rig.lower_mount);
  EXPECT_EQ(a.rig.upper_mount, b.rig.upper_mount);
  EXPECT_EQ(a.rig.l_bias_cm, b.rig.l_bias_cm);
  EXPECT_EQ(a.vehicle.length_cm, b.vehicle.length_cm);
  EXPECT_EQ(a.vehicle.width_cm, b.vehicle.width_cm);
  EXPECT_EQ(a.vehicle.height_cm, b.vehicle.height_cm);
  EXPECT_EQ(a.odometer.wheels.wheel_diameter_cm, b.odometer.wheels.wheel_diameter_cm);
  EXPECT_EQ(a.odometer.wheels.wheel_base_cm, b.odometer.wheels.wheel_base_cm);
  EXPECT_EQ(a.odometer.wheels.ticks_per_rev, b.odometer.wheels.ticks_per_rev);
  EXPECT_EQ(a.odometer.wheels.distance_scale, b.odometer.wheels.distance_scale);
  EXPECT_EQ(a.odometer.drift.coeffs, b.odometer.drift.coeffs);
  EXPECT_EQ(a.odometer.noise.distance_fraction, b.odometer.noise.distance_fraction);
  EXPECT_EQ(a.odometer.noise.distance_floor_cm, b.odometer.noise.distance_floor_cm);
  EXPECT_EQ(a.odometer.noise.heading_deg_per_sqrt_m, b.odometer.noise.heading_deg_per_sqrt_m);
  EXPECT_EQ(a.odometer.noise.turn_fraction, b.odometer.noise.turn_fraction);
  EXPECT_EQ(a.odometer.noise.turn_deg, b.odometer.noise.turn_deg);
  EXPECT_EQ(a.odometer.noise.distance_scale_sigma, b.odometer.noise.distance_scale_sigma);
  EXPECT_NEAR(a.rig.lower_yaw_rad, b.rig.lower_yaw_rad, 1e-15);
  EXPECT_NEAR(a.rig.upper_yaw_rad, b.rig.upper_yaw_rad, 1e-15);
  EXPECT_EQ(a.lower_table.has_value(), b.lower_table.has_value());
  EXPECT_EQ(a.upper_table.has_value(), b.upper_table.has_value());
}

void ExpectTablesClose(const camera::PanoTable& a, const camera::PanoTable& b) {
  EXPECT_EQ(a.options().azimuth_samples, b.options().azimuth_samples);
  EXPECT_EQ(a.options().elevation_samples, b.options().elevation_samples);
  EXPECT_EQ(a.options().min_elevation_rad, b.options().min_elevation_rad);
  EXPECT_EQ(a.options().max_elevation_rad, b.options().max_elevation_rad);
  ASSERT_EQ(a.entries().size(), b.entries().size());
  for (size_t k = 0; k < a.entries().size(); ++k) {
    EXPECT_LE((a.entries()[k] - b.entries()[k]).cwiseAbs().maxCoeff(), 0.5e-4 + 1e-12);
  }
}

RigFile SampleRig() {
  RigFile file;
  file.rig.upper_focal_height_cm = 57.3;
  file.rig.l_bias_cm = -2.5;
  file.rig.upper_yaw_rad = 0.25;
  file.odometer.wheels.wheel_diameter_cm = 18.5;
  file.odometer.wheels.wheel_base_cm = 32.5;
  file.odometer.wheels.ticks_per_rev = 2048;
  file.odometer.wheels.distance_scale = 1.004;
  file.odometer.drift.coeffs = {0.0, -0.002, 0.0004, -1.4e-6};
  file.odometer.noise = {0.004, 0.15, 0.25, 0.006, 0.05, 0.0012};
  file.lower_table = SmallTable(-65, 10);
  file.upper_table = SmallTable(-10, 65);
  return file;
}

TEST(RigFile, DefaultRigJsonReadsAsTheDefaults) {
  const std::string text = DefaultRigJson();
  Result<RigFile> r = ParseRigFile(text, "rig.json", "");
  ASSERT_TRUE(r.ok()) << r.error() << "\n" << text;
  ExpectSameRig(*r, RigFile{});
  EXPECT_CONTAINS(text, "\"format\": \"omnihouse.rig/1\"");
  EXPECT_CONTAINS(text, "\"mount\": \"inverted\"");
  EXPECT_CONTAINS(text, "\"length\": 44");
}

TEST(RigFile, RoundTripWithSiblingTables) {
  TempDir dir;
  const RigFile file = SampleRig();
  const std::string path = dir.File("myrig.json");
  Result<bool> w = WriteRigFile(path, file, TableStorage::kSiblingFiles);
  ASSERT_TRUE(w.ok()) << w.error();
  EXPECT_TRUE(std::filesystem::exists(dir.File("myrig.lower.table.json")));
  EXPECT_TRUE(std::filesystem::exists(dir.File("myrig.upper.table.json")));
  EXPECT_CONTAINS(Slurp(path), "\"table\": \"myrig.lower.table.json\"");
  EXPECT_CONTAINS(Slurp(path), "\"yaw_deg\": 14.32394");
  // The tables are plain table files.
  Result<TableFile> lower = ReadTableFile(dir.File("myrig.lower.table.json"));
  ASSERT_TRUE(lower.ok()) << lower.error();
  EXPECT_EQ(lower->camera, camera::CameraId::kLower);

  Result<RigFile> r = ReadRigFile(path);
  ASSERT_TRUE(r.ok()) << r.error();
  ExpectSameRig(*r, file);
  ExpectTablesClose(*r->lower_table, *file.lower_table);
  ExpectTablesClose(*r->upper_table, *file.upper_table);

  // What was read writes the same files again.
  const std::string again = dir.File("again.json");
  ASSERT_TRUE(WriteRigFile(again, *r, TableStorage::kSiblingFiles).ok());
  EXPECT_EQ(Slurp(dir.File("again.lower.table.json")), Slurp(dir.File("myrig.lower.table.json")));
}

TEST(RigFile, RoundTripWithInlineTables) {
  TempDir dir;
  const RigFile file = SampleRig();
  const std::string path = dir.File("rig.json");
  ASSERT_TRUE(WriteRigFile(path, file, TableStorage::kInline).ok());
  EXPECT_FALSE(std::filesystem::exists(dir.File("rig.lower.table.json")));
  Result<RigFile> r = ReadRigFile(path);
  ASSERT_TRUE(r.ok()) << r.error();
  ExpectSameRig(*r, file);
  ExpectTablesClose(*r->upper_table, *file.upper_table);
}

TEST(RigFile, TablePathIsRelativeToTheRigFile) {
  TempDir dir;
  std::filesystem::create_directories(dir.File("sub/tables"));
  TableFile table{camera::CameraId::kLower, SmallTable(-65, 10), std::nullopt, ""};
  ASSERT_TRUE(WriteTableFile(dir.File("sub/tables/low.json"), table).ok());
  Json doc = *ParseStrictJson(DefaultRigJson(), "rig.json");
  doc["cameras"]["lower"]["table"] = "tables/low.json";
  Spit(dir.File("sub/rig.json"), FormatJson(doc));
  Result<RigFile> r = ReadRigFile(dir.File("sub/rig.json"));
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_TRUE(r->lower_table.has_value());
  EXPECT_FALSE(r->upper_table.has_value());
}

TEST(RigFile, AMirrorBlockIsRefused) {
  // A rig file is calibration: the mirror belongs to the hardware (omnihouse.hardware/1).
  Result<Json> doc = ParseStrictJson(DefaultRigJson(), "rig.json");
  ASSERT_TRUE(doc.ok());
  (*doc)["cameras"]["lower"]["mirror"] = {{"a", 2.8}};
  Result<RigFile> r = ParseRigFile(FormatJson(*doc), "rig.json", "");
  ASSERT_FALSE(r.ok());
  EXPECT_CONTAINS(r.error(), "rig.json: cameras.lower.mirror: a rig file holds the robot's calibration only");
  EXPECT_CONTAINS(r.error(), "omnihouse.hardware/1");
}

TEST(RigFile, WriterRefusesAnInvalidRigAndWritesNothing) {
  TempDir dir;
  RigFile file;
  file.rig.upper_focal_height_cm = 30;
  const std::string path = dir.File("rig.json");
  Result<bool> w = WriteRigFile(path, file);
  ASSERT_FALSE(w.ok());
  EXPECT_CONTAINS(w.error(), "cannot write " + path + ": cameras.upper.focal_height");
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(RigFile, BrokenFilesNameTheFileAndTheField) {
  TempDir dir;
  // Tables referenced by some cases.
  ASSERT_TRUE(WriteTableFile(dir.File("upper_table.json"),
                             TableFile{camera::CameraId::kUpper, SmallTable(-10, 65), std::nullopt, ""}).ok());
  std::string broken_table = Slurp(dir.File("upper_table.json"));
  Replace(broken_table, "\"azimuth_samples\": 36", "\"azimuth_samples\": 37");
  Spit(dir.File("broken_table.json"), broken_table);

  const Json valid = *ParseStrictJson(DefaultRigJson(), "rig.json");
  const std::vector<BrokenCase> cases = {
      {"format", [](Json& j) { j["format"] = "omnihouse.rig/2"; }, nullptr,
       {": format: expected \"omnihouse.rig/1\", got a string \"omnihouse.rig/2\""}},
      {"units", [](Json& j) { j["units"] = "mm"; }, nullptr, {": units: expected \"cm\""}},
      {"unknown_key", [](Json& j) { j["cameras"]["lower"]["d"] = 1; }, nullptr,
       {": cameras.lower.d: unknown key; expected only mount, focal_height, yaw_deg, table"}},
      {"wrong_type", [](Json& j) { j["cameras"]["upper"]["focal_height"] = "55"; }, nullptr,
       {": cameras.upper.focal_height: expected a finite number, got a string \"55\""}},
      {"overflow", nullptr,
       [](std::string& t) { Replace(t, "\"focal_height\": 55", "\"focal_height\": 1e999"); },
       {": cameras.upper.focal_height: expected a finite number, got 1e999"}},
      {"wheel_base", [](Json& j) { j["vehicle"]["wheel_base"] = -3; }, nullptr, {": vehicle.wheel_base: wheel_base must be positive"}},
      {"distance_scale", [](Json& j) { j["odometer"]["distance_scale"] = 7; }, nullptr,
       {": odometer.distance_scale: distance_scale must be in (0.5, 2)"}},
      {"noise_range", [](Json& j) { j["odometer"]["noise"]["heading_deg_per_sqrt_m"] = -0.1; }, nullptr,
       {": odometer.noise.heading_deg_per_sqrt_m: heading_deg_per_sqrt_m must be in [0, 30]"}},
      {"scale_sigma_range", [](Json& j) { j["odometer"]["noise"]["distance_scale_sigma"] = 0.5; }, nullptr,
       {": odometer.noise.distance_scale_sigma: distance_scale_sigma must be in [0, 0.5)"}},
      {"noise_missing", [](Json& j) { j["odometer"]["noise"].erase("turn_deg"); }, nullptr,
       {": odometer.noise.turn_deg: expected a finite number, the key is missing"}},
      {"unknown_camera", [](Json& j) { j["cameras"]["middle"] = Json::object(); }, nullptr, {": cameras.middle: unknown key"}},
      {"missing", [](Json& j) { j["vehicle"].erase("length"); }, nullptr,
       {": vehicle.length: expected a finite number, the key is missing"}},
      {"missing_camera", [](Json& j) { j["cameras"].erase("upper"); }, nullptr,
       {": cameras.upper: expected an object, the key is missing"}},
      {"mount", [](Json& j) { j["cameras"]["lower"]["mount"] = "sideways"; }, nullptr,
       {": cameras.lower.mount: expected one of \"upright\", \"inverted\", got a string \"sideways\""}},
      {"mh2_below_mh1", [](Json& j) { j["cameras"]["upper"]["focal_height"] = 30; }, nullptr,
       {": cameras.upper.focal_height: expected the upper camera's focal point above the lower one's (MH2 > MH1 = 35 cm), got 30"}},
      {"mh1_negative", [](Json& j) { j["cameras"]["lower"]["focal_height"] = -1; }, nullptr,
       {": cameras.lower.focal_height: expected a positive height"}},
      {"vehicle", [](Json& j) { j["vehicle"]["width"] = 0; }, nullptr, {": vehicle.width: width must be a positive"}},
      {"drift", [](Json& j) { j["odometer"]["drift_coefficients"] = {1, 2, 3}; }, nullptr,
       {": odometer.drift_coefficients: expected the drift curve's [a0, a1, a2, a3]"}},
      {"missing_table", [](Json& j) { j["cameras"]["lower"]["table"] = "nope.json"; }, nullptr,
       {": cameras.lower.table: cannot read the table \"nope.json\"", "nope.json: cannot read the file"}},
      {"table_wrong_camera", [](Json& j) { j["cameras"]["lower"]["table"] = "upper_table.json"; }, nullptr,
       {": cameras.lower.table: expected the table of the lower camera, got one for the upper camera"}},
      {"table_broken", [](Json& j) { j["cameras"]["upper"]["table"] = "broken_table.json"; }, nullptr,
       {": cameras.upper.table: cannot read the table", "broken_table.json: entries: expected 2 * M * N = 592"}},
      {"table_type", [](Json& j) { j["cameras"]["upper"]["table"] = 5; }, nullptr,
       {": cameras.upper.table: expected a table file's path (a string) or a table object"}},
      {"inline_table_broken", [](Json& j) { j["cameras"]["upper"]["table"] = {{"format", "omnihouse.pano_table/1"}}; },
       nullptr, {": cameras.upper.table.camera: expected one of"}},
      {"truncated", nullptr, [](std::string& t) { t.resize(t.find("\"upper\"")); }, {"invalid JSON", "in cameras"}},
  };
  ASSERT_NO_FATAL_FAILURE(ExpectBrokenFilesFail(dir, valid, cases, [](const std::string& path) { return ReadRigFile(path); }));
  EXPECT_CONTAINS(ReadRigFile(dir.File("none.json")).error(), "none.json: cannot read the file");
}

}  // namespace
}  // namespace omnihouse::io
