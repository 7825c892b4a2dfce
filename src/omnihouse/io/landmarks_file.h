// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "omnihouse/camera/landmark_calibration.h"
#include "omnihouse/camera/rig.h"
#include "omnihouse/geometry/result.h"

namespace omnihouse::io {

// The format tag of landmark files.
inline constexpr std::string_view kLandmarksFormat = "omnihouse.landmarks/1";

// The landmark learning input of §3.2.2 for one camera, `omnihouse.landmarks/1` (docs/formats.md).
struct LandmarksFile {
  camera::CameraId camera = camera::CameraId::kLower;
  int width_px = 640;  // the image size the pixels refer to
  int height_px = 480;
  // File order; positions already in the CCS (relative to the focal point O_m), cm.
  std::vector<camera::Landmark> landmarks;
  // Frame "axis" only: the ids of the two landmarks on one ray that fixed O_m by (3.12)-(3.13),
  // and O_m's height above the reference point O_w they gave (subtracted from every z), cm.
  std::optional<std::array<std::string, 2>> focal_pair;
  std::optional<double> focal_height_above_reference_cm;
};

// Reads a landmark file. With frame "axis" the positions are given relative to a reference point
// O_w on the mirror axis (the CCS's axes, origin moved down the axis); the reader finds O_m's
// height above O_w from the focal pair by camera::FocalPointHeight and shifts every z into the
// CCS. Never throws. Errors name the file, the field as a JSON path and what was expected: unknown
// format tag, missing field, wrong type, unknown key, non-finite number, fewer landmarks than
// LandmarkCalibrationOptions::min_landmarks, a pixel outside image_size (naming the landmark's id
// and index), duplicate or empty ids, a focal pair that is missing, names unknown ids, or whose
// pixels differ by more than 1 px or whose distances from the axis are equal.
Result<LandmarksFile> ReadLandmarksFile(const std::string& path);
// As ReadLandmarksFile, from text; `source` names the input in messages.
Result<LandmarksFile> ParseLandmarksFile(std::string_view text, std::string_view source);

// Writes `file` so that ReadLandmarksFile reads it back: in frame "axis" (z + the focal height,
// so the positions read back to within rounding of one addition) when focal_pair and
// focal_height_above_reference_cm are both set, else in frame "ccs" (exactly). Refuses, writing
// nothing, what the reader would refuse. Returns true or the error.
Result<bool> WriteLandmarksFile(const std::string& path, const LandmarksFile& file);

}  // namespace omnihouse::io
