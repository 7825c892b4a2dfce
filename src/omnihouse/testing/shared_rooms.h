// SPDX-License-Identifier: MIT
#pragma once

// For tests only: ../shared/rooms/*.json transcribed as sim::Room values, for tests of modules
// that may not read files through io/ (sim/, vision/). io/room_file_test checks the files read
// as the shared rooms.

#include <numbers>

#include "omnihouse/sim/room.h"

namespace omnihouse::testing {

// box.json: 400 x 300 cm, a door on wall 2, a window on wall 1, the start beside wall 0.
inline sim::Room SharedBox() {
  constexpr double kDeg = std::numbers::pi / 180.0;
  sim::Room room;
  room.name = "box";
  room.corners = {{0, 0}, {400, 0}, {400, 300}, {0, 300}};
  room.openings = {{sim::Opening::Type::kDoor, 2, 60, 85, 0, 205, {}, 0.0, {}},
                   {sim::Opening::Type::kWindow, 1, 80, 120, 100, 180, {}, 0.0, {}}};
  room.start = {300, 50, 178 * kDeg};
  return room;
}

// l-room.json: an L with a reflex corner at corner 3.
inline sim::Room SharedLRoom() {
  constexpr double kDeg = std::numbers::pi / 180.0;
  sim::Room room;
  room.name = "l-room";
  room.corners = {{0, 0}, {500, 0}, {500, 250}, {240, 250}, {240, 480}, {0, 480}};
  room.openings = {{sim::Opening::Type::kDoor, 5, 300, 90, 0, 200, {}, 0.0, {}},
                   {sim::Opening::Type::kWindow, 0, 150, 140, 95, 185, {}, 0.0, {}},
                   {sim::Opening::Type::kWindow, 3, 60, 100, 110, 190, {}, 0.0, {}}};
  room.start = {380, 50, 181 * kDeg};
  return room;
}

// thesis-lab.json: the thesis' 8-wall room (Table 6.1).
inline sim::Room SharedThesisLab() {
  constexpr double kDeg = std::numbers::pi / 180.0;
  sim::Room room;
  room.name = "thesis-lab";
  room.corners = {{0, 0}, {323, 0}, {323, 229.4}, {173, 229.4}, {173, 290.6}, {252.6, 290.6}, {252.6, 459.6}, {0, 459.6}};
  room.openings = {{sim::Opening::Type::kDoor, 7, 120, 90, 0, 200, {}, 0.0, {}}, {sim::Opening::Type::kWindow, 0, 110, 100, 120, 190, {}, 0.0, {}}};
  room.start = {250, 45, 184 * kDeg};
  return room;
}

}  // namespace omnihouse::testing
