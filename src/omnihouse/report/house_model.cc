// SPDX-License-Identifier: MIT
#include "omnihouse/report/house_model.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <filesystem>
#include <optional>
#include <sstream>
#include <vector>

#include <spdlog/fmt/fmt.h>
// Debian builds TinyGLTF as a shared library (libtinygltf, TinyGLTF::TinyGLTF) with its image and
// JSON code inside: no TINYGLTF_IMPLEMENTATION or STB defines here, and no images are written.
#include <tiny_gltf.h>

#include "omnihouse/io/json_fields.h"

namespace omnihouse::report {
namespace {

using Eigen::Vector3d;
using layout::HouseMesh;
using layout::MeshMaterial;
using layout::MeshPart;

// What a writer refuses in a mesh: indices or material indices out of range, a part with no
// triangles or normals not one per vertex, a non-finite number. nullopt when the mesh is sound.
std::optional<std::string> MeshProblem(const HouseMesh& mesh) {
  for (size_t i = 0; i < mesh.materials.size(); ++i) {
    const MeshMaterial& m = mesh.materials[i];
    if (m.name.empty() || !m.look.color.allFinite() || !std::isfinite(m.look.alpha)) {
      return fmt::format("materials[{}]: expected a name and finite colour and alpha", i);
    }
  }
  for (size_t i = 0; i < mesh.parts.size(); ++i) {
    const MeshPart& p = mesh.parts[i];
    const std::string where = fmt::format("parts[{}] ({})", i, p.name);
    if (p.name.empty()) return where + ": expected a name";
    if (p.material < 0 || p.material >= static_cast<int>(mesh.materials.size())) {
      return fmt::format("{}: material {} out of range [0, {})", where, p.material, mesh.materials.size());
    }
    if (p.triangles.empty()) return where + ": expected at least one triangle";
    if (p.normals.size() != p.positions.size()) return where + ": expected one normal per position";
    for (const Vector3d& v : p.positions) {
      if (!v.allFinite()) return where + ": expected finite positions";
    }
    for (const Vector3d& v : p.normals) {
      if (!v.allFinite()) return where + ": expected finite normals";
    }
    for (const auto& t : p.triangles) {
      for (const int v : t) {
        if (v < 0 || v >= static_cast<int>(p.positions.size())) {
          return fmt::format("{}: vertex index {} out of range [0, {})", where, v, p.positions.size());
        }
      }
    }
  }
  return std::nullopt;
}

// A new accessor of `count` elements over `values`, appended to the buffer in a buffer view of its
// own (4-byte aligned: every component here is 4 bytes); returns its index.
template <typename T>
int AddAccessor(tinygltf::Model& model, const std::vector<T>& values, int target, int component_type, int type, size_t count) {
  std::vector<unsigned char>& data = model.buffers[0].data;
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = values.size() * sizeof(T);
  view.target = target;
  data.resize(data.size() + view.byteLength);
  std::memcpy(data.data() + view.byteOffset, values.data(), view.byteLength);
  model.bufferViews.push_back(view);
  tinygltf::Accessor a;
  a.bufferView = static_cast<int>(model.bufferViews.size()) - 1;
  a.byteOffset = 0;
  a.componentType = component_type;
  a.type = type;
  a.count = count;
  model.accessors.push_back(a);
  return static_cast<int>(model.accessors.size()) - 1;
}

// A float VEC3 accessor of `points` mapped by `map`; POSITION accessors carry min and max.
template <typename Map>
int AddVec3(tinygltf::Model& model, const std::vector<Vector3d>& points, Map map, bool bounds) {
  std::vector<float> values;
  values.reserve(3 * points.size());
  for (const Vector3d& p : points) {
    const Vector3d q = map(p);
    values.insert(values.end(), {static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z())});
  }
  const int index = AddAccessor(model, values, TINYGLTF_TARGET_ARRAY_BUFFER, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, points.size());
  if (bounds) {
    tinygltf::Accessor& a = model.accessors[index];
    a.minValues = {values[0], values[1], values[2]};
    a.maxValues = a.minValues;
    for (size_t i = 0; i < values.size(); ++i) {
      a.minValues[i % 3] = std::min<double>(a.minValues[i % 3], values[i]);
      a.maxValues[i % 3] = std::max<double>(a.maxValues[i % 3], values[i]);
    }
  }
  return index;
}

int AddIndices(tinygltf::Model& model, const MeshPart& part) {
  std::vector<std::uint32_t> indices;
  indices.reserve(3 * part.triangles.size());
  for (const auto& t : part.triangles) {
    for (const int v : t) indices.push_back(static_cast<std::uint32_t>(v));
  }
  return AddAccessor(model, indices, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                     TINYGLTF_TYPE_SCALAR, indices.size());
}

tinygltf::Model GltfModel(const HouseMesh& mesh) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "omnihouse";
  model.buffers.emplace_back();
  for (const MeshMaterial& m : mesh.materials) {
    tinygltf::Material material;
    material.name = m.name;
    material.pbrMetallicRoughness.baseColorFactor = {m.look.color.x(), m.look.color.y(), m.look.color.z(), m.look.alpha};
    material.pbrMetallicRoughness.metallicFactor = 0.0;  // painted walls, not metal
    material.pbrMetallicRoughness.roughnessFactor = 0.9;
    material.alphaMode = m.look.alpha < 1.0 ? "BLEND" : "OPAQUE";
    material.doubleSided = m.look.double_sided;
    model.materials.push_back(material);
  }
  tinygltf::Node root;
  root.name = "house";
  model.nodes.push_back(root);
  for (const MeshPart& part : mesh.parts) {
    tinygltf::Primitive primitive;
    primitive.attributes["POSITION"] = AddVec3(model, part.positions, GltfFromGcs, true);
    primitive.attributes["NORMAL"] = AddVec3(model, part.normals, GltfDirectionFromGcs, false);
    primitive.indices = AddIndices(model, part);
    primitive.material = part.material;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh gltf_mesh;
    gltf_mesh.name = part.name;
    gltf_mesh.primitives.push_back(primitive);
    model.meshes.push_back(gltf_mesh);
    tinygltf::Node node;
    node.name = part.name;
    node.mesh = static_cast<int>(model.meshes.size()) - 1;
    model.nodes.push_back(node);
    model.nodes[0].children.push_back(static_cast<int>(model.nodes.size()) - 1);
  }
  tinygltf::Scene scene;
  scene.name = "house";
  scene.nodes = {0};
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  return model;
}

// The shortest decimal that reads back as the float.
std::string Number(double x) { return fmt::format("{}", static_cast<float>(x)); }

std::string ObjText(const HouseMesh& mesh, const std::string& mtl_name) {
  std::string out = "# omnihouse house model: metres, +Y up (GCS (x, y, z) cm as (x, z, -y) / 100)\n";
  out += "mtllib " + mtl_name + "\n";
  size_t base = 1;  // OBJ indices are 1-based and global
  for (const MeshPart& part : mesh.parts) {
    out += "o " + part.name + "\nusemtl " + mesh.materials[part.material].name + "\n";
    for (const Vector3d& p : part.positions) {
      const Vector3d q = GltfFromGcs(p);
      out += "v " + Number(q.x()) + " " + Number(q.y()) + " " + Number(q.z()) + "\n";
    }
    for (const Vector3d& n : part.normals) {
      const Vector3d q = GltfDirectionFromGcs(n);
      out += "vn " + Number(q.x()) + " " + Number(q.y()) + " " + Number(q.z()) + "\n";
    }
    for (const auto& t : part.triangles) {
      out += fmt::format("f {0}//{0} {1}//{1} {2}//{2}\n", base + t[0], base + t[1], base + t[2]);
    }
    base += part.positions.size();
  }
  return out;
}

std::string MtlText(const HouseMesh& mesh) {
  std::string out = "# omnihouse house materials (linear RGB)\n";
  for (const MeshMaterial& m : mesh.materials) {
    const Vector3d& c = m.look.color;
    out += "newmtl " + m.name + "\n";
    out += "Ka 0 0 0\nKd " + Number(c.x()) + " " + Number(c.y()) + " " + Number(c.z()) + "\n";
    out += "Ks 0 0 0\nd " + Number(m.look.alpha) + "\nillum 1\n";
  }
  return out;
}

}  // namespace

// (+ 0.0 turns the -0 of -y at y = 0 into 0, which the files write more plainly.)
Vector3d GltfFromGcs(const Vector3d& p) { return {p.x() / 100.0, p.z() / 100.0, -p.y() / 100.0 + 0.0}; }
Vector3d GltfDirectionFromGcs(const Vector3d& d) { return {d.x(), d.z(), -d.y() + 0.0}; }

Result<bool> WriteHouseGlb(const std::string& path, const HouseMesh& mesh) {
  try {
    if (const std::optional<std::string> problem = MeshProblem(mesh)) {
      return Result<bool>::Error("cannot write " + path + ": " + *problem);
    }
    const tinygltf::Model model = GltfModel(mesh);
    std::ostringstream glb;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, glb, false, true) || !glb) {
      return Result<bool>::Error("cannot write " + path + ": the glTF writer failed");
    }
    if (const std::string e = io::WriteTextFile(path, glb.str()); !e.empty()) return Result<bool>::Error(e);
    return true;
  } catch (const std::exception& e) {
    return Result<bool>::Error("cannot write " + path + ": " + e.what());
  }
}

Result<bool> WriteHouseObj(const std::string& obj_path, const HouseMesh& mesh) {
  try {
    if (const std::optional<std::string> problem = MeshProblem(mesh)) {
      return Result<bool>::Error("cannot write " + obj_path + ": " + *problem);
    }
    const std::filesystem::path mtl_path = std::filesystem::path(obj_path).replace_extension(".mtl");
    if (const std::string e = io::WriteTextFile(mtl_path.string(), MtlText(mesh)); !e.empty()) return Result<bool>::Error(e);
    if (const std::string e = io::WriteTextFile(obj_path, ObjText(mesh, mtl_path.filename().string())); !e.empty()) {
      return Result<bool>::Error(e);
    }
    return true;
  } catch (const std::exception& e) {
    return Result<bool>::Error("cannot write " + obj_path + ": " + e.what());
  }
}

Result<bool> WriteHouseModel(const std::string& out_dir, const layout::FloorLayout& layout,
                             const layout::HouseMeshOptions& options) {
  const std::filesystem::path dir(out_dir);
  const std::string glb = (dir / "house.glb").string();
  const Result<HouseMesh> mesh = layout::BuildHouseMesh(layout, options);
  if (!mesh) return Result<bool>::Error("cannot write " + glb + ": " + mesh.error());
  if (Result<bool> w = WriteHouseGlb(glb, *mesh); !w) return w;
  return WriteHouseObj((dir / "house.obj").string(), *mesh);
}

}  // namespace omnihouse::report
