// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <string_view>

#include "omnihouse/geometry/result.h"
#include "omnihouse/layout/floor_layout.h"

namespace omnihouse::io {

// The format tag of layout files.
inline constexpr std::string_view kLayoutFormat = "omnihouse.layout/1";

// Reads a floor layout, `omnihouse.layout/1` (docs/formats.md; DESIGN.md, "File formats"): lengths
// in cm in the survey's GCS. Every field is required; a wall's and an opening's `sigma`,
// `ceiling_height`, `ceiling_sigma` and `mopboard_height` may be null (unknown). Never throws.
// Errors are "<file>: <field>: <what was expected>", the field a JSON path: a wrong format tag,
// units or frame, a missing field, a wrong type, an unknown key, a non-finite number, fewer than 3
// corners, a walls count other than the corners count, a negative sigma (of a wall, an opening's
// four numbers or the ceiling), rms, points, perimeter or area, a ceiling or mopboard height that
// is not positive, an opening's wall index out of range, an optimizer other than "thesis" or "joint".
Result<layout::FloorLayout> ReadLayoutFile(const std::string& path);
// As ReadLayoutFile, from text; `source` names the input in messages.
Result<layout::FloorLayout> ParseLayoutFile(std::string_view text, std::string_view source);

// Writes `layout` so that ReadLayoutFile reads it back with every number exact. Refuses, writing
// nothing, a layout the reader would refuse (or one holding a non-finite number):
// "cannot write <path>: <field>: <message>". The file is replaced atomically. Returns true or the
// error.
Result<bool> WriteLayoutFile(const std::string& path, const layout::FloorLayout& layout);

}  // namespace omnihouse::io
