// SPDX-License-Identifier: MIT
#include "omnihouse/odometry/wheel_odometry.h"

#include <cmath>
#include <numbers>

namespace omnihouse::odometry {

std::string WheelModel::Check() const {
  if (!(std::isfinite(wheel_diameter_cm) && wheel_diameter_cm > 0)) return "wheel_diameter must be positive";
  if (!(std::isfinite(wheel_base_cm) && wheel_base_cm > 0)) return "wheel_base must be positive";
  if (ticks_per_rev < 1) return "encoder_ticks_per_rev must be >= 1";
  if (!(distance_scale > 0.5 && distance_scale < 2)) return "distance_scale must be in (0.5, 2)";
  return {};
}

std::string OdometerNoise::Check() const {
  auto in = [](double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; };
  if (!in(distance_fraction, 0, 0.5)) return "distance_fraction must be in [0, 0.5]";
  if (!(in(distance_floor_cm, 0, 100) && distance_floor_cm > 0)) return "distance_floor must be in (0, 100] cm";
  if (!in(heading_deg_per_sqrt_m, 0, 30)) return "heading_deg_per_sqrt_m must be in [0, 30]";
  if (!in(turn_fraction, 0, 0.5)) return "turn_fraction must be in [0, 0.5]";
  if (!(in(turn_deg, 0, 30) && turn_deg > 0)) return "turn_deg must be in (0, 30]";
  if (!(in(distance_scale_sigma, 0, 0.5) && distance_scale_sigma < 0.5)) return "distance_scale_sigma must be in [0, 0.5)";
  return {};
}

double WheelModel::DistanceCm(std::int64_t ticks) const {
  return static_cast<double>(ticks) * std::numbers::pi * wheel_diameter_cm * distance_scale / ticks_per_rev;
}

std::int64_t WheelModel::Ticks(double distance_cm) const {
  return std::llround(distance_cm * ticks_per_rev / (std::numbers::pi * wheel_diameter_cm * distance_scale));
}

geometry::Pose2 MeasuredMotion(std::int64_t left_ticks, std::int64_t right_ticks, const WheelModel& model) {
  const double l = model.DistanceCm(left_ticks), r = model.DistanceCm(right_ticks);
  const double s = 0.5 * (l + r), dtheta = (r - l) / model.wheel_base_cm;
  // The chord of the arc: forward s sinc(dtheta), left s (1 - cos dtheta) / dtheta.
  double forward = s, left = 0.5 * s * dtheta;
  if (std::abs(dtheta) > 1e-6) {
    forward = s * std::sin(dtheta) / dtheta;
    left = s * (1.0 - std::cos(dtheta)) / dtheta;
  }
  return geometry::AdvanceVehicle(geometry::Pose2::Identity(), forward, left, dtheta);
}

CycleMotion CorrectedCycleMotion(const CycleTicks& t, const Odometer& odometer) {
  const WheelModel& model = odometer.wheels;
  const DriftCurve& drift = odometer.drift;
  const geometry::Pose2 adjust = MeasuredMotion(t.adjust_left, t.adjust_right, model);
  const geometry::Pose2 forward = MeasuredMotion(t.forward_left, t.forward_right, model);
  const geometry::Pose2 turn = MeasuredMotion(t.turn_left, t.turn_right, model);
  CycleMotion out;
  out.forward_cm = 0.5 * (model.DistanceCm(t.forward_left) + model.DistanceCm(t.forward_right));
  geometry::Pose2 straight = forward;
  if (out.forward_cm > 0) {
    // (3.35)-(3.36): the deviation the encoders cannot see, for the measured length, added at the
    // end of the measured move (its sideways offset and turn beyond the straight line).
    const geometry::Pose2 bend = CorrectedPose(geometry::Pose2::Identity(), out.forward_cm, drift);
    const geometry::Pose2 plain = geometry::AdvanceVehicle(geometry::Pose2::Identity(), out.forward_cm, 0.0, 0.0);
    straight = forward * (plain.Inverse() * bend);
  }
  out.relative = adjust * straight * turn;
  out.measured = adjust * forward * turn;
  out.turned_rad = std::abs(adjust.rotation_rad) + std::abs(turn.rotation_rad);
  return out;
}

}  // namespace omnihouse::odometry
