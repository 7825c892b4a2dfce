// SPDX-License-Identifier: MIT
#include "omnihouse/navigation/boundary_parallax.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "omnihouse/geometry/frames.h"

namespace omnihouse::navigation {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
// A move's apparent approach against its length beyond this is another wall, not the same one.
constexpr double kMinRatio = 0.5, kMaxRatio = 4.0;
// The two sightings' directions of one wall, turned into one frame, agree within this (degrees).
constexpr double kSameWallDeg = 5.0;
// A segment lies on a remembered wall within this (cm, across it) and overlaps it to within kOverlapCm.
constexpr double kSameLineCm = 5.0, kOverlapCm = 100.0;

// The segment's points' extent along the unit direction u.
std::pair<double, double> Extent(const std::vector<Eigen::Vector2d>& points, const WallSegment& w, const Eigen::Vector2d& u) {
  double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
  for (int i = w.begin; i < w.end; ++i) {
    const double t = u.dot(points[static_cast<size_t>(i)]);
    t_min = std::min(t_min, t), t_max = std::max(t_max, t);
  }
  return {t_min, t_max};
}

// The median of a non-empty set (the mean of the middle two of an even one).
double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

std::string BoundaryParallaxOptions::Check() const {
  if (min_points < 2 || !(max_angle_deg > 0 && max_angle_deg < 45) || !(half_span_cm >= 0))
    return "need min_points >= 2, max_angle_deg in (0, 45), half_span_cm >= 0";
  if (!(min_range_cm >= 0 && max_range_cm > min_range_cm)) return "need 0 <= min_range_cm < max_range_cm";
  if (!(min_move_cm > 0) || !(near_range_cm > 0)) return "need min_move_cm > 0 and near_range_cm > 0";
  if (!(min_ratio > 1 && max_ratio > min_ratio) || !(agreement > 0) || min_agreeing < 1 ||
      !(floor_band > 0 && 1 + floor_band < min_ratio))
    return "need 1 < min_ratio < max_ratio, agreement > 0, min_agreeing >= 1, 0 < floor_band < min_ratio - 1";
  return "";
}

std::optional<SegmentSeen> WallAhead(const std::vector<Eigen::Vector2d>& ordered, const SegmentOptions& segments,
                                     const BoundaryParallaxOptions& o) {
  std::optional<SegmentSeen> nearest;
  double nearest_y = 0.0;
  const double max_sin = std::sin(o.max_angle_deg * kDeg);
  for (const WallSegment& w : SegmentWalls(ordered, segments)) {
    if (w.size() < o.min_points) continue;
    if (std::abs(w.line.Direction().y()) > max_sin) continue;  // not across the path
    const auto [x_min, x_max] = Extent(ordered, w, Eigen::Vector2d::UnitX());
    if (x_min > -o.half_span_cm || x_max < o.half_span_cm) continue;
    const double y = -w.line.c / w.line.b;  // on X_local = 0; |b| >= cos(max_angle)
    if (y < o.min_range_cm || y > o.max_range_cm) continue;
    if (nearest && y >= nearest_y) continue;
    const Eigen::Vector2d u = w.line.Direction();
    const auto [t_min, t_max] = Extent(ordered, w, u);
    const Eigen::Vector2d foot = w.line.Project(Eigen::Vector2d::Zero());
    nearest = SegmentSeen{w.line, foot + t_min * u, foot + t_max * u};
    nearest_y = y;
  }
  return nearest;
}

std::vector<Shown> WhatTheWallsShow(const std::vector<Eigen::Vector2d>& raw, double scale,
                                    const geometry::Pose2& gcs_from_local, const std::vector<BoundaryWall>& walls,
                                    const SegmentOptions& segments) {
  std::vector<Shown> shown(raw.size(), Shown::kUnknown);
  if (scale == 1.0 || walls.empty()) return shown;
  const double max_sin = std::sin(kSameWallDeg * kDeg);
  // Whether the segment's points, placed with `f` about the mast, lie on a wall of the kind.
  auto lies_on = [&](const WallSegment& w, double f, bool floor_kind) {
    const Eigen::Vector2d a = gcs_from_local(f * raw[static_cast<size_t>(w.begin)]);
    const Eigen::Vector2d b = gcs_from_local(f * raw[static_cast<size_t>(w.end - 1)]);
    const Eigen::Vector2d mid = 0.5 * (a + b);
    for (const BoundaryWall& m : walls) {
      if (m.on_floor != floor_kind) continue;
      const Eigen::Vector2d d = m.b - m.a;
      const double len = d.norm();
      if (len < 1e-6) continue;
      const Eigen::Vector2d u = d / len;
      const Eigen::Vector2d s = (b - a).normalized();
      if (std::abs(u.x() * s.y() - u.y() * s.x()) > max_sin) continue;
      const Eigen::Vector2d off = mid - m.a;
      if (std::abs(u.x() * off.y() - u.y() * off.x()) > kSameLineCm) continue;
      const double t = u.dot(off);
      if (t < -kOverlapCm || t > len + kOverlapCm) continue;
      return true;
    }
    return false;
  };
  for (const WallSegment& w : SegmentWalls(raw, segments)) {
    const bool floor = lies_on(w, 1.0, true), top = lies_on(w, scale, false);
    if (floor == top) continue;
    for (int i = w.begin; i < w.end; ++i) shown[static_cast<size_t>(i)] = floor ? Shown::kFloor : Shown::kTop;
  }
  return shown;
}

std::optional<double> ParallaxRatio(const geometry::Line2& before, const geometry::Line2& after,
                                    const geometry::Pose2& after_in_before, const BoundaryParallaxOptions& o) {
  // Unit normals from the mast towards each line, and the distances.
  const Eigen::Vector2d n1 = before.c <= 0 ? before.Normal() : Eigen::Vector2d(-before.Normal());
  const Eigen::Vector2d n2 = after.c <= 0 ? after.Normal() : Eigen::Vector2d(-after.Normal());
  const double d1 = std::abs(before.c), d2 = std::abs(after.c);
  if ((after_in_before.RotationMatrix() * n2).dot(n1) < std::cos(kSameWallDeg * kDeg)) return std::nullopt;
  const double towards = n1.dot(after_in_before.translation);
  if (towards < o.min_move_cm) return std::nullopt;
  const double k = (d1 - d2) / towards;
  if (k < kMinRatio || k > kMaxRatio) return std::nullopt;
  return k;
}

std::optional<double> EstablishedRatio(const std::vector<double>& ratios, const BoundaryParallaxOptions& o) {
  std::vector<double> high;
  int on_floor = 0;
  for (const double k : ratios) {
    if (k >= o.min_ratio && k <= o.max_ratio) high.push_back(k);
    on_floor += std::abs(k - 1.0) <= o.floor_band;
  }
  if (static_cast<int>(high.size()) < o.min_agreeing) return std::nullopt;
  std::vector<double> sorted = high;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  std::vector<double> agreeing;
  for (const double k : high)
    if (std::abs(k - median) <= o.agreement) agreeing.push_back(k);
  if (static_cast<int>(agreeing.size()) < o.min_agreeing || static_cast<int>(agreeing.size()) <= on_floor)
    return std::nullopt;
  return Median(std::move(agreeing));
}

std::optional<double> ProvisionalRatio(const std::vector<double>& ratios, const BoundaryParallaxOptions& o) {
  std::vector<double> high;
  for (const double k : ratios)
    if (k >= o.min_ratio && k <= o.max_ratio) high.push_back(k);
  if (high.empty()) return std::nullopt;
  return Median(std::move(high));
}

std::vector<char> FloorLevelInAWallsPlane(const std::vector<Eigen::Vector2d>& placed, const std::vector<Eigen::Vector2d>& raw,
                                          const SegmentOptions& segments, int min_wall_points, double on_line_cm,
                                          double off_line_cm, double beyond_cm) {
  std::vector<char> floor_level(placed.size(), 0);
  for (const WallSegment& w : SegmentWalls(placed, segments)) {
    if (w.size() < min_wall_points) continue;
    const Eigen::Vector2d u = w.line.Direction();
    const auto [t_min, t_max] = Extent(placed, w, u);
    // The mast's side of the line: SignedDistance(0) = c.
    const double mast_side = w.line.c >= 0 ? 1.0 : -1.0;
    for (size_t i = 0; i < placed.size(); ++i) {
      if (static_cast<int>(i) >= w.begin && static_cast<int>(i) < w.end) continue;
      if (placed[i] == raw[i]) continue;  // already at its raw range
      const double in_front = mast_side * w.line.SignedDistance(placed[i]);
      const double t = u.dot(raw[i]);
      if (std::abs(w.line.SignedDistance(raw[i])) <= on_line_cm && in_front >= off_line_cm && t >= t_min - beyond_cm &&
          t <= t_max + beyond_cm)
        floor_level[i] = 1;
    }
  }
  return floor_level;
}

std::optional<double> ToEstablishedRangeScale(std::vector<CycleRecord>& cycles, double l_bias_cm,
                                              const SegmentOptions& segments) {
  size_t first = 0;
  while (first < cycles.size() && cycles[first].range_scale == 1.0) ++first;
  if (first == cycles.size()) return std::nullopt;  // never established
  double last = 1.0;
  for (const CycleRecord& r : cycles)
    if (r.range_scale != 1.0) last = r.range_scale;
  for (size_t k = 0; k < first; ++k) {
    CycleRecord& r = cycles[k];
    std::vector<Eigen::Vector2d> scaled, raw;
    scaled.reserve(r.points.size());
    raw.reserve(r.points.size());
    for (const FloorPoint& p : r.points) scaled.push_back(p.p_in_local * last), raw.push_back(p.p_in_local);
    // What lies on the floor stays where it was.
    const std::vector<char> floor_level = FloorLevelInAWallsPlane(scaled, raw, segments);
    for (size_t i = 0; i < r.points.size(); ++i) {
      FloorPoint& p = r.points[i];
      if (!floor_level[i]) p.p_in_local = scaled[i];
      p.p_in_gcs = geometry::GcsFromCcsLocal(p.p_in_local, r.pose, l_bias_cm);
    }
    r.range_scale = last;
  }
  return last;
}

}  // namespace omnihouse::navigation
