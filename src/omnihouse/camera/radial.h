// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace omnihouse::camera {

// An incoming light ray through a mirror's single viewpoint, in that camera's CCS: azimuth
// counter-clockwise from +X towards +Y, elevation above the X-Y plane. Radians.
struct Ray {
  double azimuth_rad = 0.0;
  double elevation_rad = 0.0;
};

// The unit direction of a ray in the CCS (azimuth from +X towards +Y, elevation towards +Z).
Eigen::Vector3d BearingFromRay(const Ray& ray);
// The ray of a point (or direction) in the CCS: azimuth atan2(Y, X), elevation atan2(Z, hypot(X, Y)).
Ray RayOfPoint(const Eigen::Vector3d& p);

// The radial stretching function r = f_r(rho) of (3.14): image radius in px from the image
// centre as a 5th-degree polynomial of the elevation rho. Stored over the scaled variable
// s = (rho - rho_center_rad) / rho_scale_rad, which keeps the least-squares problem well
// conditioned; ThesisCoefficients() gives a_0..a_5 over raw rho in radians as printed in (3.14).
struct RadialPolynomial {
  static constexpr int kDegree = 5;
  double rho_center_rad = 0.0;
  double rho_scale_rad = 1.0;  // > 0
  std::array<double, kDegree + 1> coeffs{};  // c_k of s^k

  // (3.14) evaluated at rho (radians); px.
  double Evaluate(double rho_rad) const;
  // d f_r / d rho, px per radian.
  double Derivative(double rho_rad) const;
  // The rho in [lo_rad, hi_rad] with f_r(rho) = r, if f_r is monotonic there and r is in range.
  std::optional<double> Inverse(double r_px, double lo_rad, double hi_rad) const;
  // a_0..a_5 of (3.14) over raw rho in radians (ill-conditioned by nature: for display only).
  std::array<double, kDegree + 1> ThesisCoefficients() const;
  // Templated evaluation for Ceres autodiff.
  template <typename T>
  T EvaluateT(const T& rho_rad, const T* coeffs_in) const {
    const T s = (rho_rad - T(rho_center_rad)) / T(rho_scale_rad);
    T r = coeffs_in[kDegree];
    for (int k = kDegree - 1; k >= 0; --k) r = r * s + coeffs_in[k];
    return r;
  }
};

// Brown's decentering (tangential) distortion (D. C. Brown, "Decentering distortion of lenses",
// Photogrammetric Engineering 1966; OpenCV's p1, p2) of a dimensionless image point q:
// q' = q + [2 p1 qx qy + p2 (|q|^2 + 2 qx^2), p1 (|q|^2 + 2 qy^2) + 2 p2 qx qy]. p = {p1, p2}.
template <typename T>
void DecenterPoint(const T* p, const T& qx, const T& qy, T* out) {
  const T r2 = qx * qx + qy * qy;
  out[0] = qx + T(2.0) * p[0] * qx * qy + p[1] * (r2 + T(2.0) * qx * qx);
  out[1] = qy + p[0] * (r2 + T(2.0) * qy * qy) + T(2.0) * p[1] * qx * qy;
}

// The q with DecenterPoint(p, q) = q_distorted, by Newton's method from q_distorted; nullopt if it
// does not converge (|p| |q| far beyond the small decentering the model is meant for).
std::optional<Eigen::Vector2d> UndoDecentering(const Eigen::Vector2d& p, const Eigen::Vector2d& q_distorted);

// A camera's image geometry as the pano-mapping table encodes it: the image centre (u_0, v_0)
// (px, pixel (0,0) is the centre of the top-left pixel, x right, y down) and f_r, so that a ray
// (theta, rho) is seen at centre + f_r(rho) * (cos theta, sin theta)   (3.20).
struct RadialCamera {
  Eigen::Vector2d center_px = Eigen::Vector2d::Zero();
  RadialPolynomial radial;
  double min_elevation_rad = 0.0;  // the elevation range the calibration covered
  double max_elevation_rad = 0.0;
  int width_px = 0;
  int height_px = 0;
  // Optional affine image stretch S (as OCamCalib's [c d; e 1], Scaramuzza et al. IROS 2006) for
  // non-square pixels or a slightly tilted sensor: pixel = center + S * f_r(rho) (cos, sin).
  // Identity (the default) is the thesis' model (3.20).
  Eigen::Matrix2d stretch = Eigen::Matrix2d::Identity();
  // Optional decentering distortion (p1, p2), dimensionless, for a slightly decentred or tilted
  // mirror: with the radial offset d = f_r(rho) (cos, sin) and q = d / tangential_scale_px,
  // pixel = center + S * tangential_scale_px * DecenterPoint(tangential, q). Zero (the default)
  // keeps the radially symmetric model above. tangential_scale_px (> 0) is the radius at which
  // |q| = 1; it only fixes the units of p1, p2 (CalibrateFromCheckerboards sets it).
  Eigen::Vector2d tangential = Eigen::Vector2d::Zero();
  double tangential_scale_px = 1.0;

  // The pixel (px) of a ray, by the model above.
  Eigen::Vector2d Project(const Ray& ray) const;
  // The radial offset d = f_r(rho) (cos theta, sin theta) (px) that Project maps to pixel_px:
  // undoes S (precondition: invertible) and the decentering; nullopt if the latter does not
  // converge (see UndoDecentering).
  std::optional<Eigen::Vector2d> RadialOffset(const Eigen::Vector2d& pixel_px) const;
};

}  // namespace omnihouse::camera
