// SPDX-License-Identifier: MIT
#pragma once

// The drift calibration run of §3.3 (Table 3.2) done by the robot itself: it stands beside a long
// straight wall, facing along it, measures its distance to the wall with the lower camera (the
// mopboard's floor points, the corner classifier's left wall), drives straight by D, and measures
// again. The decrease of the distance is the leftward deviation d_y(D) of that move; the mean over
// the trials of each distance is a row of Table 3.2, and the rows are fitted as (3.32)
// (odometry::FitDriftCurve). Someone puts the robot back at its start before every trial (the
// `reset` callback: on a real robot a person, in the simulator a fresh vehicle).

#include <functional>
#include <string>
#include <vector>

#include "omnihouse/geometry/result.h"
#include "omnihouse/navigation/perception.h"
#include "omnihouse/navigation/wall_following.h"
#include "omnihouse/odometry/drift.h"
#include "omnihouse/odometry/wheel_odometry.h"
#include "omnihouse/robot/omni_camera_pair.h"
#include "omnihouse/robot/vehicle.h"

namespace omnihouse::navigation {

struct DriftCalibrationOptions {
  std::vector<double> distances_cm = {30, 50, 70, 90, 110, 130, 150};  // each > 0, as Table 3.2's range
  int trials = 3;                 // per distance, >= 1
  int min_wall_points = 30;       // a measurement needs this many points on the left wall, >= 2
  WallFollowingOptions following; // how the left wall is found (the survey's own classifier)
  odometry::DriftFitOptions fit;  // degree 3 through the origin, as (3.32)
  // The robot's wheel model: a move whose counted length is off the command by more than
  // max_count_error (a fraction) means the encoders or the model are wrong, not a drift.
  odometry::WheelModel wheels;
  double max_count_error = 0.1;   // in (0, 1)

  std::string Check() const;
};

// One trial: the distance from the vehicle origin V to the left wall before and after the move.
struct DriftTrial {
  double distance_cm = 0.0;       // commanded
  double before_cm = 0.0, after_cm = 0.0;
  double deviation_cm() const { return before_cm - after_cm; }  // leftward: toward the wall
};

struct DriftCalibration {
  std::vector<DriftTrial> trials;
  std::vector<odometry::DriftSample> table;  // the mean deviation per distance (Table 3.2's rows)
  odometry::DriftCurveFit fit;
};

// The distance from V to the left wall seen in one image pair, cm; an error when the left wall is
// not seen well enough.
Result<double> LeftWallDistanceCm(const robot::ImagePair& pair, const Perception& perception,
                                  const DriftCalibrationOptions& options);

// Runs every trial (reset, measure, MoveForward(D), measure) and fits the curve. Errors: a capture
// that fails, a wall not seen, a bump, encoders that counted another distance than commanded, a
// fit that fails.
Result<DriftCalibration> CalibrateDrift(robot::Vehicle& vehicle, robot::OmniCameraPair& cameras,
                                        const Perception& perception, const std::function<void()>& reset,
                                        const DriftCalibrationOptions& options = {});

}  // namespace omnihouse::navigation
