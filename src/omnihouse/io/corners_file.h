// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "omnihouse/camera/checkerboard_calibration.h"

namespace omnihouse::io {

// The views of a corners file, or why it could not be read.
struct CornersFileContents {
  std::vector<camera::CheckerboardView> views;  // file order; view.name = the "image" field
  std::string error;  // empty on success; otherwise names the file, the JSON path and what was expected

  bool ok() const { return error.empty(); }
};

// Reads a corners JSON file:
//   {"images": [{"image": "name.jpg", "image_points_uv": [[u, v], ...],
//                "board_points_xyz_mm": [[X, Y, Z], ...]}, ...]}
// u, v in px ((0, 0) the centre of the top-left pixel, as the file stores them); X, Y, Z in mm on
// the board plane (Z must be 0); point i of both lists match. Other keys are ignored. Never throws:
// a missing file, bad JSON, a missing or mistyped field, non-finite numbers, Z != 0, unequal list
// lengths or an empty "images" list give `error`, e.g.
// "corners.json: images[3].image_points_uv[7]: expected an array of 2 numbers [u, v]".
CornersFileContents ReadCornersFile(const std::filesystem::path& path);

// As ReadCornersFile, from text; `source` names the input in messages.
CornersFileContents ParseCorners(std::string_view json_text, std::string_view source);

}  // namespace omnihouse::io
