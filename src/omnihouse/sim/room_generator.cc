// SPDX-License-Identifier: MIT
#include "omnihouse/sim/room_generator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "omnihouse/geometry/polygon.h"
#include "omnihouse/sim/draws.h"

namespace omnihouse::sim {
namespace {

using Polygon = std::vector<Eigen::Vector2d>;

// Doors keep this far beyond the start footprint's ends on wall 0 (see RoomGeneratorOptions).
constexpr double kDoorKeepOutCm = 50;
// Draws per opening before it is left out.
constexpr int kOpeningAttempts = 20;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Squared distance between two axis-aligned boxes given by their min and max corners (a wall of a
// rectilinear room is a degenerate one).
double BoxDistanceSquared(const Eigen::Vector2d& a_min, const Eigen::Vector2d& a_max, const Eigen::Vector2d& b_min,
                          const Eigen::Vector2d& b_max) {
  const double dx = std::max({0.0, b_min.x() - a_max.x(), a_min.x() - b_max.x()});
  const double dy = std::max({0.0, b_min.y() - a_max.y(), a_min.y() - b_max.y()});
  return dx * dx + dy * dy;
}

double WallToBoxDistanceSquared(const Polygon& c, size_t k, const Eigen::Vector2d& box_min,
                                const Eigen::Vector2d& box_max) {
  const Eigen::Vector2d& p = c[k];
  const Eigen::Vector2d& q = c[(k + 1) % c.size()];
  return BoxDistanceSquared(p.cwiseMin(q), p.cwiseMax(q), box_min, box_max);
}

// True when every wall lies in [min, max] and walls that share no corner are at least
// `clearance` apart (and never touch): for an axis-parallel polygon whose adjacent walls alternate
// between horizontal and vertical, that also makes it simple.
bool WallsAcceptable(const Polygon& c, const RoomGeneratorOptions& o) {
  const size_t n = c.size();
  for (size_t i = 0; i < n; ++i) {
    const double length = (c[(i + 1) % n] - c[i]).norm();
    if (length < o.min_wall_cm || length > o.max_wall_cm) return false;
  }
  const double clearance_sq = o.min_clearance_cm * o.min_clearance_cm;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = c[i];
    const Eigen::Vector2d& q = c[(i + 1) % n];
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // walls 0 and n - 1 share corner 0
      const double d_sq = WallToBoxDistanceSquared(c, j, p.cwiseMin(q), p.cwiseMax(q));
      if (d_sq <= 0.0 || d_sq < clearance_sq) return false;
    }
  }
  return true;
}

// Crossing-number point-in-polygon test.
bool Inside(const Polygon& c, const Eigen::Vector2d& p) {
  bool inside = false;
  for (size_t i = 0, j = c.size() - 1; i < c.size(); j = i++) {
    if ((c[i].y() > p.y()) != (c[j].y() > p.y()) &&
        p.x() < (c[j].x() - c[i].x()) * (p.y() - c[i].y()) / (c[j].y() - c[i].y()) + c[i].x())
      inside = !inside;
  }
  return inside;
}

// Cuts a rectangular notch at a random convex corner whose two walls can both give up at least
// min_wall_cm while keeping min_wall_cm: the corner c becomes c - a d_in, c - a d_in + b d_out,
// c + b d_out (two walls more). Returns false when no draw kept the walls acceptable.
bool CutNotch(Polygon& c, Draws& draws, const RoomGeneratorOptions& o) {
  const size_t n = c.size();
  std::vector<size_t> eligible;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d in = c[i] - c[(i + n - 1) % n];
    const Eigen::Vector2d out = c[(i + 1) % n] - c[i];
    if (Cross(in, out) > 0 && in.norm() >= 2 * o.min_wall_cm && out.norm() >= 2 * o.min_wall_cm)
      eligible.push_back(i);
  }
  if (eligible.empty()) return false;
  for (int attempt = 0; attempt < o.notch_attempts; ++attempt) {
    const size_t i = eligible[draws.Index(eligible.size())];
    const Eigen::Vector2d corner = c[i];
    const Eigen::Vector2d in = corner - c[(i + n - 1) % n];
    const Eigen::Vector2d out = c[(i + 1) % n] - corner;
    const double in_length = in.norm(), out_length = out.norm();
    // Later draws try smaller notches: a large notch often leaves no room for the next ones when
    // the length range is narrow, while the first draws keep the full range for variety.
    const double shrink = static_cast<double>(o.notch_attempts - attempt) / o.notch_attempts;
    const auto upto = [&](double length) {
      return o.min_wall_cm + shrink * (std::min(o.max_wall_cm, length - o.min_wall_cm) - o.min_wall_cm);
    };
    const auto a = draws.Cm(o.min_wall_cm, upto(in_length));
    const auto b = draws.Cm(o.min_wall_cm, upto(out_length));
    if (!a || !b) continue;
    const Eigen::Vector2d d_in = in / in_length, d_out = out / out_length;
    Polygon cut = c;
    cut[i] = corner - *a * d_in;
    cut.insert(cut.begin() + static_cast<std::ptrdiff_t>(i) + 1,
               {corner - *a * d_in + *b * d_out, corner + *b * d_out});
    // Keep the vertices exact: the room's corners are whole centimetres.
    for (Eigen::Vector2d& v : cut) v = v.array().round();
    if (WallsAcceptable(cut, o)) {
      c = std::move(cut);
      return true;
    }
  }
  return false;
}

// The start pose beside wall 0 of `c` (see RoomGeneratorOptions), or nullopt when its footprint
// would come closer than start_clearance_cm to a wall or V would not be beside wall 0.
std::optional<StartPose> StartBesideWall0(const Polygon& c, const RoomGeneratorOptions& o) {
  const Eigen::Vector2d along = c[1] - c[0];
  const double length = along.norm();
  if (length < o.start_from_corner_cm + o.footprint.length_cm / 2 + o.start_clearance_cm) return std::nullopt;
  const Eigen::Vector2d d0 = along / length;
  const Eigen::Vector2d inward(-d0.y(), d0.x());  // the interior is on the left of a CCW wall
  const Eigen::Vector2d v = c[1] - o.start_from_corner_cm * d0 + o.start_distance_cm * inward;
  if (!Inside(c, v)) return std::nullopt;
  // The walls are axis-parallel, so the footprint is an axis-aligned box.
  const bool forward_is_x = std::abs(d0.x()) > 0.5;
  const Eigen::Vector2d half = forward_is_x ? Eigen::Vector2d(o.footprint.length_cm / 2, o.footprint.width_cm / 2)
                                            : Eigen::Vector2d(o.footprint.width_cm / 2, o.footprint.length_cm / 2);
  const double clearance_sq = o.start_clearance_cm * o.start_clearance_cm;
  for (size_t k = 0; k < c.size(); ++k)
    if (WallToBoxDistanceSquared(c, k, v - half, v + half) < clearance_sq) return std::nullopt;
  StartPose start;
  start.x_cm = v.x();
  start.y_cm = v.y();
  // Heading opposite to wall 0's direction, in [0, 2 pi), exact for the four axis directions.
  constexpr double kPi = std::numbers::pi;
  if (forward_is_x) start.heading_rad = d0.x() > 0 ? kPi : 0.0;
  else start.heading_rad = d0.y() > 0 ? 1.5 * kPi : 0.5 * kPi;
  return start;
}

struct Interval {
  double begin_cm, end_cm;
};

// Puts one opening of `width` on a random wall long enough, at least `margin` from the wall's
// ends and from the other openings on it, outside `keep_out` on wall 0. Returns false when no
// wall is long enough or no draw fitted (the opening is then left out).
bool PlaceOpening(Opening opening, const Room& room, const std::optional<Interval>& keep_out_on_wall0, double margin,
                  Draws& draws, std::vector<std::vector<Interval>>& taken, std::vector<Opening>& openings) {
  std::vector<int> walls;
  for (int k = 0; k < room.wall_count(); ++k)
    if (room.WallLength(k) - 2 * margin >= opening.width_cm) walls.push_back(k);
  if (walls.empty()) return false;
  for (int attempt = 0; attempt < kOpeningAttempts; ++attempt) {
    const int k = walls[draws.Index(walls.size())];
    const auto offset = draws.Cm(margin, room.WallLength(k) - margin - opening.width_cm);
    if (!offset) continue;
    const Interval span{*offset, *offset + opening.width_cm};
    const auto clashes = [&](const Interval& other) {
      return span.begin_cm < other.end_cm + margin && other.begin_cm < span.end_cm + margin;
    };
    if (std::any_of(taken[k].begin(), taken[k].end(), clashes)) continue;
    if (k == 0 && keep_out_on_wall0 && span.begin_cm < keep_out_on_wall0->end_cm &&
        keep_out_on_wall0->begin_cm < span.end_cm)
      continue;
    opening.wall = k;
    opening.offset_cm = *offset;
    taken[k].push_back(span);
    openings.push_back(opening);
    return true;
  }
  return false;
}

// ---- Short walls (RoomGeneratorOptions: chimney breasts, niches, jogs, a corridor, pillars) ----

// Where a wall comes from while features are cut: the wall of the room before the features that
// it lies on (or next to, for a jog's changed neighbour), and whether a feature made or changed it.
struct WallTag {
  int origin = 0;
  bool feature = false;
};

// RoomGeneratorOptions' rules for a polygon with features: every wall axis-parallel and at right
// angles to the next, feature walls in [feature_min_wall_cm, max_wall_cm] and the others in
// [min_wall_cm, max_wall_cm], walls that share no corner min_clearance_cm apart (never touching)
// except feature walls near their own origin (feature_clearance_cm), the bounding box within
// max_wall_cm, counter-clockwise. As in WallsAcceptable, that makes the polygon simple.
bool FeatureWallsAcceptable(const Polygon& c, const std::vector<WallTag>& tags, int base_walls,
                            const RoomGeneratorOptions& o) {
  const size_t n = c.size();
  Eigen::Vector2d lo = c[0], hi = c[0];
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e = c[(i + 1) % n] - c[i];
    const Eigen::Vector2d next = c[(i + 2) % n] - c[(i + 1) % n];
    const double length = e.norm();
    if (length < (tags[i].feature ? o.feature_min_wall_cm : o.min_wall_cm) || length > o.max_wall_cm) return false;
    if ((e.x() != 0.0 && e.y() != 0.0) || e.dot(next) != 0.0) return false;
    lo = lo.cwiseMin(c[i]);
    hi = hi.cwiseMax(c[i]);
  }
  if ((hi - lo).maxCoeff() > o.max_wall_cm) return false;
  const auto near = [base_walls](int a, int b) {
    const int d = ((a - b) % base_walls + base_walls) % base_walls;
    return d == 0 || d == 1 || d == base_walls - 1;
  };
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = c[i];
    const Eigen::Vector2d& q = c[(i + 1) % n];
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // walls 0 and n - 1 share corner 0
      const bool relaxed = (tags[i].feature || tags[j].feature) && near(tags[i].origin, tags[j].origin);
      const double clearance = relaxed ? o.feature_clearance_cm : o.min_clearance_cm;
      const double d_sq = WallToBoxDistanceSquared(c, j, p.cwiseMin(q), p.cwiseMax(q));
      if (d_sq <= 0.0 || d_sq < clearance * clearance) return false;
    }
  }
  return geometry::SignedArea(c) > 0.0;
}

// The start footprint as an axis-aligned box (the start heading is an axis direction).
std::pair<Eigen::Vector2d, Eigen::Vector2d> StartBox(const StartPose& start, const Footprint& footprint) {
  const Eigen::Vector2d v(start.x_cm, start.y_cm);
  const bool forward_is_x = std::abs(std::cos(start.heading_rad)) > 0.5;
  const Eigen::Vector2d half = forward_is_x ? Eigen::Vector2d(footprint.length_cm / 2, footprint.width_cm / 2)
                                            : Eigen::Vector2d(footprint.width_cm / 2, footprint.length_cm / 2);
  return {v - half, v + half};
}

// What a feature must leave of the start (GenerateRoom's promises): the start corner (corner 1
// before the features) still a corner of `c`, reached by a wall along wall 0's direction at least
// `stretch` long, V inside and its footprint start_clearance_cm from every wall. Returns the
// start corner's index in `c`.
std::optional<size_t> StartStillStands(const Polygon& c, const Eigen::Vector2d& corner1, const Eigen::Vector2d& d0,
                                       double stretch, const StartPose& start, const RoomGeneratorOptions& o) {
  const auto it = std::find(c.begin(), c.end(), corner1);
  if (it == c.end()) return std::nullopt;
  const size_t j = static_cast<size_t>(it - c.begin());
  const Eigen::Vector2d e = corner1 - c[(j + c.size() - 1) % c.size()];
  if (Cross(d0, e) != 0.0 || e.dot(d0) < stretch) return std::nullopt;
  if (!Inside(c, Eigen::Vector2d(start.x_cm, start.y_cm))) return std::nullopt;
  const auto [box_min, box_max] = StartBox(start, o.footprint);
  for (size_t k = 0; k < c.size(); ++k)
    if (WallToBoxDistanceSquared(c, k, box_min, box_max) < o.start_clearance_cm * o.start_clearance_cm)
      return std::nullopt;
  return j;
}

// Wall k of `c` becomes the path c[k], points..., c[k + 1]: its parts and the new walls are
// feature walls of wall k's origin.
void ReplaceWall(Polygon& c, std::vector<WallTag>& tags, size_t k, std::initializer_list<Eigen::Vector2d> points) {
  const WallTag tag{tags[k].origin, true};
  c.insert(c.begin() + static_cast<std::ptrdiff_t>(k) + 1, points.begin(), points.end());
  tags[k] = tag;
  tags.insert(tags.begin() + static_cast<std::ptrdiff_t>(k) + 1, points.size(), tag);
}

enum class WallFeature { kBreast, kNiche, kJog, kCorridor };

// Cuts one feature into a random wall of `c`; false when no draw in feature_attempts passed
// FeatureWallsAcceptable and StartStillStands.
bool CutFeature(WallFeature feature, Polygon& c, std::vector<WallTag>& tags, int base_walls,
                const Eigen::Vector2d& corner1, const Eigen::Vector2d& d0, double stretch, const StartPose& start,
                Draws& draws, const RoomGeneratorOptions& o) {
  for (int attempt = 0; attempt < o.feature_attempts; ++attempt) {
    const size_t n = c.size();
    const size_t k = draws.Index(n);
    const Eigen::Vector2d a = c[k], b = c[(k + 1) % n];
    const double length = (b - a).norm();
    const Eigen::Vector2d d = (b - a) / length, inward(-d.y(), d.x());  // the interior is on the left
    Polygon cut = c;
    std::vector<WallTag> cut_tags = tags;
    if (feature == WallFeature::kJog) {
      const auto at = draws.Cm(o.feature_min_wall_cm, length - o.feature_min_wall_cm);
      const double step = *draws.Cm(o.feature_depth_min_cm, o.feature_depth_max_cm);
      const bool into_room = draws.Int(0, 1) == 1, shift_end = draws.Int(0, 1) == 1;
      if (!at) continue;
      const Eigen::Vector2d p = a + *at * d, s = (into_room ? step : -step) * inward;
      if (shift_end) {  // a, p, p + s, b + s: the next wall changes by the step
        cut[(k + 1) % n] = b + s;
        cut_tags[(k + 1) % n].feature = true;
        ReplaceWall(cut, cut_tags, k, {p, p + s});
      } else {  // a + s, p + s, p, b: the previous wall changes by the step
        cut[k] = a + s;
        cut_tags[(k + n - 1) % n].feature = true;
        ReplaceWall(cut, cut_tags, k, {p + s, p});
      }
    } else {
      double width = 0, depth = 0, sign = -1;  // a niche and a corridor go out of the room
      if (feature == WallFeature::kBreast) {
        width = *draws.Cm(o.breast_width_min_cm, o.breast_width_max_cm);
        depth = *draws.Cm(o.feature_depth_min_cm, o.feature_depth_max_cm);
        sign = 1;
      } else if (feature == WallFeature::kNiche) {
        width = *draws.Cm(o.niche_width_min_cm, o.niche_width_max_cm);
        depth = *draws.Cm(o.feature_depth_min_cm, o.feature_depth_max_cm);
      } else {
        width = *draws.Cm(o.corridor_width_min_cm, o.corridor_width_max_cm);
        depth = *draws.Cm(o.corridor_length_min_cm, o.corridor_length_max_cm);
      }
      const auto at = draws.Cm(o.feature_min_wall_cm, length - o.feature_min_wall_cm - width);
      if (!at) continue;
      const Eigen::Vector2d q1 = a + *at * d, q2 = q1 + sign * depth * inward;
      ReplaceWall(cut, cut_tags, k, {q1, q2, q2 + width * d, q1 + width * d});
    }
    for (Eigen::Vector2d& v : cut) v = v.array().round();  // whole centimetres, as the notches
    if (FeatureWallsAcceptable(cut, cut_tags, base_walls, o) && StartStillStands(cut, corner1, d0, stretch, start, o)) {
      c = std::move(cut);
      tags = std::move(cut_tags);
      return true;
    }
  }
  return false;
}

// The corridor, chimney breasts, niches and jogs asked for, cut into the room's polygon (its start
// already chosen), the corners then renumbered so that the start is beside wall 0 again. False
// when one of them found no place (the caller draws another room).
bool AddWallFeatures(Draws& draws, const RoomGeneratorOptions& o, Room* room) {
  if (!o.corridor && o.chimney_breasts == 0 && o.niches == 0 && o.jogs == 0) return true;
  Polygon c = room->corners;
  const int base_walls = static_cast<int>(c.size());
  std::vector<WallTag> tags(c.size());
  for (size_t i = 0; i < c.size(); ++i) tags[i].origin = static_cast<int>(i);
  const Eigen::Vector2d corner1 = c[1], d0 = (c[1] - c[0]).normalized();
  const double stretch =
      std::min((c[1] - c[0]).norm(), o.start_from_corner_cm + o.footprint.length_cm / 2 + kDoorKeepOutCm);
  std::vector<WallFeature> features;
  if (o.corridor) features.push_back(WallFeature::kCorridor);
  features.insert(features.end(), static_cast<size_t>(o.chimney_breasts), WallFeature::kBreast);
  features.insert(features.end(), static_cast<size_t>(o.niches), WallFeature::kNiche);
  features.insert(features.end(), static_cast<size_t>(o.jogs), WallFeature::kJog);
  for (const WallFeature f : features)
    if (!CutFeature(f, c, tags, base_walls, corner1, d0, stretch, room->start, draws, o)) return false;
  const size_t j = *StartStillStands(c, corner1, d0, stretch, room->start, o);
  const size_t n = c.size();
  room->corners.resize(n);
  for (size_t i = 0; i < n; ++i) room->corners[i] = c[(j + n - 1 + i) % n];
  return true;
}

// The pillars asked for (RoomGeneratorOptions::pillars), after the openings; false when one found
// no place.
bool AddPillars(Draws& draws, const RoomGeneratorOptions& o, Room* room) {
  const Eigen::AlignedBox2d bounds = geometry::BoundingBox(room->corners);
  const Eigen::Vector2d lo = bounds.min(), hi = bounds.max();
  // Boxes a pillar keeps pillar_clearance_cm from: the start footprint, each door's leaf's sweep
  // (the square of its width on the room's side), the pillars placed.
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> keep_clear = {StartBox(room->start, o.footprint)};
  for (const Opening& op : room->openings) {
    if (op.type != Opening::Type::kDoor) continue;
    const Eigen::Vector2d a = room->WallStart(op.wall), d = (room->WallEnd(op.wall) - a).normalized();
    const Eigen::Vector2d p = a + op.offset_cm * d, q = p + op.width_cm * d + op.width_cm * Eigen::Vector2d(-d.y(), d.x());
    keep_clear.emplace_back(p.cwiseMin(q), p.cwiseMax(q));
  }
  const double clearance_sq = o.pillar_clearance_cm * o.pillar_clearance_cm;
  for (int i = 0; i < o.pillars; ++i) {
    bool placed = false;
    for (int attempt = 0; attempt < o.feature_attempts && !placed; ++attempt) {
      const double side = *draws.Cm(o.pillar_size_min_cm, o.pillar_size_max_cm);
      const auto x = draws.Cm(lo.x(), hi.x() - side), y = draws.Cm(lo.y(), hi.y() - side);
      if (!x || !y) continue;
      const Eigen::Vector2d box_min(*x, *y), box_max = box_min + Eigen::Vector2d(side, side);
      if (!Inside(room->corners, 0.5 * (box_min + box_max))) continue;
      bool clear = true;
      for (size_t k = 0; k < room->corners.size() && clear; ++k)
        clear = WallToBoxDistanceSquared(room->corners, k, box_min, box_max) >= clearance_sq;
      for (const auto& [other_min, other_max] : keep_clear)
        clear = clear && BoxDistanceSquared(box_min, box_max, other_min, other_max) >= clearance_sq;
      if (!clear) continue;
      Furniture pillar;
      pillar.x_cm = 0.5 * (box_min.x() + box_max.x());
      pillar.y_cm = 0.5 * (box_min.y() + box_max.y());
      pillar.width_cm = pillar.depth_cm = side;
      pillar.height_cm = room->ceiling_height_cm;
      pillar.material = room->materials.wall;
      room->furniture.push_back(pillar);
      keep_clear.emplace_back(box_min, box_max);
      placed = true;
    }
    if (!placed) return false;
  }
  return true;
}

// One draw of a whole room; nullopt when a step found nothing (the caller draws again).
std::optional<Room> DrawRoom(Draws& draws, const RoomGeneratorOptions& o) {
  const double width = *draws.Cm(o.min_wall_cm, o.max_wall_cm);
  const double depth = *draws.Cm(o.min_wall_cm, o.max_wall_cm);
  Polygon corners = {{0, 0}, {width, 0}, {width, depth}, {0, depth}};
  if (!WallsAcceptable(corners, o)) return std::nullopt;
  while (static_cast<int>(corners.size()) < o.walls)
    if (!CutNotch(corners, draws, o)) return std::nullopt;

  // Renumber so that a random wall that can host the start pose is wall 0.
  const size_t n = corners.size();
  std::vector<std::pair<size_t, StartPose>> starts;
  for (size_t k = 0; k < n; ++k) {
    Polygon rotated(n);
    for (size_t j = 0; j < n; ++j) rotated[j] = corners[(k + j) % n];
    if (const auto start = StartBesideWall0(rotated, o)) starts.emplace_back(k, *start);
  }
  if (starts.empty()) return std::nullopt;
  const auto& [first, start] = starts[draws.Index(starts.size())];

  Room room;
  room.corners.resize(n);
  for (size_t j = 0; j < n; ++j) room.corners[j] = corners[(first + j) % n];
  room.start = start;
  if (!AddWallFeatures(draws, o, &room)) return std::nullopt;
  room.ceiling_height_cm = *draws.Cm(o.min_ceiling_cm, o.max_ceiling_cm);
  room.mopboard_height_cm = o.mopboard_height_cm;

  // V sits start_from_corner_cm before corner 1 along wall 0.
  const double v_offset = room.WallLength(0) - o.start_from_corner_cm;
  const double half_length = o.footprint.length_cm / 2;
  const Interval keep_out{v_offset - half_length - kDoorKeepOutCm, v_offset + half_length + kDoorKeepOutCm};
  std::vector<std::vector<Interval>> taken(room.corners.size());
  const int doors = static_cast<int>(draws.Int(o.min_doors, o.max_doors));
  for (int i = 0; i < doors; ++i) {
    Opening door;
    door.type = Opening::Type::kDoor;
    door.width_cm = *draws.Cm(o.door_width_min_cm, o.door_width_max_cm);
    door.bottom_cm = 0;
    door.top_cm = *draws.Cm(o.door_top_min_cm, o.door_top_max_cm);
    PlaceOpening(door, room, keep_out, o.opening_margin_cm, draws, taken, room.openings);
  }
  const int windows = static_cast<int>(draws.Int(o.min_windows, o.max_windows));
  for (int i = 0; i < windows; ++i) {
    Opening window;
    window.type = Opening::Type::kWindow;
    window.width_cm = *draws.Cm(o.window_width_min_cm, o.window_width_max_cm);
    window.bottom_cm = *draws.Cm(o.window_bottom_min_cm, o.window_bottom_max_cm);
    const double height = *draws.Cm(o.window_height_min_cm, o.window_height_max_cm);
    window.top_cm = std::min(window.bottom_cm + height, room.ceiling_height_cm - 20);
    PlaceOpening(window, room, std::nullopt, o.opening_margin_cm, draws, taken, room.openings);
  }
  // Openings in the order of the walls they sit on, then along each wall.
  std::stable_sort(room.openings.begin(), room.openings.end(), [](const Opening& a, const Opening& b) {
    return a.wall != b.wall ? a.wall < b.wall : a.offset_cm < b.offset_cm;
  });
  if (o.pillars > 0 && !AddPillars(draws, o, &room)) return std::nullopt;
  return room;
}

bool Finite(std::initializer_list<double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// "-breasts2-niches1-jogs1-pillars1-corridor" for the features asked for; empty for none.
std::string FeatureSuffix(const RoomGeneratorOptions& o) {
  std::string s;
  for (const auto& [name, count] : {std::pair{"-breasts", o.chimney_breasts}, std::pair{"-niches", o.niches},
                                    std::pair{"-jogs", o.jogs}, std::pair{"-pillars", o.pillars}})
    if (count > 0) s += name + std::to_string(count);
  if (o.corridor) s += "-corridor";
  return s;
}

// ", then 2 chimney breasts, 1 niche, 1 jog, 1 pillar and a corridor" for the features; empty for none.
std::string FeatureList(const RoomGeneratorOptions& o) {
  std::vector<std::string> parts;
  for (const auto& [one, many, count] : {std::tuple{"chimney breast", "chimney breasts", o.chimney_breasts},
                                         std::tuple{"niche", "niches", o.niches}, std::tuple{"jog", "jogs", o.jogs},
                                         std::tuple{"pillar", "pillars", o.pillars}})
    if (count > 0) parts.push_back(std::to_string(count) + " " + (count == 1 ? one : many));
  if (o.corridor) parts.emplace_back("a corridor");
  std::string s;
  for (size_t i = 0; i < parts.size(); ++i)
    s += (i == 0 ? ", then " : i + 1 == parts.size() ? " and " : ", ") + parts[i];
  return s;
}

}  // namespace

std::string RoomGeneratorOptions::Check() const {
  const RoomGeneratorOptions& o = *this;
  if (!Finite({min_wall_cm, max_wall_cm, min_clearance_cm, min_ceiling_cm, max_ceiling_cm, mopboard_height_cm,
               door_width_min_cm, door_width_max_cm, door_top_min_cm, door_top_max_cm, window_width_min_cm,
               window_width_max_cm, window_bottom_min_cm, window_bottom_max_cm, window_height_min_cm,
               window_height_max_cm, opening_margin_cm, start_distance_cm, start_from_corner_cm, start_clearance_cm,
               footprint.length_cm, footprint.width_cm}))
    return "every length must be a finite number";
  if (walls < 4 || walls > 24) return "walls: " + std::to_string(walls) + " is outside 4..24";
  if (walls % 2 != 0)
    return "walls: " + std::to_string(walls) + " is odd; a rectilinear room has an even number of walls";
  if (min_wall_cm < 1) return "min_wall_cm: " + Num(min_wall_cm) + " must be >= 1";
  if (max_wall_cm < min_wall_cm) return "max_wall_cm: " + Num(max_wall_cm) + " must be >= min_wall_cm";
  if (max_wall_cm > 100000) return "max_wall_cm: " + Num(max_wall_cm) + " must be <= 100000 (1 km)";
  if (walls > 4 && max_wall_cm < 2 * min_wall_cm)
    return "max_wall_cm: " + Num(max_wall_cm) + " must be >= 2 min_wall_cm for more than 4 walls (a notch splits a wall)";
  if (min_clearance_cm < 0 || min_clearance_cm > min_wall_cm)
    return "min_clearance_cm: " + Num(min_clearance_cm) + " must be in [0, min_wall_cm]";
  if (mopboard_height_cm <= 0) return "mopboard_height_cm: must be > 0";
  if (min_ceiling_cm <= 0 || max_ceiling_cm < min_ceiling_cm)
    return "min_ceiling_cm, max_ceiling_cm: expected 0 < min <= max";
  if (min_doors < 0 || max_doors < min_doors || max_doors > 8)
    return "min_doors, max_doors: expected 0 <= min <= max <= 8";
  if (door_width_min_cm <= 0 || door_width_max_cm < door_width_min_cm)
    return "door_width_min_cm, door_width_max_cm: expected 0 < min <= max";
  if (door_top_min_cm <= 0 || door_top_max_cm < door_top_min_cm)
    return "door_top_min_cm, door_top_max_cm: expected 0 < min <= max";
  if (max_doors > 0 && min_ceiling_cm < door_top_max_cm + 20)
    return "min_ceiling_cm: " + Num(min_ceiling_cm) + " must be >= door_top_max_cm + 20";
  if (min_windows < 0 || max_windows < min_windows || max_windows > 8)
    return "min_windows, max_windows: expected 0 <= min <= max <= 8";
  if (window_width_min_cm <= 0 || window_width_max_cm < window_width_min_cm)
    return "window_width_min_cm, window_width_max_cm: expected 0 < min <= max";
  if (window_bottom_min_cm <= o.mopboard_height_cm || window_bottom_max_cm < window_bottom_min_cm)
    return "window_bottom_min_cm, window_bottom_max_cm: expected mopboard_height_cm < min <= max";
  if (window_height_min_cm <= 0 || window_height_max_cm < window_height_min_cm)
    return "window_height_min_cm, window_height_max_cm: expected 0 < min <= max";
  if (max_windows > 0 && min_ceiling_cm - 20 - window_bottom_max_cm < window_height_min_cm)
    return "min_ceiling_cm: " + Num(min_ceiling_cm) +
           " must be >= window_bottom_max_cm + window_height_min_cm + 20 (windows end 20 cm below the ceiling)";
  if (opening_margin_cm < 0) return "opening_margin_cm: must be >= 0";
  if (footprint.length_cm <= 0 || footprint.width_cm <= 0) return "footprint: length and width must be > 0";
  if (start_clearance_cm <= 0) return "start_clearance_cm: must be > 0";
  if (start_distance_cm - footprint.width_cm / 2 < start_clearance_cm)
    return "start_distance_cm: " + Num(start_distance_cm) + " must be >= footprint.width_cm / 2 + start_clearance_cm";
  if (start_from_corner_cm - footprint.length_cm / 2 < start_clearance_cm)
    return "start_from_corner_cm: " + Num(start_from_corner_cm) +
           " must be >= footprint.length_cm / 2 + start_clearance_cm";
  if (max_wall_cm < start_from_corner_cm + footprint.length_cm / 2 + start_clearance_cm ||
      max_wall_cm < start_distance_cm + footprint.width_cm / 2 + start_clearance_cm)
    return "max_wall_cm: " + Num(max_wall_cm) + " leaves no wall long enough for the start pose";
  if (!Finite({feature_depth_min_cm, feature_depth_max_cm, breast_width_min_cm, breast_width_max_cm, niche_width_min_cm,
               niche_width_max_cm, corridor_width_min_cm, corridor_width_max_cm, corridor_length_min_cm,
               corridor_length_max_cm, pillar_size_min_cm, pillar_size_max_cm, pillar_clearance_cm, feature_min_wall_cm,
               feature_clearance_cm}))
    return "every length must be a finite number";
  for (const auto& [name, count] : {std::pair{"chimney_breasts", chimney_breasts}, std::pair{"niches", niches},
                                    std::pair{"jogs", jogs}, std::pair{"pillars", pillars}})
    if (count < 0 || count > 8) return std::string(name) + ": " + std::to_string(count) + " is outside 0..8";
  if (feature_min_wall_cm < 1) return "feature_min_wall_cm: " + Num(feature_min_wall_cm) + " must be >= 1";
  if (!(feature_clearance_cm > 0) || feature_clearance_cm > feature_min_wall_cm)
    return "feature_clearance_cm: " + Num(feature_clearance_cm) + " must be in (0, feature_min_wall_cm]";
  for (const auto& [name, lo, hi] :
       {std::tuple{"feature_depth_min_cm, feature_depth_max_cm", feature_depth_min_cm, feature_depth_max_cm},
        std::tuple{"breast_width_min_cm, breast_width_max_cm", breast_width_min_cm, breast_width_max_cm},
        std::tuple{"niche_width_min_cm, niche_width_max_cm", niche_width_min_cm, niche_width_max_cm},
        std::tuple{"corridor_width_min_cm, corridor_width_max_cm", corridor_width_min_cm, corridor_width_max_cm},
        std::tuple{"corridor_length_min_cm, corridor_length_max_cm", corridor_length_min_cm, corridor_length_max_cm}})
    if (lo < feature_min_wall_cm || hi < lo) return std::string(name) + ": expected feature_min_wall_cm <= min <= max";
  if (!(pillar_size_min_cm > 0) || pillar_size_max_cm < pillar_size_min_cm)
    return "pillar_size_min_cm, pillar_size_max_cm: expected 0 < min <= max";
  if (!(pillar_clearance_cm > 0)) return "pillar_clearance_cm: must be > 0";
  if (feature_attempts < 1) return "feature_attempts: must be >= 1";
  if (max_attempts < 1) return "max_attempts: must be >= 1";
  if (notch_attempts < 1) return "notch_attempts: must be >= 1";
  return "";
}

Result<Room> GenerateRoom(unsigned seed, const RoomGeneratorOptions& options) {
  if (const std::string problem = options.Check(); !problem.empty())
    return Result<Room>::Error("room generator options: " + problem);
  Draws draws(seed);
  std::string last_problem = "no draw reached the wall count with every wall in range";
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    std::optional<Room> room = DrawRoom(draws, options);
    if (!room) continue;
    room->name = "generated-" + std::to_string(seed) + "-" + std::to_string(options.walls) + FeatureSuffix(options);
    room->description = "A random rectilinear room with " + std::to_string(options.walls) + " walls" +
                        FeatureList(options) + " (omnihouse gen-room, seed " + std::to_string(seed) + ").";
    const std::optional<RoomProblem> problem = ValidateRoom(*room, options.footprint);
    if (!problem) return std::move(*room);
    last_problem = "ValidateRoom refused a draw: " + problem->field + ": " + problem->message;
  }
  return Result<Room>::Error("no valid room with " + std::to_string(options.walls) + " walls found in " +
                             std::to_string(options.max_attempts) + " attempts (" + last_problem +
                             "); allow more attempts, fewer walls or a wider wall-length range");
}

}  // namespace omnihouse::sim
