// SPDX-License-Identifier: MIT
#pragma once

// The survey loop: Stage 1 of the thesis (§4.2, steps 2-3.7), vehicle navigation by mopboard
// following. Each cycle captures the image pair, locates the mopboard edge points (Alg. 4.1, 4.2),
// finds the walls around (the corner classifier (4.23)-(4.30)), adds the left wall's points to
// WallData_index, adjusts the heading (Alg. 4.3), decides (Alg. 4.4) and moves, until the robot is
// back at its start after a net turn of 360 degrees, or a safety condition stops it. It drives the
// robot/ interfaces only, so it runs the same on the simulator, a recorded session and a robot.

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "omnihouse/geometry/pose2.h"
#include "omnihouse/navigation/detour.h"
#include "omnihouse/navigation/boundary_parallax.h"
#include "omnihouse/navigation/floor_parallax.h"
#include "omnihouse/navigation/perception.h"
#include "omnihouse/navigation/survey_record.h"
#include "omnihouse/navigation/wall_following.h"
#include "omnihouse/odometry/wheel_odometry.h"
#include "omnihouse/robot/omni_camera_pair.h"
#include "omnihouse/robot/vehicle.h"

namespace omnihouse::navigation {

struct SurveyOptions {
  WallFollowingOptions following;
  // The robot's odometer as calibrated: its wheel model turns the encoders' ticks into motion, its
  // drift curve (3.34) adds what the encoders cannot see.
  odometry::Odometer odometer;
  int capture_retries = 3;          // failed captures re-tried per cycle before giving up
  int max_cycles = 2000;            // a budget: a survey that has not closed its loop by then stops
  // Back at the start: after a net turn of 360 degrees, within this lateral distance of the start
  // position and at most one step before it along the path (cm).
  double return_tolerance_cm = 45.0;
  // Going round in circles: stopped once the corrected pose has passed within looping_radius_cm and
  // looping_heading_deg of the current one looping_visits times before (not counting the last
  // looping_recent_cycles). A survey of a room's outline never passes the same place the same way
  // twice (its return to the start is checked first).
  double looping_radius_cm = 30.0;
  double looping_heading_deg = 20.0;
  int looping_recent_cycles = 8;
  int looping_visits = 1;
  // No turn (nor heading adjustment) with turn_blocking_points of the recent scans (the last
  // recent_scans) within turn_clearance_cm of the axle's midpoint: the body's corners sweep 29 cm
  // round it.
  double turn_clearance_cm = 34.0;
  int turn_blocking_points = 3;
  int recent_scans = 4;
  // The floor the body hides ahead of the mast (cm): a move is kept unconfirmed_clearance_cm short
  // of what two of the earlier recent scans saw there (within 10 cm of each other), and where that leaves no
  // move and no turn the survey stops (kBlocked).
  double hidden_ahead_cm = 60.0;
  // The recent scans keep only points at least this far from the mast when seen (cm): nearer, the
  // body hides the floor (51 cm sideways), and a point there is the mask's edge, not an obstacle.
  double min_remembered_range_cm = 50.0;
  // Beyond the thesis: the walls meet at right angles (its setting), so each wall beside the robot
  // tells the pose's heading modulo 90 degrees, relative to the first wall followed. The corrected
  // pose's heading is reset to it whenever a wall of at least manhattan_min_points points is
  // beside and the correction is below manhattan_max_deg; the odometer's heading drift (slip in
  // every turn) then does not accumulate. Off: the odometry of (3.35)-(3.36) alone.
  bool manhattan_heading = true;
  int manhattan_min_points = 15;
  double manhattan_max_deg = 5.0;
  // Beyond the thesis: round an obstacle off the room's axes (navigation/detour.h) instead of
  // turning at it as at a corner. Needs manhattan_heading (the axes).
  DetourOptions detour;
  // Beyond the thesis: the boundary's height measured by parallax on the walls driven at, and the
  // ranges scaled to it once established (navigation/boundary_parallax.h).
  BoundaryParallaxOptions parallax;
  // Beyond the thesis: a point ahead beyond which the last capture, a straight move away, shows the
  // floor going on is no obstacle (navigation/floor_parallax.h).
  FloorParallaxOptions floor_parallax;

  std::string Check() const;
};

// What one scan saw of the floor round the mast (its points and its lines' clear ends, CCS_local:
// Perception::LocateLocal): the nearest boundary, or farthest floor, per degree of azimuth. It saw
// the floor through q (CCS_local) when, within 2 degrees of q's azimuth, at least two degrees hold
// something and all of it lies 15 cm or more beyond q.
class SightLines {
 public:
  explicit SightLines(const std::vector<Eigen::Vector2d>& points_in_local);
  bool SawFloorThrough(const Eigen::Vector2d& q_in_local) const;

 private:
  std::vector<double> nearest_;  // per degree; infinity where the line found nothing
  std::vector<char> seen_;       // per degree: something (a boundary or a clear end) lies on it
};

// A place on the floor (GCS) where scans saw a boundary point, and how many scans from different
// places saw one there (navigation::UpdateLandmarks). What three or more saw from apart stands
// there: not a speck of the floor's texture, not a glint (both come and go with the view), but
// possibly a thing the floor model finds only a few points of, such as the edge of a door's leaf
// open square to the robot. It stands until a later scan sees the floor beyond it.
struct Landmark {
  Eigen::Vector2d gcs = Eigen::Vector2d::Zero();   // where it was first seen
  Eigen::Vector2d last_origin = Eigen::Vector2d::Zero();  // the mast's foot it was last counted from
  int scans = 1;
  int last_cycle = 0;
};

// The loop's state between cycles (what --resume restores by replaying the recorded cycles).
struct SurveyState {
  int cycle = 0;
  geometry::Pose2 pose;             // corrected, GCS from VCS
  geometry::Pose2 odometry;         // the encoders' motion integrated, uncorrected, GCS from VCS
  int wall_index = 0;               // advances at every 90-degree turn
  double net_turn_rad = 0.0;        // of the 90-degree turns, counter-clockwise positive
  double distance_cm = 0.0;         // driven forward
  std::optional<double> manhattan_reference_rad;  // the first wall's GCS direction, modulo pi/2
  ControlState control;
  std::optional<Detour> detour;     // round an obstacle, when under way
  // What the last cycle's right turn on the spot (Alg. 4.4's) was made at: when no wall stands on
  // the left after it, the detour round it begins (navigation/detour.h, DetourRoundWhatWasTurnedAt).
  std::optional<TurnedAt> turned_at;
  // Phantoms: what such a turn was made at and the scan after it did not see again from the same
  // place (a shadow's edge or a reflection the floor model took for a wall, GCS). Points near one
  // are no obstacle to the navigation until the cycle given.
  struct Phantom {
    Eigen::Vector2d gcs = Eigen::Vector2d::Zero();
    int until_cycle = 0;
  };
  std::vector<Phantom> phantoms;
  // Floor marks: points ahead that WhatLiesBeyond found to lie on the floor (a pool of light's edge,
  // GCS). Points this near one are no obstacle either until the cycle given (a turn on the spot
  // gives no parallax to test them again).
  std::vector<Phantom> floor_marks;
  // The last capture's lower image, its CCS_local (GCS from CCS_local, as its points were placed),
  // and whether the robot went on straight from it (no turn: the next capture can test against it).
  cv::Mat last_lower;
  geometry::Pose2 last_lower_gcs_from_local;
  bool last_lower_straight = false;
  // The floor points of the last few cycles, GCS, the latest last: what lies beside the robot now,
  // where its body hides the floor.
  std::vector<std::vector<Eigen::Vector2d>> recent_scans_gcs;
  // Beside each of them: its mirror images (Surroundings::moved_points, GCS; no obstacle, only
  // compared with later scans), and CCS_local's origin where it was taken.
  std::vector<std::vector<Eigen::Vector2d>> recent_mirror_images_gcs;
  std::vector<Eigen::Vector2d> recent_origins_gcs;
  // The last scan's sight lines and the pose it was taken at: a point of this scan, unconfirmed,
  // that it saw the floor beyond is no obstacle (Surroundings::seen_through_points).
  std::optional<SightLines> last_sight;
  geometry::Pose2 last_sight_pose;
  // What scans confirmed ahead (D_F's points, GCS) that no later scan has seen the floor beyond:
  // it still limits D_F (a leaf seen once from afar may not show from nearer).
  std::vector<Eigen::Vector2d> confirmed_ahead_gcs;
  // What several scans saw at one place (UpdateLandmarks): where the body now hides the floor it
  // limits a move as what two recent scans saw there does, and it keeps a turn from sweeping it.
  std::vector<Landmark> landmarks;
  // The last cycle had a wall too near to see beside on the left (and veered away from it).
  bool veered_from_hidden_wall = false;
  // The corrected pose at the first stop (GCS from VCS), and the nearest floor the first scan could
  // see beside the mast on the left (cm): where the start's wall stood if no scan saw it
  // (BackBesideHiddenStartWall).
  geometry::Pose2 start_pose;
  double start_hidden_reach_cm = 0.0;
  std::vector<geometry::Pose2> path;           // the corrected pose after each cycle's motion
  StopReason stop = StopReason::kNone;
  std::vector<std::vector<Eigen::Vector2d>> wall_data;  // WallData_index, GCS points
  // Beside each WallData point, CCS_local's origin (the mast's foot, GCS) it was seen from.
  std::vector<std::vector<Eigen::Vector2d>> wall_data_origins;
  // The boundary's parallax (navigation/boundary_parallax.h): the default scale and the last
  // established one (below), the measurements so far, the wall ahead as located on the floor at
  // the last capture (unset after a turn) with that capture's GCS from CCS_local, and the walls
  // driven at with the boundary each showed.
  double range_scale = 1.0;  // the default, for what no wall driven at speaks for
  double known_scale = 1.0;  // 1 / k as last established (1: never)
  std::vector<double> parallax_ratios, near_parallax_ratios;  // all, and those from near_range_cm or nearer
  std::optional<geometry::Line2> wall_ahead_raw;
  geometry::Pose2 wall_ahead_gcs_from_local;
  std::vector<BoundaryWall> boundary_walls;  // each wall so measured, and which it showed
};

class SurveyLoop {
 public:
  // Precondition: options.Check() is empty.
  SurveyLoop(const Perception& perception, const SurveyOptions& options);

  // One navigation cycle: capture (re-capturing a lost frame), perceive, decide, act. The record
  // says what it saw and did; *images receives the pair (empty when the capture failed). Sets
  // state().stop when the survey ends; a finished loop does nothing more.
  CycleRecord Step(robot::Vehicle& vehicle, robot::OmniCameraPair& cameras, robot::ImagePair* images);

  const SurveyState& state() const { return state_; }
  bool done() const { return state_.stop != StopReason::kNone; }

  // The walls found: WallData_0..n-1 once back at the start (the stretch after the last turn is
  // wall 0 again and joins it), else every index so far.
  std::vector<std::vector<Eigen::Vector2d>> WallData() const;

 private:
  void CorrectHeading(double wall_direction_local_rad);
  // The boundary's height established or refined: WallData and the points turned at are brought to
  // `scale` about the mast's foot each was seen from, and so are the recent scans, unless
  // forget_unplaced: then they, the points kept ahead, the phantoms, the floor marks and the last sight lines are
  // forgotten (scaled, a glint on the floor seen twice would come out under the robot).
  void ApplyRangeScale(double scale, bool forget_unplaced);
  // What the recent scans, the points kept ahead and the landmarks remember where `there` (GCS) is
  // true is forgotten: it lay on the floor.
  void ForgetRemembered(const std::function<bool(const Eigen::Vector2d&)>& there);

  const Perception& perception_;
  SurveyOptions options_;
  SurveyState state_;
};

// Whether the robot, its whole turn made, is on its last steps to the start: within
// return_tolerance_cm of it laterally, at most two steps before it (or one past), facing as it
// started. Those steps pass where the first ones began; that is no circle (kLooping is not
// counted then), and the next stop closes the loop.
bool ClosingOnStart(const geometry::Pose2& pose, double net_turn_rad, const SurveyOptions& options);

// Whether no wall stands beside on the left: none at all (Decide is blocked), or the only one is
// far (being steered back to) or begins ahead. Just after Alg. 4.4's right turn on the spot at a
// corner, the wall that stood ahead is beside; otherwise what it turned at was no corner.
bool NoWallBesideOnTheLeft(const Surroundings& s, const Decision& d);

// What scans confirmed ahead stands until a later one sees the floor beyond it: of kept_gcs (GCS),
// those still ahead of the mast (CCS_local y > 0, within 250 cm) for which seen_through (CCS_local)
// is false; the nearest of them in the corridor ahead lowers s's D_F (and front_any) to it.
// Returned with them: points_in_local (this scan's, CCS_local at gcs_from_local; no mirror image
// or speck seen through) in the corridor within 5 cm of D_F, in the GCS.
std::vector<Eigen::Vector2d> KeepWhatWasConfirmedAhead(const std::vector<Eigen::Vector2d>& kept_gcs,
                                                       const geometry::Pose2& gcs_from_local,
                                                       const std::function<bool(const Eigen::Vector2d&)>& seen_through,
                                                       double corridor_half_width_cm,
                                                       const std::vector<Eigen::Vector2d>& points_in_local, Surroundings& s);

// What stands ahead where the body now hides the floor, as the earlier scans (GCS points, at least
// SurveyOptions::min_remembered_range_cm from the mast when seen) saw it: the nearest point
// (CCS_local y at `pose`, cm) in the corridor ahead (|x| <= corridor_half_width_cm, 0 < y < ahead_cm)
// that two of the scans saw within 10 cm of each other, or one of them as a line (six or more of
// its points within 15 cm, spanning 8 cm or more: a leaf seen once from the side, before a turn
// brought it ahead); a few points seen once are a speck of the floor's texture. Infinity if none.
double NearestSeenAhead(std::span<const std::vector<Eigen::Vector2d>> scans, const geometry::Pose2& pose,
                        double l_bias_cm, double corridor_half_width_cm, double ahead_cm);

// Landmarks (SurveyState::landmarks) after the scan taken at `cycle` with its mast's foot at
// origin_gcs: each of its points (GCS, at least min_remembered_range_cm from the mast when seen; not
// its mirror images) within kLandmarkRadiusCm (5 cm) of a landmark counts once more for the nearest
// such landmark, if this scan was taken 10 cm or more from where that landmark was last counted,
// else it is a new landmark. A landmark counted by fewer than kLandmarkScans (3) scans and not seen
// for 6 cycles is dropped; the established ones stay until seen through (ForgetLandmarksSeenThrough).
void UpdateLandmarks(std::vector<Landmark>& landmarks, const std::vector<Eigen::Vector2d>& points_gcs,
                     const Eigen::Vector2d& origin_gcs, int cycle);
// Whether a landmark is established: seen by kLandmarkScans scans or more.
bool Established(const Landmark& landmark);
// Drops the established landmarks that the scan taken at `pose` (its sight lines: its points and
// its lines' clear ends, CCS_local) saw the floor beyond, as ForgetSeenThrough does for the recent
// scans.
void ForgetLandmarksSeenThrough(std::vector<Landmark>& landmarks, const SightLines& now, const geometry::Pose2& pose,
                                double l_bias_cm, double visible_from_cm);
// The nearest established landmark (CCS_local y at `pose`, cm) in the corridor ahead (|x| <=
// corridor_half_width_cm, 0 < y < ahead_cm); infinity if none.
double NearestLandmarkAhead(const std::vector<Landmark>& landmarks, const geometry::Pose2& pose, double l_bias_cm,
                            double corridor_half_width_cm, double ahead_cm);

// Whether every wall of `wall_data` (WallData_index, GCS) but the first and the last (the stretch
// along the first wall again, at the loop's end) holds at least min_points points.
bool EveryWallBetweenSeen(const std::vector<std::vector<Eigen::Vector2d>>& wall_data, int min_points);

// The heading adjustment away from a wall beside on the left too near to see (rad, negative:
// right). With the room's axes (axes_rad, GCS modulo pi/2; the wall lies on one), hold_max_rad off
// the axis nearest the heading (GCS), at most hold_max_rad either way: a robot already turned
// that far away (the hold steering out to its distance when the foot last showed) goes straight
// on. Without them, hold_max_rad once: nothing if the last cycle veered (veered_before).
double AwayFromHiddenWallRad(double heading_rad, std::optional<double> axes_rad, bool veered_before, double hold_max_rad);

// Whether p (GCS) lies at least margin_cm inside what the body (a box centred on V) swept along
// `path` (the corrected poses after each cycle, GCS from VCS; `start` the pose before the first):
// its box at each pose, and the box drawn along each move from one pose to the next. The robot
// drove through it without touching anything, so what a scan saw there lies on the floor (a lamp's
// shadow, a reflection, a seam), not in the robot's way.
bool DrivenThrough(const geometry::Pose2& start, const std::vector<geometry::Pose2>& path, const BodyBox& body,
                   const Eigen::Vector2d& p, double margin_cm);

// Whether the wall on the left (CCS_local, placed in the GCS by gcs_from_local) is wall 0 again:
// parallel to the line fitted to wall 0's points (GCS; at least 10 of them) within
// tolerance_deg, its foot beside the mast within tolerance_cm of it. After a whole turn, with the
// start's heading, the loop has closed there even where something keeps the robot from its start.
bool BackOnFirstWall(const std::vector<Eigen::Vector2d>& wall0_gcs, const LeftWall& left,
                     const geometry::Pose2& gcs_from_local, double tolerance_cm, double tolerance_deg);

// Whether the wall on the left (as BackOnFirstWall's) is the start's own wall where the first
// scans saw none of it (too few points to fit its line). By convention the robot starts beside a
// wall on its left; seen from nowhere, it stood nearer than the body lets the camera see the floor
// beside the mast (hidden_reach_cm: the first floor the start's camera could see, left of the mast,
// CCS_local at start_gcs_from_local). So the wall on the left now is that wall if it runs along the
// start's heading within tolerance_deg, on the start's left, no farther from the mast there than
// hidden_reach_cm plus tolerance_cm. A robot started beside a short wall turns at the corner ahead
// before it sees that wall's foot, and comes back along it at its following distance, off the start.
bool BackBesideHiddenStartWall(const geometry::Pose2& start_gcs_from_local, double hidden_reach_cm,
                               const LeftWall& left, const geometry::Pose2& gcs_from_local, double tolerance_cm,
                               double tolerance_deg);

// How many times `path` has passed `pose` before (runs of consecutive poses within options'
// looping_radius_cm and looping_heading_deg), leaving out its last looping_recent_cycles poses (a
// turn on the spot, a detour's legs): the survey stops as kLooping at looping_visits.
int PathRevisits(const std::vector<geometry::Pose2>& path, const geometry::Pose2& pose, const SurveyOptions& options);

// Forgets what `scans` (GCS) remember that a scan now sees through: points (at least
// visible_from_cm from the mast, where `now` sees the floor) that `now` (that scan's sight lines:
// its points and its lines' clear ends, CCS_local at `pose`) saw the floor through. What a scan saw
// that the next one, from elsewhere, sees the floor beyond was not there: a shadow's edge or a
// glint taken for a wall from one place only.
void ForgetSeenThrough(std::vector<std::vector<Eigen::Vector2d>>& scans, const SightLines& now,
                       const geometry::Pose2& pose, double l_bias_cm, double visible_from_cm);

// What one cycle's record and images go to (a session writer, a progress line); returning an
// error message stops the survey (e.g. the disk is full: never lose data silently).
using CycleSink = std::function<std::string(const CycleRecord&, const robot::ImagePair&)>;

struct SurveySummary {
  StopReason stop = StopReason::kNone;
  std::string sink_error;           // set when the sink stopped it
  int cycles = 0;
  int walls = 0;
  double distance_cm = 0.0;
  std::vector<std::vector<Eigen::Vector2d>> wall_data;
};

// Runs the loop to its end, handing every cycle to the sink.
SurveySummary RunSurvey(SurveyLoop& loop, robot::Vehicle& vehicle, robot::OmniCameraPair& cameras,
                        const CycleSink& sink);

// A survey kept whole in memory, for the later stages when no session is written (or one is
// replayed): its summary and every cycle's record and image pair, in order.
struct KeptSurvey {
  SurveySummary summary;
  std::vector<CycleRecord> cycles;
  std::vector<robot::ImagePair> images;
};
KeptSurvey RunSurveyKeepingCycles(SurveyLoop& loop, robot::Vehicle& vehicle, robot::OmniCameraPair& cameras);

}  // namespace omnihouse::navigation
