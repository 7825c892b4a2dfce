// SPDX-License-Identifier: MIT
#include "omnihouse/io/table_file.h"

#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "omnihouse/io/json_fields.h"

namespace omnihouse::io {
namespace {

// Entries are written to 1e-4 px: far below any calibration's accuracy, and a third of the size.
double RoundEntry(double px) { return std::round(px * 1e4) / 1e4; }

bool ReadModel(ObjectFields& f, const camera::PanoTableOptions& table_options, int width_px, int height_px,
               camera::RadialCamera* out) {
  camera::RadialCamera model;
  model.width_px = width_px;
  model.height_px = height_px;
  double center[2] = {0, 0};
  f.Numbers("center_px", center, "the image centre [u0, v0] in px");
  model.center_px = {center[0], center[1]};
  double rho_center_deg = 0, rho_scale_deg = 1;
  f.Number("rho_center_deg", &rho_center_deg);
  if (f.Number("rho_scale_deg", &rho_scale_deg) && !(rho_scale_deg > 0)) {
    f.Fail("rho_scale_deg", "expected a positive number of degrees, got " + FormatNumber(rho_scale_deg));
  }
  model.radial.rho_center_rad = RadiansFromFileDegrees(rho_center_deg);
  model.radial.rho_scale_rad = RadiansFromFileDegrees(rho_scale_deg);
  f.Numbers("coefficients", model.radial.coeffs, "the coefficients [c0, ..., c5] of f_r over s");
  // The calibrated range defaults to the table's.
  model.min_elevation_rad = table_options.min_elevation_rad;
  model.max_elevation_rad = table_options.max_elevation_rad;
  double deg = 0;
  if (f.OptionalNumber("min_elevation_deg", &deg)) model.min_elevation_rad = RadiansFromFileDegrees(deg);
  if (f.OptionalNumber("max_elevation_deg", &deg)) model.max_elevation_rad = RadiansFromFileDegrees(deg);
  if (f.reader().ok() && !(model.min_elevation_rad < model.max_elevation_rad)) {
    f.Fail(f.Has("min_elevation_deg") ? "min_elevation_deg" : "", "expected min_elevation_deg below max_elevation_deg");
  }
  if (const Json* s = f.GetOptional("stretch")) {
    const std::string path = f.PathOf("stretch");
    if (const Json* rows = f.reader().Array(*s, path, "[[s00, s01], [s10, s11]]");
        rows != nullptr && rows->size() != 2) {
      f.reader().Fail(path, "expected [[s00, s01], [s10, s11]], got " + DescribeJson(*rows));
    } else if (rows != nullptr) {
      for (int r = 0; r < 2; ++r) {
        double row[2];
        if (f.reader().Numbers((*rows)[r], ElementPath(path, r), row, "a row [s_r0, s_r1]")) {
          model.stretch(r, 0) = row[0];
          model.stretch(r, 1) = row[1];
        }
      }
      if (f.reader().ok() && !(std::abs(model.stretch(0, 0) * model.stretch(1, 1) - model.stretch(0, 1) * model.stretch(1, 0)) > 1e-9)) {
        f.reader().Fail(path, "expected an invertible 2x2 matrix");
      }
    }
  }
  if (const Json* t = f.GetOptional("tangential")) {
    double p[2];
    if (f.reader().Numbers(*t, f.PathOf("tangential"), p, "the decentering terms [p1, p2]")) model.tangential = {p[0], p[1]};
    if (!f.Number("tangential_scale_px", &model.tangential_scale_px)) return false;
    if (!(model.tangential_scale_px > 0)) {
      f.Fail("tangential_scale_px", "expected a positive number of px, got " + FormatNumber(model.tangential_scale_px));
    }
  }
  if (!f.Finish()) return false;
  *out = model;
  return true;
}

}  // namespace

namespace internal {

bool ReadTableObject(ObjectFields& f, TableFile* out) {
  JsonReader& reader = f.reader();
  if (!f.Tag("format", kTableFormat)) return false;
  TableFile file;
  int camera_index = 0;
  if (f.Choice("camera", {"lower", "upper"}, &camera_index)) {
    file.camera = camera_index == 0 ? camera::CameraId::kLower : camera::CameraId::kUpper;
  }
  int width_px = 0, height_px = 0;
  f.ImageSize("image_size", &width_px, &height_px);
  camera::PanoTableOptions options;
  f.Int("azimuth_samples", &options.azimuth_samples);
  f.Int("elevation_samples", &options.elevation_samples);
  double min_deg = 0, max_deg = 0;
  f.Number("min_elevation_deg", &min_deg);
  f.Number("max_elevation_deg", &max_deg);
  options.min_elevation_rad = RadiansFromFileDegrees(min_deg);
  options.max_elevation_rad = RadiansFromFileDegrees(max_deg);
  if (!reader.ok()) return false;
  if (const std::string e = options.Check(); !e.empty()) return f.FailCheck(e);

  if (std::optional<ObjectFields> model_fields = f.OptionalObject("model")) {
    camera::RadialCamera model;
    if (ReadModel(*model_fields, options, width_px, height_px, &model)) file.model = model;
  }
  if (const Json* calibration = f.GetOptional("calibration")) {
    if (!calibration->is_object()) {
      f.Fail("calibration", "expected an object (a free-form calibration summary), got " + DescribeJson(*calibration));
    } else {
      file.calibration_json = calibration->dump(-1, ' ', false, Json::error_handler_t::replace);
    }
  }
  std::vector<double> numbers;
  if (f.NumberList("entries", &numbers)) {
    const size_t m = options.azimuth_samples, n = options.elevation_samples;
    if (numbers.size() != 2 * m * n) {
      f.Fail("entries", "expected 2 * M * N = " + std::to_string(2 * m * n) + " numbers (u, v of each entry; M = " +
                            std::to_string(m) + ", N = " + std::to_string(n) + "), got " +
                            std::to_string(numbers.size()));
    }
  }
  if (!f.Finish()) return false;
  std::vector<Eigen::Vector2d> entries(numbers.size() / 2);
  for (size_t k = 0; k < entries.size(); ++k) entries[k] = {numbers[2 * k], numbers[2 * k + 1]};
  file.table = camera::PanoTable::FromEntries(options, std::move(entries), width_px, height_px);
  if (const std::optional<double> fold = file.table.FirstFoldElevation())
    return f.Fail("entries", "expected each azimuth's entries to move steadily away from (or towards) the table's centre "
                             "as the elevation grows; the rings fold at " +
                                 std::to_string(*fold * 180.0 / std::numbers::pi) + " deg, so the table cannot be inverted");
  *out = std::move(file);
  return true;
}

std::string TableToJson(const TableFile& file, JsonNode* out) {
  const camera::PanoTable& t = file.table;
  const camera::PanoTableOptions& o = t.options();
  Json j = Json::object();
  j["format"] = kTableFormat;
  j["camera"] = camera::CameraName(file.camera);
  j["image_size"] = {t.width_px(), t.height_px()};
  j["azimuth_samples"] = o.azimuth_samples;
  j["elevation_samples"] = o.elevation_samples;
  j["min_elevation_deg"] = FileDegreesFromRadians(o.min_elevation_rad);
  j["max_elevation_deg"] = FileDegreesFromRadians(o.max_elevation_rad);
  if (file.model) {
    const camera::RadialCamera& m = *file.model;
    Json model = Json::object();
    model["center_px"] = {m.center_px.x(), m.center_px.y()};
    model["rho_center_deg"] = FileDegreesFromRadians(m.radial.rho_center_rad);
    model["rho_scale_deg"] = FileDegreesFromRadians(m.radial.rho_scale_rad);
    model["coefficients"] = m.radial.coeffs;
    model["min_elevation_deg"] = FileDegreesFromRadians(m.min_elevation_rad);
    model["max_elevation_deg"] = FileDegreesFromRadians(m.max_elevation_rad);
    if (m.stretch != Eigen::Matrix2d::Identity()) {
      model["stretch"] = {{m.stretch(0, 0), m.stretch(0, 1)}, {m.stretch(1, 0), m.stretch(1, 1)}};
    }
    if (m.tangential != Eigen::Vector2d::Zero()) {
      model["tangential"] = {m.tangential.x(), m.tangential.y()};
      model["tangential_scale_px"] = m.tangential_scale_px;
    }
    j["model"] = std::move(model);
  }
  std::string error;
  if (!file.calibration_json.empty()) {
    Result<Json> calibration = ParseStrictJson(file.calibration_json, "calibration_json");
    if (!calibration) {
      error = calibration.error();
    } else if (!calibration->is_object()) {
      error = "calibration_json: expected a JSON object, got " + DescribeJson(*calibration);
    } else {
      j["calibration"] = std::move(*calibration);
    }
  }
  Json entries = Json::array();
  entries.get_ref<Json::array_t&>().reserve(2 * t.entries().size());
  for (const Eigen::Vector2d& e : t.entries()) {
    entries.push_back(RoundEntry(e.x()));
    entries.push_back(RoundEntry(e.y()));
  }
  j["entries"] = std::move(entries);
  out->value = std::move(j);
  return error;
}

}  // namespace internal

Result<TableFile> ParseTableFile(std::string_view text, std::string_view source) {
  return ParseAndRead<TableFile>(text, source, "table", [](const Json& doc, const std::string& name) -> Result<TableFile> {
    JsonReader reader{name};
    ObjectFields root(reader, doc, "");
    TableFile file;
    if (!internal::ReadTableObject(root, &file)) return Result<TableFile>::Error(reader.error());
    return file;
  });
}

Result<TableFile> ReadTableFile(const std::string& path) {
  Result<std::string> text = ReadTextFile(path);
  if (!text) return Result<TableFile>::Error(text.error());
  return ParseTableFile(*text, path);
}

std::string FormatTableFile(const TableFile& file) {
  JsonNode node;
  (void)internal::TableToJson(file, &node);
  return FormatJson(node.value);
}

Result<bool> WriteTableFile(const std::string& path, const TableFile& file) {
  try {
    JsonNode node;
    if (const std::string e = internal::TableToJson(file, &node); !e.empty()) {
      return Result<bool>::Error("cannot write " + path + ": " + e);
    }
    const std::string text = FormatJson(node.value);
    // Refuse what the reader would refuse, so that every written file reads back.
    if (Result<TableFile> check = ParseTableFile(text, path); !check) {
      return Result<bool>::Error("cannot write " + check.error());
    }
    if (const std::string e = WriteTextFile(path, text); !e.empty()) return Result<bool>::Error(e);
    return true;
  } catch (const std::exception& e) {
    return Result<bool>::Error("cannot write " + path + ": " + e.what());
  }
}

}  // namespace omnihouse::io
