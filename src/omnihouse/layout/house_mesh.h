// SPDX-License-Identifier: MIT
#pragma once

// Stage 3's 3-D house model (thesis §5.3, Fig. 6.7) as triangle meshes: the floor, the ceiling,
// every wall with its doors and windows cut out, the mopboards, and door and window panels, from a
// FloorLayout. Pure geometry in the survey's GCS (x, y on the floor, z up, cm); report/house_model.h
// writes it as glTF 2.0 and OBJ (and maps it to their frames there).

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "omnihouse/geometry/result.h"
#include "omnihouse/layout/floor_layout.h"

namespace omnihouse::layout {

// How a surface looks: linear RGB in [0, 1], opacity in (0, 1] (1 opaque; below 1 the writers ask
// for blending), and whether it is seen from behind too (otherwise back faces are culled).
struct SurfaceLook {
  Eigen::Vector3d color{0.8, 0.8, 0.8};
  double alpha = 1.0;
  bool double_sided = false;
};

struct HouseMeshOptions {
  // The ceiling height, cm (> 0), used when the layout has none (FloorLayout::ceiling_height_cm
  // unset): HouseMesh::ceiling_measured is then false, so the caller can say the height is assumed.
  double fallback_ceiling_cm = 250.0;
  // The mopboard height, cm (> 0, < fallback_ceiling_cm), when the layout has none
  // (FloorLayout::mopboard_height_cm unset).
  double fallback_mopboard_cm = 8.0;
  // How far the mopboard stands out from its wall into the room, cm (> 0).
  double mopboard_thickness_cm = 1.5;
  // How far door and window panels sit behind their wall's plane (away from the room), cm (>= 0),
  // so they read as recessed and never share a plane with a wall.
  double panel_inset_cm = 1.0;
  // The materials (thesis Fig. 6.7: doors green, windows yellow). Floor, wall, ceiling and mopboard
  // greys are room.json's default albedos. Walls are double-sided so that the model, seen from
  // outside, still shows them (the floor and ceiling are not: from above one sees into the room).
  SurfaceLook floor{{0.8, 0.8, 0.8}, 1.0, false};
  SurfaceLook wall{{0.85, 0.85, 0.85}, 1.0, true};
  SurfaceLook ceiling{{0.9, 0.9, 0.9}, 1.0, false};
  SurfaceLook mopboard{{0.12, 0.12, 0.12}, 1.0, false};
  SurfaceLook door{{0.1, 0.6, 0.15}, 1.0, true};
  SurfaceLook window{{0.95, 0.8, 0.1}, 0.6, true};

  // The first violated constraint ("fallback_ceiling_cm: ..."), or empty when valid.
  std::string Check() const;
};

// A named material of the model: "floor", "wall", "ceiling", "mopboard", "door" or "window".
struct MeshMaterial {
  std::string name;
  SurfaceLook look;
};

// One named part of the model (one glTF node and mesh, one OBJ object). Positions in the GCS, cm;
// one unit normal per vertex, facing into the room (the viewer is inside): up for the floor, down
// for the ceiling, towards the room for walls, panels and the mopboard's inner face. Each triangle
// is counter-clockwise seen from the side its normal points to.
struct MeshPart {
  std::string name;   // "floor", "ceiling", "wall_<k>", "mopboard_<k>", "door_<i>", "window_<i>"
  int material = 0;   // index into HouseMesh::materials
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> normals;
  std::vector<std::array<int, 3>> triangles;  // indices into positions
};

struct HouseMesh {
  // Floor, wall, ceiling, mopboard, door, window, in this order, with the options' looks.
  std::vector<MeshMaterial> materials;
  // "floor", "ceiling", "wall_<k>" for every wall k, "mopboard_<k>" for every wall k, then
  // "door_<i>" / "window_<i>" for every opening i of the layout (i its index in
  // FloorLayout::openings), in that order. A part that would have no triangles is left out: a wall
  // wholly taken by openings, a mopboard wholly interrupted by doors, an opening with nothing
  // inside its wall (listed in openings_left_out). Every part kept has at least one triangle.
  std::vector<MeshPart> parts;
  double ceiling_height_cm = 0.0;  // the layout's, else HouseMeshOptions::fallback_ceiling_cm
  bool ceiling_measured = false;   // whether it is the layout's
  double mopboard_height_cm = 0.0; // the layout's (at most the ceiling), else the fallback
  bool mopboard_measured = false;
  // Openings left out: nothing of them lies inside their wall and below the ceiling.
  std::vector<int> openings_left_out;

  // The part or material of that name, or nullptr.
  const MeshPart* Part(std::string_view name) const;
  const MeshMaterial* Material(std::string_view name) const;
};

// Builds the model. Each wall k is the quad from corner k to corner k + 1 and from the floor to the
// ceiling, in the wall's plane, with every opening cut out: a door from the floor to its top, a
// window from its bottom to its top, both clamped to the wall and to [0, ceiling]. The mopboard of
// wall k is a strip mopboard height high and mopboard_thickness_cm deep along the wall, mitred at
// the corners and interrupted where doors are (it runs on below windows). The floor and the ceiling
// are the corner polygon triangulated (TriangulateSimplePolygon).
// Errors (the layout may come from a file): invalid options, fewer than 3 corners, a non-finite
// number, a polygon that is not simple and counter-clockwise, a wall shorter than 1e-6 cm, a
// ceiling height that is not positive, an opening's wall index out of range; the message names the
// field, e.g. "corners: walls 1 and 4 (not adjacent) cross or touch; expected a simple polygon".
Result<HouseMesh> BuildHouseMesh(const FloorLayout& layout, const HouseMeshOptions& options = {});

// Ear clipping of a simple polygon (either orientation, no holes; collinear vertices allowed):
// n - 2 triangles (fewer when collinear vertices give zero-area ears, which are dropped) of vertex
// indices, each counter-clockwise, whose areas sum to the polygon's. O(n^2) per ear, for rooms.
std::vector<std::array<int, 3>> TriangulateSimplePolygon(const std::vector<Eigen::Vector2d>& polygon);

}  // namespace omnihouse::layout
