// SPDX-License-Identifier: MIT
#include "omnihouse/camera/mirror.h"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace omnihouse::camera {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Radius of the mirror point hit along elevation rho: a^2 cos rho / (b - c sin rho), increasing in rho.
double MirrorRadiusAt(const MirrorOptions& o, double rho) {
  return o.a_cm * o.a_cm * std::cos(rho) / (o.b_cm - o.c_cm * std::sin(rho));
}

}  // namespace

std::string MirrorOptions::Check() const {
  if (!(std::isfinite(a_cm) && a_cm > 0.0)) return "a must be a positive number of cm";
  if (!(std::isfinite(b_cm) && b_cm > 0.0)) return "b must be a positive number of cm";
  if (!(std::isfinite(c_cm) && std::abs(c_cm - std::hypot(a_cm, b_cm)) <= 1e-6 * std::hypot(a_cm, b_cm)))
    return "c must equal sqrt(a^2 + b^2) (hyperboloid foci)";
  if (!(std::isfinite(focal_px) && focal_px > 0.0)) return "focal_px must be positive";
  if (!(std::isfinite(rim_radius_cm) && rim_radius_cm > 0.0)) return "rim_radius must be positive";
  if (!(width_px > 0 && height_px > 0)) return "image width and height must be positive";
  if (!center_px.allFinite()) return "image centre must be finite";
  if (!(std::isfinite(min_elevation_deg) && min_elevation_deg > -90.0))
    return "min_elevation must be above -90 degrees";
  // Cross-field: the rim elevation, found the same way the mirror does.
  const double asymptote = std::asin(b_cm / c_cm);
  if (MirrorRadiusAt(*this, asymptote - 1e-9) < rim_radius_cm)
    return "rim_radius is too large: the rim lies beyond the mirror's asymptote";
  HyperboloidalMirror mirror(*this);
  if (!(mirror.min_elevation_rad() < mirror.max_elevation_rad()))
    return "min_elevation must be below the elevation of the mirror's rim";
  const double r = mirror.rim_radius_px();
  if (center_px.x() - r < -0.5 || center_px.x() + r > width_px - 0.5 || center_px.y() - r < -0.5 ||
      center_px.y() + r > height_px - 0.5)
    return "the mirror's rim circle must lie inside the image";
  return {};
}

HyperboloidalMirror::HyperboloidalMirror(const MirrorOptions& options) : options_(options) {
  min_elevation_rad_ = options.min_elevation_deg * kDegToRad;
  // The rim's elevation: MirrorRadiusAt is increasing, so bisect it against the rim radius.
  double lo = -std::numbers::pi / 2, hi = std::asin(options.b_cm / options.c_cm);
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    (MirrorRadiusAt(options, mid) < options.rim_radius_cm ? lo : hi) = mid;
  }
  max_elevation_rad_ = 0.5 * (lo + hi);
  rim_radius_px_ = RadiusOfElevation(max_elevation_rad_).value_or(0.0);
  inner_radius_px_ = RadiusOfElevation(min_elevation_rad_).value_or(0.0);
}

std::optional<double> HyperboloidalMirror::MirrorDistance(double elevation_rad) const {
  const double denominator = options_.b_cm - options_.c_cm * std::sin(elevation_rad);
  if (!(denominator > 0.0)) return std::nullopt;
  return options_.a_cm * options_.a_cm / denominator;
}

std::optional<double> HyperboloidalMirror::RadiusOfElevation(double elevation_rad) const {
  const auto t = MirrorDistance(elevation_rad);
  if (!t) return std::nullopt;
  // The pinhole at (0, 0, -2c) sees the mirror point (t cos rho, t sin rho) at this radius.
  return options_.focal_px * *t * std::cos(elevation_rad) / (*t * std::sin(elevation_rad) + 2.0 * options_.c_cm);
}

std::optional<Eigen::Vector2d> HyperboloidalMirror::Project(const Ray& ray) const {
  // A NaN or infinite angle is no ray: std::cos/std::sin of it would put NaN in the pixel.
  if (!std::isfinite(ray.azimuth_rad) || !std::isfinite(ray.elevation_rad)) return std::nullopt;
  // Tiny tolerances keep rays built from the range's own ends inside it.
  if (ray.elevation_rad < min_elevation_rad_ - 1e-12 || ray.elevation_rad > max_elevation_rad_ + 1e-12)
    return std::nullopt;
  const auto r = RadiusOfElevation(ray.elevation_rad);
  if (!r) return std::nullopt;
  return options_.center_px + *r * Eigen::Vector2d(std::cos(ray.azimuth_rad), std::sin(ray.azimuth_rad));
}

// (3.10)-(3.11) in the focus-centred CCS: the point's ray fixes the mirror point, the pinhole the pixel.
std::optional<Eigen::Vector2d> HyperboloidalMirror::Project(const Eigen::Vector3d& p_in_ccs) const {
  const double horizontal = std::hypot(p_in_ccs.x(), p_in_ccs.y());
  if (!p_in_ccs.allFinite() || (horizontal == 0.0 && p_in_ccs.z() == 0.0)) return std::nullopt;
  return Project(Ray{std::atan2(p_in_ccs.y(), p_in_ccs.x()), std::atan2(p_in_ccs.z(), horizontal)});
}

std::optional<HyperboloidalMirror::SurfaceHit> HyperboloidalMirror::IntersectPixelRay(
    const Eigen::Vector2d& pixel) const {
  const MirrorOptions& o = options_;
  if (!pixel.allFinite()) return std::nullopt;
  // Pinhole ray O + s q with O = (0, 0, -2c), q = (du / f, dv / f, 1). On the mirror sheet
  // (Z + c)^2 / b^2 - R^2 / a^2 = 1 (Z + c >= b) this gives s = a^2 / (c - b sqrt(1 + |q_xy|^2)).
  const Eigen::Vector2d q_xy = (pixel - o.center_px) / o.focal_px;
  const double denominator = o.c_cm - o.b_cm * std::sqrt(1.0 + q_xy.squaredNorm());
  if (!(denominator > 0.0)) return std::nullopt;  // the pinhole ray passes the mirror's open end
  const double s = o.a_cm * o.a_cm / denominator;
  const Eigen::Vector3d point(s * q_xy.x(), s * q_xy.y(), s - 2.0 * o.c_cm);
  if (std::hypot(point.x(), point.y()) > o.rim_radius_cm * (1.0 + 1e-12)) return std::nullopt;
  // Outward normal: minus the gradient of (Z + c)^2 / b^2 - R^2 / a^2, facing the camera.
  const Eigen::Vector3d normal = Eigen::Vector3d(point.x() / (o.a_cm * o.a_cm), point.y() / (o.a_cm * o.a_cm),
                                                 -(point.z() + o.c_cm) / (o.b_cm * o.b_cm))
                                     .normalized();
  return SurfaceHit{point, normal};
}

// (3.3)-(3.9): the reflected ray leaves through the focus, so its direction is the mirror point's.
std::optional<Ray> HyperboloidalMirror::Unproject(const Eigen::Vector2d& pixel) const {
  const auto hit = IntersectPixelRay(pixel);
  if (!hit) return std::nullopt;
  const Eigen::Vector3d& m = hit->point;
  const Ray ray{std::atan2(m.y(), m.x()), std::atan2(m.z(), std::hypot(m.x(), m.y()))};
  if (ray.elevation_rad < min_elevation_rad_ - 1e-12 || ray.elevation_rad > max_elevation_rad_ + 1e-12)
    return std::nullopt;
  return ray;
}

// (3.13): OmOw = H1 - D1 (H2 - H1) / (D2 - D1).
std::optional<double> FocalPointHeight(double d1_cm, double h1_cm, double d2_cm, double h2_cm) {
  if (d2_cm == d1_cm || !std::isfinite(d1_cm + h1_cm + d2_cm + h2_cm)) return std::nullopt;
  return h1_cm - d1_cm * (h2_cm - h1_cm) / (d2_cm - d1_cm);
}

}  // namespace omnihouse::camera
