// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "omnihouse/camera/pano_table.h"
#include "omnihouse/camera/radial.h"
#include "omnihouse/camera/rig.h"
#include "omnihouse/geometry/result.h"

namespace omnihouse::io {

// The format tag of pano-mapping table files.
inline constexpr std::string_view kTableFormat = "omnihouse.pano_table/1";

// A pano-mapping table file, `omnihouse.pano_table/1` (docs/formats.md): the table of one camera,
// optionally the radial camera model its entries were built from and a free-form calibration
// summary.
struct TableFile {
  camera::CameraId camera = camera::CameraId::kLower;
  camera::PanoTable table;  // its options hold the elevation range in radians
  // The radial camera of (3.20) the entries came from; its width/height are the table's.
  std::optional<camera::RadialCamera> model;
  // The "calibration" object as compact JSON text, keys in file order; empty when absent.
  std::string calibration_json;
};

// Reads a table file. Never throws. Errors name the file, the field as a JSON path and what was
// expected: unknown format tag, missing field, wrong type, unknown key, non-finite number, table
// options that PanoTableOptions::Check() refuses, entries count != 2 * M * N, a bad model.
Result<TableFile> ReadTableFile(const std::string& path);
// As ReadTableFile, from text; `source` names the input in messages.
Result<TableFile> ParseTableFile(std::string_view text, std::string_view source);

// Writes `file` so that ReadTableFile reads it back; entries are rounded to 4 decimals (1e-4 px),
// all other numbers are written exactly (angles converted to degrees so that they convert back
// exactly where a decimal allows). Refuses, writing nothing, what the reader would refuse.
// Returns true or the error.
Result<bool> WriteTableFile(const std::string& path, const TableFile& file);
// The text WriteTableFile writes (not validated).
std::string FormatTableFile(const TableFile& file);

// For rig_file.cc, which reads and writes tables inline; not for other callers.
class ObjectFields;  // json_fields.h
struct JsonNode;     // json_fields.h
namespace internal {
// Reads the table object that `fields` views, messages naming fields' path; calls fields.Finish().
// False (the error recorded on fields' reader) if it is invalid.
bool ReadTableObject(ObjectFields& fields, TableFile* out);
// The JSON object of a table file. An empty string, or what is wrong (a calibration_json that is
// not a JSON object).
std::string TableToJson(const TableFile& file, JsonNode* out);
}  // namespace internal

}  // namespace omnihouse::io
