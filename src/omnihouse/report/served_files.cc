// SPDX-License-Identifier: MIT
#include "omnihouse/report/served_files.h"

#include <system_error>

namespace omnihouse::report {

namespace fs = std::filesystem;

ServedFile ResolveServedFile(const fs::path& root, std::string_view request_path) {
  using Status = ServedFile::Status;
  if (request_path.empty() || request_path.front() != '/') return {Status::kForbidden, {}};
  std::string_view rel = request_path.substr(1);
  if (rel.empty()) rel = "report.html";
  if (rel.front() == '/' || rel.find('\\') != std::string_view::npos || rel.find('\0') != std::string_view::npos)
    return {Status::kForbidden, {}};
  const fs::path relative(rel);
  if (relative.is_absolute() || relative.has_root_name()) return {Status::kForbidden, {}};
  for (const fs::path& part : relative)
    if (part == "..") return {Status::kForbidden, {}};
  std::error_code ec;
  const fs::path real_root = fs::canonical(root, ec);
  if (ec) return {Status::kNotFound, {}};
  const fs::path candidate = real_root / relative;
  if (!fs::exists(candidate, ec)) return {Status::kNotFound, {}};
  const fs::path real = fs::canonical(candidate, ec);
  if (ec) return {Status::kNotFound, {}};
  // Inside the root once symlinks are resolved.
  const auto [root_end, real_it] = std::mismatch(real_root.begin(), real_root.end(), real.begin(), real.end());
  if (root_end != real_root.end()) return {Status::kForbidden, {}};
  if (!fs::is_regular_file(real, ec)) return {Status::kNotFound, {}};
  return {Status::kOk, real};
}

std::string ContentTypeOf(const fs::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".json" || ext == ".jsonl") return "application/json";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".png") return "image/png";
  if (ext == ".glb") return "model/gltf-binary";
  if (ext == ".js") return "text/javascript";
  if (ext == ".obj" || ext == ".mtl" || ext == ".md" || ext == ".txt") return "text/plain; charset=utf-8";
  return "application/octet-stream";
}

}  // namespace omnihouse::report
