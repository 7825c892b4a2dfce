// SPDX-License-Identifier: MIT
// house.glb read back with TinyGLTF's own loader, house.obj and house.mtl parsed back by line.

#include "omnihouse/report/house_model.h"

#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include "omnihouse/io/io_test_support.h"

namespace omnihouse::report {
namespace {

using Eigen::Vector3d;
using layout::HouseMesh;
using layout::OpeningEstimate;
using io::testing::Slurp;
using io::testing::TempDir;

// A 400 x 300 cm room, 250 cm high, a window on wall 1 (opening 0) and a door on wall 2 (opening 1).
layout::FloorLayout Room() {
  layout::FloorLayout l;
  l.corners = {{0, 0}, {400, 0}, {400, 300}, {0, 300}};
  for (const double length : {400.0, 300.0, 400.0, 300.0}) l.walls.push_back({length, std::nullopt, 10, 0.5});
  l.ceiling_height_cm = 250;
  l.openings = {{OpeningEstimate::Type::kWindow, 1, 80, 120, 100, 180, std::nullopt},
                {OpeningEstimate::Type::kDoor, 2, 60, 85, 0, 205, std::nullopt}};
  l.optimizer = "joint";
  return l;
}

HouseMesh Mesh() {
  Result<HouseMesh> mesh = layout::BuildHouseMesh(Room());
  EXPECT_TRUE(mesh.ok()) << mesh.error();
  return *mesh;
}

// The floats of a VEC3 accessor.
std::vector<Vector3d> Vec3s(const tinygltf::Model& model, int accessor) {
  const tinygltf::Accessor& a = model.accessors.at(accessor);
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  EXPECT_EQ(a.type, TINYGLTF_TYPE_VEC3);
  const tinygltf::BufferView& view = model.bufferViews.at(a.bufferView);
  const std::vector<unsigned char>& data = model.buffers.at(view.buffer).data;
  EXPECT_LE(view.byteOffset + a.byteOffset + a.count * 12, data.size());
  std::vector<Vector3d> out;
  for (size_t i = 0; i < a.count; ++i) {
    float xyz[3];
    std::memcpy(xyz, data.data() + view.byteOffset + a.byteOffset + 12 * i, sizeof(xyz));
    out.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  return out;
}

std::vector<std::uint32_t> Indices(const tinygltf::Model& model, int accessor) {
  const tinygltf::Accessor& a = model.accessors.at(accessor);
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
  EXPECT_EQ(a.type, TINYGLTF_TYPE_SCALAR);
  const tinygltf::BufferView& view = model.bufferViews.at(a.bufferView);
  std::vector<std::uint32_t> out(a.count);
  std::memcpy(out.data(), model.buffers.at(view.buffer).data.data() + view.byteOffset + a.byteOffset, 4 * a.count);
  return out;
}

TEST(HouseModel, GlbReadsBackWithTinyGltf) {
  TempDir dir;
  const HouseMesh mesh = Mesh();
  const std::string path = dir.File("house.glb");
  Result<bool> w = WriteHouseGlb(path, mesh);
  ASSERT_TRUE(w.ok()) << w.error();
  EXPECT_EQ(Slurp(path).substr(0, 4), "glTF");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));

  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, path)) << err;
  EXPECT_TRUE(err.empty()) << err;
  EXPECT_TRUE(warn.empty()) << warn;
  EXPECT_EQ(model.asset.version, "2.0");

  // One scene, its root "house", one child node and one mesh per part, in order.
  ASSERT_EQ(model.scenes.size(), 1u);
  ASSERT_EQ(model.scenes[0].nodes, std::vector<int>{0});
  const tinygltf::Node& root = model.nodes.at(0);
  EXPECT_EQ(root.name, "house");
  EXPECT_EQ(root.mesh, -1);
  ASSERT_EQ(root.children.size(), mesh.parts.size());
  EXPECT_EQ(model.meshes.size(), mesh.parts.size());
  EXPECT_EQ(mesh.parts.size(), 2u + 4 + 4 + 2);
  std::vector<std::string> names;
  for (size_t i = 0; i < mesh.parts.size(); ++i) {
    const tinygltf::Node& node = model.nodes.at(root.children[i]);
    names.push_back(node.name);
    EXPECT_EQ(node.name, mesh.parts[i].name);
    ASSERT_GE(node.mesh, 0);
    const tinygltf::Mesh& m = model.meshes.at(node.mesh);
    EXPECT_EQ(m.name, node.name);
    ASSERT_EQ(m.primitives.size(), 1u);
    const tinygltf::Primitive& p = m.primitives[0];
    EXPECT_EQ(p.mode, TINYGLTF_MODE_TRIANGLES);
    EXPECT_EQ(p.material, mesh.parts[i].material);
    // POSITION: min and max present and those of the data, which are the mesh's in metres, +Y up.
    const int pos = p.attributes.at("POSITION"), nrm = p.attributes.at("NORMAL");
    const std::vector<Vector3d> positions = Vec3s(model, pos), normals = Vec3s(model, nrm);
    ASSERT_EQ(positions.size(), mesh.parts[i].positions.size());
    ASSERT_EQ(normals.size(), positions.size());
    const tinygltf::Accessor& a = model.accessors[pos];
    ASSERT_EQ(a.minValues.size(), 3u);
    ASSERT_EQ(a.maxValues.size(), 3u);
    Vector3d lo = positions[0], hi = positions[0];
    for (size_t v = 0; v < positions.size(); ++v) {
      lo = lo.cwiseMin(positions[v]), hi = hi.cwiseMax(positions[v]);
      EXPECT_NEAR((positions[v] - GltfFromGcs(mesh.parts[i].positions[v])).norm(), 0.0, 1e-6);
      EXPECT_NEAR((normals[v] - GltfDirectionFromGcs(mesh.parts[i].normals[v])).norm(), 0.0, 1e-6);
    }
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(a.minValues[c], lo[c]) << node.name;
      EXPECT_EQ(a.maxValues[c], hi[c]) << node.name;
    }
    // Indices: three per triangle, each in range.
    const std::vector<std::uint32_t> indices = Indices(model, p.indices);
    EXPECT_EQ(indices.size(), 3 * mesh.parts[i].triangles.size());
    for (const std::uint32_t v : indices) EXPECT_LT(v, positions.size()) << node.name;
  }
  // The floor in glTF: y = 0, normal +Y, x in [0, 4] m and z in [-3, 0] m (GCS +y is glTF -Z).
  const tinygltf::Accessor& floor = model.accessors[model.meshes[0].primitives[0].attributes.at("POSITION")];
  EXPECT_EQ(floor.minValues, (std::vector<double>{0, 0, -3}));
  EXPECT_EQ(floor.maxValues, (std::vector<double>{4, 0, 0}));
  EXPECT_EQ(Vec3s(model, model.meshes[0].primitives[0].attributes.at("NORMAL"))[0], Vector3d(0, 1, 0));
  const tinygltf::Accessor& ceiling = model.accessors[model.meshes[1].primitives[0].attributes.at("POSITION")];
  EXPECT_FLOAT_EQ(ceiling.minValues[1], 2.5f);

  // Materials by name, door green and window yellow (and see-through).
  std::map<std::string, const tinygltf::Material*> materials;
  for (const tinygltf::Material& m : model.materials) materials[m.name] = &m;
  ASSERT_EQ(materials.size(), 6u);
  for (const char* name : {"floor", "wall", "ceiling", "mopboard", "door", "window"}) ASSERT_TRUE(materials.count(name)) << name;
  const std::vector<double> door = materials["door"]->pbrMetallicRoughness.baseColorFactor;
  const std::vector<double> window = materials["window"]->pbrMetallicRoughness.baseColorFactor;
  ASSERT_EQ(door.size(), 4u);
  ASSERT_EQ(window.size(), 4u);
  EXPECT_EQ(door, (std::vector<double>{0.1, 0.6, 0.15, 1.0}));
  EXPECT_EQ(window, (std::vector<double>{0.95, 0.8, 0.1, 0.6}));
  EXPECT_EQ(materials["window"]->alphaMode, "BLEND");
  EXPECT_EQ(materials["door"]->alphaMode, "OPAQUE");
  EXPECT_TRUE(materials["wall"]->doubleSided);
  EXPECT_FALSE(materials["floor"]->doubleSided);
  EXPECT_EQ(model.materials[model.meshes[root.children.size() - 1].primitives[0].material].name, "door");
}

// An OBJ read back by line: per object its material and its v, vn and f lines.
struct ObjObject {
  std::string material;
  int v = 0, vn = 0, f = 0;
};

TEST(HouseModel, ObjAndMtlReadBack) {
  TempDir dir;
  const HouseMesh mesh = Mesh();
  const std::string path = dir.File("house.obj");
  Result<bool> w = WriteHouseObj(path, mesh);
  ASSERT_TRUE(w.ok()) << w.error();
  std::istringstream obj(Slurp(path));
  std::vector<std::string> order;
  std::map<std::string, ObjObject> objects;
  std::string mtllib;
  int vertices = 0;
  for (std::string line; std::getline(obj, line);) {
    std::istringstream in(line);
    std::string key;
    in >> key;
    if (key == "mtllib") in >> mtllib;
    if (key == "o") {
      order.emplace_back();
      in >> order.back();
    }
    if (order.empty()) continue;
    ObjObject& o = objects[order.back()];
    if (key == "usemtl") in >> o.material;
    if (key == "v") ++o.v, ++vertices;
    if (key == "vn") ++o.vn;
    if (key == "f") {
      ++o.f;
      for (int corner = 0; corner < 3; ++corner) {
        std::string vertex;
        in >> vertex;
        const size_t slash = vertex.find("//");
        ASSERT_NE(slash, std::string::npos) << line;
        const int v = std::stoi(vertex.substr(0, slash)), vn = std::stoi(vertex.substr(slash + 2));
        EXPECT_EQ(v, vn);
        EXPECT_GE(v, vertices - o.v + 1) << "a face reaches outside its object: " << line;
        EXPECT_LE(v, vertices) << line;
      }
    }
  }
  EXPECT_EQ(mtllib, "house.mtl");
  ASSERT_EQ(order.size(), mesh.parts.size());
  for (size_t i = 0; i < mesh.parts.size(); ++i) {
    const layout::MeshPart& part = mesh.parts[i];
    EXPECT_EQ(order[i], part.name);
    const ObjObject& o = objects[part.name];
    EXPECT_EQ(o.material, mesh.materials[part.material].name) << part.name;
    EXPECT_EQ(o.v, static_cast<int>(part.positions.size())) << part.name;
    EXPECT_EQ(o.vn, static_cast<int>(part.normals.size())) << part.name;
    EXPECT_EQ(o.f, static_cast<int>(part.triangles.size())) << part.name;
  }
  EXPECT_EQ(objects["door_1"].material, "door");
  EXPECT_EQ(objects["window_0"].material, "window");

  // The material library beside it.
  std::istringstream mtl(Slurp(dir.File("house.mtl")));
  std::map<std::string, Vector3d> kd;
  std::map<std::string, double> d;
  std::string current;
  for (std::string line; std::getline(mtl, line);) {
    std::istringstream in(line);
    std::string key;
    in >> key;
    if (key == "newmtl") in >> current;
    if (key == "Kd") in >> kd[current].x() >> kd[current].y() >> kd[current].z();
    if (key == "d") in >> d[current];
  }
  EXPECT_EQ(kd.size(), 6u);
  for (const layout::MeshMaterial& m : mesh.materials) {
    ASSERT_TRUE(kd.count(m.name)) << m.name;
    EXPECT_NEAR((kd[m.name] - m.look.color).norm(), 0.0, 1e-6) << m.name;
    EXPECT_NEAR(d[m.name], m.look.alpha, 1e-6) << m.name;
  }
  EXPECT_NEAR((kd["door"] - Vector3d(0.1, 0.6, 0.15)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((kd["window"] - Vector3d(0.95, 0.8, 0.1)).norm(), 0.0, 1e-6);
}

TEST(HouseModel, WritesTheThreeFilesOrNamesTheProblem) {
  TempDir dir;
  io::testing::Spit(dir.File("house.glb"), "stale");
  Result<bool> w = WriteHouseModel(dir.path().string(), Room());
  ASSERT_TRUE(w.ok()) << w.error();
  EXPECT_EQ(Slurp(dir.File("house.glb")).substr(0, 4), "glTF");
  EXPECT_CONTAINS(Slurp(dir.File("house.obj")), "o wall_3\nusemtl wall\n");
  EXPECT_CONTAINS(Slurp(dir.File("house.mtl")), "newmtl window\n");
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
  }

  TempDir other;
  layout::FloorLayout bad = Room();
  bad.corners = {{0, 0}, {0, 300}, {400, 300}, {400, 0}};  // clockwise
  const Result<bool> refused = WriteHouseModel(other.path().string(), bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error(), "cannot write " + other.File("house.glb") + ": corners: expected a counter-clockwise polygon (seen from above)");
  EXPECT_TRUE(std::filesystem::is_empty(other.path()));

  HouseMesh broken = Mesh();
  broken.parts[3].triangles[0][1] = 1000;
  const Result<bool> glb = WriteHouseGlb(other.File("house.glb"), broken);
  ASSERT_FALSE(glb.ok());
  EXPECT_CONTAINS(glb.error(), "cannot write " + other.File("house.glb") + ": parts[3] (wall_1): vertex index 1000 out of range");
  broken = Mesh();
  broken.parts[0].material = 6;
  EXPECT_CONTAINS(WriteHouseObj(other.File("house.obj"), broken).error(), "parts[0] (floor): material 6 out of range [0, 6)");
  EXPECT_TRUE(std::filesystem::is_empty(other.path()));
  EXPECT_CONTAINS(WriteHouseGlb(dir.File("no/such/folder/house.glb"), Mesh()).error(), "no/such/folder/house.glb");
}

}  // namespace
}  // namespace omnihouse::report
