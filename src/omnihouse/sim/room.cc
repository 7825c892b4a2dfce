// SPDX-License-Identifier: MIT
#include "omnihouse/sim/room.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <utility>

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

// ---- 2-D helpers ----------------------------------------------------------------------------

double Cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

// Twice the signed area of the polygon (shoelace), positive when counter-clockwise.
double TwiceSignedArea(const std::vector<Eigen::Vector2d>& polygon) {
  double sum = 0.0;
  for (size_t k = 0; k < polygon.size(); ++k) sum += Cross(polygon[k], polygon[(k + 1) % polygon.size()]);
  return sum;
}

// Distance from p to the segment [a, b] (a point when a == b).
double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// Where the segments [a0, a1] and [b0, b1] meet, if they share any point: the crossing point, or
// for touching or overlapping segments a shared end point. Exact for crossings decided by the
// signs of the orientation tests; touching is decided with the (exact) zero of those tests.
std::optional<Eigen::Vector2d> SegmentsMeet(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1,
                                            const Eigen::Vector2d& b0, const Eigen::Vector2d& b1) {
  const double d1 = Cross(a1 - a0, b0 - a0);
  const double d2 = Cross(a1 - a0, b1 - a0);
  const double d3 = Cross(b1 - b0, a0 - b0);
  const double d4 = Cross(b1 - b0, a1 - b0);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return b0 + (d1 / (d1 - d2)) * (b1 - b0);  // proper crossing: b0, b1 lie |d1| : |d2| from line a
  }
  // A point lying exactly on the other segment (collinear with it and within its bounding box).
  const auto on = [](const Eigen::Vector2d& p, const Eigen::Vector2d& s0, const Eigen::Vector2d& s1, double d) {
    return d == 0.0 && p.x() >= std::min(s0.x(), s1.x()) && p.x() <= std::max(s0.x(), s1.x()) &&
           p.y() >= std::min(s0.y(), s1.y()) && p.y() <= std::max(s0.y(), s1.y());
  };
  if (on(b0, a0, a1, d1)) return b0;
  if (on(b1, a0, a1, d2)) return b1;
  if (on(a0, b0, b1, d3)) return a0;
  if (on(a1, b0, b1, d4)) return a1;
  return std::nullopt;
}

// Whether p lies inside the polygon (crossing number; points on the boundary may go either way,
// which the footprint check settles).
bool PointInPolygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon) {
  bool inside = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
      inside = !inside;
    }
  }
  return inside;
}

// An axis-aligned rectangle [-half_x, half_x] x [-half_y, half_y] in its own frame.
struct Rectangle {
  double half_x = 0.0;
  double half_y = 0.0;
};

// Distance from p (in the rectangle's frame) to the solid rectangle; 0 inside.
double PointRectangleDistance(const Eigen::Vector2d& p, const Rectangle& r) {
  return std::hypot(std::max(std::abs(p.x()) - r.half_x, 0.0), std::max(std::abs(p.y()) - r.half_y, 0.0));
}

// The signed clearance between the solid rectangle and the segment [a, b] (in the rectangle's
// frame): their distance when they are apart, 0 when they touch, and minus the depth the
// segment reaches into the rectangle (the largest distance of one of its points from the
// rectangle's boundary) when it enters the interior.
double RectangleSegmentClearance(const Rectangle& r, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  // Depth inside, min(hx - x, hx + x, hy - y, hy + y), is concave and piecewise linear along the
  // segment, so its maximum lies at an end or where two of the four linear pieces are equal.
  const Eigen::Vector2d d = b - a;
  const std::array<std::pair<double, double>, 4> pieces = {{{r.half_x - a.x(), -d.x()},
                                                            {r.half_x + a.x(), d.x()},
                                                            {r.half_y - a.y(), -d.y()},
                                                            {r.half_y + a.y(), d.y()}}};  // value + slope * t
  const auto depth = [&](double t) {
    double m = std::numeric_limits<double>::infinity();
    for (const auto& [v, s] : pieces) m = std::min(m, v + s * t);
    return m;
  };
  double max_depth = std::max(depth(0.0), depth(1.0));
  for (size_t i = 0; i < pieces.size(); ++i) {
    for (size_t j = i + 1; j < pieces.size(); ++j) {
      const double ds = pieces[i].second - pieces[j].second;
      if (ds == 0.0) continue;
      const double t = (pieces[j].first - pieces[i].first) / ds;
      if (t > 0.0 && t < 1.0) max_depth = std::max(max_depth, depth(t));
    }
  }
  if (max_depth > 0.0) return -max_depth;
  // Apart or touching: for two convex sets the distance is reached at a vertex of one of them.
  double distance = std::min(PointRectangleDistance(a, r), PointRectangleDistance(b, r));
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      distance = std::min(distance, PointSegmentDistance(Eigen::Vector2d(sx * r.half_x, sy * r.half_y), a, b));
    }
  }
  return distance;
}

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
    if (!c->allFinite()) return Problem(name, "expected a finite linear RGB albedo, got " + Rgb(*c));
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
      if (const auto at = SegmentsMeet(room.WallStart(i), room.WallEnd(i), room.WallStart(j), room.WallEnd(j))) {
        return Problem("corners", "walls " + std::to_string(i) + " and " + std::to_string(j) +
                                      " (not adjacent) cross or touch at " + Point(*at) +
                                      "; expected a simple polygon");
      }
    }
  }
  const double area = 0.5 * TwiceSignedArea(room.corners);
  if (!(area > 0.0)) {
    return Problem("corners", "expected the corners counter-clockwise seen from above (a positive signed area), got a "
                              "signed area of " + Num(area) + " cm^2 (clockwise)");
  }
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
    if (!(c->minCoeff() >= 0.0 && c->maxCoeff() <= 1.0)) {
      return Problem(name, "expected a linear RGB albedo with each channel in [0, 1], got " + Rgb(*c));
    }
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
  if (!PointInPolygon(v, room.corners)) {
    return Problem("start", "expected the start position inside the room, got " + Point(v) + ", outside the polygon");
  }
  // The footprint in the VCS: V_x (width) right, V_y (length) forward, centred on V.
  const geometry::Pose2 vcs_from_gcs = geometry::GcsFromVehicle(v.x(), v.y(), room.start.heading_rad).Inverse();
  const Rectangle body{0.5 * footprint.width_cm, 0.5 * footprint.length_cm};
  int worst_wall = -1;
  double worst = std::numeric_limits<double>::infinity();
  for (int k = 0; k < room.wall_count(); ++k) {
    const double clearance =
        RectangleSegmentClearance(body, vcs_from_gcs(room.WallStart(k)), vcs_from_gcs(room.WallEnd(k)));
    if (clearance < worst) {
      worst = clearance;
      worst_wall = k;
    }
  }
  if (worst <= 0.0) {
    const std::string how = worst < 0.0 ? "crosses wall " + std::to_string(worst_wall) + ", which reaches " +
                                              Num(Tidy(-worst)) + " cm into it"
                                        : "touches wall " + std::to_string(worst_wall);
    return Problem("start", "expected the " + Num(footprint.length_cm) + " x " + Num(footprint.width_cm) +
                                " cm footprint (length along the heading, centred on V) clear of every wall, but at " +
                                pose + " it " + how + " (clearance " + Num(Tidy(worst)) + " cm)");
  }
  return std::nullopt;
}

}  // namespace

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
  return std::nullopt;
}

}  // namespace omnihouse::sim
