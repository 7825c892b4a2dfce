// SPDX-License-Identifier: MIT
#pragma once

// The default floor-layout optimizer (`--optimizer joint`, issue 5 §1, beyond the thesis): one
// least-squares refinement (Ceres) of a single Manhattan orientation, every wall's offset and
// every survey pose, from all floor points of every stop (each associated with a wall of the
// preliminary layout, robust loss), with the odometry between stops as priors. The loop closure
// is in the data: the start wall is seen again at the end.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "omnihouse/geometry/pose2.h"
#include "omnihouse/layout/floor_layout.h"
#include "omnihouse/odometry/wheel_odometry.h"

namespace omnihouse::layout {

// One stop of the survey: the pose the survey believed (GCS from VCS) and every floor point it
// located there, in the VCS.
struct Stop {
  geometry::Pose2 pose;
  std::vector<Eigen::Vector2d> points_in_vcs;
};

// The odometry between stop k and k + 1: the relative pose the encoders measured (drift
// corrected, VCS_k from VCS_k+1; odometry::CorrectedCycleMotion) and the amounts that set its
// uncertainty.
struct Motion {
  geometry::Pose2 relative;
  double distance_cm = 0.0;   // driven straight
  double turned_rad = 0.0;    // turned on the spot, in absolute value, summed
};

struct JointOptions {
  // The odometer's noise (1 sigma): the robot's own figure (odometry::Odometer::noise, from the rig
  // file), never the simulator's slip model. Its distance_scale_sigma is an error every straight
  // move shares, so the walls' positions along the path cannot average it out and the loop closes
  // whatever it is: it adds (sigma L)^2 to each wall length L's variance. (Solved for instead,
  // within its prior, it took up the floor points' range errors: over the 24 plain generated rooms
  // the perimeters came out +0.31 % against +0.24 % held.)
  odometry::OdometerNoise odometry;
  // A floor point's noise grows with its range from the mast: sigma = base + per_m * range.
  double point_sigma_cm = 0.3;
  double point_sigma_per_m_cm = 0.5;
  // Points farther than this from the preliminary layout's nearest wall, or beyond this range
  // from the vehicle, are not used (cm). Measured on the shared rooms, 3 seeds: up to 120 cm the
  // perimeter is within 0.063 %; with points to 180 cm within 0.153 %, to 300 cm 0.218 %: farther
  // floor points carry a systematic error of the calibration (they come out nearer), which
  // shrinks the room.
  double association_gate_cm = 12.0;
  double max_point_range_cm = 120.0;
  double huber_sigmas = 2.0;  // the robust loss's scale, in sigmas
  // The odometry's robust loss, in its sigmas, on each motion's residual as a whole (position and
  // heading together): a motion the walls contradict by more (a slip, a bump) pulls no harder than
  // this, so vision wins. Its sigmas are the drift calibration's, in
  // quadrature as fitted: (fraction x D)^2 + floor^2 in position. Summed instead (until the
  // fifteenth session) they weighed the odometry 1.3-1.4 times looser than measured; without the
  // robust loss, a 15 cm slip then kept 1.1 cm of itself in the perimeter (JointRefine tests).
  double odometry_huber_sigmas = 3.0;
  // Every floor point of the lower camera shares one shift in the VCS, solved for (cm): what a
  // camera tilted a little, or a mast offset off its design (l_bias), does to the points near the
  // robot to first order. The turns make it observable (a wall seen ahead, then beside); its prior
  // is zero within shift_prior_cm (0: held at zero).
  double shift_prior_cm = 2.0;
  // Each wall's offset carries this much more error (1 sigma, cm) than its points' scatter says,
  // however many there are: the calibration's range error at the distance the robot follows the
  // wall, which every point a stop sees of the wall shares and the next stop repeats. It adds to
  // every wall length's sigma twice (one per neighbour). It was 0.3 cm, measured from the 0.55 cm
  // RMS scatter of the walls' length errors over the 24 plain generated rooms of `stress
  // --hardware per-room --seed 1000`, while the calibration object's taped height still scaled
  // every floor point (0.51 % RMS over 60 units). With the floor marks' heights known the range
  // error is 0.066 % RMS at 60 cm (sim/calibration_scene.h): 0.05 cm at the 60-75 cm the robot
  // keeps from a wall. Measured with it (fourteenth session, the odometer's per-move floor
  // measured too): 82.0 % of the reliable varied suite's walls within 1 sigma, 96.7 % within 2;
  // plain 83.8 / 99.6 %, fresh plain seeds 83.2 / 99.3 %: more than the 68 / 95 % of honest
  // sigmas. With the odometry in quadrature (fifteenth session): 77.3 / 96.1 %, plain 78.9 /
  // 99.6 %, fresh 78.6 / 98.9 %; still a little loose (the unit's shared range error is taken per
  // wall; docs/accuracy.md).
  double wall_offset_floor_cm = 0.05;
  // A motion whose refined relative pose departs from the odometry by more than this many of the
  // odometer's sigmas (in position or heading) is reported as a disagreement (a slip, a bump).
  double disagreement_sigmas = 5.0;
  int max_iterations = 100;

  std::string Check() const;
};

// A motion where the walls put the robot elsewhere than its odometry by more than the odometer's
// noise allows (a slip, a bump): the layout follows the walls (vision wins), and says so.
struct OdometryDisagreement {
  int from_stop = 0;          // the motion from stop from_stop to from_stop + 1
  double position_cm = 0.0;   // refined relative translation - measured, its length
  double heading_deg = 0.0;   // refined relative rotation - measured
  double sigmas = 0.0;        // the larger of the two in the odometer's sigmas
};

struct JointLayout {
  FloorLayout layout;          // corners, walls (with sigma), perimeter, area; optimizer "joint"
  // The refined stop poses (GCS from VCS). The lower camera's floor points lie on the walls from
  // them after the shared shift (shift_cm); Stage 3 places both cameras' views from the poses
  // alone, which is right for a tilt of the lower camera and 1-2 cm off for a mast off its design.
  std::vector<geometry::Pose2> poses;
  std::vector<OdometryDisagreement> disagreements;  // in motion order
  Eigen::Vector2d shift_cm = Eigen::Vector2d::Zero();  // the floor points' shared shift (JointOptions)
  int observations = 0;        // floor points used
  double final_cost = 0.0;
  bool converged = false;
};

// Refines `preliminary` (counter-clockwise walls, e.g. ThesisFloorLayout's) with the stops and
// the motions between them (motions.size() == stops.size() - 1). Stop 0's pose is held fixed (it
// defines the GCS). nullopt for inconsistent input or a failed solve.
std::optional<JointLayout> JointRefine(const FloorLayout& preliminary, const std::vector<Stop>& stops,
                                       const std::vector<Motion>& motions, const JointOptions& options = {});

}  // namespace omnihouse::layout
