// SPDX-License-Identifier: MIT
#include "omnihouse/navigation/detour.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace omnihouse::navigation {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kQuarter = std::numbers::pi / 2;

// The turn (counter-clockwise positive) that brings the robot's forward direction onto `gcs_dir`,
// at most max_rad either way.
double TurnOnto(const Eigen::Vector2d& gcs_dir, const geometry::Pose2& gcs_from_local, double max_rad) {
  const Eigen::Vector2d forward = gcs_from_local.RotationMatrix() * Eigen::Vector2d::UnitY();
  const double a = std::atan2(forward.x() * gcs_dir.y() - forward.y() * gcs_dir.x(), forward.dot(gcs_dir));
  return std::clamp(a, -max_rad, max_rad);
}

// The box with the point (out . p, along . p) = (u, v) in it.
void Include(Detour& d, double u, double v) {
  d.out_min = std::min(d.out_min, u), d.out_max = std::max(d.out_max, u);
  d.along_min = std::min(d.along_min, v), d.along_max = std::max(d.along_max, v);
}

// Grows the box by the points within grow_cm of it, as long as it stays within max_size_cm.
void Grow(Detour& d, const std::vector<Eigen::Vector2d>& gcs, const DetourOptions& o) {
  for (bool grew = true; grew;) {
    grew = false;
    for (const Eigen::Vector2d& p : gcs) {
      const double u = d.out.dot(p), v = d.along.dot(p);
      // Not the wall's own foot: short pieces of it off the axes would chain the box along it.
      if (u - d.wall < o.wall_margin_cm) continue;
      const double du = std::max({d.out_min - u, u - d.out_max, 0.0}), dv = std::max({d.along_min - v, v - d.along_max, 0.0});
      if (du == 0.0 && dv == 0.0) continue;
      if (std::hypot(du, dv) > o.grow_cm) continue;
      Detour grown = d;
      Include(grown, u, v);
      if (grown.out_max - grown.out_min > o.max_size_cm || grown.along_max - grown.along_min > o.max_size_cm) continue;
      d = grown;
      grew = true;
    }
  }
}

// The detour's frame on the left wall s.left (which it has), its box empty.
Detour Frame(const Surroundings& s, const geometry::Pose2& gcs_from_local, double axes_local_rad) {
  Detour d;
  // The room's axis nearest the robot's forward direction (local +Y), and its right.
  const double forward_local = kQuarter + geometry::NormalizeQuarterTurn(axes_local_rad - kQuarter);
  const Eigen::Matrix2d r = gcs_from_local.RotationMatrix();
  d.along = r * Eigen::Vector2d(std::cos(forward_local), std::sin(forward_local));
  d.out = Eigen::Vector2d(d.along.y(), -d.along.x());
  const Eigen::Vector2d foot = s.left->line.Project(Eigen::Vector2d::Zero());
  d.wall = d.out.dot(gcs_from_local(foot));
  constexpr double kInf = std::numeric_limits<double>::infinity();
  d.out_min = d.along_min = kInf, d.out_max = d.along_max = -kInf;  // empty
  return d;
}

bool Empty(const Detour& d) { return d.out_min > d.out_max; }

// In the corridor the body sweeps ahead (CCS_local).
bool InCorridor(const Eigen::Vector2d& p, const WallFollowingOptions& f) {
  return p.y() > 0 && std::abs(p.x()) <= f.corridor_half_width_cm;
}

// The box with the point g (GCS) in it, unless g lies at the wall's foot (within wall_margin_cm).
void IncludeOffTheWall(Detour& d, const Eigen::Vector2d& g, const DetourOptions& o) {
  const double u = d.out.dot(g), v = d.along.dot(g);
  if (u - d.wall >= o.wall_margin_cm) Include(d, u, v);
}

std::vector<Eigen::Vector2d> OffAxisInGcs(const Surroundings& s, const std::vector<Eigen::Vector2d>& local,
                                          const geometry::Pose2& gcs_from_local) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(s.off_axis_points.size());
  for (const int i : s.off_axis_points) out.push_back(gcs_from_local(local[static_cast<size_t>(i)]));
  return out;
}

}  // namespace

std::string DetourOptions::Check() const {
  if (!(clearance_cm >= 0 && std::isfinite(clearance_cm))) return "clearance_cm must be finite and >= 0";
  if (!(grow_cm > 0 && std::isfinite(grow_cm))) return "grow_cm must be finite and > 0";
  if (!(max_size_cm > 0 && std::isfinite(max_size_cm))) return "max_size_cm must be finite and > 0";
  if (!(same_wall_cm > 0 && std::isfinite(same_wall_cm))) return "same_wall_cm must be finite and > 0";
  if (!(wall_margin_cm >= 0 && std::isfinite(wall_margin_cm))) return "wall_margin_cm must be finite and >= 0";
  if (!(out_front_cm > 0 && std::isfinite(out_front_cm))) return "out_front_cm must be finite and > 0";
  return "";
}


std::optional<TurnedAt> WhatWasTurnedAt(const Surroundings& s, const std::vector<Eigen::Vector2d>& local,
                                        const geometry::Pose2& gcs_from_local, double axes_local_rad,
                                        const WallFollowingOptions& f, const DetourOptions& o) {
  if (!s.left) return std::nullopt;
  double nearest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : local)
    if (InCorridor(p, f)) nearest = std::min(nearest, p.y());
  if (!(nearest < f.safe_range_front_cm + 1.0)) return std::nullopt;  // RoomAhead < 1 cm: Decide turns
  TurnedAt t{Frame(s, gcs_from_local, axes_local_rad), {}};
  // As StartDetour's seed: the points within one growth step of the nearest.
  for (const Eigen::Vector2d& p : local)
    if (InCorridor(p, f) && p.y() <= nearest + o.grow_cm) t.points_gcs.push_back(gcs_from_local(p));
  return t;
}

bool TurnedAtNothing(const TurnedAt& t, const std::vector<Eigen::Vector2d>& gcs, double seen_again_cm,
                     const std::function<bool(const Eigen::Vector2d&)>& sees_floor_at) {
  if (t.points_gcs.empty()) return false;
  for (const Eigen::Vector2d& p : t.points_gcs) {
    if (!sees_floor_at(p)) return false;
    for (const Eigen::Vector2d& q : gcs)
      if ((q - p).norm() <= seen_again_cm) return false;
  }
  return true;
}

std::optional<Detour> DetourRoundWhatWasTurnedAt(const TurnedAt& t, const Surroundings& s,
                                                 const std::vector<Eigen::Vector2d>& gcs,
                                                 const geometry::Pose2& gcs_from_local, const WallFollowingOptions& f,
                                                 const DetourOptions& o) {
  Detour d = t.frame;
  double room = std::numeric_limits<double>::infinity();
  if (s.distances.front) room = *s.distances.front - o.out_front_cm;
  if (s.front_any) room = std::min(room, *s.front_any - f.unconfirmed_clearance_cm);
  if (std::isfinite(room)) d.out_limit = d.out.dot(gcs_from_local.translation) + room;
  for (const Eigen::Vector2d& g : t.points_gcs) IncludeOffTheWall(d, g, o);
  if (Empty(d)) return std::nullopt;
  Grow(d, gcs, o);
  return d;
}

std::optional<Detour> StartDetour(const Surroundings& s, const std::vector<Eigen::Vector2d>& local,
                                  const geometry::Pose2& gcs_from_local, double axes_local_rad,
                                  const WallFollowingOptions& f, const DetourOptions& o) {
  if (!s.left) return std::nullopt;
  Detour d = Frame(s, gcs_from_local, axes_local_rad);
  // The seed: the obstacle's points in the corridor ahead, within one growth step of the nearest.
  double nearest = std::numeric_limits<double>::infinity();
  for (const int i : s.off_axis_points) {
    const Eigen::Vector2d& p = local[static_cast<size_t>(i)];
    if (InCorridor(p, f)) nearest = std::min(nearest, p.y());
  }
  if (!std::isfinite(nearest)) return std::nullopt;
  for (const int i : s.off_axis_points) {
    const Eigen::Vector2d& p = local[static_cast<size_t>(i)];
    if (InCorridor(p, f) && p.y() <= nearest + o.grow_cm) IncludeOffTheWall(d, gcs_from_local(p), o);
  }
  if (Empty(d)) return std::nullopt;  // every seed at the wall's foot
  Grow(d, OffAxisInGcs(s, local, gcs_from_local), o);
  return d;
}

std::optional<DetourMove> StepDetour(Detour& d, const Surroundings& s, const std::vector<Eigen::Vector2d>& local,
                                     const geometry::Pose2& gcs_from_local, const WallFollowingOptions& f,
                                     const DetourOptions& o) {
  Grow(d, OffAxisInGcs(s, local, gcs_from_local), o);
  const Eigen::Vector2d mast = gcs_from_local.translation;
  const double room_ahead = RoomAhead(s, f);
  const double clear = f.corridor_half_width_cm + o.clearance_cm;
  const double max_adjust = f.hold_max_deg * kDeg;
  DetourMove m;
  auto go = [&](double need, const Eigen::Vector2d& dir) {
    m.decision.forward_cm = std::min({f.move_dist_fix_cm, need, room_ahead});
    m.adjust_rad = TurnOnto(dir, gcs_from_local, max_adjust);
  };
  switch (d.leg) {
    case Detour::Leg::kOut: {
      const double need = d.out_max + clear - d.out.dot(mast);
      // A wall beside on the left too near to see its foot: this was a corner, not an obstacle.
      if (s.hidden_wall_left) return std::nullopt;
      if (need < 1.0) {  // clear of the box: turn to pass it
        m.decision.turn_rad = kQuarter;
        d.leg = Detour::Leg::kPast;
        return m;
      }
      // The way out measured as the detour began, else what this scan allows.
      const double room = d.out_limit ? *d.out_limit - d.out.dot(mast) : room_ahead;
      if (room < need) return std::nullopt;  // no way round it on this side
      go(need, d.out);
      if (d.out_limit) {  // short of what this scan sees ahead unconfirmed, not of the wall measured
        const double unconfirmed = s.front_any ? *s.front_any - f.unconfirmed_clearance_cm : need;
        m.decision.forward_cm = std::min({f.move_dist_fix_cm, need, unconfirmed});
        if (m.decision.forward_cm < 1.0) return std::nullopt;
      }
      return m;
    }
    case Detour::Leg::kPast: {
      const double need = d.along_max + clear - d.along.dot(mast);
      if (need < 1.0 && s.hidden_wall_left) return std::nullopt;  // no way back to the wall there
      if (need < 1.0) {
        m.decision.turn_rad = kQuarter;
        d.leg = Detour::Leg::kBack;
        return m;
      }
      if (room_ahead < 1.0) return std::nullopt;  // a wall ahead before the box is passed
      go(need, d.along);
      return m;
    }
    case Detour::Leg::kBack: {
      const double hold = f.hold_distance_cm > 0 ? f.hold_distance_cm : f.safe_range_front_cm;
      const double need = d.out.dot(mast) - d.wall - hold;
      if (std::min(need, room_ahead) >= 1.0) {
        go(need, -d.out);
      } else {  // at the following distance: on along the wall
        m.decision.turn_rad = -kQuarter;
        m.finished = true;
      }
      return m;
    }
  }
  return std::nullopt;
}

bool SeesDetourWall(const Detour& d, const Surroundings& s, const geometry::Pose2& gcs_from_local,
                    const DetourOptions& o) {
  if (d.leg != Detour::Leg::kPast || !s.left || s.left->far || !s.distances.left) return false;
  const double expected = d.out.dot(gcs_from_local.translation) - d.wall;
  return std::abs(*s.distances.left - expected) <= o.same_wall_cm;
}

}  // namespace omnihouse::navigation
