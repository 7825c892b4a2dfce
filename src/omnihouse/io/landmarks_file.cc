// SPDX-License-Identifier: MIT
#include "omnihouse/io/landmarks_file.h"

#include <cmath>
#include <map>

#include "omnihouse/camera/mirror.h"
#include "omnihouse/io/json_fields.h"

namespace omnihouse::io {
namespace {

// Two pixels "agree" (one ray) within this distance, px.
constexpr double kFocalPairPixelTolerancePx = 1.0;

std::string Quoted(const std::string& s) { return Json(s).dump(-1, ' ', false, Json::error_handler_t::replace); }

std::string PixelText(const Eigen::Vector2d& p) {
  std::string text = "(";
  return text.append(FormatNumber(p.x())).append(", ").append(FormatNumber(p.y())).append(")");
}

Result<LandmarksFile> ParseLandmarksDocument(const Json& doc, const std::string& source) {
  JsonReader reader(source);
  ObjectFields root(reader, doc, "");
  LandmarksFile file;
  if (!root.Tag("format", kLandmarksFormat)) return Result<LandmarksFile>::Error(reader.error());
  if (root.Has("units")) root.Tag("units", "cm");
  int camera_index = 0;
  if (root.Choice("camera", {"lower", "upper"}, &camera_index)) {
    file.camera = camera_index == 0 ? camera::CameraId::kLower : camera::CameraId::kUpper;
  }
  root.ImageSize("image_size", &file.width_px, &file.height_px);
  int frame = 0;  // 0: ccs, 1: axis
  root.Choice("frame", {"ccs", "axis"}, &frame);
  std::array<std::string, 2> pair;
  if (frame == 1) {
    if (const Json* v = root.Get("focal_pair", "the ids of two landmarks on one ray, [\"L0\", \"L1\"]")) {
      const std::string path = root.PathOf("focal_pair");
      if (!v->is_array() || v->size() != 2) {
        reader.Fail(path, "expected the ids of two landmarks on one ray, [\"L0\", \"L1\"], got " + DescribeJson(*v));
      }
      for (size_t k = 0; k < 2 && reader.ok(); ++k) reader.String((*v)[k], ElementPath(path, k), &pair[k]);
      if (reader.ok() && pair[0] == pair[1]) reader.Fail(path, "expected two different landmarks, got " + Quoted(pair[0]) + " twice");
    }
  } else if (root.Has("focal_pair")) {
    root.Fail("focal_pair", "only allowed with frame \"axis\" (positions in the CCS need no focal pair)");
  }

  const camera::LandmarkCalibrationOptions defaults;
  const Json* list = root.Array("landmarks", "an array of landmarks {\"id\", \"position\", \"pixel\"}");
  std::map<std::string, size_t> index_of_id;
  if (list != nullptr) {
    for (size_t k = 0; k < list->size() && reader.ok(); ++k) {
      const std::string path = ElementPath(root.PathOf("landmarks"), k);
      ObjectFields f(reader, (*list)[k], path);
      camera::Landmark landmark;
      double p[3] = {0, 0, 0}, uv[2] = {0, 0};
      if (f.String("id", &landmark.id) && landmark.id.empty()) f.Fail("id", "expected a non-empty id");
      f.Numbers("position", p, "the position [x, y, z] in cm");
      f.Numbers("pixel", uv, "the pixel [u, v] in px");
      if (!f.Finish()) break;
      landmark.p_in_ccs_cm = {p[0], p[1], p[2]};
      landmark.pixel = {uv[0], uv[1]};
      if (const auto [it, inserted] = index_of_id.emplace(landmark.id, k); !inserted) {
        f.Fail("id", "duplicate id " + Quoted(landmark.id) + " (also landmarks[" + std::to_string(it->second) + "])");
        break;
      }
      // (0, 0) is the centre of the top-left pixel, so the image spans [-0.5, size - 0.5].
      if (landmark.pixel.x() < -0.5 || landmark.pixel.y() < -0.5 || landmark.pixel.x() > file.width_px - 0.5 ||
          landmark.pixel.y() > file.height_px - 0.5) {
        f.Fail("pixel", "landmark " + Quoted(landmark.id) + " at " + PixelText(landmark.pixel) + " lies outside the " +
                            std::to_string(file.width_px) + "x" + std::to_string(file.height_px) +
                            " image; expected -0.5 <= u <= " + FormatNumber(file.width_px - 0.5) +
                            " and -0.5 <= v <= " + FormatNumber(file.height_px - 0.5));
        break;
      }
      file.landmarks.push_back(std::move(landmark));
    }
    if (reader.ok() && static_cast<int>(list->size()) < defaults.min_landmarks) {
      reader.Fail(root.PathOf("landmarks"), std::to_string(list->size()) + " given, at least " +
                                                std::to_string(defaults.min_landmarks) + " needed");
    }
  }
  root.Finish();

  if (reader.ok() && frame == 1) {
    // (3.12)-(3.13): O_m's height above O_w from two landmarks on one ray.
    const camera::Landmark* l[2] = {nullptr, nullptr};
    for (int k = 0; k < 2 && reader.ok(); ++k) {
      const auto it = index_of_id.find(pair[k]);
      if (it == index_of_id.end()) {
        reader.Fail(ElementPath(root.PathOf("focal_pair"), k), "expected the id of a landmark, no landmark has id " + Quoted(pair[k]));
      } else {
        l[k] = &file.landmarks[it->second];
      }
    }
    if (reader.ok()) {
      const double gap_px = (l[0]->pixel - l[1]->pixel).norm();
      const auto d = [](const camera::Landmark& m) { return std::hypot(m.p_in_ccs_cm.x(), m.p_in_ccs_cm.y()); };
      const std::optional<double> height =
          gap_px > kFocalPairPixelTolerancePx
              ? std::nullopt
              : camera::FocalPointHeight(d(*l[0]), l[0]->p_in_ccs_cm.z(), d(*l[1]), l[1]->p_in_ccs_cm.z());
      if (gap_px > kFocalPairPixelTolerancePx) {
        root.Fail("focal_pair", "expected two landmarks seen at the same pixel (within 1 px), but " + Quoted(pair[0]) +
                                    " is at " + PixelText(l[0]->pixel) + " and " + Quoted(pair[1]) + " at " +
                                    PixelText(l[1]->pixel) + ", " + FormatNumber(gap_px) + " px apart");
      } else if (!height || !std::isfinite(*height)) {
        root.Fail("focal_pair", "expected two landmarks at different distances from the mirror axis, but " +
                                    Quoted(pair[0]) + " and " + Quoted(pair[1]) + " are both " +
                                    FormatNumber(d(*l[0])) + " cm from it");
      } else {
        for (camera::Landmark& m : file.landmarks) m.p_in_ccs_cm.z() -= *height;
        file.focal_pair = pair;
        file.focal_height_above_reference_cm = *height;
      }
    }
  }
  if (!reader.ok()) return Result<LandmarksFile>::Error(reader.error());
  return file;
}

}  // namespace

Result<LandmarksFile> ParseLandmarksFile(std::string_view text, std::string_view source) {
  return ParseAndRead<LandmarksFile>(text, source, "landmarks", ParseLandmarksDocument);
}

Result<LandmarksFile> ReadLandmarksFile(const std::string& path) {
  Result<std::string> text = ReadTextFile(path);
  if (!text) return Result<LandmarksFile>::Error(text.error());
  return ParseLandmarksFile(*text, path);
}

Result<bool> WriteLandmarksFile(const std::string& path, const LandmarksFile& file) {
  try {
    const bool axis = file.focal_pair.has_value() && file.focal_height_above_reference_cm.has_value();
    const double lift_cm = axis ? *file.focal_height_above_reference_cm : 0.0;
    Json j = Json::object();
    j["format"] = kLandmarksFormat;
    j["units"] = "cm";
    j["camera"] = camera::CameraName(file.camera);
    j["image_size"] = {file.width_px, file.height_px};
    j["frame"] = axis ? "axis" : "ccs";
    if (axis) j["focal_pair"] = {(*file.focal_pair)[0], (*file.focal_pair)[1]};
    Json list = Json::array();
    for (const camera::Landmark& l : file.landmarks) {
      list.push_back({{"id", l.id},
                      {"position", {l.p_in_ccs_cm.x(), l.p_in_ccs_cm.y(), l.p_in_ccs_cm.z() + lift_cm}},
                      {"pixel", {l.pixel.x(), l.pixel.y()}}});
    }
    j["landmarks"] = std::move(list);
    const std::string text = FormatJson(j);
    // Refuse what the reader would refuse, so that every written file reads back.
    Result<LandmarksFile> check = ParseLandmarksFile(text, path);
    if (!check) return Result<bool>::Error("cannot write " + check.error());
    if (axis && !(std::abs(*check->focal_height_above_reference_cm - lift_cm) <= 1e-6 * (1.0 + std::abs(lift_cm)))) {
      return Result<bool>::Error("cannot write " + path + ": focal_pair: the landmarks " + Quoted((*file.focal_pair)[0]) +
                                 " and " + Quoted((*file.focal_pair)[1]) + " give a focal height of " +
                                 FormatNumber(*check->focal_height_above_reference_cm) + " cm, not " +
                                 FormatNumber(lift_cm) + " cm; expected two landmarks on one ray through O_m");
    }
    if (const std::string e = WriteTextFile(path, text); !e.empty()) return Result<bool>::Error(e);
    return true;
  } catch (const std::exception& e) {
    return Result<bool>::Error("cannot write " + path + ": " + e.what());
  }
}

}  // namespace omnihouse::io
