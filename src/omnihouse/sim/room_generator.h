// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "omnihouse/geometry/result.h"
#include "omnihouse/sim/room.h"

namespace omnihouse::sim {

// How GenerateRoom draws a random rectilinear room. Lengths in cm. All drawn lengths and heights
// are whole centimetres, so that generated rooms are exact in binary and in their JSON.
struct RoomGeneratorOptions {
  // Number of walls (= corners). Even, 4..24: a rectilinear polygon has an even number of sides.
  int walls = 8;
  // Every wall's length lies in [min_wall_cm, max_wall_cm]; 1 <= min, and with more than 4 walls
  // max >= 2 min (cutting a notch splits a wall into two parts of at least min). The room's
  // bounding box is at most max_wall_cm on each side.
  double min_wall_cm = 60;
  double max_wall_cm = 1200;
  // Walls that do not share a corner are at least this far apart (segment distance), so that no
  // wall pinches another part of the room shut; 0..min_wall_cm.
  double min_clearance_cm = 60;
  // Ceiling height, uniform in [min, max]; min >= door_top_max_cm + 20 and leaves room for the
  // smallest window (window_bottom_max_cm + window_height_min_cm + 20).
  double min_ceiling_cm = 240;
  double max_ceiling_cm = 300;
  double mopboard_height_cm = 8;  // > 0, below window_bottom_min_cm

  // Doors: the count is uniform in [min_doors, max_doors] (0..8). bottom 0, width and top uniform
  // in their ranges. No door is put on the stretch of wall 0 beside the start pose, where the
  // robot first aligns itself with the mopboard.
  int min_doors = 1;
  int max_doors = 2;
  double door_width_min_cm = 80;
  double door_width_max_cm = 95;
  double door_top_min_cm = 200;
  double door_top_max_cm = 210;
  // Windows: the count is uniform in [min_windows, max_windows] (0..8); bottom above the
  // mopboard, top at most ceiling - 20 (the height is cut to fit under the ceiling).
  int min_windows = 0;
  int max_windows = 3;
  double window_width_min_cm = 60;
  double window_width_max_cm = 150;
  double window_bottom_min_cm = 80;
  double window_bottom_max_cm = 120;
  double window_height_min_cm = 60;
  double window_height_max_cm = 120;
  // Openings keep this far from their wall's ends and from each other on one wall, >= 0.
  double opening_margin_cm = 10;

  // The start pose: beside wall 0, the wall on the robot's left, heading opposite to wall 0's
  // direction (so the robot travels clockwise), V start_distance_cm from wall 0 and
  // start_from_corner_cm from corner 1 measured along wall 0. The footprint must keep at least
  // start_clearance_cm from every wall (so start_distance_cm - width / 2 and
  // start_from_corner_cm - length / 2 must both be >= start_clearance_cm).
  double start_distance_cm = 45;
  double start_from_corner_cm = 75;
  double start_clearance_cm = 10;
  Footprint footprint;

  // Short walls (issue 12 §4, docs/simulator.md "Short walls"), all off by default. Each count
  // 0..8; every one asked for is made, or the whole room is drawn again. They are cut into the
  // polygon after the start pose is chosen and before the ceiling and the openings are drawn (so
  // doors and windows may sit on their walls), pillars after the openings. With none asked for,
  // the generator draws exactly what it drew before they existed.
  // A chimney breast: a rectangular protrusion into the room from a wall (4 walls more), its
  // depth in [feature_depth_min_cm, feature_depth_max_cm], its face breast_width_*.
  int chimney_breasts = 0;
  // A niche: a rectangular recess into a wall (4 walls more), as deep, niche_width_* wide.
  int niches = 0;
  // A jog: a step of feature_depth_* in a wall, in or out (2 walls more; the next or the
  // previous wall grows or shrinks by the step).
  int jogs = 0;
  // Pillars: free-standing columns, square boxes (room/2 furniture) of the wall's material from the
  // floor to the ceiling, pillar_size_* on a side, at least pillar_clearance_cm from every wall,
  // every other pillar, the start footprint and the square each door's leaf sweeps.
  int pillars = 0;
  // A corridor: an arm out of a wall, corridor_width_* wide and corridor_length_* long (4 walls more).
  bool corridor = false;
  double feature_depth_min_cm = 20;  // >= feature_min_wall_cm, <= max
  double feature_depth_max_cm = 60;
  double breast_width_min_cm = 80;   // >= feature_min_wall_cm, <= max
  double breast_width_max_cm = 160;
  double niche_width_min_cm = 40;    // >= feature_min_wall_cm, <= max
  double niche_width_max_cm = 120;
  double corridor_width_min_cm = 80;  // >= feature_min_wall_cm, <= max
  double corridor_width_max_cm = 120;
  double corridor_length_min_cm = 200;  // >= feature_min_wall_cm, <= max
  double corridor_length_max_cm = 400;
  double pillar_size_min_cm = 30;    // > 0, <= max
  double pillar_size_max_cm = 50;
  double pillar_clearance_cm = 60;   // > 0
  // The walls a feature makes or changes ("feature walls": its own, the two parts of the wall it
  // splits, a jog's changed neighbour) are at least feature_min_wall_cm long (>= 1) and at
  // most max_wall_cm. min_clearance_cm is relaxed to feature_clearance_cm (in (0,
  // feature_min_wall_cm]) between a feature wall and the walls that come from the same wall of
  // the room before the features or from its two neighbours; every other pair keeps
  // min_clearance_cm, so a feature never pinches the rest of the room. The start pose keeps its
  // wall 0 (straight for start_from_corner_cm + half the footprint + 50 cm before corner 1) and
  // start_clearance_cm from every wall; the bounding box stays within max_wall_cm.
  double feature_min_wall_cm = 20;
  double feature_clearance_cm = 20;
  // Draws per feature (and per pillar) before the room is drawn again, >= 1.
  int feature_attempts = 60;

  // Whole rooms drawn before giving up, >= 1; each notch gets notch_attempts draws, >= 1.
  int max_attempts = 200;
  int notch_attempts = 40;

  // The first violated constraint, cross-field ones included, as a message; empty when valid.
  std::string Check() const;
};

// A random valid rectilinear room, the same for the same seed and options on any platform and
// standard library (std::mt19937's raw output with our own mapping to ranges). Method: a random
// rectangle (corner 0 at the origin), then (walls - 4) / 2 rectangular notches cut at random
// convex corners, each kept only when every wall stays in [min_wall_cm, max_wall_cm] and
// min_clearance_cm from the walls it does not touch; the corners are then renumbered so that a
// random wall long enough for the start pose is wall 0; then the ceiling, doors and windows
// (placed on random walls long enough, best effort: an opening that does not fit after a few
// draws is left out) and the start pose. The room is named "generated-<seed>-<walls>" and
// passes ValidateRoom(room, options.footprint). Short-wall features follow the start pose (the
// corridor first, then chimney breasts, niches and jogs; pillars after the openings); the name
// then ends in what was asked for ("-breasts2-niches1-jogs1-pillars1-corridor") and the wall
// count is `walls` plus 4 per breast, niche and corridor and 2 per jog. Fails (with the reason)
// when options.Check() does, or when no room was found in max_attempts draws (e.g. too many
// walls for the lengths, or features that find no place).
Result<Room> GenerateRoom(unsigned seed, const RoomGeneratorOptions& options = {});

// The generator's options for rooms the survey can drive round with `walls` walls (docs/
// simulator.md, "What the survey needs of a room"): the robot follows the wall 75 cm from the
// mast, stops 75 cm before a wall ahead and drives 75 cm past a convex corner before turning left;
// its 44 x 38 cm body hides the floor within about 51 cm. A wall between two concave corners must
// therefore be at least 75 + 75 cm long (after the right turn at one end the other end must still
// be safeRange_F ahead: at 125 cm its foot is hidden and the robot drives into it), and a corner
// must keep as far from the walls it does not touch (at 100 or 125 cm the robot cannot get round
// a convex corner facing a wall: it turns back and forth or stops with no wall beside). Measured:
// 150 / 150 cm completes every room of the generated-room tests. max_wall_cm 800 keeps each
// survey near 2 s (bounding box at most 8 x 8 m) and still leaves room for 16 walls (the
// generator then needs more attempts than its default).
inline RoomGeneratorOptions SurveyableRoomOptions(int walls) {
  RoomGeneratorOptions o;
  o.walls = walls;
  o.min_wall_cm = 150;
  o.min_clearance_cm = 150;
  o.max_wall_cm = 800;
  o.max_attempts = 20000;
  return o;
}

}  // namespace omnihouse::sim
