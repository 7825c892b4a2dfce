// SPDX-License-Identifier: MIT
#include "omnihouse/sim/room.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <utility>

#include "omnihouse/geometry/polygon.h"
#include "omnihouse/geometry/pose2.h"

namespace omnihouse::sim {
namespace {

// Walls shorter than this count as zero-length, cm.
constexpr double kMinWallLengthCm = 1.0;
// Adjacent walls are perpendicular when |cos| of their angle is at most this.
constexpr double kMaxAbsCosPerpendicular = 1e-6;

// ---- Messages -------------------------------------------------------------------------------

// The shortest decimal that reads back as x ("35", "2.8", "nan", "inf").
std::string Num(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
  if (ec != std::errc()) return std::to_string(x);
  return std::string(buf, end);
}

// x to 1e-6, for numbers computed through rotations (4 rather than 3.9999999999999996).
double Tidy(double x) { return std::round(x * 1e6) / 1e6; }

// Appended rather than "(" + ...: that trips a GCC 12 -Wrestrict false positive.
std::string Point(const Eigen::Vector2d& p) {
  std::string text = "(";
  return text.append(Num(p.x())).append(", ").append(Num(p.y())).append(")");
}

std::string Rgb(const Eigen::Vector3d& c) {
  std::string text = "[";
  return text.append(Num(c[0])).append(", ").append(Num(c[1])).append(", ").append(Num(c[2])).append("]");
}

std::string Index(std::string_view array, int k) { return std::string(array) + "[" + std::to_string(k) + "]"; }

RoomProblem Problem(std::string field, std::string message) { return {std::move(field), std::move(message)}; }

// ---- The rules ------------------------------------------------------------------------------

bool Finite(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

std::optional<RoomProblem> CheckFinite(const Room& room) {
  for (int k = 0; k < room.wall_count(); ++k) {
    if (!Finite(room.corners[k])) {
      return Problem(Index("corners", k), "expected finite coordinates [x, y] in cm, got " + Point(room.corners[k]));
    }
  }
  const auto number = [](const char* field, double x) -> std::optional<RoomProblem> {
    if (std::isfinite(x)) return std::nullopt;
    return Problem(field, "expected a finite number, got " + Num(x));
  };
  if (auto p = number("ceiling_height", room.ceiling_height_cm)) return p;
  if (auto p = number("mopboard.height", room.mopboard_height_cm)) return p;
  const Materials& m = room.materials;
  for (const auto& [name, c] : {std::pair{"materials.floor", &m.floor}, std::pair{"materials.wall", &m.wall},
                                std::pair{"materials.ceiling", &m.ceiling}, std::pair{"materials.mopboard", &m.mopboard},
                                std::pair{"materials.door", &m.door}, std::pair{"materials.window", &m.window}}) {
    if (!c->albedo.allFinite()) return Problem(name, "expected a finite linear RGB albedo, got " + Rgb(c->albedo));
  }
  for (int k = 0; k < static_cast<int>(room.openings.size()); ++k) {
    const Opening& o = room.openings[k];
    const std::string path = Index("openings", k);
    for (const auto& [key, x] : {std::pair{".offset", o.offset_cm}, std::pair{".width", o.width_cm},
                                 std::pair{".bottom", o.bottom_cm}, std::pair{".top", o.top_cm}}) {
      if (auto p = number("", x)) return Problem(path + key, p->message);
    }
  }
  if (auto p = number("start.x", room.start.x_cm)) return p;
  if (auto p = number("start.y", room.start.y_cm)) return p;
  if (auto p = number("start.heading_deg", room.start.heading_rad)) return p;
  return std::nullopt;
}

std::optional<RoomProblem> CheckPolygon(const Room& room) {
  const int n = room.wall_count();
  if (n < 4) {
    return Problem("corners", "expected at least 4 corners (a closed polygon of walls), got " + std::to_string(n));
  }
  for (int k = 0; k < n; ++k) {
    if (room.WallLength(k) < kMinWallLengthCm) {
      return Problem(Index("corners", (k + 1) % n),
                     "wall " + std::to_string(k) + " from corners[" + std::to_string(k) + "] " +
                         Point(room.WallStart(k)) + " to corners[" + std::to_string((k + 1) % n) + "] " +
                         Point(room.WallEnd(k)) + " is " + Num(room.WallLength(k)) + " cm long; expected at least " +
                         Num(kMinWallLengthCm) + " cm");
    }
  }
  // Walls k - 1 and k meet at corner k. Collinear (cos +1) and folded-back (cos -1) walls fail too.
  for (int k = 0; k < n; ++k) {
    const int prev = (k + n - 1) % n;
    const Eigen::Vector2d u = (room.WallEnd(prev) - room.WallStart(prev)).normalized();
    const Eigen::Vector2d v = (room.WallEnd(k) - room.WallStart(k)).normalized();
    const double cos_angle = u.dot(v);
    if (std::abs(cos_angle) > kMaxAbsCosPerpendicular) {
      const double angle_deg = std::acos(std::clamp(cos_angle, -1.0, 1.0)) * 180.0 / std::numbers::pi;
      return Problem(Index("corners", k), "walls " + std::to_string(prev) + " and " + std::to_string(k) +
                                              " meet at " + Point(room.corners[k]) + " turning by " + Num(angle_deg) +
                                              " degrees (cos " + Num(cos_angle) +
                                              "); expected perpendicular walls (|cos| <= " +
                                              Num(kMaxAbsCosPerpendicular) + ")");
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through corner 0
      if (const auto at = geometry::SegmentMeetingPoint(room.WallStart(i), room.WallEnd(i), room.WallStart(j),
                                                        room.WallEnd(j))) {
        return Problem("corners", "walls " + std::to_string(i) + " and " + std::to_string(j) +
                                      " (not adjacent) cross or touch at " + Point(*at) +
                                      "; expected a simple polygon");
      }
    }
  }
  const double area = geometry::SignedArea(room.corners);
  if (!(area > 0.0)) {
    return Problem("corners", "expected the corners counter-clockwise seen from above (a positive signed area), got a "
                              "signed area of " + Num(area) + " cm^2 (clockwise)");
  }
  return std::nullopt;
}

std::optional<RoomProblem> CheckMaterial(const std::string& name, const Material& m) {
  if (!(m.albedo.allFinite() && m.albedo.minCoeff() >= 0.0 && m.albedo.maxCoeff() <= 1.0))
    return Problem(name, "expected a linear RGB albedo with each channel in [0, 1], got " + Rgb(m.albedo));
  if (!(m.scale_cm == 0.0 || (m.scale_cm >= 0.1 && m.scale_cm <= 1000.0)))
    return Problem(name + ".scale", "expected a texture scale in [0.1, 1000] cm, got " + Num(m.scale_cm));
  if (!(m.contrast >= 0.0 && m.contrast <= 1.0))
    return Problem(name + ".contrast", "expected a contrast in [0, 1], got " + Num(m.contrast));
  if (!(m.gloss >= 0.0 && m.gloss <= 1.0)) return Problem(name + ".gloss", "expected a gloss in [0, 1], got " + Num(m.gloss));
  return std::nullopt;
}

std::optional<RoomProblem> CheckHeightsAndMaterials(const Room& room) {
  if (!(room.ceiling_height_cm > 0.0)) {
    return Problem("ceiling_height", "expected a positive height in cm, got " + Num(room.ceiling_height_cm));
  }
  if (!(room.mopboard_height_cm > 0.0)) {
    return Problem("mopboard.height", "expected a positive height in cm, got " + Num(room.mopboard_height_cm));
  }
  if (!(room.mopboard_height_cm < room.ceiling_height_cm)) {
    return Problem("mopboard.height", "expected a height below the ceiling (" + Num(room.ceiling_height_cm) +
                                          " cm), got " + Num(room.mopboard_height_cm));
  }
  const Materials& m = room.materials;
  for (const auto& [name, c] : {std::pair{"materials.floor", &m.floor}, std::pair{"materials.wall", &m.wall},
                                std::pair{"materials.ceiling", &m.ceiling}, std::pair{"materials.mopboard", &m.mopboard},
                                std::pair{"materials.door", &m.door}, std::pair{"materials.window", &m.window}}) {
    if (auto p = CheckMaterial(name, *c)) return p;
  }
  return std::nullopt;
}

std::optional<RoomProblem> CheckOpenings(const Room& room) {
  const int n = room.wall_count();
  for (int k = 0; k < static_cast<int>(room.openings.size()); ++k) {
    const Opening& o = room.openings[k];
    const std::string path = Index("openings", k);
    const bool door = o.type == Opening::Type::kDoor;
    if (o.wall < 0 || o.wall >= n) {
      return Problem(path + ".wall", "expected a wall index in [0, " + std::to_string(n - 1) + "] (the room has " +
                                         std::to_string(n) + " walls), got " + std::to_string(o.wall));
    }
    const double length = room.WallLength(o.wall);
    if (!(o.offset_cm >= 0.0)) return Problem(path + ".offset", "expected an offset >= 0 cm, got " + Num(o.offset_cm));
    if (!(o.width_cm > 0.0)) return Problem(path + ".width", "expected a positive width in cm, got " + Num(o.width_cm));
    if (!(o.offset_cm + o.width_cm <= length)) {
      return Problem(path + ".width", "expected the opening inside wall " + std::to_string(o.wall) + " (" +
                                          Num(length) + " cm long), but offset + width = " + Num(o.offset_cm) +
                                          " + " + Num(o.width_cm) + " = " + Num(o.offset_cm + o.width_cm) + " cm");
    }
    if (!(o.bottom_cm >= 0.0)) return Problem(path + ".bottom", "expected a bottom >= 0 cm, got " + Num(o.bottom_cm));
    if (door && o.bottom_cm != 0.0) {
      return Problem(path + ".bottom", "expected bottom 0: a door reaches the floor, got " + Num(o.bottom_cm));
    }
    if (!door && !(o.bottom_cm >= room.mopboard_height_cm)) {
      return Problem(path + ".bottom",
                     "expected a window's bottom at or above the mopboard (" + Num(room.mopboard_height_cm) +
                         " cm), got " + Num(o.bottom_cm) +
                         ": the mopboard runs unbroken below a window (only doors interrupt it), and the lower "
                         "camera finds the walls by the floor/mopboard boundary");
    }
    if (!(o.top_cm > o.bottom_cm)) {
      return Problem(path + ".top", "expected a top above the bottom (" + Num(o.bottom_cm) + " cm), got " + Num(o.top_cm));
    }
    if (!(o.top_cm <= room.ceiling_height_cm)) {
      return Problem(path + ".top", "expected a top at or below the ceiling (" + Num(room.ceiling_height_cm) +
                                        " cm), got " + Num(o.top_cm));
    }
    for (int j = 0; j < k; ++j) {
      const Opening& e = room.openings[j];
      if (e.wall == o.wall && o.offset_cm < e.offset_cm + e.width_cm && e.offset_cm < o.offset_cm + o.width_cm) {
        return Problem(path + ".offset", "overlaps openings[" + std::to_string(j) + "] on wall " +
                                             std::to_string(o.wall) + ": [" + Num(o.offset_cm) + ", " +
                                             Num(o.offset_cm + o.width_cm) + ") and [" + Num(e.offset_cm) + ", " +
                                             Num(e.offset_cm + e.width_cm) + ") cm along the wall; expected "
                                             "openings on one wall not to overlap");
      }
    }
  }
  return std::nullopt;
}

std::optional<RoomProblem> CheckStart(const Room& room, const Footprint& footprint) {
  const Eigen::Vector2d v(room.start.x_cm, room.start.y_cm);
  const std::string pose = Point(v) + " heading " + Num(room.start.heading_rad * 180.0 / std::numbers::pi) + " degrees";
  // A start on an edge may pass here either way; the footprint clearance below then reports it.
  if (!geometry::EvenOddInside(v, room.corners)) {
    return Problem("start", "expected the start position inside the room, got " + Point(v) + ", outside the polygon");
  }
  // The footprint in the VCS: V_x (width) right, V_y (length) forward, centred on V.
  const geometry::Pose2 vcs_from_gcs = geometry::GcsFromVehicle(v.x(), v.y(), room.start.heading_rad).Inverse();
  const Eigen::Vector2d half_body(0.5 * footprint.width_cm, 0.5 * footprint.length_cm);
  int worst_wall = -1;
  double worst = std::numeric_limits<double>::infinity();
  for (int k = 0; k < room.wall_count(); ++k) {
    const double clearance =
        geometry::RectangleSegmentClearance(half_body, vcs_from_gcs(room.WallStart(k)), vcs_from_gcs(room.WallEnd(k)));
    if (clearance < worst) {
      worst = clearance;
      worst_wall = k;
    }
  }
  if (worst <= room.mopboard_depth_cm) {  // the mopboard's face stands this far proud of the wall
    const std::string how = worst < 0.0 ? "crosses wall " + std::to_string(worst_wall) + ", which reaches " +
                                              Num(Tidy(-worst)) + " cm into it"
                                        : "touches wall " + std::to_string(worst_wall);
    return Problem("start", "expected the " + Num(footprint.length_cm) + " x " + Num(footprint.width_cm) +
                                " cm footprint (length along the heading, centred on V) clear of every wall, but at " +
                                pose + " it " + how + " (clearance " + Num(Tidy(worst)) + " cm)");
  }
  return std::nullopt;
}

// room/2: the mopboard's depth, frames, open doors, daylight, lights, furniture.
std::optional<RoomProblem> CheckRoom2(const Room& room, const Footprint& footprint) {
  if (!(room.mopboard_depth_cm >= 0.0 && room.mopboard_depth_cm <= 5.0))
    return Problem("mopboard.depth", "expected a depth in [0, 5] cm, got " + Num(room.mopboard_depth_cm));
  if (auto p = CheckMaterial("materials.frame", room.materials.frame)) return p;
  if (room.sun) {
    const Sun& sun = *room.sun;
    if (!std::isfinite(sun.azimuth_rad)) return Problem("sun.azimuth_deg", "expected a finite angle");
    if (!(sun.elevation_rad > 0.0 && sun.elevation_rad < 0.5 * std::numbers::pi))
      return Problem("sun.elevation_deg", "expected an elevation in (0, 90) degrees, got " +
                                              Num(sun.elevation_rad * 180.0 / std::numbers::pi));
    if (!(sun.intensity >= 0.0 && sun.intensity <= 10000.0))
      return Problem("sun.intensity", "expected an intensity in [0, 10000], got " + Num(sun.intensity));
  }
  for (int k = 0; k < static_cast<int>(room.openings.size()); ++k) {
    const Opening& o = room.openings[k];
    const std::string path = Index("openings", k);
    if (o.frame) {
      if (!(o.frame->width_cm > 0.0 && o.frame->width_cm <= 50.0))
        return Problem(path + ".frame.width", "expected a width in (0, 50] cm, got " + Num(o.frame->width_cm));
      if (!(o.frame->depth_cm >= 0.0 && o.frame->depth_cm <= 10.0))
        return Problem(path + ".frame.depth", "expected a depth in [0, 10] cm, got " + Num(o.frame->depth_cm));
      const double length = room.WallLength(o.wall);
      if (!(o.offset_cm - o.frame->width_cm >= 0.0 && o.offset_cm + o.width_cm + o.frame->width_cm <= length))
        return Problem(path + ".frame.width", "expected the frame inside wall " + std::to_string(o.wall) + " (" +
                                                  Num(length) + " cm long)");
      if (!(o.top_cm + o.frame->width_cm <= room.ceiling_height_cm))
        return Problem(path + ".frame.width", "expected the frame's head below the ceiling");
    }
    if (!(o.open_deg >= 0.0 && o.open_deg <= 90.0))
      return Problem(path + ".open_deg", "expected an angle in [0, 90] degrees, got " + Num(o.open_deg));
    if (o.open_deg > 0.0 && o.type != Opening::Type::kDoor)
      return Problem(path + ".open_deg", "only a door opens (a window's is always 0)");
    if (o.daylight && o.type != Opening::Type::kWindow) return Problem(path + ".daylight", "only a window has daylight");
    if (o.daylight && !(*o.daylight >= 0.0 && *o.daylight <= 100.0))
      return Problem(path + ".daylight", "expected a multiple in [0, 100] of a white wall's radiance, got " + Num(*o.daylight));
  }
  for (int k = 0; k < static_cast<int>(room.lights.size()); ++k) {
    const RoomLight& l = room.lights[k];
    const std::string path = Index("lights", k);
    if (!(l.position_cm.allFinite() && geometry::EvenOddInside(l.position_cm.head<2>(), room.corners) &&
          l.position_cm.z() > 0.0 && l.position_cm.z() < room.ceiling_height_cm))
      return Problem(path, "expected a lamp inside the room, between the floor and the ceiling, got " + Rgb(l.position_cm));
    if (!(l.intensity >= 0.0 && l.intensity <= 1000.0))
      return Problem(path + ".intensity", "expected an intensity in [0, 1000], got " + Num(l.intensity));
  }
  if (room.furniture.size() > 200) return Problem("furniture", "expected at most 200 pieces");
  const geometry::Pose2 vcs_from_room =
      geometry::GcsFromVehicle(room.start.x_cm, room.start.y_cm, room.start.heading_rad).Inverse();
  const Eigen::Vector2d half_body(0.5 * footprint.width_cm, 0.5 * footprint.length_cm);
  for (int k = 0; k < static_cast<int>(room.furniture.size()); ++k) {
    const Furniture& f = room.furniture[k];
    const std::string path = Index("furniture", k);
    if (!(std::isfinite(f.x_cm) && std::isfinite(f.y_cm) && std::isfinite(f.heading_rad)))
      return Problem(path, "expected finite x, y and heading_deg");
    if (!(f.width_cm > 0.0 && f.depth_cm > 0.0 && f.width_cm <= 2000.0 && f.depth_cm <= 2000.0))
      return Problem(path + ".width", "expected a width and depth in (0, 2000] cm");
    if (!(f.height_cm > 0.0 && f.height_cm <= room.ceiling_height_cm))
      return Problem(path + ".height", "expected a height above 0 and at most the ceiling's, got " + Num(f.height_cm));
    if (auto p = CheckMaterial(path + ".material", f.material)) return p;
    if (f.legs) {
      if (!(f.legs->clearance_cm > 0.0 && f.legs->clearance_cm < f.height_cm))
        return Problem(path + ".legs.clearance", "expected a clearance in (0, height), got " + Num(f.legs->clearance_cm));
      if (!(f.legs->size_cm > 0.0 && 2.0 * f.legs->size_cm <= std::min(f.width_cm, f.depth_cm)))
        return Problem(path + ".legs.size", "expected a leg in (0, half the width and depth], got " + Num(f.legs->size_cm));
    }
    for (const Eigen::Vector2d& c : OrientedRectangleCorners({f.x_cm, f.y_cm}, f.width_cm, f.depth_cm, f.heading_rad))
      if (!geometry::EvenOddInside(c, room.corners))
        return Problem(path, "expected the piece inside the room, but its corner " + Point(c) + " is outside");
    for (const auto& obstacle : FurnitureObstacles(f, kRobotHeightCm))
      for (size_t i = 0; i < obstacle.size(); ++i)
        if (geometry::RectangleSegmentClearance(half_body, vcs_from_room(obstacle[i]),
                                                vcs_from_room(obstacle[(i + 1) % obstacle.size()])) <= 0.0)
          return Problem("start", "expected the robot's footprint clear of furniture[" + std::to_string(k) + "]");
  }
  return std::nullopt;
}

}  // namespace

std::vector<Eigen::Vector2d> OrientedRectangleCorners(const Eigen::Vector2d& center, double width_cm, double depth_cm,
                                                      double heading_rad) {
  const Eigen::Vector2d u(std::cos(heading_rad), std::sin(heading_rad)), v(-u.y(), u.x());
  const Eigen::Vector2d a = 0.5 * width_cm * u, b = 0.5 * depth_cm * v;
  return {center - a - b, center + a - b, center + a + b, center - a + b};
}

std::vector<std::vector<Eigen::Vector2d>> FurnitureObstacles(const Furniture& f, double robot_height_cm) {
  const Eigen::Vector2d c(f.x_cm, f.y_cm);
  if (!f.legs || f.legs->clearance_cm < robot_height_cm)
    return {OrientedRectangleCorners(c, f.width_cm, f.depth_cm, f.heading_rad)};
  std::vector<std::vector<Eigen::Vector2d>> legs;
  const Eigen::Vector2d u(std::cos(f.heading_rad), std::sin(f.heading_rad)), v(-u.y(), u.x());
  const double s = f.legs->size_cm;
  for (const double a : {-1.0, 1.0})
    for (const double b : {-1.0, 1.0})
      legs.push_back(OrientedRectangleCorners(c + a * 0.5 * (f.width_cm - s) * u + b * 0.5 * (f.depth_cm - s) * v, s, s,
                                              f.heading_rad));
  return legs;
}

std::vector<Eigen::Vector2d> OpenLeafCorners(const Room& room, const Opening& o, double from_hinge_cm) {
  if (o.type != Opening::Type::kDoor || !(o.open_deg > 0.0) || o.wall < 0 || o.wall >= room.wall_count()) return {};
  const Eigen::Vector2d a = room.WallStart(o.wall), dir = (room.WallEnd(o.wall) - a).normalized(), inward(-dir.y(), dir.x());
  const double swing = o.open_deg * (std::numbers::pi / 180.0);
  const Eigen::Vector2d leaf = std::cos(swing) * dir + std::sin(swing) * inward, across(-leaf.y(), leaf.x());
  const Eigen::Vector2d h = a + o.offset_cm * dir + from_hinge_cm * leaf;
  const double length = o.width_cm - from_hinge_cm;
  return {h, h + length * leaf, h + length * leaf + kDoorLeafThicknessCm * across, h + kDoorLeafThicknessCm * across};
}

std::vector<std::vector<Eigen::Vector2d>> RoomObstacles(const Room& room, double robot_height_cm) {
  std::vector<std::vector<Eigen::Vector2d>> out;
  for (const Furniture& f : room.furniture)
    for (auto& obstacle : FurnitureObstacles(f, robot_height_cm)) out.push_back(std::move(obstacle));
  for (const Opening& o : room.openings)
    if (auto leaf = OpenLeafCorners(room, o); !leaf.empty()) out.push_back(std::move(leaf));
  return out;
}

std::optional<RoomProblem> ValidateRoom(const Room& room, const Footprint& footprint) {
  if (!(footprint.length_cm > 0.0 && footprint.width_cm > 0.0 && std::isfinite(footprint.length_cm) &&
        std::isfinite(footprint.width_cm))) {
    return Problem("footprint", "expected a positive finite length and width in cm, got " + Num(footprint.length_cm) +
                                    " x " + Num(footprint.width_cm));
  }
  if (auto p = CheckFinite(room)) return p;
  if (auto p = CheckPolygon(room)) return p;
  if (auto p = CheckHeightsAndMaterials(room)) return p;
  if (auto p = CheckOpenings(room)) return p;
  if (auto p = CheckStart(room, footprint)) return p;
  if (auto p = CheckRoom2(room, footprint)) return p;
  return std::nullopt;
}

std::string_view TextureName(Texture texture) {
  switch (texture) {
    case Texture::kPlain: return "plain";
    case Texture::kPlanks: return "planks";
    case Texture::kTiles: return "tiles";
    case Texture::kCarpet: return "carpet";
    case Texture::kPlaster: return "plaster";
  }
  return "plain";
}

std::optional<Texture> TextureFromName(std::string_view name) {
  for (const Texture t : {Texture::kPlain, Texture::kPlanks, Texture::kTiles, Texture::kCarpet, Texture::kPlaster})
    if (TextureName(t) == name) return t;
  return std::nullopt;
}

double DefaultTextureScaleCm(Texture texture) {
  switch (texture) {
    case Texture::kPlanks: return 14.0;
    case Texture::kTiles: return 30.0;
    case Texture::kCarpet: return 0.6;
    case Texture::kPlaster: return 6.0;
    case Texture::kPlain: break;
  }
  return 1.0;
}

}  // namespace omnihouse::sim
