// SPDX-License-Identifier: MIT
#include "omnihouse/io/rig_file.h"

#include <cmath>
#include <filesystem>

#include "omnihouse/io/json_fields.h"
#include "omnihouse/io/table_file.h"

namespace omnihouse::io {
namespace {

constexpr std::string_view kMountNames[] = {"upright", "inverted"};

// The optional "table" of a camera: a path relative to base_dir, or an inline table object.
bool ReadCameraTable(ObjectFields& camera_fields, camera::CameraId id,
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
  *out = std::move(table.table);
  return true;
}

void ReadCamera(ObjectFields& f, camera::CameraId id, const std::string& base_dir, camera::Mount* mount, double* focal_height_cm, double* yaw_rad,
                std::optional<camera::PanoTable>* table) {
  int mount_index = 0;
  if (f.Choice("mount", {kMountNames[0], kMountNames[1]}, &mount_index)) {
    *mount = mount_index == 0 ? camera::Mount::kUpright : camera::Mount::kInverted;
  }
  f.Number("focal_height", focal_height_cm);
  double yaw_deg = 0.0;
  if (f.OptionalNumber("yaw_deg", &yaw_deg)) *yaw_rad = RadiansFromFileDegrees(yaw_deg);
  if (f.Has("mirror")) {
    f.Fail("mirror", "a rig file holds the robot's calibration only (tables, focal heights, yaws); the mirror "
                     "itself is hardware truth, for the simulator's hardware file (omnihouse.hardware/1)");
    return;
  }
  if (!ReadCameraTable(f, id, base_dir, table)) return;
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
  odometry::WheelModel& wheels = file.odometer.wheels;
  vehicle.Number("wheel_diameter", &wheels.wheel_diameter_cm);
  vehicle.OptionalNumber("wheel_base", &wheels.wheel_base_cm);
  if (vehicle.Has("encoder_ticks_per_rev")) vehicle.Int("encoder_ticks_per_rev", &wheels.ticks_per_rev);
  vehicle.Number("l_bias", &rig.l_bias_cm);
  if (vehicle.Finish()) {
    if (const std::string e = file.vehicle.Check(); !e.empty()) vehicle.FailCheck(e);
    else if (const std::string w = wheels.Check(); !w.empty()) vehicle.FailCheck(w);
  }

  ObjectFields cameras = root.Object("cameras");
  ObjectFields lower = cameras.Object("lower");
  ReadCamera(lower, camera::CameraId::kLower, base_dir, &rig.lower_mount,
             &rig.lower_focal_height_cm, &rig.lower_yaw_rad, &file.lower_table);
  ObjectFields upper = cameras.Object("upper");
  ReadCamera(upper, camera::CameraId::kUpper, base_dir, &rig.upper_mount,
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
    odometer->Numbers("drift_coefficients", file.odometer.drift.coeffs, "the drift curve's [a0, a1, a2, a3] (3.34)");
    odometer->OptionalNumber("distance_scale", &wheels.distance_scale);
    // The base's random error between stops, as its calibration or maker gives it; without it the
    // loose guess of odometry::OdometerNoise.
    if (std::optional<ObjectFields> noise = odometer->OptionalObject("noise")) {
      odometry::OdometerNoise& n = file.odometer.noise;
      noise->Number("distance_fraction", &n.distance_fraction);
      noise->Number("distance_floor", &n.distance_floor_cm);
      noise->Number("heading_deg_per_sqrt_m", &n.heading_deg_per_sqrt_m);
      noise->Number("turn_fraction", &n.turn_fraction);
      noise->Number("turn_deg", &n.turn_deg);
      noise->OptionalNumber("distance_scale_sigma", &n.distance_scale_sigma);
      if (noise->Finish()) {
        if (const std::string e = n.Check(); !e.empty()) noise->FailCheck(e);
      }
    }
    if (odometer->Finish()) {
      if (const std::string w = wheels.Check(); !w.empty()) odometer->FailCheck(w);
    }
  }
  root.Finish();
  if (reader.ok()) {
    // The field checks above cover RigOptions::Check(); this keeps the two from drifting apart.
    if (const std::string e = rig.Check(); !e.empty()) reader.Fail("cameras", e);
  }
  if (!reader.ok()) return Result<RigFile>::Error(reader.error());
  return file;
}

Json CameraToJson(camera::Mount mount, double focal_height_cm, double yaw_rad) {
  Json j = Json::object();
  j["mount"] = kMountNames[mount == camera::Mount::kUpright ? 0 : 1];
  j["focal_height"] = focal_height_cm;
  if (yaw_rad != 0.0) j["yaw_deg"] = FileDegreesFromRadians(yaw_rad);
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
                  {"wheel_diameter", file.odometer.wheels.wheel_diameter_cm},
                  {"wheel_base", file.odometer.wheels.wheel_base_cm},
                  {"encoder_ticks_per_rev", file.odometer.wheels.ticks_per_rev},
                  {"l_bias", rig.l_bias_cm}};
  j["cameras"] = {{"lower", CameraToJson(rig.lower_mount, rig.lower_focal_height_cm, rig.lower_yaw_rad)},
                  {"upper", CameraToJson(rig.upper_mount, rig.upper_focal_height_cm, rig.upper_yaw_rad)}};
  const odometry::OdometerNoise& n = file.odometer.noise;
  j["odometer"] = {{"drift_coefficients", file.odometer.drift.coeffs},
                   {"distance_scale", file.odometer.wheels.distance_scale},
                   {"noise",
                    {{"distance_fraction", n.distance_fraction},
                     {"distance_floor", n.distance_floor_cm},
                     {"heading_deg_per_sqrt_m", n.heading_deg_per_sqrt_m},
                     {"turn_fraction", n.turn_fraction},
                     {"turn_deg", n.turn_deg},
                     {"distance_scale_sigma", n.distance_scale_sigma}}}};
  return j;
}

}  // namespace

std::string VehicleBody::Check() const {
  if (!(std::isfinite(length_cm) && length_cm > 0)) return "length must be a positive number of cm";
  if (!(std::isfinite(width_cm) && width_cm > 0)) return "width must be a positive number of cm";
  if (!(std::isfinite(height_cm) && height_cm > 0)) return "height must be a positive number of cm";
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
