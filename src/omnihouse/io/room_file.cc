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
std::array<std::pair<const char*, sim::Material sim::Materials::*>, 7> MaterialKeys() {
  return {{{"floor", &sim::Materials::floor},
           {"wall", &sim::Materials::wall},
           {"ceiling", &sim::Materials::ceiling},
           {"mopboard", &sim::Materials::mopboard},
           {"door", &sim::Materials::door},
           {"window", &sim::Materials::window},
           {"frame", &sim::Materials::frame}}};
}

constexpr const char* kRgbWhat = "a linear RGB albedo [r, g, b], each in [0, 1]";

// A material: [r, g, b], or (room/2) {"albedo": [r, g, b], "texture", "scale", "contrast", "gloss"};
// the fields an object leaves out keep sim::Material's defaults (plain, matte, the texture's own scale).
void ReadMaterial(ObjectFields& parent, std::string_view key, bool room2, sim::Material* out) {
  double rgb[3] = {0, 0, 0};
  const Json* v = parent.GetOptional(key);
  if (v == nullptr) return;
  if (v->is_object() && room2) {
    ObjectFields m = parent.Object(key);
    sim::Material material;
    if (m.Numbers("albedo", rgb, kRgbWhat)) material.albedo = Eigen::Vector3d(rgb[0], rgb[1], rgb[2]);
    std::string texture = "plain";
    if (m.OptionalString("texture", &texture)) {
      if (const std::optional<sim::Texture> t = sim::TextureFromName(texture)) {
        material.texture = *t;
      } else {
        m.Fail("texture", "expected \"plain\", \"planks\", \"tiles\", \"carpet\" or \"plaster\", got \"" + texture + "\"");
      }
    }
    m.OptionalNumber("scale", &material.scale_cm);
    m.OptionalNumber("contrast", &material.contrast);
    m.OptionalNumber("gloss", &material.gloss);
    if (m.Finish()) *out = material;
    return;
  }
  if (parent.Numbers(key, rgb, room2 ? "a linear RGB albedo [r, g, b] or a material object {\"albedo\", ...}" : kRgbWhat))
    *out = sim::Material(Eigen::Vector3d(rgb[0], rgb[1], rgb[2]));
}

// [r, g, b] for a plain matte material (as room/1 wrote it), else the object.
Json MaterialJson(const sim::Material& m) {
  const Json rgb = {m.albedo[0], m.albedo[1], m.albedo[2]};
  if (m.IsPlainMatte()) return rgb;
  Json j = {{"albedo", rgb}, {"texture", std::string(sim::TextureName(m.texture))}, {"contrast", m.contrast}, {"gloss", m.gloss}};
  if (m.scale_cm > 0.0) j["scale"] = m.scale_cm;
  return j;
}

void ReadOpening(ObjectFields& f, bool room2, sim::Opening* o) {
  ReadOpeningFields(f, o);  // the wall index is checked by ValidateRoom
  if (room2) {
    if (std::optional<ObjectFields> frame = f.OptionalObject("frame")) {
      sim::OpeningFrame fr;
      frame->Number("width", &fr.width_cm);
      frame->Number("depth", &fr.depth_cm);
      if (frame->Finish()) o->frame = fr;
    }
    f.OptionalNumber("open_deg", &o->open_deg);
    double daylight = 0;
    if (f.OptionalNumber("daylight", &daylight)) o->daylight = daylight;
  }
  f.Finish();
}

Result<sim::Room> ParseRoomDocument(const Json& doc, const std::string& source, const sim::Footprint& footprint) {
  JsonReader reader(source);
  ObjectFields root(reader, doc, "");
  sim::Room room;
  int version = 0;
  if (!root.Choice("format", {kRoomFormat1, kRoomFormat}, &version)) return Result<sim::Room>::Error(reader.error());
  const bool room2 = version == 1;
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
    if (room2) mopboard.OptionalNumber("depth", &room.mopboard_depth_cm);
    mopboard.Finish();
  }
  if (std::optional<ObjectFields> materials = root.OptionalObject("materials")) {
    for (const auto& [key, member] : MaterialKeys()) {
      if (!room2 && std::string_view(key) == "frame") continue;
      ReadMaterial(*materials, key, room2, &(room.materials.*member));  // absent: the default stays
    }
    materials->Finish();
  }
  if (root.Has("openings")) {
    if (const Json* list = root.Array("openings", "an array of openings {\"type\", \"wall\", \"offset\", \"width\", \"bottom\", \"top\"}")) {
      for (size_t k = 0; k < list->size() && reader.ok(); ++k) {
        ObjectFields f(reader, (*list)[k], ElementPath(root.PathOf("openings"), k));
        sim::Opening opening;
        ReadOpening(f, room2, &opening);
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
  if (room2 && root.Has("lights")) {
    if (const Json* list = root.Array("lights", "an array of lamps {\"x\", \"y\", \"z\", \"intensity\"}")) {
      for (size_t k = 0; k < list->size() && reader.ok(); ++k) {
        ObjectFields f(reader, (*list)[k], ElementPath(root.PathOf("lights"), k));
        sim::RoomLight l;
        f.Number("x", &l.position_cm.x());
        f.Number("y", &l.position_cm.y());
        f.Number("z", &l.position_cm.z());
        f.Number("intensity", &l.intensity);
        f.Finish();
        room.lights.push_back(l);
      }
    }
  }
  if (room2) {
    if (std::optional<ObjectFields> sun = root.OptionalObject("sun")) {
      sim::Sun sn;
      double azimuth_deg = 0, elevation_deg = 0;
      if (sun->Number("azimuth_deg", &azimuth_deg)) sn.azimuth_rad = RadiansFromFileDegrees(azimuth_deg);
      if (sun->Number("elevation_deg", &elevation_deg)) sn.elevation_rad = RadiansFromFileDegrees(elevation_deg);
      sun->Number("intensity", &sn.intensity);
      if (sun->Finish()) room.sun = sn;
    }
  }
  if (room2 && root.Has("furniture")) {
    if (const Json* list = root.Array("furniture", "an array of boxes {\"x\", \"y\", \"width\", \"depth\", \"height\", ...}")) {
      for (size_t k = 0; k < list->size() && reader.ok(); ++k) {
        ObjectFields f(reader, (*list)[k], ElementPath(root.PathOf("furniture"), k));
        sim::Furniture piece;
        f.Number("x", &piece.x_cm);
        f.Number("y", &piece.y_cm);
        f.Number("width", &piece.width_cm);
        f.Number("depth", &piece.depth_cm);
        f.Number("height", &piece.height_cm);
        double heading_deg = 0;
        if (f.OptionalNumber("heading_deg", &heading_deg)) piece.heading_rad = RadiansFromFileDegrees(heading_deg);
        ReadMaterial(f, "material", true, &piece.material);
        if (std::optional<ObjectFields> legs = f.OptionalObject("legs")) {
          sim::Furniture::Legs l;
          legs->Number("clearance", &l.clearance_cm);
          legs->Number("size", &l.size_cm);
          if (legs->Finish()) piece.legs = l;
        }
        f.Finish();
        room.furniture.push_back(piece);
      }
    }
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
  if (room.mopboard_depth_cm != 0.0) j["mopboard"]["depth"] = room.mopboard_depth_cm;
  Json materials = Json::object();
  for (const auto& [key, member] : MaterialKeys()) materials[key] = MaterialJson(room.materials.*member);
  j["materials"] = std::move(materials);
  Json openings = Json::array();
  for (const sim::Opening& o : room.openings) {
    Json oj = OpeningJson(o);
    if (o.frame) oj["frame"] = {{"width", o.frame->width_cm}, {"depth", o.frame->depth_cm}};
    if (o.open_deg != 0.0) oj["open_deg"] = o.open_deg;
    if (o.daylight) oj["daylight"] = *o.daylight;
    openings.push_back(std::move(oj));
  }
  j["openings"] = std::move(openings);
  if (!room.lights.empty()) {
    Json lights = Json::array();
    for (const sim::RoomLight& l : room.lights)
      lights.push_back({{"x", l.position_cm.x()}, {"y", l.position_cm.y()}, {"z", l.position_cm.z()}, {"intensity", l.intensity}});
    j["lights"] = std::move(lights);
  }
  if (!room.furniture.empty()) {
    Json list = Json::array();
    for (const sim::Furniture& f : room.furniture) {
      Json p = {{"x", f.x_cm}, {"y", f.y_cm}, {"width", f.width_cm}, {"depth", f.depth_cm}, {"height", f.height_cm},
                {"heading_deg", FileDegreesFromRadians(f.heading_rad)}, {"material", MaterialJson(f.material)}};
      if (f.legs) p["legs"] = {{"clearance", f.legs->clearance_cm}, {"size", f.legs->size_cm}};
      list.push_back(std::move(p));
    }
    j["furniture"] = std::move(list);
  }
  if (room.sun) {
    j["sun"] = {{"azimuth_deg", FileDegreesFromRadians(room.sun->azimuth_rad)},
                {"elevation_deg", FileDegreesFromRadians(room.sun->elevation_rad)},
                {"intensity", room.sun->intensity}};
  }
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
