// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace omnihouse::cli {

// Why --out cannot name a file to write (it is a folder, or its folder does not exist), so that a
// command refuses before doing any work; nullopt when it can.
inline std::optional<std::string> OutputFileProblem(const std::string& out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path path(out);
  if (fs::is_directory(path, ec)) return "--out " + out + ": is a folder, expected a file name";
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec)) return "--out " + out + ": the folder " + parent.string() + " does not exist";
  return std::nullopt;
}

}  // namespace omnihouse::cli
