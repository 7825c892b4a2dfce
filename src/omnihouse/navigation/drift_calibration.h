// SPDX-License-Identifier: MIT
#pragma once

// The drift calibration run of §3.3 (Table 3.2) done by the robot itself: it stands beside a long
// straight wall, facing along it, measures its distance to the wall with the lower camera (the
// mopboard's floor points, the corner classifier's left wall), drives straight by D, and measures
// again. The decrease of the distance is the leftward deviation d_y(D) of that move; the mean over
// the trials of each distance is a row of Table 3.2, and the rows are fitted as (3.32)
// (odometry::FitDriftCurve). Someone puts the robot back at its start before every trial (the
// `reset` callback: on a real robot a person, in the simulator a fresh vehicle), and may read
// with a tape how far it went (the `tape` callback): a wall beside the robot cannot show that, and
// the wheels' true size (the odometer's distance scale) is fitted from it.

#include <functional>
#include <optional>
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
  // Turns on the spot by a full turn, each from a fresh start: the wall's direction before and
  // after gives the turn's error (the turn noise); >= 0, at least 2 for an estimate.
  int turn_trials = 8;
  int min_wall_points = 30;       // a measurement needs this many points on the left wall, >= 2
  WallFollowingOptions following; // how the left wall is found (the survey's own classifier)
  odometry::DriftFitOptions fit;  // degree 3 through the origin, as (3.32)
  // The robot's wheel model: a move whose counted length is off the command by more than
  // max_count_error (a fraction) means the encoders or the model are wrong, not a drift.
  odometry::WheelModel wheels;
  double max_count_error = 0.1;   // in (0, 1)

  std::string Check() const;
};

// The left wall as one image pair shows it: the distance from the vehicle origin V to it, and its
// direction in the VCS (radians, counter-clockwise from V_x; along the path it is near pi / 2).
struct LeftWallSighting {
  double distance_cm = 0.0;
  double direction_rad = 0.0;
};

// One trial: the left wall before and after the move.
struct DriftTrial {
  double distance_cm = 0.0;       // commanded
  double counted_cm = 0.0;        // what the encoders counted (the options' wheel model)
  std::optional<double> taped_cm; // how far it went, as the person with the tape read it
  double before_cm = 0.0, after_cm = 0.0;
  double before_direction_rad = 0.0, after_direction_rad = 0.0;
  double deviation_cm() const { return before_cm - after_cm; }  // leftward: toward the wall
  // How far the robot turned left during the move, against the wall that stood still (radians).
  double heading_change_rad() const;
};

struct DriftCalibration {
  std::vector<DriftTrial> trials;
  std::vector<odometry::DriftSample> table;  // the mean deviation per distance (Table 3.2's rows)
  odometry::DriftCurveFit fit;
  // The random heading error of a straight move, sigma per sqrt(metre) (degrees): the scatter of
  // the trials' heading changes about their mean at each distance, pooled as variance = k^2 D / 1 m
  // (the odometer's heading noise, odometry::OdometerNoise). It includes the wall direction's own
  // measurement noise, so it errs high. Unset with fewer than two trials at some distance.
  std::optional<double> heading_deg_per_sqrt_m;
  // Each full turn's error (radians, left positive): how much more the robot turned, by the wall,
  // than its encoders said (with the options' wheel model).
  std::vector<double> turn_errors_rad;
  // The turns' random error as a fraction of the turned angle: their scatter about their mean over
  // 2 pi (odometry::OdometerNoise::turn_fraction, the per-turn part folded in, so it errs high).
  // Unset with fewer than two turns.
  std::optional<double> turn_fraction;
  // Their mean: the odometer's systematic turn error (wheels and a base unlike the model's), and
  // the wheel base that removes it (WithMeasuredWheels). Unset without turns.
  std::optional<double> mean_turn_error_rad;
  std::optional<double> wheel_base_cm;
  // The straight moves' taped lengths against their counts, fitted through the origin: taped =
  // k counted. distance_scale is the options' wheel scale times k (odometry::WheelModel),
  // distance_scale_sigma k's 1-sigma as a fraction, from the fit's scatter, and distance_fraction
  // and distance_floor_cm the scatter itself, (f D)^2 + floor^2 for a move of length D
  // (odometry::OdometerNoise: the tape's own error is in it, so it errs high); the floor only
  // from moves of more than one length. Unset with fewer than two taped moves.
  std::optional<double> distance_scale;
  std::optional<double> distance_scale_sigma;
  std::optional<double> distance_fraction;
  std::optional<double> distance_floor_cm;
};

// The person with the tape: how far the robot went in the straight move just made (cm), or
// nullopt when nobody measured.
using TapeReading = std::function<std::optional<double>()>;

// The left wall seen in one image pair; an error when it is not seen well enough.
Result<LeftWallSighting> SightLeftWall(const robot::ImagePair& pair, const Perception& perception,
                                       const DriftCalibrationOptions& options);

// `noise` with the figures the run measured (heading_deg_per_sqrt_m, turn_fraction and, with a
// tape, distance_scale_sigma, distance_fraction and distance_floor_cm) in place of its own; the
// rest as given.
odometry::OdometerNoise WithMeasuredNoise(const DriftCalibration& run, odometry::OdometerNoise noise);

// `wheels` with the wheel base the full turns measured (the base for which the encoders' turn is
// the wall's) and the distance scale the tape measured, when they did.
odometry::WheelModel WithMeasuredWheels(const DriftCalibration& run, odometry::WheelModel wheels);

// The pooled heading noise of trials (DriftCalibration::heading_deg_per_sqrt_m); nullopt unless
// some distance has two trials or more.
std::optional<double> HeadingNoiseDegPerSqrtM(const std::vector<DriftTrial>& trials);

// The distance scale fit of the taped trials (DriftCalibration::distance_scale, _sigma), as k and
// its sigma; nullopt with fewer than two taped trials or a reading that is not finite.
struct ScaleFit {
  double k = 1.0, sigma = 0.0;
  // The moves' scatter about k: (fraction D)^2 + floor_cm^2 for a move of length D, the floor at
  // least a millimetre reading's. When every move had one length, all of it is the fraction's
  // and the floor is not measured (unset).
  double fraction = 0.0;
  std::optional<double> floor_cm;
};
std::optional<ScaleFit> FitDistanceScale(const std::vector<DriftTrial>& trials);

// run's distance_scale (relative to `wheels`, whose model counted the trials), distance_scale_sigma,
// distance_fraction and distance_floor_cm from the taped trials in run.trials; left unset without
// two of them.
// CalibrateDrift calls it; a user's table of taped moves can too.
void SetTapedDistanceScale(const odometry::WheelModel& wheels, DriftCalibration& run);

// Runs every trial (reset, measure, MoveForward(D), measure, tape) and fits the curve. Errors: a
// capture that fails, a wall not seen, a bump, encoders that counted another distance than
// commanded, a tape reading not a plausible length, a fit that fails.
Result<DriftCalibration> CalibrateDrift(robot::Vehicle& vehicle, robot::OmniCameraPair& cameras,
                                        const Perception& perception, const std::function<void()>& reset,
                                        const DriftCalibrationOptions& options = {}, const TapeReading& tape = {});

}  // namespace omnihouse::navigation
