// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

#include "omnihouse/camera/checkerboard_calibration.h"
#include "omnihouse/geometry/result.h"

namespace omnihouse::io {

// Reads a checkerboard corners JSON file:
//   {"note": "free text", "images": [{"image": "name.jpg", "image_points_uv": [[u, v], ...],
//                                     "board_points_xyz_mm": [[X, Y, Z], ...]}, ...]}
// The views in file order, view.name = the "image" field. u, v in px exactly as the file stores
// them: no origin shift is applied, although the repo's convention is (0, 0) the centre of the
// top-left pixel and the shipped VMR and Mei files appear 1-based (MATLAB); the CLI's
// --pixel-origin 1 subtracts the 1 px (docs/formats.md). X, Y, Z in mm on the board plane (Z must be 0); point
// i of both lists match. "note" (a string) is optional; any other key, at the top level or in an
// image, is an error. Never throws. Errors name the file, the field as a JSON path and what was
// expected (JSON syntax errors their line and column): an unreadable file, strict-JSON errors
// (see ParseStrictJson), a missing, mistyped or unknown field, non-finite numbers, Z != 0,
// unequal or empty point lists or an empty "images" list, e.g.
// "corners.json: images[3].image_points_uv[7]: expected the pixel [u, v] in px, an array of 2 finite numbers, got ...".
Result<std::vector<camera::CheckerboardView>> ReadCornersFile(const std::filesystem::path& path);

// As ReadCornersFile, from text; `source` names the input in messages.
Result<std::vector<camera::CheckerboardView>> ParseCorners(std::string_view json_text, std::string_view source);

}  // namespace omnihouse::io
