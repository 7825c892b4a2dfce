// SPDX-License-Identifier: MIT
#include "omnihouse/io/rig_file.h"

#include <cmath>
#include <filesystem>

#include "omnihouse/io/json_fields.h"
#include "omnihouse/io/table_file.h"

namespace omnihouse::io {
namespace {

constexpr std::string_view kMountNames[] = {"upright", "inverted"};

bool ReadMirror(ObjectFields& f, camera::MirrorOptions* out) {
  camera::MirrorOptions m;
  f.Number("a", &m.a_cm);
  f.Number("b", &m.b_cm);
  const bool has_c = f.OptionalNumber("c", &m.c_cm);
  f.Number("focal_px", &m.focal_px);
  f.Number("rim_radius", &m.rim_radius_cm);
  f.Number("min_elevation_deg", &m.min_elevation_deg);
  double center[2] = {0, 0};
  if (f.Numbers("center_px", center, "the image centre [u0, v0] in px")) m.center_px = {center[0], center[1]};
  f.ImageSize("image_size", &m.width_px, &m.height_px);
  if (!f.Finish()) return false;
  const double c = std::hypot(m.a_cm, m.b_cm);
  if (!has_c) {
    m.c_cm = c;
  } else if (!(std::abs(m.c_cm - c) <= 1e-6 * c)) {
    return f.Fail("c", "expected sqrt(a^2 + b^2) = " + FormatNumber(c) + " (the hyperboloid's focal half-distance), got " +
                           FormatNumber(m.c_cm) + "; omit c to have it computed");
  }
  if (const std::string e = m.Check(); !e.empty()) return f.FailCheck(e);
  *out = m;
  return true;
}

// The optional "table" of a camera: a path relative to base_dir, or an inline table object.
bool ReadCameraTable(ObjectFields& camera_fields, camera::CameraId id, const camera::MirrorOptions& mirror,
                     const std::string& base_dir, std::optional<camera::PanoTable>* out) {
  JsonReader& reader = camera_fields.reader();
  const Json* v = camera_fields.GetOptional("table");
  if (v == nullptr) return reader.ok();
  const std::string path = camera_fields.PathOf("table");
  TableFile table;
  std::string where;  // names the table file in consistency errors
  if (v->is_string()) {
    const std::string ref = v->get<std::string>();
    const std::string full = (std::filesystem::path(base_dir) / ref).string();
    Result<TableFile> read = ReadTableFile(full);
    if (!read) return reader.Fail(path, "cannot read the table \"" + ref + "\": " + read.error());
    table = std::move(*read);
    where = " (in " + full + ")";
  } else if (v->is_object()) {
    ObjectFields table_fields(reader, *v, path);
    if (!internal::ReadTableObject(table_fields, &table)) return false;
  } else {
    return reader.Fail(path, "expected a table file's path (a string) or a table object, got " + DescribeJson(*v));
  }
  if (table.camera != id) {
    return reader.Fail(path, std::string("expected the table of the ") + camera::CameraName(id) +
                                 " camera, got one for the " + camera::CameraName(table.camera) + " camera" + where);
  }
  if (table.table.width_px() != mirror.width_px || table.table.height_px() != mirror.height_px) {
    return reader.Fail(path, "expected a table for " + std::to_string(mirror.width_px) + "x" +
                                 std::to_string(mirror.height_px) + " images (the mirror's image_size), got " +
                                 std::to_string(table.table.width_px()) + "x" +
                                 std::to_string(table.table.height_px()) + where);
  }
  *out = std::move(table.table);
  return true;
}

void ReadCamera(ObjectFields& f, camera::CameraId id, const std::string& base_dir, camera::MirrorOptions* mirror,
                camera::Mount* mount, double* focal_height_cm, double* yaw_rad,
                std::optional<camera::PanoTable>* table) {
  int mount_index = 0;
  if (f.Choice("mount", {kMountNames[0], kMountNames[1]}, &mount_index)) {
    *mount = mount_index == 0 ? camera::Mount::kUpright : camera::Mount::kInverted;
  }
  f.Number("focal_height", focal_height_cm);
  double yaw_deg = 0.0;
  if (f.OptionalNumber("yaw_deg", &yaw_deg)) *yaw_rad = RadiansFromFileDegrees(yaw_deg);
  ObjectFields mirror_fields = f.Object("mirror");
  if (!f.reader().ok() || !ReadMirror(mirror_fields, mirror)) return;
  if (!ReadCameraTable(f, id, *mirror, base_dir, table)) return;
  f.Finish();
}

Result<RigFile> ParseRigDocument(const Json& doc, const std::string& source, const std::string& base_dir) {
  JsonReader reader(source);
  ObjectFields root(reader, doc, "");
  RigFile file;
  camera::RigOptions& rig = file.rig;
  if (!root.Tag("format", kRigFormat)) return Result<RigFile>::Error(reader.error());
  root.Tag("units", "cm");

  ObjectFields vehicle = root.Object("vehicle");
  vehicle.Number("length", &file.vehicle.length_cm);
  vehicle.Number("width", &file.vehicle.width_cm);
  vehicle.Number("height", &file.vehicle.height_cm);
  vehicle.Number("wheel_diameter", &file.vehicle.wheel_diameter_cm);
  vehicle.Number("l_bias", &rig.l_bias_cm);
  if (vehicle.Finish()) {
    if (const std::string e = file.vehicle.Check(); !e.empty()) vehicle.FailCheck(e);
  }

  ObjectFields cameras = root.Object("cameras");
  ObjectFields lower = cameras.Object("lower");
  ReadCamera(lower, camera::CameraId::kLower, base_dir, &rig.lower_mirror, &rig.lower_mount,
             &rig.lower_focal_height_cm, &rig.lower_yaw_rad, &file.lower_table);
  ObjectFields upper = cameras.Object("upper");
  ReadCamera(upper, camera::CameraId::kUpper, base_dir, &rig.upper_mirror, &rig.upper_mount,
             &rig.upper_focal_height_cm, &rig.upper_yaw_rad, &file.upper_table);
  cameras.Finish();
  if (reader.ok() && !(rig.lower_focal_height_cm > 0)) {
    lower.Fail("focal_height", "expected a positive height (MH1) in cm, got " + FormatNumber(rig.lower_focal_height_cm));
  }
  if (reader.ok() && !(rig.upper_focal_height_cm > rig.lower_focal_height_cm)) {
    upper.Fail("focal_height", "expected the upper camera's focal point above the lower one's (MH2 > MH1 = " +
                                   FormatNumber(rig.lower_focal_height_cm) + " cm), got " +
                                   FormatNumber(rig.upper_focal_height_cm));
  }

  if (std::optional<ObjectFields> odometer = root.OptionalObject("odometer")) {
    odometer->Numbers("drift_coefficients", file.drift.coeffs, "the drift curve's [a0, a1, a2, a3] (3.34)");
    odometer->Finish();
  }
  root.Finish();
  if (reader.ok()) {
    // The field checks above cover RigOptions::Check(); this keeps the two from drifting apart.
    if (const std::string e = rig.Check(); !e.empty()) reader.Fail("cameras", e);
  }
  if (!reader.ok()) return Result<RigFile>::Error(reader.error());
  return file;
}

Json MirrorToJson(const camera::MirrorOptions& m) {
  Json j = Json::object();
  j["a"] = m.a_cm;
  j["b"] = m.b_cm;
  j["c"] = m.c_cm;
  j["focal_px"] = m.focal_px;
  j["rim_radius"] = m.rim_radius_cm;
  j["min_elevation_deg"] = m.min_elevation_deg;
  j["center_px"] = {m.center_px.x(), m.center_px.y()};
  j["image_size"] = {m.width_px, m.height_px};
  return j;
}

Json CameraToJson(const camera::MirrorOptions& mirror, camera::Mount mount, double focal_height_cm, double yaw_rad) {
  Json j = Json::object();
  j["mount"] = kMountNames[mount == camera::Mount::kUpright ? 0 : 1];
  j["focal_height"] = focal_height_cm;
  if (yaw_rad != 0.0) j["yaw_deg"] = FileDegreesFromRadians(yaw_rad);
  j["mirror"] = MirrorToJson(mirror);
  return j;
}

// The rig without tables.
Json RigToJson(const RigFile& file) {
  const camera::RigOptions& rig = file.rig;
  Json j = Json::object();
  j["format"] = kRigFormat;
  j["units"] = "cm";
  j["vehicle"] = {{"length", file.vehicle.length_cm},
                  {"width", file.vehicle.width_cm},
                  {"height", file.vehicle.height_cm},
                  {"wheel_diameter", file.vehicle.wheel_diameter_cm},
                  {"l_bias", rig.l_bias_cm}};
  j["cameras"] = {{"lower", CameraToJson(rig.lower_mirror, rig.lower_mount, rig.lower_focal_height_cm, rig.lower_yaw_rad)},
                  {"upper", CameraToJson(rig.upper_mirror, rig.upper_mount, rig.upper_focal_height_cm, rig.upper_yaw_rad)}};
  j["odometer"] = {{"drift_coefficients", file.drift.coeffs}};
  return j;
}

}  // namespace

std::string VehicleBody::Check() const {
  if (!(std::isfinite(length_cm) && length_cm > 0)) return "length must be a positive number of cm";
  if (!(std::isfinite(width_cm) && width_cm > 0)) return "width must be a positive number of cm";
  if (!(std::isfinite(height_cm) && height_cm > 0)) return "height must be a positive number of cm";
  if (!(std::isfinite(wheel_diameter_cm) && wheel_diameter_cm > 0)) return "wheel_diameter must be a positive number of cm";
  return {};
}

Result<RigFile> ParseRigFile(std::string_view text, std::string_view source, const std::string& base_dir) {
  return ParseAndRead<RigFile>(text, source, "rig", [&](const Json& doc, const std::string& name) {
    return ParseRigDocument(doc, name, base_dir);
  });
}

Result<RigFile> ReadRigFile(const std::string& path) {
  Result<std::string> text = ReadTextFile(path);
  if (!text) return Result<RigFile>::Error(text.error());
  return ParseRigFile(*text, path, std::filesystem::path(path).parent_path().string());
}

Result<bool> WriteRigFile(const std::string& path, const RigFile& file, TableStorage storage) {
  try {
    const std::filesystem::path rig_path(path);
    const std::string stem = rig_path.stem().string();
    Json doc = RigToJson(file);
    Json inline_doc = doc;
    struct Sibling {
      std::string name;
      Json json;
    };
    std::vector<Sibling> siblings;
    for (camera::CameraId id : {camera::CameraId::kLower, camera::CameraId::kUpper}) {
      const std::optional<camera::PanoTable>& table = id == camera::CameraId::kLower ? file.lower_table : file.upper_table;
      if (!table) continue;
      JsonNode node;
      if (const std::string e = internal::TableToJson(TableFile{id, *table, std::nullopt, ""}, &node); !e.empty()) {
        return Result<bool>::Error("cannot write " + path + ": " + e);
      }
      const char* name = camera::CameraName(id);
      inline_doc["cameras"][name]["table"] = node.value;
      if (storage == TableStorage::kSiblingFiles) {
        const std::string sibling = stem + "." + name + ".table.json";
        doc["cameras"][name]["table"] = sibling;
        siblings.push_back({sibling, std::move(node.value)});
      }
    }
    // Refuse what the reader would refuse: the inline form holds everything the reader checks.
    const std::string inline_text = FormatJson(inline_doc);
    if (Result<RigFile> check = ParseRigFile(inline_text, path, ""); !check) {
      return Result<bool>::Error("cannot write " + check.error());
    }
    for (const Sibling& s : siblings) {
      const std::string e = WriteTextFile((rig_path.parent_path() / s.name).string(), FormatJson(s.json));
      if (!e.empty()) return Result<bool>::Error(e);
    }
    const std::string e = WriteTextFile(path, storage == TableStorage::kInline ? inline_text : FormatJson(doc));
    if (!e.empty()) return Result<bool>::Error(e);
    return true;
  } catch (const std::exception& e) {
    return Result<bool>::Error("cannot write " + path + ": " + e.what());
  }
}

std::string DefaultRigJson() { return FormatJson(RigToJson(RigFile{})); }

}  // namespace omnihouse::io
