// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "omnihouse/geometry/pose2.h"
#include "omnihouse/robot/vehicle.h"
#include "omnihouse/sim/hardware.h"
#include "omnihouse/sim/room.h"

namespace omnihouse::sim {

// How the simulated base moves: its hardware (wheels, drift, slip, body) and the run's seed.
struct SimulatedVehicleOptions {
  VehicleHardware hardware;          // the unit's truth (Hardware::vehicle)
  bool slip = true;                  // the random slips and controller stop errors of the hardware
  double collision_step_cm = 1.0;    // the path is checked for contact at least this often, > 0
  std::uint32_t seed = 1;

  std::string Check() const;
};

// A contact of the body with a wall: where the vehicle stopped (true pose, room frame).
struct CollisionEvent {
  int command_index = 0;     // 0-based count of commands issued
  geometry::Pose2 room_from_vcs;
  int wall = -1;             // the wall touched; -1 a piece of furniture (room/2)
};

// The simulated Pioneer 3-DX, a differential drive. A command sets each wheel's encoder target
// from the nominal wheel geometry; the controller stops each wheel near it (stop error). The
// wheels then roll their true radii (the unit's errors), the body turns by their difference over
// the true wheel base, the unit's drift curve bends a straight move and the floor adds slip:
// none of which the encoders see. The encoders count each wheel's rotation, quantised to ticks,
// including the part of a motion cut short by a bump. The footprint is checked against every wall
// along every command; a command that would touch a wall stops at the last free position and is
// recorded, never silently passed through.
class SimulatedVehicle : public robot::Vehicle {
 public:
  // Precondition: options.Check() is empty and the room is valid (ValidateRoom).
  SimulatedVehicle(const Room& room, const SimulatedVehicleOptions& options);

  robot::MotionStatus MoveForward(double distance_cm) override;
  robot::MotionStatus Turn(double angle_rad) override;
  robot::WheelTicks Odometry() const override;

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
  // wall and recording the contact. Returns the fraction of the motion done.
  double Follow(int command, int steps, const std::function<geometry::Pose2(double)>& pose_at);
  // The wheels' rotations (ticks, not quantised) for encoder targets, with the stop errors.
  std::pair<double, double> Rotations(std::int64_t left_target, std::int64_t right_target);

  Room room_;
  std::vector<std::vector<Eigen::Vector2d>> obstacles_;  // RoomObstacles(room_): furniture, open leaves
  SimulatedVehicleOptions options_;
  std::mt19937 rng_;
  geometry::Pose2 room_from_vcs_;
  geometry::Pose2 room_from_gcs_;
  double left_rotation_ticks_ = 0.0, right_rotation_ticks_ = 0.0;  // each wheel's rotation so far
  std::vector<CollisionEvent> collisions_;
  int commands_ = 0;
};

// The vehicle a person puts back at the start between trials (the drift calibration run): each
// placement a new simulated vehicle, emplaced in `current` (in place, so the cameras that follow
// it keep following it); this forwards to whichever stands there now. `current` must hold one
// whenever the robot moves.
class PlacedVehicle : public robot::Vehicle {
 public:
  explicit PlacedVehicle(std::optional<SimulatedVehicle>& current) : current_(current) {}
  robot::MotionStatus MoveForward(double distance_cm) override { return current_->MoveForward(distance_cm); }
  robot::MotionStatus Turn(double angle_rad) override { return current_->Turn(angle_rad); }
  robot::WheelTicks Odometry() const override { return current_->Odometry(); }

 private:
  std::optional<SimulatedVehicle>& current_;
};

}  // namespace omnihouse::sim
