// SPDX-License-Identifier: MIT
#pragma once

// Beyond the thesis: a detour round an obstacle that is not a wall. An open door's leaf stands in
// the room off its axes, hinged at the wall; Alg. 4.4 turns right at it as at a corner and then has
// no wall to follow. The detour instead leaves the wall (a right turn), passes the obstacle (left),
// comes back to the wall (left) and follows it on (right): four turns that make no new wall, with
// the obstacle's box (on the room's axes, grown from every scan's off-axis points) kept clear by the
// swept corridor plus a margin. Pure functions of CCS_local points and the pose.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "omnihouse/geometry/pose2.h"
#include "omnihouse/navigation/wall_following.h"

namespace omnihouse::navigation {

struct DetourOptions {
  bool enabled = true;
  double clearance_cm = 10.0;   // kept from the obstacle's box beyond the swept corridor's half-width
  double grow_cm = 20.0;        // an off-axis point this near the box is part of the obstacle
  double max_size_cm = 200.0;   // the box grows no larger along either axis (a door's leaf: <= 100)
  double same_wall_cm = 15.0;   // the left wall seen while passing is the wall left within this
  // Off-axis points this near the wall's line are not the obstacle's (pieces of the wall's own foot
  // would chain the box along it); the leaf's last few cm at its hinge are left out with them.
  double wall_margin_cm = 5.0;
  // A detour begun after the turn (DetourRoundWhatWasTurnedAt) measures its way out once, from the
  // wall ahead as the turn left it, and goes out to at most this far from it (cm; below safeRange_F:
  // the body hides the floor within about 60 cm ahead, so the wall is not watched on the way).
  double out_front_cm = 55.0;

  std::string Check() const;
};

struct Detour {
  enum class Leg {
    kOut,   // away from the wall, until the corridor clears the box
    kPast,  // along the wall, until the corridor is past the box
    kBack,  // back to the wall, to the following distance
  };
  Leg leg = Leg::kOut;
  // The frame of the wall left, GCS unit vectors on the room's axes: `along` the way the robot
  // went, `out` away from the wall (the robot's right as the detour began).
  Eigen::Vector2d along = Eigen::Vector2d::UnitX();
  Eigen::Vector2d out = -Eigen::Vector2d::UnitY();
  double wall = 0.0;  // the wall's line: out . p
  // The obstacle's box: out . p and along . p of its points.
  double out_min = 0.0, out_max = 0.0, along_min = 0.0, along_max = 0.0;
  // The leg kOut goes no farther out than this (out . p of the mast), when set: measured as it began.
  std::optional<double> out_limit;
};

// The detour that begins as Alg. 4.4 turns right at an obstacle (Surroundings::obstacle_ahead):
// gcs_from_local places the scan, axes_local_rad is a room axis in CCS_local. nullopt without a
// left wall to come back to or without obstacle points ahead.
std::optional<Detour> StartDetour(const Surroundings& s, const std::vector<Eigen::Vector2d>& points_in_local,
                                  const geometry::Pose2& gcs_from_local, double axes_local_rad,
                                  const WallFollowingOptions& following, const DetourOptions& options);

// What Alg. 4.4 turned right at on the spot, kept for the next cycle: the detour's frame on the
// wall it left (its box empty) and the points in the corridor ahead that stopped the robot (GCS).
struct TurnedAt {
  Detour frame;
  std::vector<Eigen::Vector2d> points_gcs;
};

// TurnedAt for a scan where Alg. 4.4 turns right on the spot with s.left beside: nullopt without a
// left wall, or when no point of the scan stopped the robot (the nearest in the corridor ahead is
// safeRange_F or farther: a hidden foot did). Its points: those within grow_cm of the nearest.
std::optional<TurnedAt> WhatWasTurnedAt(const Surroundings& s, const std::vector<Eigen::Vector2d>& points_in_local,
                                        const geometry::Pose2& gcs_from_local, double axes_local_rad,
                                        const WallFollowingOptions& following, const DetourOptions& options);

// Whether what the robot turned right at is gone after the turn: the scan taken then, from the
// same place (its points points_gcs), has no point within seen_again_cm of any of TurnedAt's
// points, though each lies where it sees the floor (sees_floor_at, GCS: beyond the body's mask,
// Perception::SeesFloorAt). Then it was a phantom (a shadow's edge, a glint the floor model took
// for a wall, seen only from the heading before the turn), not an obstacle.
bool TurnedAtNothing(const TurnedAt& turned_at, const std::vector<Eigen::Vector2d>& points_gcs, double seen_again_cm,
                     const std::function<bool(const Eigen::Vector2d&)>& sees_floor_at);

// The detour round what the robot turned right at, begun one cycle late: after the turn no wall
// stands on the left, so that was no corner but an obstacle (the tip of an open door's leaf, a
// short run of points ahead). The robot already faces out from the wall (leg kOut); the box is the
// points that stopped it, grown by this scan's points (points_gcs; all of them: a leaf open at
// 90 degrees lies on the room's axes). nullopt when every point of it lies at the wall's foot.
// The way out is limited by out_front_cm short of s's wall ahead (D_F; else front_any short by
// unconfirmed_clearance_cm; else by nothing the scan saw).
std::optional<Detour> DetourRoundWhatWasTurnedAt(const TurnedAt& turned_at, const Surroundings& s,
                                                 const std::vector<Eigen::Vector2d>& points_gcs,
                                                 const geometry::Pose2& gcs_from_local,
                                                 const WallFollowingOptions& following, const DetourOptions& options);

// One cycle of a detour: the box grown by this scan's off-axis points, then the leg's move, its
// heading held on the leg's axis by adjust_rad. Its turns make no new wall; `finished` after the
// last. nullopt: the detour is over and Alg. 4.4 decides, either because the room leaves no way
// round the box on the right (in leg kOut: what the robot turned at was a corner after all; so
// too with a wall beside on the left too near to see, Surroundings::hidden_wall_left) or because a
// wall blocks the way past it (kPast: e.g. the room's corner beyond a leaf, or a hidden wall on the
// left where it would turn back).
struct DetourMove {
  Decision decision;
  double adjust_rad = 0.0;
  bool finished = false;
};
std::optional<DetourMove> StepDetour(Detour& detour, const Surroundings& s,
                                     const std::vector<Eigen::Vector2d>& points_in_local,
                                     const geometry::Pose2& gcs_from_local, const WallFollowingOptions& following,
                                     const DetourOptions& options);

// Whether the scan's left wall is the wall the detour left (beside, within same_wall_cm of where
// that wall should be): its points are that wall's WallData.
bool SeesDetourWall(const Detour& detour, const Surroundings& s, const geometry::Pose2& gcs_from_local,
                    const DetourOptions& options);

}  // namespace omnihouse::navigation
