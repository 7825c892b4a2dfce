// SPDX-License-Identifier: MIT
#pragma once

// For tests only: where the project's shared/ folder (real data, rooms) is.

#include <cstdlib>
#include <filesystem>

namespace omnihouse::testing {

// The environment variable first (CTest sets it; a user may override it), then the path CMake was
// configured with, so running a test binary by hand from any folder still finds the data.
inline std::filesystem::path SharedDir() {
  if (const char* env = std::getenv("OMNIHOUSE_SHARED_DIR"); env && *env) return std::filesystem::path(env);
#ifndef OMNIHOUSE_SHARED_DIR_DEFAULT
#error "OMNIHOUSE_SHARED_DIR_DEFAULT is set by omnihouse_add_test (cmake/omnihouse.cmake)"
#endif
  return std::filesystem::path(OMNIHOUSE_SHARED_DIR_DEFAULT);
}

}  // namespace omnihouse::testing
