// SPDX-License-Identifier: MIT
#include "omnihouse/navigation/wall_following.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

namespace omnihouse::navigation {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Pieces along the path whose lines cross beside the mast within this of each other are one wall
// (cm): a few times the floor points' noise there, well below any step between parallel walls.
constexpr double kCollinearCm = 6.0;
// A left wall's end is taken as a convex corner only this near (cm): farther, the end of the
// points is where the detection gives out, not where the wall does.
constexpr double kConvexEndRangeCm = 300.0;
// An off-axis obstacle ahead is gone round only when no wall's point in the corridor is within
// this of it (cm): a wall just behind it leaves no way round, and it is a corner to turn at.
constexpr double kWallBehindObstacleCm = 60.0;
// A far wall on the left is steered back to when it reaches to within this far ahead (cm).
constexpr double kFarWallAheadCm = 100.0;
// A point ahead is confirmed by one of the last scan's within this distance (cm): the odometry of
// one step, and the floor points' scatter, are a few cm.
constexpr double kConfirmCm = 10.0;
// A point moved with the robot (a mirror image) when the previous scan saw it displaced by this
// share of the robot's motion since, within kMovedAcrossCm across it (Surroundings::moved_points).
constexpr double kMovedMin = 0.5, kMovedMax = 1.2, kMovedAcrossCm = 5.0;
constexpr int kMovedMinPoints = 5;

// Whether one of `scan`'s points lies within kConfirmCm of p (both in one frame).
bool SeenThere(const std::vector<Eigen::Vector2d>& scan, const Eigen::Vector2d& p) {
  for (const Eigen::Vector2d& q : scan)
    if ((q - p).squaredNorm() <= kConfirmCm * kConfirmCm) return true;
  return false;
}

// A run's end point this far off the line through the rest belongs to another wall (cm): several
// times the floor points' noise near the robot, far below a corner's neighbour's offset.
constexpr double kCornerNeighbourCm = 5.0;

std::vector<Eigen::Vector2d> Slice(const std::vector<Eigen::Vector2d>& p, int begin, int end) {
  return std::vector<Eigen::Vector2d>(p.begin() + begin, p.begin() + end);
}

// A line's direction from X_local in degrees, in [0, 180).
double DirectionDeg(const geometry::Line2& line) {
  const Eigen::Vector2d d = line.Direction();
  double deg = std::atan2(d.y(), d.x()) / kDeg;
  if (deg < 0) deg += 180.0;
  return deg >= 180.0 ? deg - 180.0 : deg;
}

std::optional<WallSegment> MakeSegment(const std::vector<Eigen::Vector2d>& p, int begin, int end) {
  const auto fit = geometry::FitLine(Slice(p, begin, end));
  if (!fit) return std::nullopt;
  WallSegment s;
  s.begin = begin;
  s.end = end;
  s.line = fit->line;
  s.mean = fit->mean;
  s.rms_cm = fit->rms_residual;
  s.y_min = kInf;
  s.y_max = -kInf;
  for (int i = begin; i < end; ++i) s.y_min = std::min(s.y_min, p[i].y()), s.y_max = std::max(s.y_max, p[i].y());
  s.direction_deg = DirectionDeg(fit->line);
  return s;
}

void Split(const std::vector<Eigen::Vector2d>& p, int begin, int end, const SegmentOptions& o,
           std::vector<WallSegment>* out) {
  if (end - begin < o.min_points) return;
  const std::optional<WallSegment> whole = MakeSegment(p, begin, end);
  if (!whole) return;
  if (whole->rms_cm > o.straight_rms_cm) {
    // (4.23)-(4.30): the corner that best divides the run into two perpendicular walls.
    const std::optional<CornerSplit> corner = ClassifyCorner(Slice(p, begin, end));
    if (corner && corner->has_corner) {
      const int mid = begin + corner->split_index + 1;  // P_t closes the first part
      if (mid > begin && mid < end) {
        Split(p, begin, mid, o, out);
        Split(p, mid, end, o, out);
        return;
      }
    }
    // An end point far off the line of the rest is the next wall's, round a corner whose other side
    // shows too few points for the classifier (one or two where the front wall meets the left):
    // left in, it turns the line by several degrees. Not below min_points: clutter keeps its run.
    for (const bool first : {true, false}) {
      const int b = first ? begin + 1 : begin, e = first ? end : end - 1;
      if (e - b < o.min_points) break;
      const std::optional<WallSegment> rest = MakeSegment(p, b, e);
      if (rest && std::abs(rest->line.SignedDistance(p[first ? begin : end - 1])) > kCornerNeighbourCm) {
        Split(p, b, e, o, out);
        return;
      }
    }
  }
  out->push_back(*whole);
}

double AngleFrom90(double direction_deg) { return std::abs(direction_deg - 90.0); }
bool IsParallel(const WallSegment& s, double tol) { return AngleFrom90(s.direction_deg) <= tol; }

// Where a segment's line crosses the X_local axis (y = 0): its lateral position beside the mast.
double CrossingX(const geometry::Line2& line) {
  // a x + b y + c = 0 at y = 0; a is far from 0 for lines within 25 degrees of Y_local.
  return std::abs(line.a) > 1e-9 ? -line.c / line.a : kInf;
}

}  // namespace

std::string WallFollowingOptions::Check() const {
  if (!(pass_length_near_cm > 0 && pass_length_far_cm > pass_length_near_cm))
    return "need 0 < pass_length_near_cm < pass_length_far_cm";
  if (!(move_dist_fix_cm > 0)) return "move_dist_fix_cm must be > 0";
  if (!(safe_range_front_cm > 0)) return "safe_range_front_cm must be > 0";
  if (!(safe_range_left_back_cm > 0)) return "safe_range_left_back_cm must be > 0";
  if (!(corridor_half_width_cm > 0)) return "corridor_half_width_cm must be > 0";
  if (!(parallel_tolerance_deg > 0 && parallel_tolerance_deg < 45)) return "parallel_tolerance_deg must be in (0, 45)";
  if (!(hold_distance_cm >= 0 && hold_lookahead_cm > 0 && hold_max_deg >= 0 && hold_max_deg < 90))
    return "need hold_distance_cm >= 0, hold_lookahead_cm > 0, hold_max_deg in [0, 90)";
  if (!(segments.min_points >= 4)) return "segments.min_points must be >= 4 (the corner classifier's minimum)";
  if (!(axis_tolerance_deg > 0 && axis_tolerance_deg < 45)) return "axis_tolerance_deg must be in (0, 45)";
  if (!(unconfirmed_clearance_cm > 0 && unconfirmed_clearance_cm <= safe_range_front_cm))
    return "unconfirmed_clearance_cm must be in (0, safe_range_front_cm]";
  if (!(unconfirmed_visible_cm >= unconfirmed_clearance_cm && unconfirmed_visible_cm <= safe_range_front_cm))
    return "unconfirmed_visible_cm must be in [unconfirmed_clearance_cm, safe_range_front_cm]";
  if (!(reacquire_far_cm >= pass_length_far_cm && std::isfinite(reacquire_far_cm)))
    return "reacquire_far_cm must be finite and >= pass_length_far_cm";
  return regions.Check();
}

std::vector<WallSegment> SegmentWalls(const std::vector<Eigen::Vector2d>& p, const SegmentOptions& o) {
  std::vector<WallSegment> out;
  int run_begin = 0;
  for (int i = 1; i <= static_cast<int>(p.size()); ++i) {
    const bool cut = i == static_cast<int>(p.size()) ||
                     (p[i] - p[i - 1]).norm() > o.gap_cm + o.gap_fraction * std::min(p[i].norm(), p[i - 1].norm());
    if (!cut) continue;
    Split(p, run_begin, i, o, &out);
    run_begin = i;
  }
  return out;
}

Surroundings Survey(const std::vector<Eigen::Vector2d>& points, const WallFollowingOptions& o,
                    std::optional<double> axes_local_rad, const std::vector<Eigen::Vector2d>* previous_in_local,
                    const EarlierScan* parallax_scan,
                    const std::function<bool(const Eigen::Vector2d&)>& seen_through_before) {
  Surroundings s;
  // Scan order around the mast starting behind the robot (azimuth 270: right, ahead, left, back),
  // so that the walls right, ahead and left of it are each one unbroken run.
  auto key = [](const Eigen::Vector2d& p) { return FromRangeStart(std::atan2(p.y(), p.x()), 270.0 * kDeg); };
  s.order.resize(points.size());
  std::iota(s.order.begin(), s.order.end(), 0);
  std::stable_sort(s.order.begin(), s.order.end(), [&](int i, int j) { return key(points[i]) < key(points[j]); });
  std::vector<Eigen::Vector2d> ordered;
  ordered.reserve(points.size());
  for (const int i : s.order) ordered.push_back(points[i]);
  s.segments = SegmentWalls(ordered, o.segments);

  // D_F: the nearest obstacle in the corridor the body sweeps ahead that the scan confirms: a point
  // of a straight run, or one the last scan saw there too. A few points of neither (a plank's
  // shading taken for an edge, seen from one place only, or seen at the first stop) only limit the
  // step (front_any).
  std::vector<char> in_segment(points.size(), 0);
  for (const WallSegment& w : s.segments)
    for (int j = w.begin; j < w.end; ++j) in_segment[static_cast<size_t>(s.order[j])] = 1;
  auto seen_before = [&](const Eigen::Vector2d& p) { return previous_in_local && SeenThere(*previous_in_local, p); };
  auto in_corridor = [&](const Eigen::Vector2d& p) { return p.y() > 0 && std::abs(p.x()) <= o.corridor_half_width_cm; };
  // Seen from two places: the parallax scan was taken far enough away to tell a mirror image.
  const bool parallax = parallax_scan && parallax_scan->origin_in_local.norm() >= kParallaxBaselineCm;
  auto seen_there_from_afar = [&](const Eigen::Vector2d& p) { return SeenThere(parallax_scan->points_in_local, p); };
  std::vector<char> moved(points.size(), 0);
  if (parallax) {
    // A point that the robot's motion since that scan (-origin) carried along: the scan saw it at
    // p + s x origin, s in [kMovedMin, kMovedMax], not at p.
    const std::vector<Eigen::Vector2d>& before = parallax_scan->points_in_local;
    const Eigen::Vector2d& t = parallax_scan->origin_in_local;
    std::vector<char> moved_before(before.size(), 0);
    for (size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector2d& p = points[i];
      if (!in_corridor(p) || seen_there_from_afar(p)) continue;
      for (size_t j = 0; j < before.size(); ++j) {
        const Eigen::Vector2d d = before[j] - p;
        const double along = d.dot(t) / t.squaredNorm();
        if (along >= kMovedMin && along <= kMovedMax && (d - along * t).norm() <= kMovedAcrossCm)
          moved[i] = 1, moved_before[j] = 1;
      }
      if (moved[i]) s.moved_points.push_back(static_cast<int>(i));
    }
    for (size_t j = 0; j < moved_before.size(); ++j)
      if (moved_before[j]) s.moved_previous.push_back(static_cast<int>(j));
    // A mirror image is a line of points; a few that happen to meet earlier ones so are not.
    if (static_cast<int>(s.moved_points.size()) < kMovedMinPoints) {
      s.moved_points.clear(), s.moved_previous.clear();
      std::fill(moved.begin(), moved.end(), 0);
    }
  }
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d& p = points[i];
    if (!in_corridor(p) || moved[i]) continue;
    const bool confirmed = in_segment[i] || seen_before(p);
    if (!confirmed && seen_through_before && seen_through_before(p)) {
      s.seen_through_points.push_back(static_cast<int>(i));
      continue;
    }
    s.front_any = std::min(s.front_any.value_or(kInf), p.y());
    if (p.y() < s.distances.front.value_or(kInf) && confirmed) s.distances.front = p.y();
  }

  // Off the room's axes: no wall (the angle between the segment and the nearest axis).
  auto off_axes = [&](const WallSegment& w, double tolerance_deg) {
    if (!axes_local_rad) return false;
    const double q = 90.0, a = w.direction_deg - *axes_local_rad / kDeg;
    return std::abs(a - q * std::round(a / q)) > tolerance_deg;
  };
  if (axes_local_rad) {
    // What the corridor's nearest points belong to: an off-axis obstacle or a wall.
    double obstacle = kInf, wall = kInf;
    for (const WallSegment& w : s.segments) {
      const bool off = off_axes(w, o.axis_tolerance_deg);
      double& nearest = off ? obstacle : wall;
      for (int j = w.begin; j < w.end; ++j) {
        const int i = s.order[j];
        if (off) s.off_axis_points.push_back(i);
        const Eigen::Vector2d& p = points[i];
        if (p.y() > 0 && std::abs(p.x()) <= o.corridor_half_width_cm) nearest = std::min(nearest, p.y());
      }
    }
    s.obstacle_ahead = obstacle < kInf && obstacle <= s.distances.front.value_or(kInf) + o.convex_margin_cm &&
                       wall >= obstacle + kWallBehindObstacleCm;
  }

  // Walls running along the path, left and right of the mast; collinear pieces (one wall seen in
  // parts, e.g. where the body hides its foot beside the robot) are taken together.
  struct Side {
    int segment;
    double distance, y_min, y_max;
  };
  std::vector<Side> left, right, far_left;
  auto collect = [&](double axis_tolerance_deg) {
    left.clear(), right.clear(), far_left.clear();
    for (int k = 0; k < static_cast<int>(s.segments.size()); ++k) {
      const WallSegment& w = s.segments[k];
      if (!IsParallel(w, o.parallel_tolerance_deg) || off_axes(w, axis_tolerance_deg)) continue;
      const double x0 = CrossingX(w.line);
      // Beside, or beginning a little ahead: its near end hidden behind an obstacle (an open door's
      // leaf in the corner, turned at as at the corner itself).
      if (x0 < 0 && -x0 <= o.reacquire_far_cm && w.y_min <= kFarWallAheadCm && w.y_max >= 0.0)
        far_left.push_back({k, -x0, w.y_min, w.y_max});
      if (std::abs(x0) > o.pass_length_far_cm) continue;  // no wall beside within passLength_far
      (x0 < 0 ? left : right).push_back({k, std::abs(x0), w.y_min, w.y_max});
    }
  };
  collect(o.axis_tolerance_deg);
  // Nothing on the left on the axes at all: the heading may have drifted past the tolerance (it is
  // reset only within manhattan_max_deg), so segments up to twice as far off count again (not
  // farther: a door's leaf at 45 degrees is never a wall).
  if (axes_local_rad && left.empty() && far_left.empty()) collect(2.0 * o.axis_tolerance_deg);
  // Nothing on the left within passLength_far: the nearest far wall beside, to steer back to.
  const bool reacquiring = left.empty() && !far_left.empty();
  if (reacquiring) left = far_left;
  auto merge = [](std::vector<Side>& sides) {
    for (Side& a : sides)
      for (const Side& b : sides)
        if (std::abs(a.distance - b.distance) < kCollinearCm) a.y_min = std::min(a.y_min, b.y_min), a.y_max = std::max(a.y_max, b.y_max);
  };
  merge(left);
  merge(right);
  auto beside = [](const Side& x) { return x.y_min <= 0.0 && x.y_max >= 0.0; };
  // The wall beside the robot if there is one (the nearest), else the nearest end behind or start ahead.
  const Side* best = nullptr;
  auto rank = [&](const Side& x) {
    if (beside(x)) return std::make_pair(0.0, x.distance);
    return std::make_pair(1.0, x.y_max < 0 ? -x.y_max : x.y_min);
  };
  for (const Side& x : left)
    if (!best || rank(x) < rank(*best)) best = &x;
  if (best) {
    // The left wall's line from all its collinear pieces.
    LeftWall l;
    std::vector<Eigen::Vector2d> pts;
    for (const Side& x : left) {
      if (std::abs(x.distance - best->distance) >= kCollinearCm) continue;
      l.segments.push_back(x.segment);
      for (int i = s.segments[x.segment].begin; i < s.segments[x.segment].end; ++i) pts.push_back(ordered[i]);
    }
    const auto fit = geometry::FitLine(pts);
    l.line = fit ? fit->line : s.segments[best->segment].line;
    std::sort(l.segments.begin(), l.segments.end());
    l.distance_cm = std::abs(l.line.SignedDistance(Eigen::Vector2d::Zero()));
    l.y_min = best->y_min;
    l.y_max = best->y_max;
    l.direction_deg = DirectionDeg(l.line);
    l.far = reacquiring;
    s.left = l;
    if (beside(*best)) s.distances.left = l.distance_cm;
    else if (best->y_max < 0) s.distances.left_back = -best->y_max;  // past the corner (Fig. 4.10(b))
    // The wall ends ahead with open floor beyond: a convex corner to turn left at.
    const double front = s.distances.front.value_or(kInf);
    s.convex_end_ahead = !reacquiring && beside(*best) && l.y_max < front - o.convex_margin_cm && l.y_max < kConvexEndRangeCm;
  }
  for (const Side& x : right)
    if (beside(x)) s.distances.right = std::min(s.distances.right.value_or(kInf), x.distance);
  return s;
}

double HeadingAdjustmentRad(double wall_direction_deg) {
  // Alg. 4.3 Step 3.2: theta_L0 > 90: turn left by theta_L0 - 90; < 90: right by 90 - theta_L0.
  return (wall_direction_deg - 90.0) * kDeg;
}

double AdjustmentRad(const LeftWall& left, const WallFollowingOptions& o) {
  double a = HeadingAdjustmentRad(left.direction_deg);
  if (o.hold_distance_cm > 0) {
    // Nearer than passLength_near the wall's foot hides behind the body: turn away at the full rate.
    const double hold = left.distance_cm < o.pass_length_near_cm
                            ? -o.hold_max_deg * kDeg
                            : std::atan2(left.distance_cm - o.hold_distance_cm, o.hold_lookahead_cm);
    a += std::clamp(hold, -o.hold_max_deg * kDeg, o.hold_max_deg * kDeg);
  }
  return a;
}

double RoomAhead(const Surroundings& s, const WallFollowingOptions& o) {
  const double confirmed = s.distances.front.value_or(kInf) - o.safe_range_front_cm;
  return std::min(confirmed, s.front_any.value_or(kInf) - o.unconfirmed_visible_cm);
}

Decision Decide(const Surroundings& s, const ControlState& state, const WallFollowingOptions& o) {
  Decision d;
  const WallDistances& w = s.distances;
  const double room_ahead = RoomAhead(s, o);
  // Step 2.2 (and its Step 3.2): forward while the wall ahead allows, else turn right.
  auto forward_or_turn_right = [&]() {
    if (room_ahead >= 1.0) {
      d.forward_cm = std::min(o.move_dist_fix_cm, room_ahead);
      // A convex end seen within this step: go just safeRange_LB past it and turn (Step 3.1 ii).
      if (s.convex_end_ahead && s.left) {
        const double reach = s.left->y_max + o.safe_range_left_back_cm;
        if (reach <= d.forward_cm) d.forward_cm = std::max(reach, 0.0), d.turn_rad = std::numbers::pi / 2;
      }
    } else {
      d.turn_rad = -std::numbers::pi / 2;  // Step 3.2
    }
    return d;
  };
  // Step 1: after a left turn the new wall is not beside yet; go straight to Step 2.2.
  if (state.after_left_turn && !w.left) {
    if (!s.left) return forward_or_turn_right();  // its wall starts beyond the first step
    if (s.left->y_min > 0) return forward_or_turn_right();
  }
  // Step 2.1: a wall beside (within the band, or steered back into it by the distance hold).
  if (w.left) return forward_or_turn_right();
  // A wall beside whose foot the body hides: on along it (the distance hold turns away from it).
  if (s.hidden_wall_left) return forward_or_turn_right();
  // Step 3.1: the wall beside ended behind: safeRange_LB past its end, then turn left. Not just
  // after turning right on the spot: that wall is the one turned from, and turning back would
  // repeat the last two cycles for ever. Ahead if there is room, else right again (a dead end).
  if (w.left_back && state.turned_right_in_place) return forward_or_turn_right();
  if (w.left_back) {
    const double missing = o.safe_range_left_back_cm - *w.left_back;
    if (missing > 1.0) {
      d.forward_cm = std::min(missing, std::max(room_ahead, 0.0));
      // The wall ahead stops it short: move what it allows and decide again; once it allows no
      // more, turn here (a wall safeRange_F ahead leaves room to turn, and the distance hold then
      // steers away from the new wall, nearer than safeRange_LB) rather than wait for ever.
      if (d.forward_cm + 1.0 < missing && d.forward_cm >= 1.0) return d;
    }
    d.turn_rad = std::numbers::pi / 2;
    return d;
  }
  // The left wall starts ahead (it was hidden or is being approached): forward to it.
  if (s.left && s.left->y_min > 0) return forward_or_turn_right();
  d.blocked = true;  // no wall on the left at all: do not drive blind
  return d;
}

}  // namespace omnihouse::navigation
