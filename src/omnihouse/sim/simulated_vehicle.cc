// SPDX-License-Identifier: MIT
#include "omnihouse/sim/simulated_vehicle.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "omnihouse/geometry/polygon.h"

namespace omnihouse::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

}  // namespace

std::string SimulatedVehicleOptions::Check() const {
  if (std::string e = hardware.Check(); !e.empty()) return e;
  if (!(collision_step_cm > 0)) return "collision_step_cm must be positive";
  return {};
}

SimulatedVehicle::SimulatedVehicle(const Room& room, const SimulatedVehicleOptions& options)
    : room_(room), obstacles_(RoomObstacles(room, kRobotHeightCm)), options_(options), rng_(options.seed) {
  room_from_vcs_ = geometry::GcsFromVehicle(room.start.x_cm, room.start.y_cm, room.start.heading_rad);
  room_from_gcs_ = room_from_vcs_;
}

robot::WheelTicks SimulatedVehicle::Odometry() const {
  return {static_cast<std::int64_t>(std::floor(left_rotation_ticks_)),
          static_cast<std::int64_t>(std::floor(right_rotation_ticks_))};
}

double SimulatedVehicle::Gaussian(double sigma) {
  if (!options_.slip || sigma == 0.0) return 0.0;
  // Box-Muller over mt19937's raw output, so that a seed gives the same motion on any library.
  const double u1 = (static_cast<double>(rng_()) + 1.0) / 4294967297.0;
  const double u2 = static_cast<double>(rng_()) / 4294967296.0;
  return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

bool SimulatedVehicle::Touches(const geometry::Pose2& room_from_vcs, int* wall) const {
  const VehicleHardware& v = options_.hardware;
  const auto shape = geometry::OrientedRectangle(room_from_vcs.translation, geometry::HeadingRad(room_from_vcs),
                                                 v.body_length_cm, v.body_width_cm);
  const geometry::Clearance c = geometry::ShapeClearance(shape, room_.corners);
  *wall = c.nearest_edge;
  // The mopboard's face stands proud of the wall: the body touches it first.
  if (!c.inside || c.distance <= room_.mopboard_depth_cm) return true;
  // Furniture (room/2): its footprint, or its legs when the robot fits under it; open door leaves.
  const geometry::Pose2 vcs_from_room = room_from_vcs.Inverse();
  const Eigen::Vector2d half_body(0.5 * v.body_width_cm, 0.5 * v.body_length_cm);
  for (const auto& obstacle : obstacles_)
    for (size_t i = 0; i < obstacle.size(); ++i)
      if (geometry::RectangleSegmentClearance(half_body, vcs_from_room(obstacle[i]),
                                              vcs_from_room(obstacle[(i + 1) % obstacle.size()])) <= 0.0) {
        *wall = -1;  // furniture or a door's leaf, not a wall
        return true;
      }
  return false;
}

std::pair<double, double> SimulatedVehicle::Rotations(std::int64_t left_target, std::int64_t right_target) {
  const VehicleHardware& v = options_.hardware;
  const double ticks_per_cm = v.encoder_ticks_per_rev / (std::numbers::pi * v.wheel_diameter_cm);
  const double left = static_cast<double>(left_target) + Gaussian(v.stop_error_cm) * ticks_per_cm;
  const double right = static_cast<double>(right_target) + Gaussian(v.stop_error_cm) * ticks_per_cm;
  return {left, right};
}

robot::MotionStatus SimulatedVehicle::MoveForward(double distance_cm) {
  const int command = commands_++;
  const VehicleHardware& v = options_.hardware;
  const double cm_per_tick = std::numbers::pi * v.wheel_diameter_cm / v.encoder_ticks_per_rev;
  const auto target = static_cast<std::int64_t>(std::llround(std::max(0.0, distance_cm) / cm_per_tick));
  const auto [left, right] = Rotations(target, target);
  // What the wheels really roll, and the body with them: the true radii, then the floor's slip.
  const double left_cm = left * cm_per_tick * (1.0 + v.left_wheel_radius_error);
  const double right_cm = right * cm_per_tick * (1.0 + v.right_wheel_radius_error);
  const double travelled = 0.5 * (left_cm + right_cm) * (1.0 + Gaussian(v.slip.distance_fraction));
  const double curvature =
      travelled > 0 ? (right_cm - left_cm) / (v.wheel_base_cm * (1.0 + v.wheel_base_error)) / travelled : 0.0;
  const double heading_slip =
      Gaussian(v.slip.heading_deg_per_sqrt_m * kDegToRad * std::sqrt(std::max(travelled, 0.0) / 100.0));
  const geometry::Pose2 from = room_from_vcs_;
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(travelled) / options_.collision_step_cm)));
  const double done = Follow(command, steps, [&](double t) {
    const double s = travelled * t;
    // The arc of the wheels' difference, bent further by the unit's drift (3.34) along its slope.
    const double dtheta = curvature * s + std::atan(v.drift.Slope(s)) + heading_slip * t;
    return geometry::AdvanceVehicle(from, s, 0.5 * curvature * s * s + v.drift.DeviationCm(s), dtheta);
  });
  left_rotation_ticks_ += done * left;
  right_rotation_ticks_ += done * right;
  return {done < 1.0};
}

robot::MotionStatus SimulatedVehicle::Turn(double angle_rad) {
  const int command = commands_++;
  const VehicleHardware& v = options_.hardware;
  const double cm_per_tick = std::numbers::pi * v.wheel_diameter_cm / v.encoder_ticks_per_rev;
  // Each wheel rolls the arc of half the nominal wheel base, opposite ways.
  const auto arc = static_cast<std::int64_t>(std::llround(0.5 * angle_rad * v.wheel_base_cm / cm_per_tick));
  const auto [left, right] = Rotations(-arc, arc);
  const double left_cm = left * cm_per_tick * (1.0 + v.left_wheel_radius_error);
  const double right_cm = right * cm_per_tick * (1.0 + v.right_wheel_radius_error);
  const double turned = (right_cm - left_cm) / (v.wheel_base_cm * (1.0 + v.wheel_base_error)) *
                            (1.0 + Gaussian(v.slip.turn_fraction)) +
                        Gaussian(v.slip.turn_deg * kDegToRad);
  const double shift = 0.5 * (left_cm + right_cm);
  const geometry::Pose2 from = room_from_vcs_;
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(turned) / (2.0 * kDegToRad))));
  const double done =
      Follow(command, steps, [&](double t) { return geometry::AdvanceVehicle(from, shift * t, 0.0, turned * t); });
  left_rotation_ticks_ += done * left;
  right_rotation_ticks_ += done * right;
  return {done < 1.0};
}

double SimulatedVehicle::Follow(int command, int steps, const std::function<geometry::Pose2(double)>& pose_at) {
  for (int k = 1; k <= steps; ++k) {
    const geometry::Pose2 next = pose_at(static_cast<double>(k) / steps);
    int wall = -1;
    if (Touches(next, &wall)) {
      collisions_.push_back({command, room_from_vcs_, wall});
      return static_cast<double>(k - 1) / steps;
    }
    room_from_vcs_ = next;
  }
  return 1.0;
}

}  // namespace omnihouse::sim
