// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <string_view>

#include "omnihouse/geometry/result.h"
#include "omnihouse/sim/room.h"

namespace omnihouse::io {

// The format tags of room files: the one written, and the first version, still read.
inline constexpr std::string_view kRoomFormat = "omnihouse.room/2";
inline constexpr std::string_view kRoomFormat1 = "omnihouse.room/1";

// Reads a room, `omnihouse.room/2` or `omnihouse.room/1` (docs/formats.md; DESIGN.md, "File
// formats"; room/2 adds the mopboard's depth, material objects, frames, open doors, daylight
// windows, lamps and furniture, which room/1 refuses as unknown keys): lengths in cm,
// the start heading in degrees in the file (radians in sim::Room). `materials` (each key in it),
// `openings` and `description` are optional; every other field is required. Never throws.
// Errors are "<file>: <field>: <what was expected>", the field a JSON path: a wrong format tag or
// units, a missing field, a wrong type, an unknown key, a non-finite number, and every rule of
// sim::ValidateRoom (checked with `footprint`, the vehicle's by default).
Result<sim::Room> ReadRoomFile(const std::string& path, const sim::Footprint& footprint = {});
// As ReadRoomFile, from text; `source` names the input in messages.
Result<sim::Room> ParseRoomFile(std::string_view text, std::string_view source,
                                const sim::Footprint& footprint = {});

// Writes `room` so that ReadRoomFile reads it back: every number exactly, and the heading as the
// shortest decimal degrees that convert back to the same radians (exact for any heading read from
// a file; other radians may come back an ulp or so off). All materials are written out. Refuses, writing nothing, a room sim::ValidateRoom(room, footprint) refuses:
// "cannot write <path>: <field>: <message>". The file is replaced atomically. Returns true or
// the error.
Result<bool> WriteRoomFile(const std::string& path, const sim::Room& room, const sim::Footprint& footprint = {});

}  // namespace omnihouse::io
