// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "omnihouse/camera/radial.h"

namespace omnihouse::camera {

// A perspective camera behind a hyperboloidal mirror in the single-viewpoint configuration
// (§3.1.2). The mirror R^2/a^2 - Z'^2/b^2 = -1 (Z' from the hyperboloid's centre) has its
// inner focus O_m, the single viewpoint, at the origin of the CCS, and the camera's pinhole at
// the outer focus (0, 0, -2c). The CCS is right-handed: X along image x, Y along image y, Z from
// the camera towards the mirror. The image centre therefore sees elevation -90 degrees (the
// camera itself) and the image radius grows with elevation up to the mirror's rim.
struct MirrorOptions {
  double a_cm = 2.8;    // hyperboloid semi-axis a, > 0
  double b_cm = 2.3;    // hyperboloid semi-axis b, > 0
  double c_cm = 3.6235341863986874;  // focal half-distance, must equal sqrt(a^2 + b^2)
  double focal_px = 401.0;          // lens focal length in pixels, > 0
  double rim_radius_cm = 4.62;      // radius of the mirror's rim; sets the highest elevation seen
  // Rays steeper than this are hidden by the camera and its mount (the blind centre disc).
  double min_elevation_deg = -65.0;
  Eigen::Vector2d center_px{319.5, 239.5};  // where the mirror axis meets the image
  int width_px = 640;
  int height_px = 480;

  // An empty string when valid, otherwise the first violated constraint (cross-field ones too:
  // c = sqrt(a^2 + b^2), the rim inside the image, min elevation below the rim's).
  std::string Check() const;
};

class HyperboloidalMirror {
 public:
  // Precondition: options.Check() is empty.
  explicit HyperboloidalMirror(const MirrorOptions& options);

  const MirrorOptions& options() const { return options_; }
  // The elevation range [min, max] in radians: min from the options, max from the rim.
  double min_elevation_rad() const { return min_elevation_rad_; }
  double max_elevation_rad() const { return max_elevation_rad_; }
  // Image radius of the rim and of the blind centre disc, px.
  double rim_radius_px() const { return rim_radius_px_; }
  double inner_radius_px() const { return inner_radius_px_; }

  // Distance t from the focus to the mirror along the ray of elevation rho: t = a^2 / (b - c sin rho).
  // nullopt when the ray leaves through the mirror's open end (sin rho >= b / c).
  std::optional<double> MirrorDistance(double elevation_rad) const;
  // Image radius (px) of a ray of elevation rho, through the mirror point (3.10)-(3.11).
  std::optional<double> RadiusOfElevation(double elevation_rad) const;

  // (3.10)-(3.11): a point in the CCS (cm) or a ray to its pixel; nullopt outside the field of
  // view and for any NaN or infinite coordinate or angle. A finite azimuth of any size is taken
  // modulo 2 pi (as std::cos/std::sin reduce it), so Ray{1e300, rho} is an ordinary ray.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& p_in_ccs) const;
  std::optional<Eigen::Vector2d> Project(const Ray& ray) const;
  // (3.3)-(3.9): a pixel to its incoming ray, by intersecting the pinhole ray with the mirror
  // and reflecting it through the focus; nullopt for pixels outside the field of view.
  std::optional<Ray> Unproject(const Eigen::Vector2d& pixel) const;

  // The mirror point (CCS, cm) that the pixel sees and its outward unit normal, for renderers.
  struct SurfaceHit {
    Eigen::Vector3d point;
    Eigen::Vector3d normal;
  };
  std::optional<SurfaceHit> IntersectPixelRay(const Eigen::Vector2d& pixel) const;

 private:
  MirrorOptions options_;
  double min_elevation_rad_ = 0.0;
  double max_elevation_rad_ = 0.0;
  double rim_radius_px_ = 0.0;
  double inner_radius_px_ = 0.0;
};

// (3.12)-(3.13): the position of the focal point O_m along the mirror axis relative to a reference
// point O_w on it, from two landmarks L1 (D1, H1) and L2 (D2, H2) seen at one pixel (on one ray
// through O_m): D = distance from the axis, H = coordinate along the CCS's Z measured from O_w, cm
// (height above O_w for an upright camera; for an inverted one Z points down). The result is O_m's
// coordinate on that same axis, signed. nullopt if D1 == D2 or any input is not finite.
std::optional<double> FocalPointHeight(double d1_cm, double h1_cm, double d2_cm, double h2_cm);

}  // namespace omnihouse::camera
