// SPDX-License-Identifier: MIT
#pragma once

// What `omnihouse view OUT` may serve (issue 6 §2): only regular files inside OUT. A request
// path (already URL-decoded, e.g. "/report.html") maps to OUT/<path>; refused are ".." segments,
// absolute paths ("//etc/passwd"), backslashes and NUL, and anything whose real path (symlinks
// resolved) is not inside OUT's real path. "/" is report.html.

#include <filesystem>
#include <string>
#include <string_view>

namespace omnihouse::report {

struct ServedFile {
  enum class Status { kOk, kForbidden, kNotFound };
  Status status = Status::kNotFound;
  std::filesystem::path path;  // the real path, when kOk
};

ServedFile ResolveServedFile(const std::filesystem::path& root, std::string_view request_path);

// The Content-Type for a served file, by its extension.
std::string ContentTypeOf(const std::filesystem::path& path);

}  // namespace omnihouse::report
