// SPDX-License-Identifier: MIT
#include "omnihouse/camera/radial.h"

#include <cmath>

#include <Eigen/LU>

namespace omnihouse::camera {

Eigen::Vector3d BearingFromRay(const Ray& ray) {
  const double c = std::cos(ray.elevation_rad);
  return {c * std::cos(ray.azimuth_rad), c * std::sin(ray.azimuth_rad), std::sin(ray.elevation_rad)};
}

Ray RayOfPoint(const Eigen::Vector3d& p) { return {std::atan2(p.y(), p.x()), std::atan2(p.z(), std::hypot(p.x(), p.y()))}; }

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

std::optional<Eigen::Vector2d> UndoDecentering(const Eigen::Vector2d& p, const Eigen::Vector2d& q_distorted) {
  if (p.isZero()) return q_distorted;  // exact: no iteration error for the radial model
  Eigen::Vector2d q = q_distorted;
  for (int it = 0; it < 50; ++it) {
    double f[2];
    DecenterPoint(p.data(), q.x(), q.y(), f);
    const Eigen::Vector2d residual = Eigen::Vector2d(f[0], f[1]) - q_distorted;
    // d DecenterPoint / d q.
    Eigen::Matrix2d jacobian;
    jacobian << 1.0 + 2.0 * p.x() * q.y() + 6.0 * p.y() * q.x(), 2.0 * p.x() * q.x() + 2.0 * p.y() * q.y(),
        2.0 * p.x() * q.x() + 2.0 * p.y() * q.y(), 1.0 + 6.0 * p.x() * q.y() + 2.0 * p.y() * q.x();
    const Eigen::Vector2d step = jacobian.partialPivLu().solve(residual);
    if (!step.allFinite()) return std::nullopt;
    q -= step;
    if (step.norm() <= 1e-15 * (1.0 + q.norm())) break;
  }
  double f[2];
  DecenterPoint(p.data(), q.x(), q.y(), f);
  if (!((Eigen::Vector2d(f[0], f[1]) - q_distorted).norm() <= 1e-12 * (1.0 + q_distorted.norm()))) {
    return std::nullopt;
  }
  return q;
}

Eigen::Vector2d RadialCamera::Project(const Ray& ray) const {
  const double r = radial.Evaluate(ray.elevation_rad);
  const Eigen::Vector2d d = r * Eigen::Vector2d(std::cos(ray.azimuth_rad), std::sin(ray.azimuth_rad));
  if (tangential.isZero()) return center_px + stretch * d;  // the radial model, bit for bit
  const double s = tangential_scale_px;
  double q[2];
  DecenterPoint(tangential.data(), d.x() / s, d.y() / s, q);
  return center_px + stretch * (s * Eigen::Vector2d(q[0], q[1]));
}

std::optional<Eigen::Vector2d> RadialCamera::RadialOffset(const Eigen::Vector2d& pixel_px) const {
  const Eigen::Vector2d w = stretch.inverse() * (pixel_px - center_px);
  if (tangential.isZero()) return w;
  const double s = tangential_scale_px;
  const auto q = UndoDecentering(tangential, w / s);
  if (!q) return std::nullopt;
  return s * *q;
}

}  // namespace omnihouse::camera
