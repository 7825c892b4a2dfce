// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "omnihouse/geometry/pose2.h"
#include "omnihouse/odometry/drift.h"
#include "omnihouse/robot/vehicle.h"
#include "omnihouse/sim/room.h"

namespace omnihouse::sim {

// How the simulated base moves against what it was told (§3.3). The thesis measured only the
// leftward drift (Table 3.2); the slip magnitudes are assumptions, documented as such.
struct SimulatedVehicleOptions {
  // Leftward deviation d_y(D) of a straight move of D cm (3.34); the true path bends along it and
  // ends heading along its slope. Default: the thesis' curve (3.32).
  odometry::DriftCurve drift = odometry::ThesisDriftCurve();
  bool slip = true;                      // add the random slips below
  double distance_slip_fraction = 0.005; // sigma of the relative error of a move's length, >= 0
  double heading_slip_deg_per_sqrt_m = 0.3;  // sigma of a move's heading error per sqrt(metre), >= 0
  double turn_slip_fraction = 0.005;     // sigma of the relative error of a turn, >= 0
  double turn_slip_deg = 0.1;            // sigma of a turn's absolute error, degrees, >= 0
  double collision_step_cm = 1.0;        // the path is checked for contact at least this often, > 0
  Footprint footprint;
  std::uint32_t seed = 1;

  std::string Check() const;
};

// A contact of the body with a wall: where the vehicle stopped (true pose, room frame).
struct CollisionEvent {
  int command_index = 0;     // 0-based count of commands issued
  geometry::Pose2 room_from_vcs;
  int wall = -1;             // the wall touched
};

// The simulated Pioneer 3-DX: differential drive in the room, the drift of (3.32) plus seeded slip
// in the true motion, an odometer that reports the commanded motion only (GCS = the VCS at the
// start, so the odometer starts at the identity), and the footprint checked against every wall
// along every command. A command that would touch a wall stops at the last free position and is
// recorded, never silently passed through.
class SimulatedVehicle : public robot::Vehicle {
 public:
  // Precondition: options.Check() is empty and the room is valid (ValidateRoom).
  SimulatedVehicle(const Room& room, const SimulatedVehicleOptions& options);

  robot::MotionStatus MoveForward(double distance_cm) override;
  robot::MotionStatus Turn(double angle_rad) override;
  geometry::Pose2 Odometry() const override { return odometry_; }

  // Ground truth, for the simulator and eval/ only.
  const geometry::Pose2& TruePose() const { return room_from_vcs_; }
  const std::vector<CollisionEvent>& collisions() const { return collisions_; }
  // The room frame's pose of the GCS (the true start pose).
  const geometry::Pose2& RoomFromGcs() const { return room_from_gcs_; }

 private:
  // Whether the footprint at this pose touches or leaves the room; the nearest wall if so.
  bool Touches(const geometry::Pose2& room_from_vcs, int* wall) const;
  double Gaussian(double sigma);
  // Moves through pose_at(k / steps), k = 1..steps, stopping before the first pose that touches a
  // wall and recording the contact.
  robot::MotionStatus Follow(int command, int steps, const std::function<geometry::Pose2(double)>& pose_at);

  Room room_;
  SimulatedVehicleOptions options_;
  std::mt19937 rng_;
  geometry::Pose2 room_from_vcs_;
  geometry::Pose2 room_from_gcs_;
  geometry::Pose2 odometry_;
  std::vector<CollisionEvent> collisions_;
  int commands_ = 0;
};

}  // namespace omnihouse::sim
