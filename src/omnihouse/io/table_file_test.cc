// SPDX-License-Identifier: MIT
#include "omnihouse/io/table_file.h"

#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "omnihouse/io/io_test_support.h"
#include "omnihouse/io/json_fields.h"

namespace omnihouse::io {
namespace {

using namespace testing;  // io_test_support.h

constexpr double kDeg = std::numbers::pi / 180.0;

camera::RadialCamera SmallCamera() {
  camera::RadialCamera cam;
  cam.center_px = {319.25, 240.5};
  cam.radial.rho_center_rad = -0.5;
  cam.radial.rho_scale_rad = 0.7;
  cam.radial.coeffs = {150.0, 60.0, -5.0, 1.0, 0.1, 0.0};
  cam.min_elevation_rad = -65 * kDeg;
  cam.max_elevation_rad = 10 * kDeg;
  cam.width_px = 640;
  cam.height_px = 480;
  return cam;
}

TableFile SmallTableFile() {
  camera::PanoTableOptions options;
  options.azimuth_samples = 36;
  options.elevation_samples = 8;
  options.min_elevation_rad = -65 * kDeg;
  options.max_elevation_rad = 10 * kDeg;
  TableFile file;
  file.camera = camera::CameraId::kUpper;
  file.model = SmallCamera();
  file.table = camera::PanoTable::Build(*file.model, options);
  file.calibration_json = R"({"method":"landmarks","rms_px":0.31,"landmarks":12,"worst":{"id":"L7","px":0.9}})";
  return file;
}

TEST(TableFile, WriteReadRoundTrip) {
  TempDir dir;
  const TableFile file = SmallTableFile();
  const std::string path = dir.File("lower.table.json");
  Result<bool> written = WriteTableFile(path, file);
  ASSERT_TRUE(written.ok()) << written.error();
  Result<TableFile> read = ReadTableFile(path);
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ(read->camera, camera::CameraId::kUpper);
  const camera::PanoTableOptions& o = read->table.options();
  EXPECT_EQ(o.azimuth_samples, 36);
  EXPECT_EQ(o.elevation_samples, 8);
  EXPECT_EQ(o.min_elevation_rad, file.table.options().min_elevation_rad);
  EXPECT_EQ(o.max_elevation_rad, file.table.options().max_elevation_rad);
  EXPECT_EQ(read->table.width_px(), 640);
  EXPECT_EQ(read->table.height_px(), 480);
  ASSERT_EQ(read->table.entries().size(), file.table.entries().size());
  for (size_t k = 0; k < file.table.entries().size(); ++k) {
    EXPECT_LE((read->table.entries()[k] - file.table.entries()[k]).cwiseAbs().maxCoeff(), 0.5e-4 + 1e-12);
  }
  ASSERT_TRUE(read->model.has_value());
  EXPECT_EQ(read->model->center_px, file.model->center_px);
  EXPECT_EQ(read->model->radial.coeffs, file.model->radial.coeffs);
  EXPECT_DOUBLE_EQ(read->model->radial.rho_center_rad, file.model->radial.rho_center_rad);
  EXPECT_DOUBLE_EQ(read->model->radial.rho_scale_rad, file.model->radial.rho_scale_rad);
  EXPECT_EQ(read->model->min_elevation_rad, file.model->min_elevation_rad);
  EXPECT_EQ(read->model->max_elevation_rad, file.model->max_elevation_rad);
  EXPECT_EQ(read->model->stretch, Eigen::Matrix2d::Identity());
  EXPECT_EQ(read->calibration_json, file.calibration_json);  // kept as given, keys in order
  // What was read writes the same file again (the rounding of entries is idempotent).
  const std::string again = dir.File("again.json");
  ASSERT_TRUE(WriteTableFile(again, *read).ok());
  EXPECT_EQ(Slurp(again), Slurp(path));
  EXPECT_CONTAINS(Slurp(path), "\"min_elevation_deg\": -65,");
}

TEST(TableFile, MinimalFileWithoutModelOrCalibration) {
  TempDir dir;
  TableFile file = SmallTableFile();
  file.model.reset();
  file.calibration_json.clear();
  const std::string path = dir.File("t.json");
  ASSERT_TRUE(WriteTableFile(path, file).ok());
  Result<TableFile> read = ReadTableFile(path);
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_FALSE(read->model.has_value());
  EXPECT_TRUE(read->calibration_json.empty());
  EXPECT_EQ(Slurp(path).find("\"model\""), std::string::npos);
}

TEST(TableFile, ModelStretchAndDecenteringRoundTrip) {
  TempDir dir;
  TableFile file = SmallTableFile();
  file.model->stretch << 1.01, 0.002, -0.003, 1.0;
  file.model->tangential = {0.0014, -0.0021};
  file.model->tangential_scale_px = 240.0;
  const std::string path = dir.File("t.json");
  ASSERT_TRUE(WriteTableFile(path, file).ok());
  Result<TableFile> read = ReadTableFile(path);
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ(read->model->stretch, file.model->stretch);
  EXPECT_EQ(read->model->tangential, file.model->tangential);
  EXPECT_EQ(read->model->tangential_scale_px, 240.0);
}

TEST(TableFile, WriterRefusesAnInvalidTableAndWritesNothing) {
  TempDir dir;
  const std::string path = dir.File("t.json");
  Result<bool> w = WriteTableFile(path, TableFile{});  // default table: empty range, no entries
  ASSERT_FALSE(w.ok());
  EXPECT_CONTAINS(w.error(), "cannot write " + path);
  EXPECT_FALSE(std::filesystem::exists(path));
  TableFile bad_calibration = SmallTableFile();
  bad_calibration.calibration_json = "[1, 2]";
  EXPECT_CONTAINS(WriteTableFile(path, bad_calibration).error(), "calibration_json: expected a JSON object");
}

TEST(TableFile, BrokenFilesNameTheFileAndTheField) {
  TempDir dir;
  JsonNode valid;
  ASSERT_EQ(internal::TableToJson(SmallTableFile(), &valid), "");
  const std::vector<BrokenCase> cases = {
      {"format", [](Json& j) { j["format"] = "omnihouse.pano_table/2"; }, nullptr,
       {": format: expected \"omnihouse.pano_table/1\", got a string \"omnihouse.pano_table/2\""}},
      {"no_format", [](Json& j) { j.erase("format"); }, nullptr, {": format: expected", "the key is missing"}},
      {"unknown_key", [](Json& j) { j["colour"] = 1; }, nullptr, {": colour: unknown key"}},
      {"unknown_model_key", [](Json& j) { j["model"]["centre"] = 1; }, nullptr, {": model.centre: unknown key"}},
      {"missing", [](Json& j) { j.erase("azimuth_samples"); }, nullptr,
       {": azimuth_samples: expected an integer, the key is missing"}},
      {"wrong_type", [](Json& j) { j["elevation_samples"] = "8"; }, nullptr,
       {": elevation_samples: expected an integer, got a string \"8\""}},
      {"float_samples", [](Json& j) { j["azimuth_samples"] = 36.5; }, nullptr, {": azimuth_samples: expected an integer"}},
      {"camera", [](Json& j) { j["camera"] = "middle"; }, nullptr, {": camera: expected one of \"lower\", \"upper\""}},
      {"image_size", [](Json& j) { j["image_size"] = {640}; }, nullptr, {": image_size: expected [width, height]"}},
      {"overflow", nullptr, [](std::string& t) { Replace(t, "\"min_elevation_deg\": -65", "\"min_elevation_deg\": -1e999"); },
       {": min_elevation_deg: expected a finite number, got -1e999"}},
      {"too_few_azimuths", [](Json& j) { j["azimuth_samples"] = 20; }, nullptr,
       {": azimuth_samples: azimuth_samples (M) must be >= 36"}},
      {"empty_range", [](Json& j) { j["max_elevation_deg"] = -70; }, nullptr,
       {": min_elevation_deg: min_elevation must be below max_elevation"}},
      {"entries_count", [](Json& j) { j["entries"].erase(j["entries"].size() - 1); }, nullptr,
       {": entries: expected 2 * M * N = 576 numbers", "got 575"}},
      {"entries_string", [](Json& j) { j["entries"][5] = "x"; }, nullptr, {": entries[5]: expected a finite number"}},
      {"entries_fold",  // row 4's entry of azimuth 3 back on row 0's
       [](Json& j) {
         for (int k = 0; k < 2; ++k) j["entries"][2 * (4 * 36 + 3) + k] = j["entries"][2 * 3 + k];
       },
       nullptr, {": entries: expected each azimuth's entries to move steadily", "the rings fold at"}},
      {"model_coefficients", [](Json& j) { j["model"]["coefficients"].erase(0); }, nullptr,
       {": model.coefficients: expected the coefficients", "an array of 6 finite numbers"}},
      {"model_scale", [](Json& j) { j["model"]["rho_scale_deg"] = 0; }, nullptr,
       {": model.rho_scale_deg: expected a positive number of degrees"}},
      {"model_stretch", [](Json& j) { j["model"]["stretch"] = {{1, 0}, {1}}; }, nullptr, {": model.stretch[1]: expected"}},
      {"calibration", [](Json& j) { j["calibration"] = "good"; }, nullptr, {": calibration: expected an object"}},
      {"duplicate_key", nullptr, [](std::string& t) { Replace(t, "\"camera\": \"upper\",", "\"camera\": \"upper\", \"camera\": \"lower\","); },
       {": camera: duplicate key"}},
      {"truncated", nullptr, [](std::string& t) { t.resize(t.find("\"entries\"") + 20); }, {"invalid JSON"}},
      {"not_an_object", [](Json& j) { j = Json::array(); }, nullptr, {": expected an object, got an array"}},
  };
  ASSERT_NO_FATAL_FAILURE(ExpectBrokenFilesFail(dir, valid.value, cases, [](const std::string& path) { return ReadTableFile(path); }));
  EXPECT_CONTAINS(ReadTableFile(dir.File("absent.json")).error(), "absent.json: cannot read the file");
}

}  // namespace
}  // namespace omnihouse::io
