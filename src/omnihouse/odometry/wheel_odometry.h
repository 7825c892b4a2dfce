// SPDX-License-Identifier: MIT
#pragma once

// Wheel odometry of a differential drive, the robot's side: encoder ticks to motion with the
// robot's own (calibrated or nominal) wheel geometry, and the corrected motion of one survey
// cycle: (3.35)-(3.36) on the measured straight move.

#include <cstdint>
#include <string>

#include "omnihouse/geometry/pose2.h"
#include "omnihouse/odometry/drift.h"

namespace omnihouse::odometry {

// The wheel geometry the robot believes (rig file, vehicle block).
struct WheelModel {
  double wheel_diameter_cm = 19.0;   // > 0
  double wheel_base_cm = 33.0;       // between the wheels' contact points, > 0
  int ticks_per_rev = 19150;         // encoder ticks per wheel revolution, >= 1
  double distance_scale = 1.0;       // calibrated metres per nominal metre, in (0.5, 2)

  std::string Check() const;
  // The distance a wheel rolled for `ticks`, cm.
  double DistanceCm(std::int64_t ticks) const;
  // The encoder counts of a roll of distance_cm (rounded), for a controller's targets.
  std::int64_t Ticks(double distance_cm) const;
};

// The odometer's random error (1 sigma) over one cycle, after the drift correction: what the
// encoders cannot see (slip on the floor, where each wheel's controller stops). Stage 2 weighs the
// odometry with it against the floor points. It is the base's own figure, from its calibration or
// its maker (the rig file's odometer.noise). Until then, a deliberately loose guess for a
// differential drive on a hard floor (1 % of a move, 0.5 deg per sqrt(m) of heading, 1 % and
// 0.2 deg of a turn): a too confident odometer would bend the walls to fit it, a loose one only
// lets the floor points decide.
struct OdometerNoise {
  double distance_fraction = 0.01;        // of a straight move's length, [0, 0.5]
  double distance_floor_cm = 0.3;         // every move's, in quadrature with the fraction's share, (0, 100]
  double heading_deg_per_sqrt_m = 0.5;    // heading error of a straight move per sqrt(metre), [0, 30]
  double turn_fraction = 0.01;            // of the turned angle, [0, 0.5]
  double turn_deg = 0.2;                  // of every turn (the adjustment and the turn), (0, 30]
  // The wheel model's distance scale (WheelModel::distance_scale), 1 sigma as a fraction: every
  // straight move shares its error. The loose guess until a tape measures it, [0, 0.5).
  double distance_scale_sigma = 0.01;

  // Empty when valid; otherwise the first violated constraint.
  std::string Check() const;
};

// The robot's whole odometer: its wheel model, its calibrated drift curve (3.34) and its noise.
struct Odometer {
  WheelModel wheels;
  DriftCurve drift = ThesisDriftCurve();
  OdometerNoise noise;
};

// The motion the encoders measured between two readings (ticks of each wheel), as a pose
// increment VCS_before from VCS_after: the arc of a differential drive, s = (l + r) / 2 along it,
// turned by (r - l) / wheel base.
geometry::Pose2 MeasuredMotion(std::int64_t left_ticks, std::int64_t right_ticks, const WheelModel& model);

// The ticks measured in each part of a cycle's command (navigation::Command's order): the heading
// adjustment, the straight move, the turn. A part not executed counted nothing.
struct CycleTicks {
  std::int64_t adjust_left = 0, adjust_right = 0;
  std::int64_t forward_left = 0, forward_right = 0;
  std::int64_t turn_left = 0, turn_right = 0;
  bool operator==(const CycleTicks&) const = default;
};

// What one cycle moved: the corrected relative pose (VCS_start from VCS_end: the adjustment, the
// straight move as measured with the drift curve's sideways deviation and turn (3.35)-(3.36)
// added for its measured length, the turn), and the amounts that set its uncertainty.
struct CycleMotion {
  geometry::Pose2 relative;
  geometry::Pose2 measured;   // the encoders' motion alone, uncorrected (the raw odometer's increment)
  double forward_cm = 0.0;    // the straight move's measured length
  double turned_rad = 0.0;    // |adjustment| + |turn|, as measured
};
CycleMotion CorrectedCycleMotion(const CycleTicks& ticks, const Odometer& odometer);

}  // namespace omnihouse::odometry
