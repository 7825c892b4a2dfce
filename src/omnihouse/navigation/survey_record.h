// SPDX-License-Identifier: MIT
#pragma once

// What one navigation cycle of the survey (Stage 1, steps 2-3.7) saw, thought and did: the record
// io/ writes as one line of session/cycles.jsonl and a replay reads back. Plain data only.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "omnihouse/geometry/pose2.h"
#include "omnihouse/odometry/wheel_odometry.h"
#include "omnihouse/vision/mopboard_detector.h"

namespace omnihouse::navigation {

// The motion a cycle commands, executed in this order: the heading adjustment (Alg. 4.3, plus the
// distance hold), a straight move, then the turn of Alg. 4.4 (+pi/2 left, -pi/2 right, or 0).
struct Command {
  double adjust_rad = 0.0;   // counter-clockwise positive
  double forward_cm = 0.0;   // >= 0
  double turn_rad = 0.0;     // counter-clockwise positive
};

// Why a survey stopped.
enum class StopReason {
  kNone,            // still running
  kBackAtStart,     // Stage 1 step 3.7: back at the start after a net turn of 360 degrees
  kCollision,       // a motion reported a contact: the survey never drives on after one
  kCaptureFailed,   // no image pair after the configured retries
  kWallLost,        // no wall on the left for too many cycles: it does not drive blind
  kCycleLimit,      // the configured cycle or turn budget was used up
  kLooping,         // back where it had been, facing the same way, without closing the room's loop
  kBlocked,         // its next turn or move would meet what earlier scans saw where the body hides the floor
};
const char* StopReasonName(StopReason reason);  // "back_at_start", "collision", ...
std::optional<StopReason> StopReasonFromName(const std::string& name);

// One floor point of a detected mopboard edge: the edge pixel (Alg. 4.1), its point in CCS_local
// (Alg. 4.2 Step 3, (4.15)) and in the GCS (Step 4, with the corrected pose of the cycle).
struct FloorPoint {
  vision::EdgePoint edge;
  Eigen::Vector2d p_in_local = Eigen::Vector2d::Zero();  // cm
  Eigen::Vector2d p_in_gcs = Eigen::Vector2d::Zero();    // cm
};

// The distances of Alg. 4.4 in cm, each unset when that wall was not detected.
struct WallDistances {
  std::optional<double> left, front, right, left_back;  // D_L, D_F, D_R, D_LB
};

struct CycleRecord {
  int cycle = 0;                 // 0-based
  int capture_failures = 0;      // failed captures before the pair of this cycle (re-captured)
  double timestamp_s = 0.0;      // of the image pair
  geometry::Pose2 odometry;      // the encoders' motion integrated (raw, uncorrected), GCS from VCS, at the capture
  geometry::Pose2 pose;          // the corrected pose (3.35)-(3.36), GCS from VCS, at the capture
  int wall_index = 0;            // WallData_index the left wall's points went to
  std::vector<FloorPoint> points;        // every detected edge point of the lower image, scan order
  // The floor points' ranges (p_in_local about the mast's foot) were multiplied by this: 1 while the
  // boundary is taken to lie on the floor, 1 / k once the survey has measured it at a height by
  // parallax (navigation/boundary_parallax.h).
  double range_scale = 1.0;
  // This cycle's parallax measurement k, when the move before it was one (the wall ahead's apparent
  // approach over the odometry's).
  std::optional<double> parallax_ratio;
  std::vector<int> left_wall_points;     // indices into points: S_L', added to WallData_index
  // Indices into points found on the floor by the plane parallax (navigation/floor_parallax.h): no
  // obstacle to the navigation.
  std::vector<int> floor_edge_points;
  WallDistances distances;
  Command command;
  odometry::CycleTicks ticks;    // what the encoders counted in each part of the command
  bool bumped = false;           // the command's motion reported a contact
  StopReason stop = StopReason::kNone;   // set on the last cycle
  // The image pair's file names, relative to the session folder (set by the session writer).
  std::string lower_image, upper_image;
};

}  // namespace omnihouse::navigation
