// SPDX-License-Identifier: MIT
#include "omnihouse/io/layout_file.h"

#include <cmath>
#include <exception>
#include <optional>
#include <utility>

#include "omnihouse/io/json_fields.h"
#include "omnihouse/io/opening_fields.h"

namespace omnihouse::io {
namespace {

using layout::FloorLayout;
using layout::OpeningEstimate;
using layout::WallEstimate;

// A finite number, or null for unknown (nullopt).
bool NullableNumber(ObjectFields& f, std::string_view key, std::optional<double>* out) {
  const Json* v = f.Get(key, "a finite number or null");
  if (v == nullptr) return false;
  if (v->is_null()) {
    out->reset();
    return true;
  }
  if (!v->is_number()) return f.Fail(key, "expected a finite number or null, got " + DescribeJson(*v));
  double x = 0.0;
  if (!f.reader().Number(*v, f.PathOf(key), &x)) return false;
  *out = x;
  return true;
}

// A finite number >= 0 (`what` names it in the message, e.g. "length in cm").
bool NonNegative(ObjectFields& f, std::string_view key, std::string_view what, double* out) {
  double x = 0.0;
  if (!f.Number(key, &x)) return false;
  if (x < 0) return f.Fail(key, "expected a non-negative " + std::string(what) + ", got " + FormatNumber(x));
  *out = x;
  return true;
}

void ReadWall(ObjectFields& f, WallEstimate* w) {
  NonNegative(f, "length", "length in cm", &w->length_cm);
  if (NullableNumber(f, "sigma", &w->sigma_cm) && w->sigma_cm && *w->sigma_cm < 0) {
    f.Fail("sigma", "expected a non-negative 1-sigma length uncertainty in cm or null, got " + FormatNumber(*w->sigma_cm));
  }
  if (f.Int("points", &w->points) && w->points < 0) {
    f.Fail("points", "expected a non-negative point count, got " + std::to_string(w->points));
  }
  NonNegative(f, "rms", "RMS in cm", &w->rms_cm);
  f.Finish();
}

// An opening's "sigma": {"offset", "width", "bottom", "top"} (each a non-negative 1-sigma in cm),
// or null when the detector gives none.
void ReadOpeningSigma(ObjectFields& f, std::optional<OpeningEstimate::Sigma>* out) {
  constexpr std::string_view kWhat = "an object {\"offset\", \"width\", \"bottom\", \"top\"} of 1-sigma uncertainties in cm, or null";
  const Json* v = f.Get("sigma", kWhat);
  if (v == nullptr) return;
  if (v->is_null()) {
    out->reset();
    return;
  }
  if (!v->is_object()) {
    f.Fail("sigma", "expected " + std::string(kWhat) + ", got " + DescribeJson(*v));
    return;
  }
  ObjectFields s(f.reader(), *v, f.PathOf("sigma"));
  OpeningEstimate::Sigma sigma;
  NonNegative(s, "offset", "1-sigma offset uncertainty in cm", &sigma.offset_cm);
  NonNegative(s, "width", "1-sigma width uncertainty in cm", &sigma.width_cm);
  NonNegative(s, "bottom", "1-sigma bottom uncertainty in cm", &sigma.bottom_cm);
  NonNegative(s, "top", "1-sigma top uncertainty in cm", &sigma.top_cm);
  if (s.Finish()) *out = sigma;
}

void ReadOpening(ObjectFields& f, int wall_count, OpeningEstimate* o) {
  o->wall = 0;
  ReadOpeningFields(f, o);
  if (o->wall < 0 || o->wall >= wall_count) {
    f.Fail("wall", "expected a wall index in [0, " + std::to_string(wall_count - 1) + "], got " + std::to_string(o->wall));
  }
  ReadOpeningSigma(f, &o->sigma);
  f.Finish();
}

Result<FloorLayout> ParseLayoutDocument(const Json& doc, const std::string& source) {
  JsonReader reader(source);
  ObjectFields root(reader, doc, "");
  FloorLayout layout;
  if (!root.Tag("format", kLayoutFormat)) return Result<FloorLayout>::Error(reader.error());
  root.Tag("units", "cm");
  root.Tag("frame", "gcs");

  if (const Json* list = root.Array("corners", "an array of corners [x, y] in cm")) {
    for (size_t k = 0; k < list->size() && reader.ok(); ++k) {
      double xy[2] = {0, 0};
      if (reader.Numbers((*list)[k], ElementPath(root.PathOf("corners"), k), xy, "a corner [x, y] in cm")) {
        layout.corners.emplace_back(xy[0], xy[1]);
      }
    }
    if (reader.ok() && list->size() < 3) {
      root.Fail("corners", "expected at least 3 corners, got " + std::to_string(list->size()));
    }
  }
  if (const Json* list = root.Array("walls", "an array of walls {\"length\", \"sigma\", \"points\", \"rms\"}")) {
    for (size_t k = 0; k < list->size() && reader.ok(); ++k) {
      ObjectFields f(reader, (*list)[k], ElementPath(root.PathOf("walls"), k));
      WallEstimate wall;
      ReadWall(f, &wall);
      layout.walls.push_back(wall);
    }
    if (reader.ok() && list->size() != layout.corners.size()) {
      root.Fail("walls", "expected one wall per corner (" + std::to_string(layout.corners.size()) + "), got " +
                             std::to_string(list->size()));
    }
  }
  if (NullableNumber(root, "ceiling_height", &layout.ceiling_height_cm) && layout.ceiling_height_cm &&
      *layout.ceiling_height_cm <= 0) {
    root.Fail("ceiling_height", "expected a positive height in cm or null, got " + FormatNumber(*layout.ceiling_height_cm));
  }
  if (NullableNumber(root, "ceiling_sigma", &layout.ceiling_sigma_cm) && layout.ceiling_sigma_cm &&
      *layout.ceiling_sigma_cm < 0) {
    root.Fail("ceiling_sigma", "expected a non-negative 1-sigma height uncertainty in cm or null, got " +
                                   FormatNumber(*layout.ceiling_sigma_cm));
  }
  if (NullableNumber(root, "mopboard_height", &layout.mopboard_height_cm) && layout.mopboard_height_cm &&
      *layout.mopboard_height_cm <= 0) {
    root.Fail("mopboard_height", "expected a positive height in cm or null, got " + FormatNumber(*layout.mopboard_height_cm));
  }
  if (const Json* list = root.Array("openings", "an array of openings {\"type\", \"wall\", \"offset\", \"width\", \"bottom\", \"top\", \"sigma\"}")) {
    const int wall_count = static_cast<int>(layout.walls.size());
    for (size_t k = 0; k < list->size() && reader.ok(); ++k) {
      ObjectFields f(reader, (*list)[k], ElementPath(root.PathOf("openings"), k));
      OpeningEstimate opening;
      ReadOpening(f, wall_count, &opening);
      layout.openings.push_back(opening);
    }
  }
  NonNegative(root, "perimeter", "perimeter in cm", &layout.perimeter_cm);
  NonNegative(root, "area", "area in cm^2", &layout.area_cm2);
  int optimizer = 0;
  if (root.Choice("optimizer", {"thesis", "joint"}, &optimizer)) layout.optimizer = optimizer == 0 ? "thesis" : "joint";
  // An array of strings at `key`, one sentence each.
  auto read_sentences = [&](const char* key, const char* what, std::vector<std::string>* out) {
    if (const Json* list = root.Array(key, what)) {
      for (size_t k = 0; k < list->size() && reader.ok(); ++k) {
        std::string sentence;
        if (reader.String((*list)[k], ElementPath(root.PathOf(key), k), &sentence)) out->push_back(sentence);
      }
    }
  };
  // The self-checks' verdict (issue 13 §6; optional: layouts written before it have neither).
  if (root.Has("status") || root.Has("problems")) {
    int status = 0;
    root.Choice("status", {"reliable", "unreliable"}, &status);
    read_sentences("problems", "an array of sentences, empty when the status is \"reliable\"", &layout.problems);
    if (reader.ok() && (status == 1) != !layout.problems.empty())
      root.Fail("problems", status == 1 ? "expected at least one problem with \"status\": \"unreliable\", got none"
                                        : "expected none with \"status\": \"reliable\", got " + std::to_string(layout.problems.size()));
  }
  // Optional: layouts written before issue 13 §4 have none.
  if (root.Has("notes")) read_sentences("notes", "an array of sentences", &layout.notes);
  root.Finish();
  if (!reader.ok()) return Result<FloorLayout>::Error(reader.error());
  return layout;
}

// Null for unknown; the value otherwise.
Json Nullable(const std::optional<double>& x) { return x ? Json(*x) : Json(nullptr); }

Json LayoutJson(const FloorLayout& layout) {
  Json j = Json::object();
  j["format"] = kLayoutFormat;
  j["units"] = "cm";
  j["frame"] = "gcs";
  Json corners = Json::array();
  for (const Eigen::Vector2d& c : layout.corners) corners.push_back({c.x(), c.y()});
  j["corners"] = std::move(corners);
  Json walls = Json::array();
  for (const WallEstimate& w : layout.walls) {
    walls.push_back({{"length", w.length_cm}, {"sigma", Nullable(w.sigma_cm)}, {"points", w.points}, {"rms", w.rms_cm}});
  }
  j["walls"] = std::move(walls);
  j["ceiling_height"] = Nullable(layout.ceiling_height_cm);
  j["ceiling_sigma"] = Nullable(layout.ceiling_sigma_cm);
  j["mopboard_height"] = Nullable(layout.mopboard_height_cm);
  Json openings = Json::array();
  for (const OpeningEstimate& o : layout.openings) {
    Json opening = OpeningJson(o);
    opening["sigma"] = o.sigma ? Json{{"offset", o.sigma->offset_cm}, {"width", o.sigma->width_cm},
                                      {"bottom", o.sigma->bottom_cm}, {"top", o.sigma->top_cm}}
                               : Json(nullptr);
    openings.push_back(std::move(opening));
  }
  j["openings"] = std::move(openings);
  j["perimeter"] = layout.perimeter_cm;
  j["area"] = layout.area_cm2;
  j["optimizer"] = layout.optimizer;
  j["status"] = layout::ReliabilityStatus(layout.problems);
  j["problems"] = layout.problems;
  j["notes"] = layout.notes;
  return j;
}

// The first non-finite number of `layout` as "<field>: expected a finite number, got <x>" (the
// file would hold null there, which reads back as unknown or is refused, a poorer message).
std::optional<std::string> NonFiniteField(const FloorLayout& layout) {
  auto bad = [](const std::string& field, double x) -> std::optional<std::string> {
    if (std::isfinite(x)) return std::nullopt;
    return field + ": expected a finite number, got " + FormatNumber(x);
  };
  for (size_t k = 0; k < layout.corners.size(); ++k) {
    for (int i = 0; i < 2; ++i) {
      if (auto e = bad(ElementPath(ElementPath("corners", k), i), layout.corners[k][i])) return e;
    }
  }
  for (size_t k = 0; k < layout.walls.size(); ++k) {
    const WallEstimate& w = layout.walls[k];
    const std::string path = ElementPath("walls", k);
    if (auto e = bad(KeyPath(path, "length"), w.length_cm)) return e;
    if (w.sigma_cm) {
      if (auto e = bad(KeyPath(path, "sigma"), *w.sigma_cm)) return e;
    }
    if (auto e = bad(KeyPath(path, "rms"), w.rms_cm)) return e;
  }
  for (const auto& [key, x] : {std::pair{"ceiling_height", &layout.ceiling_height_cm}, std::pair{"ceiling_sigma", &layout.ceiling_sigma_cm},
                               std::pair{"mopboard_height", &layout.mopboard_height_cm}}) {
    if (*x) {
      if (auto e = bad(key, **x)) return e;
    }
  }
  // The four numbers of an opening, or of its sigma, under their keys.
  auto bad_four = [&bad](const std::string& path, double offset, double width, double bottom, double top) {
    std::optional<std::string> e;
    for (const auto& [key, x] : {std::pair{"offset", offset}, std::pair{"width", width}, std::pair{"bottom", bottom}, std::pair{"top", top}}) {
      if (!e) e = bad(KeyPath(path, key), x);
    }
    return e;
  };
  for (size_t k = 0; k < layout.openings.size(); ++k) {
    const OpeningEstimate& o = layout.openings[k];
    const std::string path = ElementPath("openings", k);
    if (auto e = bad_four(path, o.offset_cm, o.width_cm, o.bottom_cm, o.top_cm)) return e;
    if (o.sigma) {
      const OpeningEstimate::Sigma& s = *o.sigma;
      if (auto e = bad_four(KeyPath(path, "sigma"), s.offset_cm, s.width_cm, s.bottom_cm, s.top_cm)) return e;
    }
  }
  if (auto e = bad("perimeter", layout.perimeter_cm)) return e;
  return bad("area", layout.area_cm2);
}

}  // namespace

Result<FloorLayout> ParseLayoutFile(std::string_view text, std::string_view source) {
  return ParseAndRead<FloorLayout>(text, source, "layout", [](const Json& doc, const std::string& name) {
    return ParseLayoutDocument(doc, name);
  });
}

Result<FloorLayout> ReadLayoutFile(const std::string& path) {
  Result<std::string> text = ReadTextFile(path);
  if (!text) return Result<FloorLayout>::Error(text.error());
  return ParseLayoutFile(*text, path);
}

Result<bool> WriteLayoutFile(const std::string& path, const FloorLayout& layout) {
  try {
    if (const std::optional<std::string> problem = NonFiniteField(layout)) {
      return Result<bool>::Error("cannot write " + path + ": " + *problem);
    }
    return WriteReadableJson<FloorLayout>(path, LayoutJson(layout), [](std::string_view text, const std::string& source) {
      return ParseLayoutFile(text, source);
    });
  } catch (const std::exception& e) {
    return Result<bool>::Error("cannot write " + path + ": " + e.what());
  }
}

}  // namespace omnihouse::io
