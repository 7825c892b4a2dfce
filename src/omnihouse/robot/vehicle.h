// SPDX-License-Identifier: MIT
#pragma once

#include "omnihouse/geometry/pose2.h"

namespace omnihouse::robot {

// What a motion command did, as the robot itself can tell.
struct MotionStatus {
  bool bumped = false;  // the body touched something and the motion stopped there
};

// The wheeled base the survey drives (§2.2: a Pioneer 3-DX). The simulator implements it, and so
// will a real robot's driver. Odometry is the robot's own belief: the commanded motion integrated,
// never the true pose.
class Vehicle {
 public:
  virtual ~Vehicle() = default;
  // Drive straight ahead by distance_cm (>= 0).
  virtual MotionStatus MoveForward(double distance_cm) = 0;
  // Turn on the spot by angle_rad, counter-clockwise positive.
  virtual MotionStatus Turn(double angle_rad) = 0;
  // The odometer's pose: GCS from VCS (see geometry::GcsFromVehicle), GCS the start pose.
  virtual geometry::Pose2 Odometry() const = 0;
};

}  // namespace omnihouse::robot
