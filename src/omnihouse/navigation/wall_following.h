// SPDX-License-Identifier: MIT
#pragma once

// Mopboard following, one cycle's reasoning (§4.5): the floor points of the lower image split into
// straight wall segments, the walls beside, ahead and right of the robot and their distances, the
// heading adjustment (Alg. 4.3) and the control decision (Alg. 4.4). Pure functions of CCS_local
// points (X_local right, Y_local forward, cm, origin at the mast's foot).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "omnihouse/geometry/line2.h"
#include "omnihouse/navigation/corner_classifier.h"
#include "omnihouse/navigation/survey_record.h"

namespace omnihouse::navigation {

// One straight run of consecutive scan points: points [begin, end) of the ordered set.
struct WallSegment {
  int begin = 0, end = 0;
  geometry::Line2 line;           // total-least-squares fit
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  double rms_cm = 0.0;            // of the points about the line
  double y_min = 0.0, y_max = 0.0;  // extent along Y_local (cm)
  double direction_deg = 0.0;     // the line's direction from X_local, in [0, 180)
  int size() const { return end - begin; }
};

struct SegmentOptions {
  // Consecutive points farther apart than gap_cm + gap_fraction * range start a new segment
  // (an occlusion, or two parallel walls at different depths).
  double gap_cm = 20.0;
  double gap_fraction = 0.15;
  // A run this straight (RMS about its line, cm) is not split further by the corner classifier.
  double straight_rms_cm = 1.5;
  int min_points = 5;             // shorter runs are dropped
};

// The thesis' corner classifier (4.23)-(4.30) applied recursively (split at the corner it finds,
// then each part again, until no part has a corner), after cutting the sequence at gaps. Input in
// scan order (increasing azimuth around the mast).
std::vector<WallSegment> SegmentWalls(const std::vector<Eigen::Vector2d>& ordered_points,
                                      const SegmentOptions& options = {});

struct WallFollowingOptions {
  SegmentOptions segments;
  // Alg. 4.4's thresholds (cm). The body is 44 x 38 cm and hides the floor within ~51 cm of the
  // mast sideways (its top edge, 22 cm high, seen from the lower focal point at 35 cm), so the
  // wall is followed at 75 cm: far enough to see its foot beside the robot, near enough to locate it.
  double pass_length_near_cm = 55.0;   // passLength_near: nearer, the distance hold turns away at its full rate
  double pass_length_far_cm = 110.0;   // passLength_far: a wall farther to the side is not followed
  double move_dist_fix_cm = 30.0;      // moveDist_fix: one forward step between captures
  double safe_range_front_cm = 75.0;   // safeRange_F: nearest approach to the wall ahead
  // Nearest approach to points ahead the scan does not confirm (Surroundings::front_any): the body
  // reaches 22 cm ahead of the mast and turns within 29 cm of it.
  double unconfirmed_clearance_cm = 40.0;
  // ... and no nearer than this (cm, in [unconfirmed_clearance_cm, safe_range_front_cm]): the body
  // hides the floor within about 60 cm ahead of the mast, and a point the next scan cannot see
  // again is neither confirmed nor refuted. At 40 cm the robot drove into what it had seen once
  // (a door's leaf seen edge-on, two lines 62 cm ahead, then hidden: generated-1011-6 of `stress
  // --realism varied`).
  double unconfirmed_visible_cm = 65.0;
  double safe_range_left_back_cm = 75.0;  // safeRange_LB: how far past a convex corner before turning left
  // The corridor the body sweeps forward: points within this half-width of the path are obstacles.
  double corridor_half_width_cm = 34.0;
  // A segment counts as parallel (beside) or perpendicular (ahead) within this angle (degrees).
  double parallel_tolerance_deg = 25.0;
  // Beyond the thesis: hold the distance to the left wall at hold_distance_cm by steering towards
  // it over hold_lookahead_cm of travel, at most hold_max_deg per cycle (0 disables: Alg. 4.3 alone).
  double hold_distance_cm = 75.0;
  double hold_lookahead_cm = 60.0;
  double hold_max_deg = 20.0;
  // S_L' (4.20): the left wall's points added to WallData are those of R_L (the thesis' region).
  RegionOptions regions;
  // Points nearer than this to a convex end seen ahead are taken as the wall's end (cm).
  double convex_margin_cm = 30.0;
  // Beyond the thesis, once the room's axes are known (Survey's axes_local_rad): a segment more
  // than axis_tolerance_deg (in (0, 45)) off both axes is no wall (an open door's leaf, a chair),
  // only an obstacle in the corridor.
  double axis_tolerance_deg = 12.0;
  // With no wall within pass_length_far beside, ahead or behind on the left (after a turn at an
  // obstacle, a start far from the wall), a parallel wall up to reacquire_far_cm away on the left
  // (> pass_length_far_cm; equal to it disables this), beside or beginning at most 100 cm ahead (its
  // near end hidden behind a door's leaf turned at in a corner), is steered back to by the distance
  // hold.
  double reacquire_far_cm = 250.0;

  std::string Check() const;
};

// The left wall as found in one scan.
struct LeftWall {
  std::vector<int> segments;       // its collinear pieces, into Surroundings::segments
  bool far = false;                // beyond pass_length_far: being steered back to, not followed
  geometry::Line2 line;
  double distance_cm = 0.0;        // from the mast's foot to the line
  double y_min = 0.0, y_max = 0.0; // its visible extent along Y_local
  double direction_deg = 90.0;
};

// A scan taken elsewhere, placed in this one's CCS_local: its points and where it was taken.
struct EarlierScan {
  std::vector<Eigen::Vector2d> points_in_local;
  Eigen::Vector2d origin_in_local = Eigen::Vector2d::Zero();
};

// What one scan tells the navigation: the walls around and the distances of Alg. 4.4.
struct Surroundings {
  std::vector<WallSegment> segments;
  std::vector<int> order;            // the scan-ordered point indices the segments index into
  std::optional<LeftWall> left;
  WallDistances distances;           // D_L (wall beside), D_F, D_R, D_LB
  std::optional<double> front_any;   // the nearest point in the corridor ahead, confirmed or not
  // Mirror images: points in the corridor ahead (into the input points) that the parallax scan,
  // taken at least kParallaxBaselineCm away, saw displaced by 50-120 % of the robot's own motion
  // (those of that scan in moved_previous, into its points_in_local), not where they are.
  // A glossy floor's reflection of a far wall's ceiling edge lies at D x H / (H + ceiling) and
  // follows the robot at nine tenths of its pace; it is no obstacle.
  std::vector<int> moved_points, moved_previous;
  // Points in the corridor ahead, neither on a segment nor seen there by the previous scan, where
  // an earlier scan saw the floor beyond them (into the input points; Survey's seen_through_before):
  // what one view of the floor took for an edge and another saw through (a grout line, a glint).
  // They count in neither D_F nor front_any.
  std::vector<int> seen_through_points;
  // A wall stands beside on the left nearer than the body lets the camera see its foot (the
  // survey sets it from Perception's hidden feet): no left wall to follow, none to turn left round.
  bool hidden_wall_left = false;
  bool convex_end_ahead = false;     // the left wall ends ahead, with open floor beyond it
  // With the room's axes known: the points of every segment off them (into the input points), and
  // whether what stops the robot ahead is such an obstacle rather than a wall (the nearest point in
  // the corridor belongs to an off-axis segment, every wall's point there is farther by
  // kWallBehindObstacleCm): an open door's leaf to go round, not a corner to turn at.
  std::vector<int> off_axis_points;
  bool obstacle_ahead = false;
};

// Classifies the scan's points (CCS_local) into walls and measures the distances. axes_local_rad,
// when given, is the direction of one of the room's axes in CCS_local (the other is at 90 degrees):
// segments off both by more than axis_tolerance_deg are not walls.
// - left wall: the nearest segment left of the mast running within parallel_tolerance of Y_local;
//   D_L is its distance when it reaches beside the robot (y_min <= 0 <= y_max); D_LB = -y_max when
//   it ended behind the robot (the vehicle "exceeds the corner", Fig. 4.10(b));
// - D_F: the nearest point ahead inside the swept corridor that the scan confirms: one of a
//   segment (a wall's corner seen at the corridor's edge may be the only point of what the body
//   would hit), or one with a point of the previous scan (previous_in_local: placed in this scan's
//   CCS_local; null at the first stop) within a few cm. front_any is the nearest of all;
//   points that moved with the robot since `parallax`, an earlier scan taken at least
//   kParallaxBaselineCm away (moved_points), count in neither, nor do unconfirmed points for which
//   seen_through_before (when given) is true (seen_through_points);
// - D_R: the nearest parallel segment right of the mast.
Surroundings Survey(const std::vector<Eigen::Vector2d>& points_in_local, const WallFollowingOptions& options,
                    std::optional<double> axes_local_rad = std::nullopt,
                    const std::vector<Eigen::Vector2d>* previous_in_local = nullptr,
                    const EarlierScan* parallax = nullptr,
                    const std::function<bool(const Eigen::Vector2d&)>& seen_through_before = {});

// How far apart two scans must be taken for what both see at one place to be no mirror image (cm):
// a step of 15 cm moves the ceiling edge's reflection 13 cm, beyond a point's confirmation (10 cm).
inline constexpr double kParallaxBaselineCm = 15.0;

// How far the robot may move ahead: safeRange_F short of D_F, and unconfirmed_visible_cm short of
// any point ahead (cm; negative when already nearer).
double RoomAhead(const Surroundings& s, const WallFollowingOptions& options);

// Alg. 4.3 Step 3: the turn (counter-clockwise positive, radians) that makes the vehicle parallel to
// a wall line whose direction is theta_L0 (degrees from V_x, in [0, 180)): theta_L0 - 90 degrees.
double HeadingAdjustmentRad(double wall_direction_deg);

// The heading adjustment of one cycle: Alg. 4.3 from the left wall, plus the distance hold.
double AdjustmentRad(const LeftWall& left, const WallFollowingOptions& options);

// Alg. 4.4 with the state it needs: whether the last cycle turned left (Step 1), extended to "until
// the new left wall reaches beside the robot" (after a left turn at a convex corner the next wall
// starts safeRange_LB ahead, more than one moveDist_fix away).
struct ControlState {
  bool after_left_turn = false;
  // The last cycle turned right without moving forward: a left turn now would undo it on the spot
  // (a wall behind the robot read as the one it left), and the robot would turn back and forth.
  bool turned_right_in_place = false;
};
struct Decision {
  double forward_cm = 0.0;
  double turn_rad = 0.0;
  bool blocked = false;   // no safe motion: neither ahead nor a turn is justified (never drive blind)
};
Decision Decide(const Surroundings& s, const ControlState& state, const WallFollowingOptions& options);

}  // namespace omnihouse::navigation
