// SPDX-License-Identifier: MIT
#include "omnihouse/layout/house_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <utility>

#include <Eigen/Geometry>

#include "omnihouse/geometry/polygon.h"

namespace omnihouse::layout {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// The order of HouseMesh::materials.
enum MaterialIndex { kFloor = 0, kWall, kCeiling, kMopboard, kDoor, kWindow };

// z-component of the cross product: > 0 when a -> b -> c turns left.
double Cross(const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

Vector3d At(const Vector2d& p, double z) { return {p.x(), p.y(), z}; }

// Appends faces to a part; every face is wound counter-clockwise seen from the side of the normal
// it is given, whatever order its corners come in (they must be convex and planar).
class PartBuilder {
 public:
  PartBuilder(std::string name, int material) { part_.name = std::move(name), part_.material = material; }

  // a, b, c, d in order round the quad (either direction).
  void Quad(const Vector3d& a, const Vector3d& b, const Vector3d& c, const Vector3d& d, const Vector3d& normal) {
    Polygon({a, b, c, d}, {{{0, 1, 2}}, {{0, 2, 3}}}, normal);
  }
  // A planar polygon's vertices and its triangles (indices into them), sharing the vertices.
  void Polygon(const std::vector<Vector3d>& vertices, const std::vector<std::array<int, 3>>& triangles, const Vector3d& normal) {
    const int first = static_cast<int>(part_.positions.size());
    for (const Vector3d& p : vertices) {
      part_.positions.push_back(p);
      part_.normals.push_back(normal);
    }
    for (std::array<int, 3> t : triangles) {
      const Vector3d &a = vertices[t[0]], &b = vertices[t[1]], &c = vertices[t[2]];
      if ((b - a).cross(c - a).dot(normal) < 0) std::swap(t[1], t[2]);
      part_.triangles.push_back({first + t[0], first + t[1], first + t[2]});
    }
  }
  MeshPart& part() { return part_; }

 private:
  MeshPart part_;
};

// One wall of the layout in its own coordinates: s along it from corner k, z up from the floor.
struct WallFrame {
  Vector2d start;   // corner k
  Vector2d dir;     // unit, towards corner k + 1
  Vector2d inward;  // unit normal into the room (left of dir: the polygon is counter-clockwise)
  double length = 0.0;
  Vector3d At(double s, double z, double out = 0.0) const {
    const Vector2d p = start + s * dir - out * inward;
    return {p.x(), p.y(), z};
  }
  Vector3d Normal() const { return {inward.x(), inward.y(), 0.0}; }
};

// An opening clamped to its wall and to [0, ceiling]: [s0, s1] along the wall, [bottom, top] up.
struct Cut {
  int opening = 0;
  bool door = false;
  double s0 = 0, s1 = 0, bottom = 0, top = 0;
};

// The layout's problems BuildHouseMesh refuses, as a message naming the field, or nullopt.
std::optional<std::string> LayoutProblem(const FloorLayout& layout) {
  const auto& c = layout.corners;
  const int n = static_cast<int>(c.size());
  if (n < 3) return "corners: expected at least 3 corners, got " + std::to_string(n);
  for (int k = 0; k < n; ++k) {
    if (!c[k].allFinite()) return "corners[" + std::to_string(k) + "]: expected finite coordinates";
  }
  for (int k = 0; k < n; ++k) {
    if ((c[(k + 1) % n] - c[k]).norm() < 1e-6) {
      return "corners[" + std::to_string((k + 1) % n) + "]: wall " + std::to_string(k) + " is shorter than 1e-6 cm";
    }
  }
  for (int k = 0; k < n; ++k) {
    const Vector2d a = c[(k + n - 1) % n], b = c[k], d = c[(k + 1) % n];
    const Vector2d u = (b - a).normalized(), v = (d - b).normalized();
    if (std::abs(u.x() * v.y() - u.y() * v.x()) < 1e-12 && u.dot(v) < 0) {
      return "corners[" + std::to_string(k) + "]: walls " + std::to_string((k + n - 1) % n) + " and " + std::to_string(k) +
             " fold back on each other; expected a simple polygon";
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through corner 0
      if (geometry::SegmentMeetingPoint(c[i], c[(i + 1) % n], c[j], c[(j + 1) % n])) {
        return "corners: walls " + std::to_string(i) + " and " + std::to_string(j) +
               " (not adjacent) cross or touch; expected a simple polygon";
      }
    }
  }
  if (geometry::SignedArea(c) <= 0) return "corners: expected a counter-clockwise polygon (seen from above)";
  if (layout.ceiling_height_cm && !(std::isfinite(*layout.ceiling_height_cm) && *layout.ceiling_height_cm > 0)) {
    return "ceiling_height: expected a positive finite height in cm";
  }
  if (layout.mopboard_height_cm && !(std::isfinite(*layout.mopboard_height_cm) && *layout.mopboard_height_cm > 0)) {
    return "mopboard_height: expected a positive finite height in cm";
  }
  for (size_t i = 0; i < layout.openings.size(); ++i) {
    const OpeningEstimate& o = layout.openings[i];
    const std::string path = "openings[" + std::to_string(i) + "]";
    if (o.wall < 0 || o.wall >= n) {
      return path + ".wall: expected a wall index in [0, " + std::to_string(n - 1) + "], got " + std::to_string(o.wall);
    }
    if (!(std::isfinite(o.offset_cm) && std::isfinite(o.width_cm) && std::isfinite(o.bottom_cm) && std::isfinite(o.top_cm))) {
      return path + ": expected finite offset, width, bottom and top";
    }
  }
  return std::nullopt;
}

// The wall's opening cut-outs, clamped; those with no area left are reported in *left_out.
std::vector<std::vector<Cut>> Cuts(const FloorLayout& layout, const std::vector<WallFrame>& walls, double ceiling_cm,
                                   std::vector<int>* left_out) {
  std::vector<std::vector<Cut>> cuts(walls.size());
  for (size_t i = 0; i < layout.openings.size(); ++i) {
    const OpeningEstimate& o = layout.openings[i];
    const WallFrame& w = walls[o.wall];
    Cut cut;
    cut.opening = static_cast<int>(i);
    cut.door = o.type == OpeningEstimate::Type::kDoor;
    cut.s0 = std::clamp(o.offset_cm, 0.0, w.length);
    cut.s1 = std::clamp(o.offset_cm + o.width_cm, 0.0, w.length);
    cut.bottom = cut.door ? 0.0 : std::clamp(o.bottom_cm, 0.0, ceiling_cm);
    cut.top = std::clamp(o.top_cm, 0.0, ceiling_cm);
    if (cut.s1 - cut.s0 > 1e-9 && cut.top - cut.bottom > 1e-9) {
      cuts[o.wall].push_back(cut);
    } else {
      left_out->push_back(cut.opening);
    }
  }
  return cuts;
}

// The sorted distinct values of `v`.
std::vector<double> Breaks(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// The wall as the grid of rectangles between every opening edge, less those inside an opening:
// no T-junctions, and the area is exactly the wall's less the openings' union.
void WallFaces(const WallFrame& w, const std::vector<Cut>& cuts, double ceiling_cm, PartBuilder* out) {
  std::vector<double> s = {0.0, w.length}, z = {0.0, ceiling_cm};
  for (const Cut& c : cuts) {
    s.insert(s.end(), {c.s0, c.s1});
    z.insert(z.end(), {c.bottom, c.top});
  }
  s = Breaks(s), z = Breaks(z);
  for (size_t i = 0; i + 1 < s.size(); ++i) {
    for (size_t j = 0; j + 1 < z.size(); ++j) {
      const double sm = 0.5 * (s[i] + s[i + 1]), zm = 0.5 * (z[j] + z[j + 1]);
      const bool open = std::any_of(cuts.begin(), cuts.end(),
                                    [&](const Cut& c) { return c.s0 < sm && sm < c.s1 && c.bottom < zm && zm < c.top; });
      if (open) continue;
      out->Quad(w.At(s[i], z[j]), w.At(s[i + 1], z[j]), w.At(s[i + 1], z[j + 1]), w.At(s[i], z[j + 1]), w.Normal());
    }
  }
}

// The stretches of wall k the mopboard runs along: [0, length] less the doors, and less stretches
// shorter than the mopboard is thick (slivers beside a door).
std::vector<std::pair<double, double>> MopboardRuns(const WallFrame& w, const std::vector<Cut>& cuts, double min_length) {
  std::vector<std::pair<double, double>> doors;
  for (const Cut& c : cuts) {
    if (c.door) doors.emplace_back(c.s0, c.s1);
  }
  std::sort(doors.begin(), doors.end());
  std::vector<std::pair<double, double>> runs;
  double from = 0.0;
  for (const auto& [a, b] : doors) {
    if (a - from >= min_length) runs.emplace_back(from, a);
    from = std::max(from, b);
  }
  if (w.length - from >= min_length) runs.emplace_back(from, w.length);
  return runs;
}

// Where the mopboard's inner edges of walls k - 1 and k meet (the mitre at corner k), as the
// distance along wall k from corner k: +t at a convex right-angled corner, -t at a reflex one.
double MitreAlong(const WallFrame& previous, const WallFrame& w, double t) {
  const double across = w.dir.dot(previous.inward);
  if (std::abs(across) < 1e-9) return 0.0;  // collinear walls
  return t * (1.0 - w.inward.dot(previous.inward)) / across;
}

void MopboardFaces(const std::vector<WallFrame>& walls, const std::vector<std::vector<std::pair<double, double>>>& runs, int k,
                   double height, double t, PartBuilder* out) {
  const int n = static_cast<int>(walls.size());
  const WallFrame& w = walls[k];
  const WallFrame& previous = walls[(k + n - 1) % n];
  const WallFrame& next = walls[(k + 1) % n];
  const double eps = 1e-9;
  const auto reaches_end = [&](int wall) { return !runs[wall].empty() && runs[wall].back().second >= walls[wall].length - eps; };
  const auto reaches_start = [&](int wall) { return !runs[wall].empty() && runs[wall].front().first <= eps; };
  // The mitres at corners k and k + 1, as wall k's s of the inner edge's ends.
  const double start_mitre = MitreAlong(previous, w, t);
  const Vector2d end_corner = next.start + t * next.inward + MitreAlong(w, next, t) * next.dir;
  const double end_mitre = (end_corner - w.start - t * w.inward).dot(w.dir);
  const Vector3d up(0, 0, 1), dir3(w.dir.x(), w.dir.y(), 0);
  for (const auto& [s0, s1] : runs[k]) {
    // Mitred where the neighbour's strip meets this one at the corner; square (and capped) at a
    // door, or at a corner the neighbour's strip does not reach.
    const bool mitre_start = s0 <= eps && reaches_end((k + n - 1) % n);
    const bool mitre_end = s1 >= w.length - eps && reaches_start((k + 1) % n);
    const double i0 = mitre_start ? start_mitre : s0, i1 = mitre_end ? end_mitre : s1;
    if (i1 - i0 <= eps) continue;  // a sliver shorter than the mitre: nothing of it shows
    const Vector2d w0 = w.start + s0 * w.dir, w1 = w.start + s1 * w.dir;
    const Vector2d p0 = w.start + i0 * w.dir + t * w.inward, p1 = w.start + i1 * w.dir + t * w.inward;
    out->Quad(At(w0, height), At(w1, height), At(p1, height), At(p0, height), up);
    out->Quad(At(p0, 0), At(p1, 0), At(p1, height), At(p0, height), w.Normal());
    // The square ends' caps (a mitre face lies inside the mopboard and is left out), as is the
    // face against the wall and the one on the floor.
    if (!mitre_start) out->Quad(At(w0, 0), At(p0, 0), At(p0, height), At(w0, height), -dir3);
    if (!mitre_end) out->Quad(At(w1, 0), At(p1, 0), At(p1, height), At(w1, height), dir3);
  }
}

std::vector<MeshMaterial> Materials(const HouseMeshOptions& o) {
  return {{"floor", o.floor}, {"wall", o.wall}, {"ceiling", o.ceiling}, {"mopboard", o.mopboard}, {"door", o.door}, {"window", o.window}};
}

}  // namespace

std::string HouseMeshOptions::Check() const {
  if (!(std::isfinite(fallback_ceiling_cm) && fallback_ceiling_cm > 0)) return "fallback_ceiling_cm: expected a positive height in cm";
  if (!(fallback_mopboard_cm > 0 && fallback_mopboard_cm < fallback_ceiling_cm)) {
    return "fallback_mopboard_cm: expected a height in cm in (0, fallback_ceiling_cm)";
  }
  if (!(std::isfinite(mopboard_thickness_cm) && mopboard_thickness_cm > 0)) return "mopboard_thickness_cm: expected a positive thickness in cm";
  if (!(std::isfinite(panel_inset_cm) && panel_inset_cm >= 0)) return "panel_inset_cm: expected a non-negative distance in cm";
  for (const MeshMaterial& m : Materials(*this)) {
    if (!(m.look.color.array() >= 0.0).all() || !(m.look.color.array() <= 1.0).all()) {
      return m.name + ".color: expected linear RGB in [0, 1]";
    }
    if (!(m.look.alpha > 0 && m.look.alpha <= 1)) return m.name + ".alpha: expected an opacity in (0, 1]";
  }
  return "";
}

const MeshPart* HouseMesh::Part(std::string_view name) const {
  for (const MeshPart& p : parts) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const MeshMaterial* HouseMesh::Material(std::string_view name) const {
  for (const MeshMaterial& m : materials) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

std::vector<std::array<int, 3>> TriangulateSimplePolygon(const std::vector<Vector2d>& polygon) {
  std::vector<std::array<int, 3>> triangles;
  const int n = static_cast<int>(polygon.size());
  if (n < 3) return triangles;
  std::vector<int> left(n);
  std::iota(left.begin(), left.end(), 0);
  if (geometry::SignedArea(polygon) < 0) std::reverse(left.begin(), left.end());
  // Turns and containment are decided to within eps, relative to the polygon's size.
  Eigen::AlignedBox2d box;
  for (const Vector2d& p : polygon) box.extend(p);
  const double eps = 1e-12 * std::max(box.diagonal().squaredNorm(), 1e-300);
  const auto inside_or_on = [&](const Vector2d& p, const Vector2d& a, const Vector2d& b, const Vector2d& c) {
    return Cross(a, b, p) >= -eps && Cross(b, c, p) >= -eps && Cross(c, a, p) >= -eps;
  };
  while (left.size() > 3) {
    const int m = static_cast<int>(left.size());
    bool clipped = false;
    for (int i = 0; i < m && !clipped; ++i) {
      const int ia = left[(i + m - 1) % m], ib = left[i], ic = left[(i + 1) % m];
      const Vector2d &a = polygon[ia], &b = polygon[ib], &c = polygon[ic];
      if (Cross(a, b, c) <= eps) continue;  // reflex or collinear: not an ear
      bool ear = true;
      for (int j = 0; j < m && ear; ++j) {
        const int v = left[j];
        if (v == ia || v == ib || v == ic) continue;
        if (inside_or_on(polygon[v], a, b, c)) ear = false;
      }
      if (!ear) continue;
      triangles.push_back({ia, ib, ic});
      left.erase(left.begin() + i);
      clipped = true;
    }
    if (clipped) continue;
    // No ear: a collinear vertex (a zero-area ear) goes without a triangle; failing that (only
    // through rounding in a near-degenerate polygon) the most convex vertex is clipped anyway.
    int best = 0;
    double best_turn = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < m; ++i) {
      const double turn = Cross(polygon[left[(i + m - 1) % m]], polygon[left[i]], polygon[left[(i + 1) % m]]);
      if (std::abs(turn) <= eps) {
        best = i, best_turn = 0.0;
        break;
      }
      if (turn > best_turn) best = i, best_turn = turn;
    }
    if (best_turn > 0) triangles.push_back({left[(best + m - 1) % m], left[best], left[(best + 1) % m]});
    left.erase(left.begin() + best);
  }
  if (Cross(polygon[left[0]], polygon[left[1]], polygon[left[2]]) > eps) triangles.push_back({left[0], left[1], left[2]});
  return triangles;
}

Result<HouseMesh> BuildHouseMesh(const FloorLayout& layout, const HouseMeshOptions& options) {
  if (const std::string e = options.Check(); !e.empty()) return Result<HouseMesh>::Error("options: " + e);
  if (const std::optional<std::string> e = LayoutProblem(layout)) return Result<HouseMesh>::Error(*e);
  HouseMesh mesh;
  mesh.materials = Materials(options);
  mesh.ceiling_measured = layout.ceiling_height_cm.has_value();
  mesh.ceiling_height_cm = layout.ceiling_height_cm.value_or(options.fallback_ceiling_cm);
  mesh.mopboard_measured = layout.mopboard_height_cm.has_value();
  mesh.mopboard_height_cm = std::min(layout.mopboard_height_cm.value_or(options.fallback_mopboard_cm), mesh.ceiling_height_cm);
  const double ceiling = mesh.ceiling_height_cm;

  const auto& corners = layout.corners;
  const int n = static_cast<int>(corners.size());
  std::vector<WallFrame> walls(n);
  for (int k = 0; k < n; ++k) {
    WallFrame& w = walls[k];
    w.start = corners[k];
    const Vector2d along = corners[(k + 1) % n] - corners[k];
    w.length = along.norm();
    w.dir = along / w.length;
    w.inward = {-w.dir.y(), w.dir.x()};
  }

  // Floor (normal up) and ceiling (normal down) share the triangulation, wound oppositely.
  const std::vector<std::array<int, 3>> triangles = TriangulateSimplePolygon(corners);
  std::vector<Vector3d> floor_corners, ceiling_corners;
  for (const Vector2d& c : corners) floor_corners.push_back(At(c, 0.0)), ceiling_corners.push_back(At(c, ceiling));
  PartBuilder floor("floor", kFloor), top("ceiling", kCeiling);
  floor.Polygon(floor_corners, triangles, Vector3d::UnitZ());
  top.Polygon(ceiling_corners, triangles, -Vector3d::UnitZ());
  std::vector<PartBuilder> parts = {std::move(floor), std::move(top)};

  const std::vector<std::vector<Cut>> cuts = Cuts(layout, walls, ceiling, &mesh.openings_left_out);
  for (int k = 0; k < n; ++k) {
    parts.emplace_back("wall_" + std::to_string(k), kWall);
    WallFaces(walls[k], cuts[k], ceiling, &parts.back());
  }
  std::vector<std::vector<std::pair<double, double>>> runs(n);
  for (int k = 0; k < n; ++k) runs[k] = MopboardRuns(walls[k], cuts[k], options.mopboard_thickness_cm);
  for (int k = 0; k < n; ++k) {
    parts.emplace_back("mopboard_" + std::to_string(k), kMopboard);
    MopboardFaces(walls, runs, k, mesh.mopboard_height_cm, options.mopboard_thickness_cm, &parts.back());
  }
  // Panels in opening order, each a quad filling its cut-out, set back behind the wall's plane.
  std::vector<const Cut*> panels;
  for (const auto& wall_cuts : cuts) {
    for (const Cut& c : wall_cuts) panels.push_back(&c);
  }
  std::sort(panels.begin(), panels.end(), [](const Cut* a, const Cut* b) { return a->opening < b->opening; });
  for (const Cut* c : panels) {
    const WallFrame& w = walls[layout.openings[c->opening].wall];
    parts.emplace_back((c->door ? "door_" : "window_") + std::to_string(c->opening), c->door ? kDoor : kWindow);
    const double out = options.panel_inset_cm;
    parts.back().Quad(w.At(c->s0, c->bottom, out), w.At(c->s1, c->bottom, out), w.At(c->s1, c->top, out),
                      w.At(c->s0, c->top, out), w.Normal());
  }
  std::sort(mesh.openings_left_out.begin(), mesh.openings_left_out.end());
  for (PartBuilder& p : parts) {
    if (!p.part().triangles.empty()) mesh.parts.push_back(std::move(p.part()));
  }
  return mesh;
}

}  // namespace omnihouse::layout
