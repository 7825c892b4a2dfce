// SPDX-License-Identifier: MIT
#include "omnihouse/sim/hardware.h"

#include <cmath>
#include <numbers>
#include <random>

namespace omnihouse::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A rotation by angle_rad about the horizontal axis perpendicular to the direction azimuth_rad, so
// that the vertical leans toward that direction.
Eigen::Matrix3d Lean(double angle_rad, double azimuth_rad) {
  const Eigen::Vector3d axis(-std::sin(azimuth_rad), std::cos(azimuth_rad), 0.0);
  return Eigen::AngleAxisd(angle_rad, axis).toRotationMatrix();
}

std::string CheckCamera(const CameraHardware& c, const char* name) {
  const std::string where = std::string(name) + " camera: ";
  if (const std::string e = c.TrueMirror().Check(); !e.empty()) return where + "mirror: " + e;
  if (!kFocalHeightRangeCm.Contains(c.focal_height_cm)) return where + "focal_height must be in (0, 300] cm";
  if (!kTiltRangeDeg.Contains(c.tilt_deg)) return where + "tilt must be in [0, 5] degrees";
  if (!std::isfinite(c.tilt_azimuth_deg)) return where + "tilt azimuth must be finite";
  if (!kYawRangeDeg.Contains(c.yaw_deg)) return where + "yaw must be in [-10, 10] degrees";
  if (!c.decentring_px.allFinite() || c.decentring_px.norm() > 20) return where + "decentring must be within 20 px";
  if (!kVignettingRange.Contains(c.vignetting)) return where + "vignetting must be in [0, 0.8]";
  for (int i = 0; i < 3; ++i)
    if (!kChannelGainRange.Contains(c.channel_gain[i])) return where + "channel gains must be in [0.5, 2]";
  return {};
}

// A uniform draw in [-1, 1] from mt19937_64's raw output (the same on every library).
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double Symmetric() { return 2.0 * Unit() - 1.0; }
  double Unit() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 rng_;
};

}  // namespace

camera::MirrorOptions CameraHardware::TrueMirror() const {
  camera::MirrorOptions m = mirror;
  m.center_px = Eigen::Vector2d((m.width_px - 1) / 2.0, (m.height_px - 1) / 2.0) + decentring_px;
  return m;
}

Eigen::Isometry3d Hardware::LocalFromCcs(camera::CameraId id) const {
  const CameraHardware& c = camera(id);
  Eigen::Matrix3d mount = Eigen::Matrix3d::Identity();
  if (c.mount == camera::Mount::kInverted) mount.diagonal() << -1, 1, -1;
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(c.yaw_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d tilt = Lean(c.tilt_deg * kDeg, c.tilt_azimuth_deg * kDeg);
  const Eigen::Matrix3d mast = Lean(mast_tilt_deg * kDeg, mast_tilt_azimuth_deg * kDeg);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = mast * yaw * tilt * mount;
  t.translation() = mast * Eigen::Vector3d(0, 0, c.focal_height_cm);
  return t;
}

std::string Hardware::Check() const {
  if (std::string e = CheckCamera(lower, "lower"); !e.empty()) return e;
  if (std::string e = CheckCamera(upper, "upper"); !e.empty()) return e;
  if (!(upper.focal_height_cm > lower.focal_height_cm)) return "upper camera focal_height must be above the lower one";
  if (!kTiltRangeDeg.Contains(mast_tilt_deg)) return "mast tilt must be in [0, 5] degrees";
  if (!std::isfinite(mast_tilt_azimuth_deg)) return "mast tilt azimuth must be finite";
  if (!kLBiasRangeCm.Contains(l_bias_cm)) return "l_bias must be in [-50, 50] cm";
  return vehicle.Check();
}

std::string VehicleHardware::Check() const {
  const VehicleHardware& v = *this;
  for (const double c : v.drift.coeffs)
    if (!std::isfinite(c)) return "vehicle drift coefficients must be finite";
  for (const double d : {30.0, 90.0, 150.0})
    if (!(std::abs(v.drift.DeviationCm(d)) <= 0.5 * d)) return "vehicle drift must stay within half the distance driven";
  if (!kWheelDiameterRangeCm.Contains(v.wheel_diameter_cm)) return "vehicle wheel_diameter must be in [5, 100] cm";
  if (!kWheelBaseRangeCm.Contains(v.wheel_base_cm)) return "vehicle wheel_base must be in [10, 200] cm";
  for (const double e : {v.left_wheel_radius_error, v.right_wheel_radius_error, v.wheel_base_error})
    if (!kWheelErrorRange.Contains(e)) return "vehicle wheel errors must be in [-0.05, 0.05]";
  if (!kEncoderTicksRange.Contains(v.encoder_ticks_per_rev)) return "vehicle encoder_ticks_per_rev must be in [100, 10000000]";
  if (!kStopErrorRangeCm.Contains(v.stop_error_cm)) return "vehicle stop_error must be in [0, 9.99] cm";
  const SlipModel& s = v.slip;
  for (const double x : {s.distance_fraction, s.heading_deg_per_sqrt_m, s.turn_fraction, s.turn_deg})
    if (!kSlipSigmaRange.Contains(x)) return "vehicle slip sigmas must be in [0, 99]";
  if (!(kBodyRangeCm.Contains(v.body_length_cm) && kBodyRangeCm.Contains(v.body_width_cm)))
    return "vehicle body length and width must be in [1, 999] cm";
  return {};
}

Hardware IdealHardware() {
  Hardware h;
  h.name = "ideal";
  h.lower.focal_height_cm = 35.0;
  h.lower.mount = camera::Mount::kUpright;
  h.upper.focal_height_cm = 55.0;
  h.upper.mount = camera::Mount::kInverted;
  h.vehicle.drift = odometry::ThesisDriftCurve();
  h.vehicle.stop_error_cm = 0.0;
  return h;
}

std::string HardwareDrawOptions::Check() const {
  for (const double x : {mirror_ab_fraction, lens_focal_fraction, focal_height_cm, l_bias_cm, tilt_deg, decentring_px, yaw_deg,
                         mast_tilt_deg, drift_cm_at_150, wheel_radius_fraction, wheel_base_fraction, channel_gain_fraction})
    if (!(x >= 0 && std::isfinite(x))) return "every spread must be a finite number >= 0";
  if (!(slip_scale_min >= 0 && slip_scale_max >= slip_scale_min && std::isfinite(slip_scale_max)))
    return "need 0 <= slip_scale_min <= slip_scale_max";
  if (!(vignetting_min >= 0 && vignetting_max >= vignetting_min && vignetting_max <= kVignettingRange.hi))
    return "need 0 <= vignetting_min <= vignetting_max <= 0.8";
  if (!(channel_gain_fraction < 0.5)) return "channel_gain_fraction must be below 0.5";
  return {};
}

Hardware DrawHardware(std::uint64_t seed, const HardwareDrawOptions& o) {
  Draw draw(seed * 0x9E3779B97F4A7C15ull + 0x5EED);
  Hardware h = IdealHardware();
  h.name = "unit-" + std::to_string(seed);
  for (CameraHardware* c : {&h.lower, &h.upper}) {
    camera::MirrorOptions& m = c->mirror;
    m.a_cm *= 1.0 + o.mirror_ab_fraction * draw.Symmetric();
    m.b_cm *= 1.0 + o.mirror_ab_fraction * draw.Symmetric();
    m.c_cm = std::hypot(m.a_cm, m.b_cm);
    m.focal_px *= 1.0 + o.lens_focal_fraction * draw.Symmetric();
    c->focal_height_cm += o.focal_height_cm * draw.Symmetric();
    c->tilt_deg = o.tilt_deg * draw.Unit();
    c->tilt_azimuth_deg = 360.0 * draw.Unit();
    const double r = o.decentring_px * draw.Unit(), phi = 2 * std::numbers::pi * draw.Unit();
    c->decentring_px = Eigen::Vector2d(r * std::cos(phi), r * std::sin(phi));
    c->yaw_deg = o.yaw_deg * draw.Symmetric();
  }
  h.l_bias_cm += o.l_bias_cm * draw.Symmetric();
  h.mast_tilt_deg = o.mast_tilt_deg * draw.Unit();
  h.mast_tilt_azimuth_deg = 360.0 * draw.Unit();
  VehicleHardware& v = h.vehicle;
  // d_y(D) = d150 (alpha u + beta u^2 + gamma u^3), u = D / 150 cm, alpha + beta + gamma = 1: a
  // smooth curve through the origin of either sign, not (3.32).
  const double d150 = o.drift_cm_at_150 * draw.Symmetric();
  const double alpha = 0.3 * draw.Symmetric(), gamma = 0.8 * draw.Symmetric(), beta = 1.0 - alpha - gamma;
  v.drift.coeffs = {0.0, d150 * alpha / 150.0, d150 * beta / (150.0 * 150.0), d150 * gamma / (150.0 * 150.0 * 150.0)};
  v.left_wheel_radius_error = o.wheel_radius_fraction * draw.Symmetric();
  v.right_wheel_radius_error = o.wheel_radius_fraction * draw.Symmetric();
  v.wheel_base_error = o.wheel_base_fraction * draw.Symmetric();
  v.stop_error_cm = 0.05;
  const double scale = o.slip_scale_min + (o.slip_scale_max - o.slip_scale_min) * draw.Unit();
  v.slip.distance_fraction *= scale;
  v.slip.heading_deg_per_sqrt_m *= scale;
  v.slip.turn_fraction *= scale;
  v.slip.turn_deg *= scale;
  // Drawn last, so that the units drawn before the sensor model existed stay as they were.
  for (CameraHardware* c : {&h.lower, &h.upper}) {
    c->vignetting = o.vignetting_min + (o.vignetting_max - o.vignetting_min) * draw.Unit();
    for (int i = 0; i < 3; ++i) c->channel_gain[i] = 1.0 + o.channel_gain_fraction * draw.Symmetric();
  }
  return h;
}

bool MakePerfect(std::string_view part, Hardware* h) {
  const Hardware ideal = IdealHardware();
  VehicleHardware& v = h->vehicle;
  for (const auto& [c, i] : {std::pair{&h->lower, &ideal.lower}, std::pair{&h->upper, &ideal.upper}}) {
    if (part == "mirrors") c->mirror = i->mirror;
    else if (part == "heights") c->focal_height_cm = i->focal_height_cm;
    else if (part == "tilt") c->tilt_deg = 0.0;
    else if (part == "yaw") c->yaw_deg = 0.0;
    else if (part == "decentring") c->decentring_px = Eigen::Vector2d::Zero();
    else if (part == "sensor") {
      c->vignetting = i->vignetting;
      c->channel_gain = i->channel_gain;
    }
  }
  if (part == "mast") h->mast_tilt_deg = 0.0;
  else if (part == "l_bias") h->l_bias_cm = ideal.l_bias_cm;
  else if (part == "wheels") v.left_wheel_radius_error = v.right_wheel_radius_error = v.wheel_base_error = 0.0;
  else if (part == "drift") v.drift = odometry::DriftCurve{};
  else if (part == "slip") {
    v.slip = SlipModel{0, 0, 0, 0};
    v.stop_error_cm = 0.0;
  } else if (part != "mirrors" && part != "heights" && part != "tilt" && part != "yaw" && part != "decentring" &&
             part != "sensor") {
    return false;
  }
  return true;
}

Hardware DefaultHardware() {
  Hardware h = DrawHardware(1);
  h.name = "default";
  return h;
}

}  // namespace omnihouse::sim
