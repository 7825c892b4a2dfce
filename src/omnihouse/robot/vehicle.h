// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

#include "omnihouse/geometry/pose2.h"

namespace omnihouse::robot {

// What a differential drive's wheel encoders have counted since the robot was switched on:
// signed ticks of each wheel, positive when the wheel rolls forward. Integers, as a robot's
// encoders deliver them, so that a recorded session replays them exactly.
struct WheelTicks {
  std::int64_t left = 0;
  std::int64_t right = 0;
  WheelTicks operator-(const WheelTicks& o) const { return {left - o.left, right - o.right}; }
  bool operator==(const WheelTicks&) const = default;
};

// What a motion command did, as the robot itself can tell.
struct MotionStatus {
  bool bumped = false;  // the body touched something and the motion stopped there
};

// The wheeled base the survey drives (§2.2: a Pioneer 3-DX). The simulator implements it, and so
// will a real robot's driver. Odometry is what the encoders measured, never the true pose and not
// the command: a wheel that slips still counts, a motion stopped by a bump counts what it drove.
class Vehicle {
 public:
  virtual ~Vehicle() = default;
  // Drive straight ahead by distance_cm (>= 0), as the base's controller understands it.
  virtual MotionStatus MoveForward(double distance_cm) = 0;
  // Turn on the spot by angle_rad, counter-clockwise positive.
  virtual MotionStatus Turn(double angle_rad) = 0;
  // The encoders' counts now. The robot turns them into motion with its own calibrated wheel
  // model (odometry::WheelModel).
  virtual WheelTicks Odometry() const = 0;
};

}  // namespace omnihouse::robot
