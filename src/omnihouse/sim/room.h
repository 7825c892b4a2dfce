// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace omnihouse::sim {

// The architrave around a door or a window (room/2): a band `width` wide round its sides and top
// (and below a window), standing `depth` proud of the wall, in the material `frame`.
struct OpeningFrame {
  double width_cm = 0.0;   // > 0
  double depth_cm = 0.0;   // >= 0
};

// A door or a window: a flat object on one wall (DESIGN.md, room.json).
struct Opening {
  enum class Type { kDoor, kWindow };
  Type type = Type::kDoor;
  int wall = 0;            // wall k runs from corner k to corner k + 1
  double offset_cm = 0.0;  // from corner k along the wall to the opening's near edge
  double width_cm = 0.0;
  double bottom_cm = 0.0;  // heights above the floor; a door has bottom 0
  double top_cm = 0.0;
  std::optional<OpeningFrame> frame;  // room/2
  double open_deg = 0.0;   // a door's leaf, hinged at the near edge, swung into the room, [0, 90]
  // A window's view outside as an emitter: this many times the radiance of a white wall at the
  // window under the room's light; 0 a dark night window. Unset: the window's albedo (room/1).
  std::optional<double> daylight;
};

// A lamp of the room (room/2), in the room frame (cm); `intensity` is the irradiance at 1 m
// facing it, as sim::PointLight's.
struct RoomLight {
  Eigen::Vector3d position_cm = Eigen::Vector3d::Zero();
  double intensity = 2.0;
};

// A procedural texture (room/2) that varies a material's albedo across its surface (DESIGN.md,
// room.json; docs/formats.md says how each looks).
enum class Texture { kPlain, kPlanks, kTiles, kCarpet, kPlaster };
// "plain", "planks", "tiles", "carpet", "plaster" and back; nullopt for any other name.
std::string_view TextureName(Texture texture);
std::optional<Texture> TextureFromName(std::string_view name);
// The feature size a texture has when the room gives none, cm: a plank's width (its length is 8
// widths), a tile's side, a carpet's tuft, plaster's undulation.
double DefaultTextureScaleCm(Texture texture);

// What a surface is made of: its mean linear RGB albedo, a texture and a gloss. An albedo alone
// converts implicitly (room/1: a plain, matte surface).
struct Material {
  Eigen::Vector3d albedo{0.5, 0.5, 0.5};  // each channel in [0, 1]
  Texture texture = Texture::kPlain;
  double scale_cm = 0.0;  // the texture's feature size, > 0; 0: DefaultTextureScaleCm
  double contrast = 0.3;  // how far the texture moves the albedo from its mean, [0, 1]
  // [0, 1]: the share of a polished surface's Fresnel reflection it has (0 matte; 1 polished tile
  // or lacquered wood), its sharpness likewise (the reflection's blur shrinks as gloss grows). The
  // renderer draws reflections in the floor; on other surfaces gloss is accepted and drawn matte.
  double gloss = 0.0;

  Material() = default;
  Material(const Eigen::Vector3d& rgb) : albedo(rgb) {}  // NOLINT(google-explicit-constructor): room/1's albedos
  Material(double r, double g, double b) : albedo(r, g, b) {}
  double ScaleCm() const { return scale_cm > 0.0 ? scale_cm : DefaultTextureScaleCm(texture); }
  bool IsPlainMatte() const { return texture == Texture::kPlain && gloss == 0.0; }
  bool operator==(const Material&) const = default;
};

// The sun (room/2): a distant light from azimuth (counter-clockwise from the room's +x) and
// elevation above the horizon, shining in through every window with daylight. `intensity` is the
// irradiance on a surface facing it, in the unit of sim::PointLight's (a lamp's at 1 m).
struct Sun {
  double azimuth_rad = 0.0;
  double elevation_rad = 0.5;  // (0, pi / 2)
  double intensity = 20.0;     // >= 0
  bool operator==(const Sun&) const = default;
};

// A piece of furniture (room/2): a box standing on the floor, or raised on four legs at its corners.
struct Furniture {
  double x_cm = 0.0, y_cm = 0.0;    // its centre on the floor, room frame
  double width_cm = 0.0;            // along its heading, > 0
  double depth_cm = 0.0;            // across it, > 0
  double height_cm = 0.0;           // its top above the floor, > 0
  double heading_rad = 0.0;         // direction of its width, counter-clockwise from +x
  Material material{Eigen::Vector3d(0.45, 0.35, 0.25)};
  struct Legs {
    double clearance_cm = 0.0;      // the box's underside above the floor, in (0, height)
    double size_cm = 0.0;           // each leg's square section, > 0, at most half the width and depth
  };
  std::optional<Legs> legs;
};

// The material of each surface; the defaults (plain, matte) are DESIGN.md's albedos.
struct Materials {
  Material floor{Eigen::Vector3d(0.8, 0.8, 0.8)};
  Material wall{Eigen::Vector3d(0.85, 0.85, 0.85)};
  Material ceiling{Eigen::Vector3d(0.9, 0.9, 0.9)};
  Material mopboard{Eigen::Vector3d(0.12, 0.12, 0.12)};
  Material door{Eigen::Vector3d(0.2, 0.2, 0.2)};
  Material window{Eigen::Vector3d(0.08, 0.08, 0.08)};
  Material frame{Eigen::Vector3d(0.85, 0.85, 0.82)};
};

// The robot's start pose in the room's frame: position of the vehicle origin V and the forward
// heading, counter-clockwise from +x.
struct StartPose {
  double x_cm = 0.0;
  double y_cm = 0.0;
  double heading_rad = 0.0;
};

// The ground truth of an empty room (omnihouse.room/1): the floor polygon, counter-clockwise seen
// from above, walls at right angles, the ceiling, the mopboard, doors and windows, the start pose.
// Only the simulator and eval/ may see it (DESIGN.md, "Honesty rules").
struct Room {
  std::string name;
  std::string description;
  std::vector<Eigen::Vector2d> corners;  // cm
  double ceiling_height_cm = 250.0;
  double mopboard_height_cm = 8.0;
  double mopboard_depth_cm = 0.0;   // how far its face stands proud of the wall (room/2), [0, 5]
  Materials materials;
  std::vector<Opening> openings;
  std::vector<RoomLight> lights;    // room/2; empty: the renderer's default ceiling lights
  std::vector<Furniture> furniture; // room/2
  std::optional<Sun> sun;           // room/2; through the windows with daylight
  StartPose start;

  int wall_count() const { return static_cast<int>(corners.size()); }
  // Wall k's end points and length.
  Eigen::Vector2d WallStart(int k) const { return corners[k]; }
  Eigen::Vector2d WallEnd(int k) const { return corners[(k + 1) % corners.size()]; }
  double WallLength(int k) const { return (WallEnd(k) - WallStart(k)).norm(); }
};

// The vehicle's footprint for collision checks, in the VCS (V_x right, V_y forward), cm: the
// Pioneer 3-DX body (44 long, 38 wide) centred on the wheel axle's midpoint V.
struct Footprint {
  double length_cm = 44.0;  // along V_y
  double width_cm = 38.0;   // along V_x
};

// What of a piece of furniture stops the robot on the floor, room frame: its footprint's corners
// (counter-clockwise), or, raised on legs high enough for the robot with its mast to pass under
// (clearance >= robot_height_cm), each leg's.
std::vector<std::vector<Eigen::Vector2d>> FurnitureObstacles(const Furniture& f, double robot_height_cm);
// An open door's leaf on the floor plan, room frame: the 4 cm thick slab hinged at the door's near
// edge, swung open_deg into the room, counter-clockwise corners from the hinge (the hinge, the far
// edge, then the leaf's other face); the renderer draws it, the vehicle collides with it. With
// from_hinge_cm > 0 the slab starts that far along the leaf (a check that the leaf clears its own
// wall). Empty for a closed door, a window or an opening on no wall.
inline constexpr double kDoorLeafThicknessCm = 4.0;
std::vector<Eigen::Vector2d> OpenLeafCorners(const Room& room, const Opening& opening, double from_hinge_cm = 0.0);
// What stops the robot on the floor besides the walls: each piece of furniture's obstacles and
// each open door's leaf.
std::vector<std::vector<Eigen::Vector2d>> RoomObstacles(const Room& room, double robot_height_cm);
// The rectangle of `width` along `heading_rad` and `depth` across it centred on `center`, counter-clockwise.
std::vector<Eigen::Vector2d> OrientedRectangleCorners(const Eigen::Vector2d& center, double width_cm, double depth_cm,
                                                      double heading_rad);
// How tall the robot is with its mast and cameras (the highest part the collision check knows), cm.
inline constexpr double kRobotHeightCm = 70.0;

// Where a room breaks a rule of omnihouse.room/1: `field` is the JSON path of the offending value
// (e.g. "corners[3]", "openings[1].offset", "start") and `message` says what was expected.
struct RoomProblem {
  std::string field;
  std::string message;
};

// Checks every rule of omnihouse.room/1 in this version: at least 4 corners, a simple
// counter-clockwise polygon, no zero-length walls, adjacent walls perpendicular, openings inside
// their wall and not overlapping (a door reaches the floor; bottom < top <= ceiling), a start
// pose inside the room whose footprint touches no wall, positive heights, finite numbers, albedos
// in [0, 1]; and of room/2: the mopboard's depth, frames on their wall, open doors, daylight
// windows, lamps inside the room, furniture inside it and clear of the start (docs/formats.md).
// Returns the first problem found, or nullopt for a valid room. Pure geometry, no
// tolerance beyond the stated ones (walls >= 1 cm, |cos| <= 1e-6 between adjacent walls); a
// footprint that is not positive and finite is reported at the field "footprint".
std::optional<RoomProblem> ValidateRoom(const Room& room, const Footprint& footprint = {});

}  // namespace omnihouse::sim
