// SPDX-License-Identifier: MIT
#include "omnihouse/io/room_file.h"

#include <array>
#include <exception>
#include <utility>

#include "omnihouse/io/json_fields.h"
#include "omnihouse/io/opening_fields.h"

namespace omnihouse::io {
namespace {

// The keys of `materials` and the members they fill.
std::array<std::pair<const char*, Eigen::Vector3d sim::Materials::*>, 6> MaterialKeys() {
  return {{{"floor", &sim::Materials::floor},
           {"wall", &sim::Materials::wall},
           {"ceiling", &sim::Materials::ceiling},
           {"mopboard", &sim::Materials::mopboard},
           {"door", &sim::Materials::door},
           {"window", &sim::Materials::window}}};
}

void ReadOpening(ObjectFields& f, sim::Opening* o) {
  ReadOpeningFields(f, o);  // the wall index is checked by ValidateRoom
  f.Finish();
}

Result<sim::Room> ParseRoomDocument(const Json& doc, const std::string& source, const sim::Footprint& footprint) {
  JsonReader reader(source);
  ObjectFields root(reader, doc, "");
  sim::Room room;
  if (!root.Tag("format", kRoomFormat)) return Result<sim::Room>::Error(reader.error());
  root.Tag("units", "cm");
  root.String("name", &room.name);
  root.OptionalString("description", &room.description);

  if (const Json* list = root.Array("corners", "an array of corners [x, y] in cm")) {
    for (size_t k = 0; k < list->size() && reader.ok(); ++k) {
      double xy[2] = {0, 0};
      if (reader.Numbers((*list)[k], ElementPath(root.PathOf("corners"), k), xy, "a corner [x, y] in cm")) {
        room.corners.emplace_back(xy[0], xy[1]);
      }
    }
  }
  root.Number("ceiling_height", &room.ceiling_height_cm);
  {
    ObjectFields mopboard = root.Object("mopboard");
    mopboard.Number("height", &room.mopboard_height_cm);
    mopboard.Finish();
  }
  if (std::optional<ObjectFields> materials = root.OptionalObject("materials")) {
    for (const auto& [key, member] : MaterialKeys()) {
      if (!materials->Has(key)) {
        materials->GetOptional(key);  // known, absent: the default stays
        continue;
      }
      double rgb[3] = {0, 0, 0};
      if (materials->Numbers(key, rgb, "a linear RGB albedo [r, g, b], each in [0, 1]")) {
        room.materials.*member = Eigen::Vector3d(rgb[0], rgb[1], rgb[2]);
      }
    }
    materials->Finish();
  }
  if (root.Has("openings")) {
    if (const Json* list = root.Array("openings", "an array of openings {\"type\", \"wall\", \"offset\", \"width\", \"bottom\", \"top\"}")) {
      for (size_t k = 0; k < list->size() && reader.ok(); ++k) {
        ObjectFields f(reader, (*list)[k], ElementPath(root.PathOf("openings"), k));
        sim::Opening opening;
        ReadOpening(f, &opening);
        room.openings.push_back(opening);
      }
    }
  }
  {
    ObjectFields start = root.Object("start");
    start.Number("x", &room.start.x_cm);
    start.Number("y", &room.start.y_cm);
    double heading_deg = 0.0;
    if (start.Number("heading_deg", &heading_deg)) room.start.heading_rad = RadiansFromFileDegrees(heading_deg);
    start.Finish();
  }
  root.Finish();
  if (reader.ok()) {
    if (const std::optional<sim::RoomProblem> problem = sim::ValidateRoom(room, footprint)) {
      reader.Fail(problem->field, problem->message);
    }
  }
  if (!reader.ok()) return Result<sim::Room>::Error(reader.error());
  return room;
}

Json RoomJson(const sim::Room& room) {
  Json j = Json::object();
  j["format"] = kRoomFormat;
  j["name"] = room.name;
  if (!room.description.empty()) j["description"] = room.description;
  j["units"] = "cm";
  Json corners = Json::array();
  for (const Eigen::Vector2d& c : room.corners) corners.push_back({c.x(), c.y()});
  j["corners"] = std::move(corners);
  j["ceiling_height"] = room.ceiling_height_cm;
  j["mopboard"] = {{"height", room.mopboard_height_cm}};
  Json materials = Json::object();
  for (const auto& [key, member] : MaterialKeys()) {
    const Eigen::Vector3d& c = room.materials.*member;
    materials[key] = {c[0], c[1], c[2]};
  }
  j["materials"] = std::move(materials);
  Json openings = Json::array();
  for (const sim::Opening& o : room.openings) {
    openings.push_back(OpeningJson(o));
  }
  j["openings"] = std::move(openings);
  j["start"] = {{"x", room.start.x_cm}, {"y", room.start.y_cm}, {"heading_deg", FileDegreesFromRadians(room.start.heading_rad)}};
  return j;
}

}  // namespace

Result<sim::Room> ParseRoomFile(std::string_view text, std::string_view source, const sim::Footprint& footprint) {
  return ParseAndRead<sim::Room>(text, source, "room", [&](const Json& doc, const std::string& name) {
    return ParseRoomDocument(doc, name, footprint);
  });
}

Result<sim::Room> ReadRoomFile(const std::string& path, const sim::Footprint& footprint) {
  Result<std::string> text = ReadTextFile(path);
  if (!text) return Result<sim::Room>::Error(text.error());
  return ParseRoomFile(*text, path, footprint);
}

Result<bool> WriteRoomFile(const std::string& path, const sim::Room& room, const sim::Footprint& footprint) {
  try {
    // Validate first: the file would hold null for a non-finite number, a poorer message.
    if (const std::optional<sim::RoomProblem> problem = sim::ValidateRoom(room, footprint)) {
      return Result<bool>::Error("cannot write " + path + ": " + problem->field + ": " + problem->message);
    }
    return WriteReadableJson<sim::Room>(path, RoomJson(room), [&](std::string_view text, const std::string& source) {
      return ParseRoomFile(text, source, footprint);
    });
  } catch (const std::exception& e) {
    return Result<bool>::Error("cannot write " + path + ": " + e.what());
  }
}

}  // namespace omnihouse::io
