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

  Eigen::Vector2d Project(const Ray& ray) const;
};

}  // namespace omnihouse::camera
