// SPDX-License-Identifier: MIT
// The 3-D house model: ear clipping on concave floors, walls with their openings cut out,
// mopboards interrupted at doors, panels, normals facing into the room.

#include "omnihouse/layout/house_mesh.h"

#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "omnihouse/geometry/polygon.h"

namespace omnihouse::layout {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using Type = OpeningEstimate::Type;

std::vector<Vector2d> Transformed(const std::vector<Vector2d>& polygon, double turn_rad, const Vector2d& shift) {
  const Eigen::Rotation2Dd r(turn_rad);
  std::vector<Vector2d> out;
  for (const Vector2d& p : polygon) out.push_back(r * p + shift);
  return out;
}

const std::vector<Vector2d> kBox = {{0, 0}, {400, 0}, {400, 300}, {0, 300}};
// ../shared/rooms/l-room.json's floor: corner 3 (240, 250) is the reflex one.
const std::vector<Vector2d> kL = {{0, 0}, {500, 0}, {500, 250}, {240, 250}, {240, 480}, {0, 480}};
const std::vector<Vector2d> kU = {{0, 0}, {600, 0}, {600, 400}, {450, 400}, {450, 120}, {150, 120}, {150, 400}, {0, 400}};

// A comb: `teeth` teeth 40 cm wide and 100 cm deep on a 60 cm deep back, every turn a right angle.
std::vector<Vector2d> Crenellated(int teeth) {
  std::vector<Vector2d> p = {{0, 0}, {80.0 * teeth - 40, 0}};
  for (int i = teeth - 1; i >= 0; --i) {
    const double x1 = 80.0 * i + 40, x0 = 80.0 * i;
    p.push_back({x1, 160});
    p.push_back({x0, 160});
    if (i > 0) {
      p.push_back({x0, 60});
      p.push_back({x0 - 40, 60});
    }
  }
  return p;
}

double TriangleArea(const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

double Area3(const MeshPart& part, int t) {
  const auto& tri = part.triangles[t];
  const Vector3d& a = part.positions[tri[0]];
  return 0.5 * (part.positions[tri[1]] - a).cross(part.positions[tri[2]] - a).norm();
}

double PartArea(const MeshPart& part) {
  double area = 0;
  for (size_t t = 0; t < part.triangles.size(); ++t) area += Area3(part, static_cast<int>(t));
  return area;
}

Vector3d Centroid(const MeshPart& part, int t) {
  const auto& tri = part.triangles[t];
  return (part.positions[tri[0]] + part.positions[tri[1]] + part.positions[tri[2]]) / 3.0;
}

void ExpectTriangulates(const std::vector<Vector2d>& polygon, const std::string& what) {
  SCOPED_TRACE(what);
  const std::vector<std::array<int, 3>> tris = TriangulateSimplePolygon(polygon);
  ASSERT_EQ(tris.size(), polygon.size() - 2);
  double sum = 0;
  for (const auto& t : tris) {
    const double a = TriangleArea(polygon[t[0]], polygon[t[1]], polygon[t[2]]);
    EXPECT_GT(a, 0) << "triangle " << t[0] << " " << t[1] << " " << t[2] << " is not counter-clockwise";
    sum += a;
    const Vector2d centroid = (polygon[t[0]] + polygon[t[1]] + polygon[t[2]]) / 3.0;
    EXPECT_TRUE(geometry::PointInPolygon(centroid, polygon)) << "a triangle outside the polygon";
  }
  EXPECT_NEAR(sum, std::abs(geometry::SignedArea(polygon)), 1e-9 * std::abs(geometry::SignedArea(polygon)));
}

TEST(TriangulateSimplePolygon, ConcaveRectilinearShapesAnyTurn) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> turn(-std::numbers::pi, std::numbers::pi), shift(-1000, 1000);
  const std::vector<std::pair<std::string, std::vector<Vector2d>>> shapes = {
      {"box", kBox}, {"L", kL}, {"U", kU}, {"comb 3", Crenellated(3)}, {"comb 9", Crenellated(9)}};
  for (const auto& [name, shape] : shapes) {
    ExpectTriangulates(shape, name);
    for (int trial = 0; trial < 50; ++trial) {
      ExpectTriangulates(Transformed(shape, turn(rng), {shift(rng), shift(rng)}), name + " turned, trial " + std::to_string(trial));
    }
    // Clockwise input gives counter-clockwise triangles all the same.
    ExpectTriangulates(std::vector<Vector2d>(shape.rbegin(), shape.rend()), name + " clockwise");
  }
}

TEST(TriangulateSimplePolygon, CollinearVerticesAndTriangles) {
  // A box with a vertex in the middle of its bottom edge and one in its top edge.
  const std::vector<Vector2d> p = {{0, 0}, {200, 0}, {400, 0}, {400, 300}, {100, 300}, {0, 300}};
  const auto tris = TriangulateSimplePolygon(p);
  double sum = 0;
  for (const auto& t : tris) {
    const double a = TriangleArea(p[t[0]], p[t[1]], p[t[2]]);
    EXPECT_GT(a, 0);
    sum += a;
  }
  EXPECT_NEAR(sum, 400.0 * 300.0, 1e-6);
  EXPECT_EQ(TriangulateSimplePolygon({{0, 0}, {1, 0}, {0, 1}}).size(), 1u);
  EXPECT_TRUE(TriangulateSimplePolygon({{0, 0}, {1, 0}}).empty());
}

// A layout of `corners` with walls measured as their sides.
FloorLayout Layout(const std::vector<Vector2d>& corners) {
  FloorLayout l;
  l.corners = corners;
  const int n = static_cast<int>(corners.size());
  for (int k = 0; k < n; ++k) l.walls.push_back({(corners[(k + 1) % n] - corners[k]).norm(), 0.4, 100, 0.5});
  l.ceiling_height_cm = 260;
  l.optimizer = "joint";
  return l;
}

// The box with a window on wall 1 (opening 0) and a door on wall 2 (opening 1).
FloorLayout BoxWithDoorAndWindow() {
  FloorLayout l = Layout(kBox);
  l.openings.push_back({Type::kWindow, 1, 80, 120, 100, 180, std::nullopt});
  l.openings.push_back({Type::kDoor, 2, 60, 85, 0, 205, OpeningEstimate::Sigma{1, 1, 0, 1}});
  l.mopboard_height_cm = 9;
  return l;
}

// Wall k's coordinates of p: (s along the wall from corner k, z up, distance into the room).
Vector3d WallCoordinates(const FloorLayout& l, int k, const Vector3d& p) {
  const int n = static_cast<int>(l.corners.size());
  const Vector2d a = l.corners[k], d = (l.corners[(k + 1) % n] - a).normalized(), in(-d.y(), d.x());
  const Vector2d q = p.head<2>() - a;
  return {q.dot(d), p.z(), q.dot(in)};
}

// Every triangle wound counter-clockwise about its vertices' normal, every normal a unit vector.
void ExpectWindingMatchesNormals(const HouseMesh& mesh) {
  for (const MeshPart& part : mesh.parts) {
    SCOPED_TRACE(part.name);
    ASSERT_EQ(part.positions.size(), part.normals.size());
    ASSERT_FALSE(part.triangles.empty());
    for (const auto& t : part.triangles) {
      for (int v : t) {
        ASSERT_GE(v, 0);
        ASSERT_LT(v, static_cast<int>(part.positions.size()));
        EXPECT_NEAR(part.normals[v].norm(), 1.0, 1e-12);
      }
      const Vector3d g = (part.positions[t[1]] - part.positions[t[0]]).cross(part.positions[t[2]] - part.positions[t[0]]);
      ASSERT_GT(g.norm(), 0) << "a degenerate triangle";
      for (int v : t) EXPECT_NEAR(g.normalized().dot(part.normals[v]), 1.0, 1e-9);
    }
  }
}

std::vector<std::string> Names(const HouseMesh& mesh) {
  std::vector<std::string> names;
  for (const MeshPart& p : mesh.parts) names.push_back(p.name);
  return names;
}

TEST(HouseMesh, BoxWithADoorAndAWindow) {
  const FloorLayout l = BoxWithDoorAndWindow();
  const Result<HouseMesh> built = BuildHouseMesh(l);
  ASSERT_TRUE(built.ok()) << built.error();
  const HouseMesh& mesh = *built;
  EXPECT_EQ(Names(mesh), (std::vector<std::string>{"floor", "ceiling", "wall_0", "wall_1", "wall_2", "wall_3", "mopboard_0",
                                                   "mopboard_1", "mopboard_2", "mopboard_3", "window_0", "door_1"}));
  EXPECT_TRUE(mesh.ceiling_measured);
  EXPECT_EQ(mesh.ceiling_height_cm, 260);
  EXPECT_TRUE(mesh.mopboard_measured);
  EXPECT_EQ(mesh.mopboard_height_cm, 9);
  EXPECT_TRUE(mesh.openings_left_out.empty());
  ASSERT_NO_FATAL_FAILURE(ExpectWindingMatchesNormals(mesh));

  // Walls: length x ceiling less the openings, and nothing left inside an opening.
  const double window = 120.0 * 80, door = 85.0 * 205;
  const double lengths[4] = {400, 300, 400, 300}, cut[4] = {0, window, door, 0};
  for (int k = 0; k < 4; ++k) {
    const MeshPart* wall = mesh.Part("wall_" + std::to_string(k));
    ASSERT_NE(wall, nullptr);
    EXPECT_NEAR(PartArea(*wall), lengths[k] * 260 - cut[k], 1e-6) << "wall " << k;
    for (size_t t = 0; t < wall->triangles.size(); ++t) {
      const Vector3d c = WallCoordinates(l, k, Centroid(*wall, static_cast<int>(t)));
      EXPECT_NEAR(c[2], 0.0, 1e-9) << "wall " << k << " leaves its plane";
      for (const OpeningEstimate& o : l.openings) {
        if (o.wall != k) continue;
        const bool inside = c.x() > o.offset_cm && c.x() < o.offset_cm + o.width_cm && c.y() > o.bottom_cm && c.y() < o.top_cm;
        EXPECT_FALSE(inside) << "wall " << k << " has a triangle inside an opening";
      }
    }
    // Its normal points into the room.
    const Vector3d p = Centroid(*wall, 0) + 5.0 * wall->normals[wall->triangles[0][0]];
    EXPECT_TRUE(geometry::PointInPolygon(p.head<2>(), l.corners)) << "wall " << k;
  }

  // Floor and ceiling: the polygon, normals up and down.
  const MeshPart& floor = *mesh.Part("floor");
  const MeshPart& ceiling = *mesh.Part("ceiling");
  EXPECT_NEAR(PartArea(floor), 120000, 1e-6);
  EXPECT_EQ(floor.positions.size(), 4u);  // the corners, shared by its triangles
  EXPECT_EQ(floor.triangles.size(), 2u);
  EXPECT_NEAR(PartArea(ceiling), 120000, 1e-6);
  for (const Vector3d& n : floor.normals) EXPECT_EQ(n, Vector3d::UnitZ());
  for (const Vector3d& n : ceiling.normals) EXPECT_EQ(n, -Vector3d::UnitZ());
  for (const Vector3d& p : ceiling.positions) EXPECT_EQ(p.z(), 260);

  // The mopboard stops at the door and runs on below the window.
  const MeshPart& m2 = *mesh.Part("mopboard_2");
  for (const Vector3d& p : m2.positions) {
    const Vector3d c = WallCoordinates(l, 2, p);
    EXPECT_FALSE(c.x() > 60 + 1e-9 && c.x() < 145 - 1e-9) << "mopboard across the door at s = " << c.x();
    EXPECT_GE(c.z(), -1e-9);
    EXPECT_LE(c.z(), 1.5 + 1e-9);
    EXPECT_GE(p.z(), 0);
    EXPECT_LE(p.z(), 9);
  }
  bool under_window = false;
  for (size_t t = 0; t < mesh.Part("mopboard_1")->triangles.size(); ++t) {
    const Vector3d c = WallCoordinates(l, 1, Centroid(*mesh.Part("mopboard_1"), static_cast<int>(t)));
    under_window |= c.x() > 80 && c.x() < 200;
  }
  EXPECT_TRUE(under_window);

  // Panels fill their openings, set back 1 cm behind the wall, facing the room.
  const MeshPart& d = *mesh.Part("door_1");
  EXPECT_EQ(mesh.materials[d.material].name, "door");
  EXPECT_NEAR(PartArea(d), door, 1e-6);
  for (const Vector3d& p : d.positions) EXPECT_NEAR(WallCoordinates(l, 2, p)[2], -1.0, 1e-9);
  EXPECT_NEAR(PartArea(*mesh.Part("window_0")), window, 1e-6);
  EXPECT_EQ(mesh.materials[mesh.Part("window_0")->material].name, "window");

  // The bounding box is the layout's extents and the ceiling; panels stay within their set-back.
  Eigen::AlignedBox3d box, all;
  for (const MeshPart& part : mesh.parts) {
    for (const Vector3d& p : part.positions) {
      all.extend(p);
      if (part.name.rfind("door_", 0) != 0 && part.name.rfind("window_", 0) != 0) box.extend(p);
    }
  }
  EXPECT_TRUE(box.min().isApprox(Vector3d(0, 0, 0)) && box.min().norm() < 1e-9) << box.min().transpose();
  EXPECT_TRUE(box.max().isApprox(Vector3d(400, 300, 260))) << box.max().transpose();
  EXPECT_TRUE(Eigen::AlignedBox3d(Vector3d(-1, -1, 0), Vector3d(401, 301, 260)).contains(all));
}

TEST(HouseMesh, MaterialsByNameWithTheirColours) {
  HouseMeshOptions options;
  options.wall.color = {0.5, 0.25, 0.125};
  const Result<HouseMesh> mesh = BuildHouseMesh(BoxWithDoorAndWindow(), options);
  ASSERT_TRUE(mesh.ok()) << mesh.error();
  std::vector<std::string> names;
  for (const MeshMaterial& m : mesh->materials) names.push_back(m.name);
  EXPECT_EQ(names, (std::vector<std::string>{"floor", "wall", "ceiling", "mopboard", "door", "window"}));
  EXPECT_EQ(mesh->Material("wall")->look.color, Vector3d(0.5, 0.25, 0.125));
  const Vector3d door = mesh->Material("door")->look.color, window = mesh->Material("window")->look.color;
  EXPECT_GT(door.y(), 2 * door.x());  // green
  EXPECT_GT(door.y(), 2 * door.z());
  EXPECT_GT(window.x(), 0.7);         // yellow
  EXPECT_GT(window.y(), 0.7);
  EXPECT_LT(window.z(), 0.3);
  EXPECT_EQ(mesh->Material("glass"), nullptr);
  for (const MeshPart& p : mesh->parts) {
    const std::string& m = mesh->materials[p.material].name;
    const std::string expected = p.name.substr(0, p.name.find('_'));
    EXPECT_EQ(m, expected == "floor" || expected == "ceiling" || expected == "door" || expected == "window" ||
                         expected == "wall" || expected == "mopboard"
                     ? expected
                     : "?")
        << p.name;
  }
}

// The L-room turned by an arbitrary angle, a door beside its reflex corner and one in a corner.
TEST(HouseMesh, TurnedLRoomWithMitredMopboards) {
  const double turn = 0.7312;
  FloorLayout l = Layout(Transformed(kL, turn, {-120, 40}));
  l.ceiling_height_cm.reset();  // the fallback
  // Wall 2 runs from (500, 250) to (240, 250); wall 3 from the reflex corner (240, 250) up.
  l.openings.push_back({Type::kDoor, 3, 0, 80, 0, 200, std::nullopt});   // at the reflex corner
  l.openings.push_back({Type::kWindow, 0, 150, 200, 90, 200, std::nullopt});
  l.openings.push_back({Type::kDoor, 5, 300, 90, 0, 210, std::nullopt});  // wall 5: (0, 480) -> (0, 0)
  const Result<HouseMesh> built = BuildHouseMesh(l);
  ASSERT_TRUE(built.ok()) << built.error();
  const HouseMesh& mesh = *built;
  EXPECT_FALSE(mesh.ceiling_measured);
  EXPECT_EQ(mesh.ceiling_height_cm, 250);
  EXPECT_FALSE(mesh.mopboard_measured);
  EXPECT_EQ(mesh.mopboard_height_cm, 8);
  ASSERT_NO_FATAL_FAILURE(ExpectWindingMatchesNormals(mesh));
  EXPECT_EQ(mesh.parts.size(), 2u + 6 + 6 + 3);

  const double area = 500.0 * 250 + 240.0 * 230;
  EXPECT_NEAR(PartArea(*mesh.Part("floor")), area, 1e-6);
  EXPECT_EQ(mesh.Part("floor")->positions.size(), 6u);
  EXPECT_EQ(mesh.Part("ceiling")->triangles.size(), 4u);
  EXPECT_NEAR(PartArea(*mesh.Part("ceiling")), area, 1e-6);
  const double lengths[6] = {500, 250, 260, 230, 240, 480};
  const double cut[6] = {200.0 * 110, 0, 0, 80.0 * 200, 0, 90.0 * 210};
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(PartArea(*mesh.Part("wall_" + std::to_string(k))), lengths[k] * 250 - cut[k], 1e-6) << "wall " << k;
  }
  // The mopboards' tops tile the band between the floor polygon and its 1.5 cm inward offset,
  // t (P - 4 t) for a rectilinear room, less the doorways' t w: no overlaps, no gaps at the mitres.
  const double t = 1.5, perimeter = 2 * (500 + 480);
  double top = 0;
  for (const MeshPart& part : mesh.parts) {
    if (part.name.rfind("mopboard_", 0) != 0) continue;
    for (size_t i = 0; i < part.triangles.size(); ++i) {
      if (part.normals[part.triangles[i][0]].z() > 0.5) top += Area3(part, static_cast<int>(i));
    }
  }
  // The door at the reflex corner takes t * 80 and the t x t square in the corner, where the mitre
  // of walls 2 and 3 would have been (wall 2's mopboard ends square at the door's frame).
  EXPECT_NEAR(top, t * (perimeter - 4 * t) - t * 80 - t * t - t * 90, 1e-6);
  // Every mopboard point within the room, none higher than the mopboard.
  for (const MeshPart& part : mesh.parts) {
    if (part.name.rfind("mopboard_", 0) != 0) continue;
    for (const Vector3d& p : part.positions) {
      EXPECT_LE(geometry::DistanceToBoundary(p.head<2>(), l.corners), t + 1e-9) << part.name;
      EXPECT_LE(p.z(), 8.0);
    }
  }
  // Bounding box: the turned corners' extents.
  Eigen::AlignedBox2d extents;
  for (const Vector2d& c : l.corners) extents.extend(c);
  Eigen::AlignedBox3d box;
  for (const char* name : {"floor", "ceiling", "wall_0", "wall_3"}) {
    for (const Vector3d& p : mesh.Part(name)->positions) box.extend(p);
  }
  EXPECT_TRUE(box.min().head<2>().isApprox(extents.min()));
  EXPECT_TRUE(box.max().head<2>().isApprox(extents.max()));
  EXPECT_EQ(box.max().z(), 250);
}

TEST(HouseMesh, OpeningsClampedOrLeftOutAndWallsWhollyOpen) {
  FloorLayout l = Layout(kBox);
  l.openings.push_back({Type::kWindow, 0, 350, 100, 100, 400, std::nullopt});  // past the end and the ceiling
  l.openings.push_back({Type::kWindow, 0, 500, 50, 100, 150, std::nullopt});   // beyond the wall
  l.openings.push_back({Type::kDoor, 1, -5, 310, 3, 300, std::nullopt});       // the whole wall 1
  const Result<HouseMesh> built = BuildHouseMesh(l);
  ASSERT_TRUE(built.ok()) << built.error();
  EXPECT_EQ(built->openings_left_out, std::vector<int>{1});
  EXPECT_EQ(built->Part("wall_1"), nullptr);
  EXPECT_EQ(built->Part("mopboard_1"), nullptr);
  EXPECT_EQ(built->Part("window_1"), nullptr);
  EXPECT_NEAR(PartArea(*built->Part("wall_0")), 400.0 * 260 - 50.0 * 160, 1e-6);
  EXPECT_NEAR(PartArea(*built->Part("window_0")), 50.0 * 160, 1e-6);
  EXPECT_NEAR(PartArea(*built->Part("door_2")), 300.0 * 260, 1e-6);
  // With the mopboard of wall 1 gone, walls 0 and 2 end their mopboards in a cap at its corners.
  ASSERT_NO_FATAL_FAILURE(ExpectWindingMatchesNormals(*built));
  int caps = 0;
  for (const Vector3d& n : built->Part("mopboard_0")->normals) caps += std::abs(n.x()) > 0.5;
  EXPECT_EQ(caps, 4);  // one quad, facing +x, at corner 1
}

TEST(HouseMesh, RefusesWhatCannotBeBuilt) {
  FloorLayout l = Layout(kBox);
  l.corners = {{0, 0}, {0, 300}, {400, 300}, {400, 0}};
  EXPECT_EQ(BuildHouseMesh(l).error(), "corners: expected a counter-clockwise polygon (seen from above)");
  l = Layout({{0, 0}, {400, 0}, {0, 300}, {400, 300}});
  EXPECT_EQ(BuildHouseMesh(l).error(), "corners: walls 1 and 3 (not adjacent) cross or touch; expected a simple polygon");
  l = Layout({{0, 0}, {400, 0}});
  EXPECT_EQ(BuildHouseMesh(l).error(), "corners: expected at least 3 corners, got 2");
  l = Layout(kBox);
  l.corners[2].x() = std::nan("");
  EXPECT_EQ(BuildHouseMesh(l).error(), "corners[2]: expected finite coordinates");
  l = Layout(kBox);
  l.openings.push_back({Type::kDoor, 4, 0, 80, 0, 200, std::nullopt});
  EXPECT_EQ(BuildHouseMesh(l).error(), "openings[0].wall: expected a wall index in [0, 3], got 4");
  HouseMeshOptions options;
  options.window.alpha = 0;
  EXPECT_EQ(BuildHouseMesh(Layout(kBox), options).error(), "options: window.alpha: expected an opacity in (0, 1]");
  options = {};
  options.fallback_mopboard_cm = 300;
  EXPECT_EQ(BuildHouseMesh(Layout(kBox), options).error(), "options: fallback_mopboard_cm: expected a height in cm in (0, fallback_ceiling_cm)");
}

}  // namespace
}  // namespace omnihouse::layout
