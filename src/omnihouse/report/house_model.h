// SPDX-License-Identifier: MIT
#pragma once

// The 3-D house model's files (DESIGN.md "out/", docs/formats.md "house.glb, house.obj"): glTF 2.0
// binary (house.glb) and Wavefront OBJ with its material library (house.obj, house.mtl), each part
// of a layout::HouseMesh ("floor", "ceiling", "wall_<k>", "mopboard_<k>", "door_<i>", "window_<i>")
// its own node or object, with its named material.
//
// Frames: the mesh is in the survey's GCS (x, y on the floor, z up, cm); glTF is in metres with +Y
// up (glTF 2.0, §3.4), so both files hold GCS (x, y, z) cm as (x / 100, z / 100, -y / 100): a
// rotation (the GCS +y axis becomes glTF -Z), no mirroring, so windings and normals keep their
// sense. The OBJ uses the same frame so the two files agree.

#include <string>

#include <Eigen/Core>

#include "omnihouse/geometry/result.h"
#include "omnihouse/layout/floor_layout.h"
#include "omnihouse/layout/house_mesh.h"

namespace omnihouse::report {

// GCS (cm, z up) to the files' frame (m, +Y up): (x / 100, z / 100, -y / 100). For directions
// (normals) use GltfDirectionFromGcs, which does not scale.
Eigen::Vector3d GltfFromGcs(const Eigen::Vector3d& p_in_gcs_cm);
Eigen::Vector3d GltfDirectionFromGcs(const Eigen::Vector3d& d_in_gcs);

// Writes house.glb: one scene whose root node "house" has one child node per part, each with its
// own mesh (one indexed triangle primitive: POSITION with min/max, NORMAL, 32-bit indices) and
// material (baseColorFactor = the look's colour and alpha, alphaMode BLEND below alpha 1,
// doubleSided as the look says, metallic 0). The file is replaced atomically. Errors, writing
// nothing: a mesh whose indices, material indices or numbers are invalid, or the file cannot be
// written ("cannot write <path>: ..."). Returns true or the error.
Result<bool> WriteHouseGlb(const std::string& path, const layout::HouseMesh& mesh);

// Writes `obj_path` (Wavefront OBJ: per part `o <name>`, `usemtl <material>`, its `v`, `vn` and
// `f v//vn` lines) and beside it the material library of the same stem with extension .mtl
// (`newmtl <name>`, `Kd` = the colour, `d` = alpha), which the OBJ names in `mtllib`. The .mtl is
// written first, each file replaced atomically. Errors as WriteHouseGlb.
Result<bool> WriteHouseObj(const std::string& obj_path, const layout::HouseMesh& mesh);

// Builds the model of `layout` (layout::BuildHouseMesh) and writes out_dir/house.glb,
// out_dir/house.obj and out_dir/house.mtl. Errors: the mesh's ("cannot write <out_dir>/house.glb:
// corners: ...") or a writer's. Returns true or the error.
Result<bool> WriteHouseModel(const std::string& out_dir, const layout::FloorLayout& layout,
                             const layout::HouseMeshOptions& options = {});

}  // namespace omnihouse::report
