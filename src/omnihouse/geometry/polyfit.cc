// SPDX-License-Identifier: MIT
#include "omnihouse/geometry/polyfit.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include <Eigen/Dense>

namespace omnihouse::geometry {
namespace {

// The data of a fit that passed validation, viewed as Eigen vectors.
struct FitInput {
  int unknowns;  // coefficients to solve for: degree + 1, or degree through the origin
  Eigen::Map<const Eigen::VectorXd> x;
  Eigen::Map<const Eigen::VectorXd> y;
};

// Shared input validation of FitPolynomial and NormalEquationsFit; std::nullopt when the options
// are invalid or the data is unusable (see FitPolynomial).
std::optional<FitInput> ValidatedInput(const std::vector<double>& x, const std::vector<double>& y,
                                       const PolynomialFitOptions& options) {
  if (!options.Check().empty()) return std::nullopt;
  if (x.size() != y.size()) return std::nullopt;
  for (size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) return std::nullopt;
  }
  const int unknowns = options.through_origin ? options.degree : options.degree + 1;
  // Without a_0 a point at x = 0 constrains nothing, so only distinct non-zero x count.
  std::set<double> distinct;
  for (double xi : x) {
    if (!(options.through_origin && xi == 0.0)) distinct.insert(xi);
  }
  if (static_cast<int>(distinct.size()) < unknowns) return std::nullopt;
  const Eigen::Index n = static_cast<Eigen::Index>(x.size());
  return FitInput{unknowns, Eigen::Map<const Eigen::VectorXd>(x.data(), n), Eigen::Map<const Eigen::VectorXd>(y.data(), n)};
}

void FillResiduals(const std::vector<double>& x, const std::vector<double>& y, PolynomialFit* fit) {
  double sum_sq = 0.0;
  fit->max_abs_residual = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - fit->Evaluate(x[i]);
    sum_sq += r * r;
    fit->max_abs_residual = std::max(fit->max_abs_residual, std::abs(r));
  }
  fit->num_points = static_cast<int>(x.size());
  fit->rms_residual = x.empty() ? 0.0 : std::sqrt(sum_sq / static_cast<double>(x.size()));
}

// The design matrix X of (3.26) over t, without the column of ones when through_origin.
Eigen::MatrixXd Vandermonde(const Eigen::VectorXd& t, const PolynomialFitOptions& options) {
  const int first_power = options.through_origin ? 1 : 0;
  Eigen::MatrixXd m(t.size(), options.degree + 1 - first_power);
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    double power = options.through_origin ? t[i] : 1.0;
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      m(i, j) = power;
      power *= t[i];
    }
  }
  return m;
}

}  // namespace

std::string PolynomialFitOptions::Check() const {
  if (degree < 0 || degree > kMaxDegree) {
    return "PolynomialFitOptions.degree must be in [0, " + std::to_string(kMaxDegree) + "], got " +
           std::to_string(degree);
  }
  if (through_origin && degree < 1) {
    return "PolynomialFitOptions.through_origin needs degree >= 1 (a_0 = 0 leaves no unknown)";
  }
  return "";
}

double PolynomialFit::Evaluate(double x) const {
  double value = 0.0;
  for (auto it = coeffs.rbegin(); it != coeffs.rend(); ++it) value = value * x + *it;
  return value;
}

std::optional<PolynomialFit> FitPolynomial(const std::vector<double>& x,
                                           const std::vector<double>& y,
                                           const PolynomialFitOptions& options) {
  const std::optional<FitInput> input = ValidatedInput(x, y, options);
  if (!input) return std::nullopt;
  const Eigen::Map<const Eigen::VectorXd>& xv = input->x;

  // t = (x - center) / scale lies in [-1, 1]; through_origin keeps center = 0 so t = 0 at x = 0.
  double center = 0.0;
  double scale = 1.0;
  if (options.through_origin) {
    scale = xv.cwiseAbs().maxCoeff();
  } else {
    const double lo = xv.minCoeff();
    const double hi = xv.maxCoeff();
    center = 0.5 * (lo + hi);
    scale = 0.5 * (hi - lo);
  }
  if (!(scale > 0.0)) scale = 1.0;  // degree 0 with a single distinct x
  const Eigen::VectorXd t = (xv.array() - center) / scale;

  const Eigen::MatrixXd design = Vandermonde(t, options);
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
  if (qr.rank() < input->unknowns) return std::nullopt;
  const Eigen::VectorXd c_scaled = qr.solve(input->y);  // coefficients of t^j

  // Back to raw x: sum_j c_j ((x - m) / s)^j = sum_j c_j s^-j sum_i C(j,i) x^i (-m)^(j-i).
  const int first_power = options.through_origin ? 1 : 0;
  PolynomialFit fit;
  fit.coeffs.assign(options.degree + 1, 0.0);
  for (int j = first_power; j <= options.degree; ++j) {
    const double cj = c_scaled[j - first_power] / std::pow(scale, j);
    double binom = 1.0;  // C(j, i)
    for (int i = 0; i <= j; ++i) {
      // With center == 0 only i == j survives, which keeps a_0 exactly 0 through the origin.
      if (i == j || center != 0.0) fit.coeffs[i] += cj * binom * std::pow(-center, j - i);
      binom = binom * (j - i) / (i + 1);
    }
  }
  FillResiduals(x, y, &fit);
  return fit;
}

std::optional<PolynomialFit> NormalEquationsFit(const std::vector<double>& x,
                                                const std::vector<double>& y,
                                                const PolynomialFitOptions& options) {
  const std::optional<FitInput> input = ValidatedInput(x, y, options);
  if (!input) return std::nullopt;

  const Eigen::MatrixXd big_x = Vandermonde(input->x, options);
  const Eigen::MatrixXd xtx = big_x.transpose() * big_x;  // the matrix of (3.25)
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(xtx);
  if (!lu.isInvertible()) return std::nullopt;
  const Eigen::VectorXd a = xtx.inverse() * big_x.transpose() * input->y;  // (3.31)
  if (!a.allFinite()) return std::nullopt;

  const int first_power = options.through_origin ? 1 : 0;
  PolynomialFit fit;
  fit.coeffs.assign(options.degree + 1, 0.0);
  for (int j = first_power; j <= options.degree; ++j) fit.coeffs[j] = a[j - first_power];
  FillResiduals(x, y, &fit);
  return fit;
}

}  // namespace omnihouse::geometry
