// SPDX-License-Identifier: MIT
#pragma once

namespace omnihouse::cli {

// The built-in default room, the thesis' 8-wall lab (../shared/rooms/thesis-lab.json), embedded
// at configure time (cli/CMakeLists.txt) so that `omnihouse survey` needs no file.
extern const char* const kDefaultRoomJson;

}  // namespace omnihouse::cli
