// SPDX-License-Identifier: MIT
#include "omnihouse/camera/radial.h"

#include <cmath>

namespace omnihouse::camera {

double RadialPolynomial::Evaluate(double rho_rad) const { return EvaluateT(rho_rad, coeffs.data()); }

double RadialPolynomial::Derivative(double rho_rad) const {
  const double s = (rho_rad - rho_center_rad) / rho_scale_rad;
  double d = kDegree * coeffs[kDegree];
  for (int k = kDegree - 1; k >= 1; --k) d = d * s + k * coeffs[k];
  return d / rho_scale_rad;
}

std::optional<double> RadialPolynomial::Inverse(double r_px, double lo_rad, double hi_rad) const {
  double f_lo = Evaluate(lo_rad) - r_px;
  double f_hi = Evaluate(hi_rad) - r_px;
  if (!std::isfinite(r_px) || f_lo * f_hi > 0.0) return std::nullopt;
  // Safeguarded Newton: bisection keeps the bracket, Newton makes it fast.
  double lo = lo_rad, hi = hi_rad;
  if (f_lo > 0.0) std::swap(lo, hi);  // now f(lo) <= 0 <= f(hi)
  double rho = 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    const double f = Evaluate(rho) - r_px;
    if (std::abs(f) < 1e-12) break;
    if (f < 0.0) lo = rho; else hi = rho;
    const double d = Derivative(rho);
    double next = rho - f / d;
    const bool inside = (next - lo) * (next - hi) < 0.0;
    if (d == 0.0 || !inside) next = 0.5 * (lo + hi);
    if (std::abs(next - rho) < 1e-15) { rho = next; break; }
    rho = next;
  }
  return rho;
}

std::array<double, RadialPolynomial::kDegree + 1> RadialPolynomial::ThesisCoefficients() const {
  // Expand sum_k c_k ((rho - m) / s)^k into powers of rho by the binomial theorem.
  std::array<double, kDegree + 1> a{};
  for (int k = 0; k <= kDegree; ++k) {
    const double scale = coeffs[k] / std::pow(rho_scale_rad, k);
    double binom = 1.0;  // C(k, j)
    for (int j = 0; j <= k; ++j) {
      a[j] += scale * binom * std::pow(-rho_center_rad, k - j);
      binom = binom * (k - j) / (j + 1);
    }
  }
  return a;
}

Eigen::Vector2d RadialCamera::Project(const Ray& ray) const {
  const double r = radial.Evaluate(ray.elevation_rad);
  return center_px + stretch * (r * Eigen::Vector2d(std::cos(ray.azimuth_rad), std::sin(ray.azimuth_rad)));
}

}  // namespace omnihouse::camera
