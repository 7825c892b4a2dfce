// SPDX-License-Identifier: MIT
#include "omnihouse/sim/room_generator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <utility>
#include <vector>

namespace omnihouse::sim {
namespace {

using Polygon = std::vector<Eigen::Vector2d>;

// Doors keep this far beyond the start footprint's ends on wall 0 (see RoomGeneratorOptions).
constexpr double kDoorKeepOutCm = 50;
// Draws per opening before it is left out.
constexpr int kOpeningAttempts = 20;

// Uniform draws from std::mt19937's raw 32-bit output, which the standard fixes bit for bit;
// the std::uniform_*_distribution mappings differ between standard libraries.
class Draws {
 public:
  explicit Draws(unsigned seed) : engine_(seed) {}

  // Uniform integer in [lo, hi] by multiply-shift (bias below 2^-32 per value). Precondition:
  // lo <= hi, hi - lo < 2^32.
  int64_t Int(int64_t lo, int64_t hi) {
    const uint64_t span = static_cast<uint64_t>(hi - lo) + 1;
    const uint64_t r = static_cast<uint32_t>(engine_());
    return lo + static_cast<int64_t>((r * span) >> 32);
  }
  // A whole number of centimetres in [lo, hi] (lo itself when the range holds none); nullopt when
  // lo > hi.
  std::optional<double> Cm(double lo, double hi) {
    if (!(lo <= hi)) return std::nullopt;
    const double a = std::ceil(lo), b = std::floor(hi);
    if (!(a <= b)) return lo;
    return static_cast<double>(Int(static_cast<int64_t>(a), static_cast<int64_t>(b)));
  }
  // Uniform index in [0, n). Precondition: n > 0.
  size_t Index(size_t n) { return static_cast<size_t>(Int(0, static_cast<int64_t>(n) - 1)); }

 private:
  std::mt19937 engine_;
};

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
  room.ceiling_height_cm = *draws.Cm(o.min_ceiling_cm, o.max_ceiling_cm);
  room.mopboard_height_cm = o.mopboard_height_cm;

  // V sits start_from_corner_cm before corner 1 along wall 0.
  const double v_offset = room.WallLength(0) - o.start_from_corner_cm;
  const double half_length = o.footprint.length_cm / 2;
  const Interval keep_out{v_offset - half_length - kDoorKeepOutCm, v_offset + half_length + kDoorKeepOutCm};
  std::vector<std::vector<Interval>> taken(n);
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
    room->name = "generated-" + std::to_string(seed) + "-" + std::to_string(options.walls);
    room->description = "A random rectilinear room with " + std::to_string(options.walls) +
                        " walls (omnihouse gen-room, seed " + std::to_string(seed) + ").";
    const std::optional<RoomProblem> problem = ValidateRoom(*room, options.footprint);
    if (!problem) return std::move(*room);
    last_problem = "ValidateRoom refused a draw: " + problem->field + ": " + problem->message;
  }
  return Result<Room>::Error("no valid room with " + std::to_string(options.walls) + " walls found in " +
                             std::to_string(options.max_attempts) + " attempts (" + last_problem +
                             "); allow more attempts, fewer walls or a wider wall-length range");
}

}  // namespace omnihouse::sim
