// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "omnihouse/camera/pano_table.h"
#include "omnihouse/camera/rig.h"
#include "omnihouse/geometry/result.h"
#include "omnihouse/odometry/wheel_odometry.h"

namespace omnihouse::io {

// The format tag of rig files.
inline constexpr std::string_view kRigFormat = "omnihouse.rig/1";

// The vehicle's body as the robot knows it, for its vehicle mask and the viewer (the thesis'
// robot by default). cm. (Kept in io until a vehicle module owns it.)
struct VehicleBody {
  double length_cm = 44.0;          // along V_y (forward), > 0
  double width_cm = 38.0;           // along V_x, > 0
  double height_cm = 22.0;          // top of the body above the floor, > 0

  // Empty when valid, otherwise the first violated constraint.
  std::string Check() const;
};

// Everything a rig file holds: the robot's calibration, never the hardware itself. The cameras'
// mounting as calibrated (focal heights, yaws), the vehicle's body, the odometer (wheel model and
// drift curve (3.34), nominal until calibrated) and, optionally, each camera's pano-mapping table.
struct RigFile {
  camera::RigOptions rig;  // includes l_bias (the file's vehicle.l_bias)
  VehicleBody vehicle;
  odometry::Odometer odometer;  // the file's vehicle wheel fields and optional odometer block
  std::optional<camera::PanoTable> lower_table;
  std::optional<camera::PanoTable> upper_table;
};

// Where WriteRigFile puts the tables.
enum class TableStorage {
  kInline,        // inside rig.json, as table objects
  kSiblingFiles,  // in <stem>.lower.table.json / <stem>.upper.table.json beside it, by relative path
};

// Reads a rig file, `omnihouse.rig/1` (docs/formats.md), and the table files it refers to (paths
// relative to the rig file's folder). Never throws. Errors name the file, the field as a JSON path
// (e.g. "rig.json: cameras.upper.focal_height: expected a finite number, got a string \"x\"")
// and what was expected: unknown format tag, missing field, wrong type, unknown key, non-finite
// number, a bad mount name, a mirror block (hardware, not calibration), values the options'
// Check() refuses (MH2 <= MH1, ...), a referenced table that cannot be read (its own message
// included) or that belongs to the other camera.
Result<RigFile> ReadRigFile(const std::string& path);
// As ReadRigFile, from text; `source` names it in messages and table paths are relative to
// `base_dir` ("" for the working directory).
Result<RigFile> ParseRigFile(std::string_view text, std::string_view source, const std::string& base_dir);

// Writes `file` so that ReadRigFile reads it back identically (tables to 1e-4 px, as
// WriteTableFile). Refuses, writing nothing, what the reader would refuse. With kSiblingFiles the
// table files are written first, beside `path`. Returns true or the error.
Result<bool> WriteRigFile(const std::string& path, const RigFile& file,
                          TableStorage storage = TableStorage::kSiblingFiles);

// The text of the default rig file: RigFile{} (the physical defaults of DESIGN.md), no tables.
std::string DefaultRigJson();

}  // namespace omnihouse::io
