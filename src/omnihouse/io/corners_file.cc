// SPDX-License-Identifier: MIT
#include "omnihouse/io/corners_file.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace omnihouse::io {
namespace {

using nlohmann::json;

// Reads an array of exactly `n` finite numbers; an empty string on success, else what was expected.
std::string ReadNumbers(const json& j, int n, double* out) {
  if (!j.is_array() || static_cast<int>(j.size()) != n) return "not an array of " + std::to_string(n) + " numbers";
  for (int i = 0; i < n; ++i) {
    if (!j[i].is_number()) return "element " + std::to_string(i) + " is not a number";
    out[i] = j[i].get<double>();
    if (!std::isfinite(out[i])) return "element " + std::to_string(i) + " is not finite";
  }
  return "";
}

std::string Describe(const json& j) {
  if (j.is_null()) return "null";
  if (j.is_object()) return "an object";
  if (j.is_array()) return "an array of " + std::to_string(j.size());
  if (j.is_string()) return "a string";
  if (j.is_boolean()) return "a boolean";
  return "a number";
}

CornersFileContents ParseCornersUnguarded(std::string_view json_text, std::string_view source) {
  CornersFileContents out;
  const std::string src(source);
  auto fail = [&](const std::string& field, const std::string& what) {
    out.views.clear();
    out.error = src + ": " + field + ": " + what;
    return out;
  };
  json doc;
  try {
    doc = json::parse(json_text);
  } catch (const json::exception& e) {
    return fail("(document)", std::string("expected valid JSON (") + e.what() + ")");
  }
  if (!doc.is_object()) return fail("(document)", "expected a JSON object, got " + Describe(doc));
  if (!doc.contains("images")) return fail("images", "expected an array of images, the key is missing");
  const json& images = doc["images"];
  if (!images.is_array()) return fail("images", "expected an array of images, got " + Describe(images));
  if (images.empty()) return fail("images", "expected at least one image, got an empty array");
  for (size_t k = 0; k < images.size(); ++k) {
    const std::string at = "images[" + std::to_string(k) + "]";
    const json& im = images[k];
    if (!im.is_object()) return fail(at, "expected an object, got " + Describe(im));
    camera::CheckerboardView view;
    if (!im.contains("image") || !im["image"].is_string()) {
      return fail(at + ".image", "expected a string (the image file name)" +
                                     std::string(im.contains("image") ? ", got " + Describe(im["image"]) : ", missing"));
    }
    view.name = im["image"].get<std::string>();
    for (const char* key : {"image_points_uv", "board_points_xyz_mm"}) {
      if (!im.contains(key)) return fail(at + "." + key, "expected an array of points, the key is missing");
      if (!im[key].is_array()) return fail(at + "." + key, "expected an array of points, got " + Describe(im[key]));
    }
    const json& uv = im["image_points_uv"];
    const json& xyz = im["board_points_xyz_mm"];
    for (size_t i = 0; i < uv.size(); ++i) {
      double p[2];
      if (const std::string e = ReadNumbers(uv[i], 2, p); !e.empty()) {
        return fail(at + ".image_points_uv[" + std::to_string(i) + "]",
                    "expected an array of 2 finite numbers [u, v] (" + e + ")");
      }
      view.image_points_px.emplace_back(p[0], p[1]);
    }
    for (size_t i = 0; i < xyz.size(); ++i) {
      double p[3];
      const std::string field = at + ".board_points_xyz_mm[" + std::to_string(i) + "]";
      if (const std::string e = ReadNumbers(xyz[i], 3, p); !e.empty()) {
        return fail(field, "expected an array of 3 finite numbers [X, Y, Z] in mm (" + e + ")");
      }
      if (p[2] != 0.0) return fail(field, "expected Z = 0 (a planar board), got Z = " + std::to_string(p[2]));
      view.board_points_mm.emplace_back(p[0], p[1], p[2]);
    }
    if (uv.size() != xyz.size()) {
      return fail(at, "expected as many image_points_uv as board_points_xyz_mm, got " + std::to_string(uv.size()) +
                          " and " + std::to_string(xyz.size()));
    }
    if (uv.empty()) return fail(at + ".image_points_uv", "expected at least one point, got an empty array");
    out.views.push_back(std::move(view));
  }
  return out;
}

}  // namespace

CornersFileContents ParseCorners(std::string_view json_text, std::string_view source) {
  // The reader checks types before every access, so this only catches resource failures.
  try {
    return ParseCornersUnguarded(json_text, source);
  } catch (const std::exception& e) {
    CornersFileContents out;
    out.error = std::string(source) + ": (document): could not be read (" + e.what() + ")";
    return out;
  }
}

CornersFileContents ReadCornersFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    CornersFileContents out;
    out.error = path.string() + ": (file): expected a readable corners JSON file, cannot open it";
    return out;
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    CornersFileContents out;
    out.error = path.string() + ": (file): read error";
    return out;
  }
  return ParseCorners(text.str(), path.string());
}

}  // namespace omnihouse::io
