// SPDX-License-Identifier: MIT
#include "omnihouse/sim/simulated_vehicle.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "omnihouse/geometry/polygon.h"

namespace omnihouse::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// d_y'(D): the slope of the drift curve, so the heading at the end of a bent move.
double DriftSlope(const odometry::DriftCurve& c, double d) {
  return c.coeffs[1] + 2 * c.coeffs[2] * d + 3 * c.coeffs[3] * d * d;
}

}  // namespace

std::string SimulatedVehicleOptions::Check() const {
  if (!(distance_slip_fraction >= 0 && heading_slip_deg_per_sqrt_m >= 0 && turn_slip_fraction >= 0 &&
        turn_slip_deg >= 0))
    return "slip sigmas must be >= 0";
  if (!(collision_step_cm > 0)) return "collision_step_cm must be positive";
  if (!(footprint.length_cm > 0 && footprint.width_cm > 0)) return "footprint length and width must be positive";
  for (double c : drift.coeffs)
    if (!std::isfinite(c)) return "drift coefficients must be finite";
  return {};
}

SimulatedVehicle::SimulatedVehicle(const Room& room, const SimulatedVehicleOptions& options)
    : room_(room), options_(options), rng_(options.seed) {
  room_from_vcs_ = geometry::GcsFromVehicle(room.start.x_cm, room.start.y_cm, room.start.heading_rad);
  room_from_gcs_ = room_from_vcs_;
  odometry_ = geometry::Pose2::Identity();
}

double SimulatedVehicle::Gaussian(double sigma) {
  if (!options_.slip || sigma == 0.0) return 0.0;
  // Box-Muller over mt19937's raw output, so that a seed gives the same motion on any library.
  const double u1 = (static_cast<double>(rng_()) + 1.0) / 4294967297.0;
  const double u2 = static_cast<double>(rng_()) / 4294967296.0;
  return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

bool SimulatedVehicle::Touches(const geometry::Pose2& room_from_vcs, int* wall) const {
  const auto shape = geometry::OrientedRectangle(room_from_vcs.translation, geometry::HeadingRad(room_from_vcs),
                                                 options_.footprint.length_cm, options_.footprint.width_cm);
  const geometry::Clearance c = geometry::ShapeClearance(shape, room_.corners);
  *wall = c.nearest_edge;
  return !c.inside || c.distance <= 0.0;
}

robot::MotionStatus SimulatedVehicle::MoveForward(double distance_cm) {
  const int command = commands_++;
  distance_cm = std::max(0.0, distance_cm);
  odometry_ = geometry::AdvanceVehicle(odometry_, distance_cm, 0.0, 0.0);  // the odometer knows the command only

  // The true move (3.34): longer or shorter by slip, bent leftward along d_y, ending along its slope.
  const double travelled = distance_cm * (1.0 + Gaussian(options_.distance_slip_fraction));
  const double heading_slip =
      Gaussian(options_.heading_slip_deg_per_sqrt_m * kDegToRad * std::sqrt(distance_cm / 100.0));
  const geometry::Pose2 from = room_from_vcs_;
  const int steps = std::max(1, static_cast<int>(std::ceil(travelled / options_.collision_step_cm)));
  return Follow(command, steps, [&](double t) {
    const double s = travelled * t;
    const double dtheta = std::atan(DriftSlope(options_.drift, s)) + heading_slip * t;
    return geometry::AdvanceVehicle(from, s, options_.drift.DeviationCm(s), dtheta);
  });
}

robot::MotionStatus SimulatedVehicle::Turn(double angle_rad) {
  const int command = commands_++;
  odometry_ = geometry::AdvanceVehicle(odometry_, 0.0, 0.0, angle_rad);
  const double turned =
      angle_rad * (1.0 + Gaussian(options_.turn_slip_fraction)) + Gaussian(options_.turn_slip_deg * kDegToRad);
  const geometry::Pose2 from = room_from_vcs_;
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(turned) / (2.0 * kDegToRad))));
  return Follow(command, steps, [&](double t) { return geometry::AdvanceVehicle(from, 0.0, 0.0, turned * t); });
}

robot::MotionStatus SimulatedVehicle::Follow(int command, int steps,
                                             const std::function<geometry::Pose2(double)>& pose_at) {
  for (int k = 1; k <= steps; ++k) {
    const geometry::Pose2 next = pose_at(static_cast<double>(k) / steps);
    int wall = -1;
    if (Touches(next, &wall)) {
      collisions_.push_back({command, room_from_vcs_, wall});
      return {true};
    }
    room_from_vcs_ = next;
  }
  return {false};
}

}  // namespace omnihouse::sim
