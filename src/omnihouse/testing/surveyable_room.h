// SPDX-License-Identifier: MIT
#pragma once

// For tests only: the generator's options for rooms the survey can drive round.

#include "omnihouse/sim/room_generator.h"

namespace omnihouse::testing {

// What the survey needs of a room (docs/simulator.md, "What the survey needs of a room"): the
// robot follows the wall 75 cm from the mast, stops 75 cm before a wall ahead and drives 75 cm
// past a convex corner before turning left; its 44 x 38 cm body hides the floor within about
// 51 cm. A wall between two concave corners must therefore be at least 75 + 75 cm long (after
// the right turn at one end the other end must still be safeRange_F ahead: at 125 cm its foot is
// hidden and the robot drives into it), and a corner must keep as far from the walls it does not
// touch (at 100 or 125 cm the robot cannot get round a convex corner facing a wall: it turns
// back and forth or stops with no wall beside). Measured: 150 / 150 cm completes every room
// below. max_wall_cm 800 keeps each survey near 2 s (bounding box at most 8 x 8 m) and still
// leaves room for 16 walls (the generator then needs more attempts than its default).
inline sim::RoomGeneratorOptions SurveyableRoom(int walls) {
  sim::RoomGeneratorOptions o;
  o.walls = walls;
  o.min_wall_cm = 150;
  o.min_clearance_cm = 150;
  o.max_wall_cm = 800;
  o.max_attempts = 20000;
  return o;
}

}  // namespace omnihouse::testing
