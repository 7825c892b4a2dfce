// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "omnihouse/geometry/result.h"
#include "omnihouse/sim/room.h"

namespace omnihouse::sim {

// How a room looks (issue 12 §4): kPlain leaves it as it is (a generated room: DESIGN.md's grey,
// matte surfaces, a flush 8 cm mopboard, closed unframed doors, the default ceiling lights);
// kVaried draws its surfaces, mopboard, frames, doors, daylight, sun and lamps as ordinary homes
// have them (DrawRealism, docs/simulator.md "Varied rooms").
enum class RoomRealism { kPlain, kVaried };
// "plain", "varied" and back; nullopt for any other name.
std::string_view RoomRealismName(RoomRealism realism);
std::optional<RoomRealism> RoomRealismFromName(std::string_view name);

// The drawn ranges that are not palettes (docs/simulator.md's table has those). Every range is
// [min, max]; a percentage is the chance of its case, in [0, 100]. The defaults are assumptions
// of ordinary homes, stated and reasoned in the table.
struct RoomRealismOptions {
  // The mopboard (skirting): height in whole cm, (0, ...]; its face proud of the wall in [0, 5]
  // cm (tenths), flush with flush_mopboard_percent.
  double mopboard_height_min_cm = 5;
  double mopboard_height_max_cm = 20;
  int flush_mopboard_percent = 15;
  double mopboard_depth_min_cm = 1.0;
  double mopboard_depth_max_cm = 2.5;
  // Architraves, one size for the room: width in whole cm (0, 50], depth in [0, 10] cm (tenths);
  // each door framed with door_frame_percent, each window with window_frame_percent.
  double frame_width_min_cm = 5;
  double frame_width_max_cm = 10;
  double frame_depth_min_cm = 1.0;
  double frame_depth_max_cm = 2.0;
  int door_frame_percent = 85;
  int window_frame_percent = 50;
  // Doors: each open with open_door_percent, by whole degrees in [open_min_deg, open_max_deg] ⊂ (0, 90].
  int open_door_percent = 40;
  double open_min_deg = 15;
  double open_max_deg = 90;
  // Night (every window dark, daylight 0) with night_percent; by day each window's daylight in
  // [daylight_min, daylight_max] ⊂ [0, 100] (tenths).
  int night_percent = 30;
  double daylight_min = 1.0;
  double daylight_max = 6.0;
  // The sun, by day in a room with a window, with sun_percent: azimuth any whole degree,
  // elevation whole degrees in [sun_elevation_min_deg, max] ⊂ (0, 90), intensity whole units in
  // [sun_intensity_min, max] ⊂ [0, 10000].
  int sun_percent = 60;
  double sun_elevation_min_deg = 10;
  double sun_elevation_max_deg = 60;
  double sun_intensity_min = 5;
  double sun_intensity_max = 30;
  // The room's own lamps instead of the renderer's default ceiling lights, with lamps_day_percent
  // by day and lamps_night_percent by night: 1 to max_lamps (1..8) of them, each a pendant or a
  // floor lamp (docs/simulator.md).
  int lamps_day_percent = 40;
  int lamps_night_percent = 70;
  int max_lamps = 3;
  // The robot's footprint the room must stay valid for (ValidateRoom's).
  Footprint footprint;

  // The first violated constraint as a message; empty when valid.
  std::string Check() const;
};

// `room` as `realism` has it. kPlain: the room unchanged. kVaried: its materials (floor, walls,
// ceiling, mopboard, doors, frames), mopboard height and depth, door and window frames, open
// doors, day or night windows, the sun and lamps drawn from `seed` (std::mt19937's raw output
// through our own mapping, so the same on every platform; a stream of its own, seeded from `seed`
// and a constant, so that it never disturbs the geometry drawn from the same seed), and every
// piece of furniture from the floor to the ceiling without legs (a generated pillar) given the
// wall's material. The room's shape, openings' places and sizes, start and furniture's places
// stay; lamps, open doors and frames are only put where they keep ValidateRoom(room, footprint)
// passing, an open door's leaf inside the room, clear of the other walls, the start footprint, the
// furniture and the other leaves. Fails (with the reason) when options.Check() does or when the
// room given does not pass ValidateRoom.
Result<Room> DrawRealism(RoomRealism realism, unsigned seed, Room room, const RoomRealismOptions& options = {});

}  // namespace omnihouse::sim
