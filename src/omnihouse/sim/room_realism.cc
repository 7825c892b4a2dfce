// SPDX-License-Identifier: MIT
#include "omnihouse/sim/room_realism.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <tuple>
#include <utility>
#include <vector>

#include "omnihouse/geometry/polygon.h"
#include "omnihouse/geometry/pose2.h"
#include "omnihouse/sim/draws.h"

namespace omnihouse::sim {
namespace {

using Rgb = Eigen::Vector3d;
using Quad = std::vector<Eigen::Vector2d>;  // an open leaf, OpenLeafCorners

// The realism's random stream is seeded with seed ^ this, so that it is not the geometry's
// (GenerateRoom draws from `seed` itself) and a varied room keeps the plain room's shape.
constexpr unsigned kRealismStream = 0x9E3779B9u;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
// What an open leaf keeps from the other walls' mopboard faces, the start footprint, the
// furniture and the other leaves, cm.
constexpr double kLeafToWallCm = 2.0;
constexpr double kLeafToStartCm = 10.0;
constexpr double kLeafToObjectCm = 5.0;
// What a lamp keeps from the furniture and the open leaves, cm, and the draws for a lamp's place.
constexpr double kLampToObjectCm = 20.0;
constexpr int kLampAttempts = 40;
// Draws of an open door's angle before the door stays closed.
constexpr int kLeafAttempts = 4;

// The palettes (linear RGB), docs/simulator.md "Varied rooms". sRGB approximations in the comments.
const Rgb kLightWood{0.50, 0.32, 0.16};  // oak, beech: sRGB ~ (188, 155, 112)
const Rgb kDarkWood{0.12, 0.06, 0.03};   // walnut, stained: ~ (97, 69, 48)
const Rgb kLightTile{0.70, 0.67, 0.60};  // ~ (219, 213, 203)
const Rgb kDarkTile{0.06, 0.06, 0.07};   // slate: ~ (70, 70, 74)
const Rgb kOffWhite{0.85, 0.80, 0.68};   // magnolia: ~ (238, 231, 215)
const std::array<Rgb, 4> kCarpets = {Rgb{0.45, 0.38, 0.28}, Rgb{0.25, 0.25, 0.25}, Rgb{0.12, 0.15, 0.22},
                                     Rgb{0.30, 0.12, 0.10}};  // beige, grey, blue-grey, red-brown
const std::array<Rgb, 6> kPaints = {Rgb{0.55, 0.65, 0.75}, Rgb{0.50, 0.58, 0.42}, Rgb{0.85, 0.75, 0.45},
                                    Rgb{0.60, 0.30, 0.18}, Rgb{0.45, 0.45, 0.45},
                                    Rgb{0.80, 0.55, 0.55}};  // pale blue, sage, pale yellow, terracotta, grey, pink

// One of the cases, by their percentages (summing to 100).
size_t Pick(Draws& draws, std::initializer_list<int> percents) {
  int r = static_cast<int>(draws.Int(0, 99));
  size_t i = 0;
  for (const int p : percents) {
    if (r < p) return i;
    r -= p;
    ++i;
  }
  return percents.size() - 1;
}

// `base` times a brightness factor in [lo, hi] (hundredths), each channel to hundredths in [0, 1].
Rgb Shade(Draws& draws, const Rgb& base, double lo = 0.85, double hi = 1.15) {
  const double f = draws.Step(lo, hi, 100);
  Rgb c;
  for (int i = 0; i < 3; ++i) c[i] = std::clamp(std::round(base[i] * f * 100.0) / 100.0, 0.0, 1.0);
  return c;
}

Rgb Grey(Draws& draws, double lo, double hi) {
  const double v = draws.Step(lo, hi, 100);
  return {v, v, v};
}

Material Plain(const Rgb& albedo) { return Material(albedo); }

Material Textured(const Rgb& albedo, Texture texture, double scale_cm, double contrast, double gloss) {
  Material m(albedo);
  m.texture = texture;
  m.scale_cm = scale_cm;
  m.contrast = contrast;
  m.gloss = gloss;
  return m;
}

Material DrawFloor(Draws& d) {
  switch (Pick(d, {25, 15, 15, 10, 20, 15})) {
    case 0: {  // light wood planks, oiled or lacquered
      const Rgb c = Shade(d, kLightWood);
      const double scale = d.Step(10, 20, 1), contrast = d.Step(0.15, 0.35, 100);
      return Textured(c, Texture::kPlanks, scale, contrast, d.Step(0.0, 0.3, 100));
    }
    case 1: {  // dark wood planks
      const Rgb c = Shade(d, kDarkWood);
      const double scale = d.Step(10, 20, 1), contrast = d.Step(0.2, 0.4, 100);
      return Textured(c, Texture::kPlanks, scale, contrast, d.Step(0.0, 0.4, 100));
    }
    case 2: {  // light tiles, glazed
      const Rgb c = Shade(d, kLightTile, 0.9, 1.1);
      const double scale = d.Step(20, 60, 1), contrast = d.Step(0.05, 0.15, 100);
      return Textured(c, Texture::kTiles, scale, contrast, d.Step(0.3, 0.7, 100));
    }
    case 3: {  // dark tiles
      const Rgb c = Shade(d, kDarkTile);
      const double scale = d.Step(30, 60, 1), contrast = d.Step(0.05, 0.2, 100);
      return Textured(c, Texture::kTiles, scale, contrast, d.Step(0.3, 0.7, 100));
    }
    case 4: {  // carpet
      const Rgb c = Shade(d, kCarpets[d.Index(kCarpets.size())]);
      const double scale = d.Step(0.4, 1.0, 10), contrast = d.Step(0.1, 0.3, 100);
      return Textured(c, Texture::kCarpet, scale, contrast, 0.0);
    }
    default: {  // painted concrete, linoleum, vinyl: one colour, a little sheen
      const Rgb c = Grey(d, 0.30, 0.60);
      Material m = Plain(c);
      m.gloss = d.Step(0.0, 0.2, 100);
      return m;
    }
  }
}

Material DrawWall(Draws& d) {
  Rgb c;
  switch (Pick(d, {45, 30, 25})) {
    case 0: c = Grey(d, 0.80, 0.88); break;                         // white paint
    case 1: c = Shade(d, kOffWhite, 0.95, 1.05); break;             // off-white
    default: c = Shade(d, kPaints[d.Index(kPaints.size())], 0.9, 1.1); break;  // a colour
  }
  if (!d.Percent(40)) return Plain(c);
  const double scale = d.Step(4, 10, 1);
  return Textured(c, Texture::kPlaster, scale, d.Step(0.03, 0.10, 100), 0.0);
}

Material DrawCeiling(Draws& d) {
  const Rgb c = Grey(d, 0.82, 0.90);
  if (!d.Percent(20)) return Plain(c);
  const double scale = d.Step(4, 10, 1);
  return Textured(c, Texture::kPlaster, scale, d.Step(0.02, 0.06, 100), 0.0);
}

Material DrawMopboard(Draws& d, const Material& wall) {
  switch (Pick(d, {40, 25, 20, 15})) {
    case 0: return Plain(Grey(d, 0.80, 0.88));                                           // white
    case 1: return Plain(Shade(d, d.Percent(50) ? kLightWood : kDarkWood));              // wood
    case 2: return Plain(wall.albedo);                                                   // painted as the wall
    default: return Plain(Grey(d, 0.04, 0.12));                                          // dark
  }
}

Material DrawDoor(Draws& d) {
  const bool light = d.Percent(60), painted = d.Percent(50);
  if (light) return Plain(painted ? Grey(d, 0.78, 0.86) : Shade(d, kLightWood));
  return Plain(painted ? Grey(d, 0.05, 0.12) : Shade(d, kDarkWood));
}

// ---- Geometry checks --------------------------------------------------------------------------

template <typename A, typename B>
double PolygonsDistance(const A& a, const B& b) {
  const std::vector<Eigen::Vector2d> pa(a.begin(), a.end()), pb(b.begin(), b.end());
  if (geometry::EvenOddInside(pa[0], pb) || geometry::EvenOddInside(pb[0], pa)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < pa.size(); ++i)
    for (size_t j = 0; j < pb.size(); ++j)
      best = std::min(best, geometry::SegmentDistance(pa[i], pa[(i + 1) % pa.size()], pb[j], pb[(j + 1) % pb.size()]));
  return best;
}

double PointToPolygonDistance(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon) {
  return geometry::EvenOddInside(p, polygon) ? 0.0 : geometry::DistanceToBoundary(p, polygon);
}

// The start footprint's clearance of `segment` (ValidateRoom's measure), cm.
double StartClearance(const Room& room, const Footprint& footprint, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const geometry::Pose2 vcs_from_room =
      geometry::GcsFromVehicle(room.start.x_cm, room.start.y_cm, room.start.heading_rad).Inverse();
  const Eigen::Vector2d half_body(0.5 * footprint.width_cm, 0.5 * footprint.length_cm);
  return geometry::RectangleSegmentClearance(half_body, vcs_from_room(a), vcs_from_room(b));
}

// Whether door k's leaf, open by its open_deg, is inside the room and clear of the other walls'
// mopboards, the start footprint, the furniture and the leaves already open.
bool LeafFits(const Room& room, int k, const std::vector<Quad>& open_leaves, const Footprint& footprint) {
  const Opening& o = room.openings[k];
  // 1 cm off the hinge, so that the leaf does not touch its own wall.
  const Quad inner = OpenLeafCorners(room, o, 1.0);
  for (const Eigen::Vector2d& p : inner)
    if (!geometry::PointInPolygon(p, room.corners)) return false;
  for (int w = 0; w < room.wall_count(); ++w) {
    if (w == o.wall) continue;
    for (size_t e = 0; e < inner.size(); ++e)
      if (geometry::SegmentDistance(inner[e], inner[(e + 1) % 4], room.WallStart(w), room.WallEnd(w)) <
          room.mopboard_depth_cm + kLeafToWallCm)
        return false;
  }
  const Quad leaf = OpenLeafCorners(room, o);
  for (size_t e = 0; e < leaf.size(); ++e)
    if (StartClearance(room, footprint, leaf[e], leaf[(e + 1) % 4]) < kLeafToStartCm) return false;
  for (const Furniture& f : room.furniture)
    if (PolygonsDistance(leaf, OrientedRectangleCorners({f.x_cm, f.y_cm}, f.width_cm, f.depth_cm, f.heading_rad)) <
        kLeafToObjectCm)
      return false;
  for (const Quad& other : open_leaves)
    if (PolygonsDistance(leaf, other) < kLeafToObjectCm) return false;
  return true;
}

// The widest frame opening k may have: to its wall's ends, half-way to its neighbours on the wall,
// to the ceiling, and for a window to the mopboard below its sill.
double FrameRoom(const Room& room, int k) {
  const Opening& o = room.openings[k];
  double room_cm = std::min(o.offset_cm, room.WallLength(o.wall) - o.offset_cm - o.width_cm);
  room_cm = std::min(room_cm, room.ceiling_height_cm - o.top_cm);
  if (o.type == Opening::Type::kWindow) room_cm = std::min(room_cm, o.bottom_cm - room.mopboard_height_cm);
  for (int j = 0; j < static_cast<int>(room.openings.size()); ++j) {
    const Opening& e = room.openings[j];
    if (j == k || e.wall != o.wall) continue;
    const double gap = e.offset_cm >= o.offset_cm ? e.offset_cm - (o.offset_cm + o.width_cm)
                                                  : o.offset_cm - (e.offset_cm + e.width_cm);
    room_cm = std::min(room_cm, 0.5 * gap);
  }
  return room_cm;
}

// A lamp's place: a pendant at least 60 cm from the walls, a floor lamp 30 to 60 cm from one,
// clear of the furniture and the open leaves; nullopt when kLampAttempts draws found none.
std::optional<Eigen::Vector2d> LampPlace(Draws& d, const Room& room, bool pendant, const std::vector<Quad>& leaves) {
  const Eigen::AlignedBox2d bounds = geometry::BoundingBox(room.corners);
  const Eigen::Vector2d lo = bounds.min(), hi = bounds.max();
  for (int attempt = 0; attempt < kLampAttempts; ++attempt) {
    const double x = *d.Cm(lo.x(), hi.x());  // two statements: the order of the draws is fixed
    const Eigen::Vector2d p(x, *d.Cm(lo.y(), hi.y()));
    if (!geometry::PointInPolygon(p, room.corners)) continue;
    const double to_wall = geometry::DistanceToBoundary(p, room.corners);
    if (pendant ? to_wall < 60.0 : (to_wall < 30.0 || to_wall > 60.0)) continue;
    bool clear = true;
    for (const Furniture& f : room.furniture)
      clear = clear && PointToPolygonDistance(p, OrientedRectangleCorners({f.x_cm, f.y_cm}, f.width_cm, f.depth_cm,
                                                                          f.heading_rad)) >= kLampToObjectCm;
    for (const Quad& leaf : leaves)
      clear = clear && PointToPolygonDistance(p, leaf) >= kLampToObjectCm;
    if (clear) return p;
  }
  return std::nullopt;
}

std::string Num(double v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

std::string_view RoomRealismName(RoomRealism realism) { return realism == RoomRealism::kVaried ? "varied" : "plain"; }

std::optional<RoomRealism> RoomRealismFromName(std::string_view name) {
  if (name == "plain") return RoomRealism::kPlain;
  if (name == "varied") return RoomRealism::kVaried;
  return std::nullopt;
}

std::string RoomRealismOptions::Check() const {
  for (const auto& [name, lo, hi, min, max] : {
           std::tuple{"mopboard_height_min_cm, mopboard_height_max_cm", mopboard_height_min_cm, mopboard_height_max_cm, 0.0, 1000.0},
           std::tuple{"mopboard_depth_min_cm, mopboard_depth_max_cm", mopboard_depth_min_cm, mopboard_depth_max_cm, 0.0, 5.0},
           std::tuple{"frame_width_min_cm, frame_width_max_cm", frame_width_min_cm, frame_width_max_cm, 0.0, 50.0},
           std::tuple{"frame_depth_min_cm, frame_depth_max_cm", frame_depth_min_cm, frame_depth_max_cm, 0.0, 10.0},
           std::tuple{"open_min_deg, open_max_deg", open_min_deg, open_max_deg, 0.0, 90.0},
           std::tuple{"daylight_min, daylight_max", daylight_min, daylight_max, 0.0, 100.0},
           std::tuple{"sun_elevation_min_deg, sun_elevation_max_deg", sun_elevation_min_deg, sun_elevation_max_deg, 0.0, 90.0},
           std::tuple{"sun_intensity_min, sun_intensity_max", sun_intensity_min, sun_intensity_max, 0.0, 10000.0}}) {
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo >= min && lo <= hi && hi <= max))
      return std::string(name) + ": expected " + Num(min) + " <= min <= max <= " + Num(max) + ", got " + Num(lo) + " and " +
             Num(hi);
  }
  if (!(mopboard_height_min_cm >= 1)) return "mopboard_height_min_cm: must be >= 1";
  if (!(frame_width_min_cm >= 1)) return "frame_width_min_cm: must be >= 1";
  if (!(open_min_deg >= 1)) return "open_min_deg: must be >= 1";
  if (!(sun_elevation_min_deg >= 1 && sun_elevation_max_deg <= 89))
    return "sun_elevation_min_deg, sun_elevation_max_deg: expected 1 <= min <= max <= 89";
  for (const auto& [name, p] : {std::pair{"flush_mopboard_percent", flush_mopboard_percent},
                                std::pair{"door_frame_percent", door_frame_percent},
                                std::pair{"window_frame_percent", window_frame_percent},
                                std::pair{"open_door_percent", open_door_percent}, std::pair{"night_percent", night_percent},
                                std::pair{"sun_percent", sun_percent}, std::pair{"lamps_day_percent", lamps_day_percent},
                                std::pair{"lamps_night_percent", lamps_night_percent}})
    if (p < 0 || p > 100) return std::string(name) + ": " + std::to_string(p) + " is outside 0..100";
  if (max_lamps < 1 || max_lamps > 8) return "max_lamps: " + std::to_string(max_lamps) + " is outside 1..8";
  if (!(footprint.length_cm > 0 && footprint.width_cm > 0)) return "footprint: length and width must be > 0";
  return "";
}

Result<Room> DrawRealism(RoomRealism realism, unsigned seed, Room room, const RoomRealismOptions& o) {
  if (const std::string problem = o.Check(); !problem.empty())
    return Result<Room>::Error("room realism options: " + problem);
  if (const auto problem = ValidateRoom(room, o.footprint))
    return Result<Room>::Error("room " + room.name + ": " + problem->field + ": " + problem->message);
  if (realism == RoomRealism::kPlain) return room;

  // The order of the draws is part of the format of a varied room: change it only on purpose.
  Draws d(seed ^ kRealismStream);
  const bool night = d.Percent(o.night_percent);
  Materials& m = room.materials;
  m.floor = DrawFloor(d);
  m.wall = DrawWall(d);
  m.ceiling = DrawCeiling(d);

  // The mopboard: no higher than the lowest sill, its face nearer the wall than the start footprint is.
  double lowest_sill = room.ceiling_height_cm - 1.0;
  for (const Opening& op : room.openings)
    if (op.type == Opening::Type::kWindow) lowest_sill = std::min(lowest_sill, op.bottom_cm);
  const double height_max = std::min(o.mopboard_height_max_cm, lowest_sill);
  room.mopboard_height_cm = *d.Cm(std::min(o.mopboard_height_min_cm, height_max), height_max);
  double start_clearance = std::numeric_limits<double>::infinity();
  for (int k = 0; k < room.wall_count(); ++k)
    start_clearance = std::min(start_clearance, StartClearance(room, o.footprint, room.WallStart(k), room.WallEnd(k)));
  const bool flush = d.Percent(o.flush_mopboard_percent);
  const double depth = d.Step(o.mopboard_depth_min_cm, o.mopboard_depth_max_cm, 10);
  room.mopboard_depth_cm = flush || !(depth < start_clearance - 1.0) ? 0.0 : depth;
  m.mopboard = DrawMopboard(d, m.wall);

  m.door = DrawDoor(d);
  m.frame = d.Percent(60) ? Plain(Grey(d, 0.80, 0.88)) : Plain(m.door.albedo);
  const double frame_width = *d.Cm(o.frame_width_min_cm, o.frame_width_max_cm);
  const double frame_depth = d.Step(o.frame_depth_min_cm, o.frame_depth_max_cm, 10);

  // Each opening in turn: its frame, a door's leaf, a window's daylight.
  std::vector<Quad> open_leaves;
  for (int k = 0; k < static_cast<int>(room.openings.size()); ++k) {
    Opening& op = room.openings[k];
    const bool door = op.type == Opening::Type::kDoor;
    op.frame.reset();
    op.open_deg = 0.0;
    op.daylight.reset();
    if (d.Percent(door ? o.door_frame_percent : o.window_frame_percent)) {
      const double room_cm = std::floor(FrameRoom(room, k));
      if (room_cm >= o.frame_width_min_cm) op.frame = OpeningFrame{std::min(frame_width, room_cm), frame_depth};
    }
    if (door) {
      if (!d.Percent(o.open_door_percent)) continue;
      for (int attempt = 0; attempt < kLeafAttempts; ++attempt) {
        op.open_deg = *d.Cm(o.open_min_deg, o.open_max_deg);
        if (LeafFits(room, k, open_leaves, o.footprint)) break;
        op.open_deg = 0.0;
      }
      if (op.open_deg > 0.0) open_leaves.push_back(OpenLeafCorners(room, op));
    } else {
      op.daylight = night ? 0.0 : d.Step(o.daylight_min, o.daylight_max, 10);
    }
  }

  room.sun.reset();
  const bool daylight = std::any_of(room.openings.begin(), room.openings.end(),
                                    [](const Opening& op) { return op.daylight && *op.daylight > 0.0; });
  if (daylight && d.Percent(o.sun_percent)) {
    Sun sun;
    sun.azimuth_rad = *d.Cm(0, 359) * kRadPerDeg;
    sun.elevation_rad = *d.Cm(o.sun_elevation_min_deg, o.sun_elevation_max_deg) * kRadPerDeg;
    sun.intensity = *d.Cm(o.sun_intensity_min, o.sun_intensity_max);
    room.sun = sun;
  }

  room.lights.clear();
  if (d.Percent(night ? o.lamps_night_percent : o.lamps_day_percent)) {
    const int lamps = static_cast<int>(d.Int(1, o.max_lamps));
    for (int i = 0; i < lamps; ++i) {
      const bool pendant = d.Percent(60);
      const double z = pendant ? room.ceiling_height_cm - *d.Cm(30, 60)
                               : std::min(*d.Cm(140, 170), room.ceiling_height_cm - 10.0);
      const double intensity = pendant ? d.Step(1.5, 4.0, 10) : d.Step(0.5, 2.0, 10);
      const std::optional<Eigen::Vector2d> at = LampPlace(d, room, pendant, open_leaves);
      if (!at || !(z > 0.0)) continue;
      room.lights.push_back(RoomLight{Eigen::Vector3d(at->x(), at->y(), z), intensity});
    }
  }

  // Generated pillars (floor to ceiling, no legs) are plastered and painted as the walls.
  for (Furniture& f : room.furniture)
    if (!f.legs && f.height_cm == room.ceiling_height_cm) f.material = m.wall;

  room.description += (room.description.empty() ? "" : " ") + std::string("Its look drawn as ordinary homes have it (") +
                      "realism varied, seed " + std::to_string(seed) + ").";
  if (const auto problem = ValidateRoom(room, o.footprint))  // a bug in the draws above, never the caller's input
    return Result<Room>::Error("DrawRealism made an invalid room (a bug): " + problem->field + ": " + problem->message);
  return room;
}

}  // namespace omnihouse::sim
