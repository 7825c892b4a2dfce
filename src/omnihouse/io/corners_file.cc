// SPDX-License-Identifier: MIT
#include "omnihouse/io/corners_file.h"

#include <optional>
#include <string>

#include "omnihouse/io/json_fields.h"

namespace omnihouse::io {
namespace {

using Views = std::vector<camera::CheckerboardView>;

// One element of "images" at `path`, or nothing (with the error on `reader`).
std::optional<camera::CheckerboardView> ReadView(JsonReader& reader, const Json& value, const std::string& path) {
  ObjectFields f(reader, value, path);
  camera::CheckerboardView view;
  if (const Json* name = f.Get("image", "a string (the image's file name)")) {
    reader.String(*name, f.PathOf("image"), &view.name);
  }
  const Json* uv = f.Array("image_points_uv", "an array of points [u, v] in px");
  const Json* xyz = f.Array("board_points_xyz_mm", "an array of points [X, Y, Z] in mm");
  if (!f.Finish()) return std::nullopt;
  for (size_t i = 0; i < uv->size(); ++i) {
    double p[2];
    if (!reader.Numbers((*uv)[i], ElementPath(f.PathOf("image_points_uv"), i), p, "the pixel [u, v] in px")) {
      return std::nullopt;
    }
    view.image_points_px.emplace_back(p[0], p[1]);
  }
  for (size_t i = 0; i < xyz->size(); ++i) {
    double p[3];
    const std::string at = ElementPath(f.PathOf("board_points_xyz_mm"), i);
    if (!reader.Numbers((*xyz)[i], at, p, "the board point [X, Y, Z] in mm")) return std::nullopt;
    if (p[2] != 0.0) {
      reader.Fail(ElementPath(at, 2), "expected Z = 0 (a planar board), got " + FormatNumber(p[2]));
      return std::nullopt;
    }
    view.board_points_mm.emplace_back(p[0], p[1], p[2]);
  }
  if (uv->size() != xyz->size()) {
    f.Fail("", "expected as many image_points_uv as board_points_xyz_mm, got " + std::to_string(uv->size()) + " and " +
                   std::to_string(xyz->size()));
    return std::nullopt;
  }
  if (uv->empty()) {
    f.Fail("image_points_uv", "expected at least one point, got an empty array");
    return std::nullopt;
  }
  return view;
}

Result<Views> ParseCornersDocument(const Json& doc, const std::string& source) {
  JsonReader reader(source);
  ObjectFields root(reader, doc, "");
  std::string note;
  root.OptionalString("note", &note);  // free text for people; not kept
  const Json* images = root.Array("images", "an array of images");
  root.Finish();
  if (!reader.ok()) return Result<Views>::Error(reader.error());
  if (images->empty()) {
    root.Fail("images", "expected at least one image, got an empty array");
    return Result<Views>::Error(reader.error());
  }
  Views views;
  for (size_t k = 0; k < images->size(); ++k) {
    std::optional<camera::CheckerboardView> view = ReadView(reader, (*images)[k], ElementPath(root.PathOf("images"), k));
    if (!view) return Result<Views>::Error(reader.error());
    views.push_back(std::move(*view));
  }
  return views;
}

}  // namespace

Result<Views> ParseCorners(std::string_view json_text, std::string_view source) {
  return ParseAndRead<Views>(json_text, source, "corners", ParseCornersDocument);
}

Result<Views> ReadCornersFile(const std::filesystem::path& path) {
  Result<std::string> text = ReadTextFile(path.string());
  if (!text) return Result<Views>::Error(text.error());
  return ParseCorners(*text, path.string());
}

}  // namespace omnihouse::io
