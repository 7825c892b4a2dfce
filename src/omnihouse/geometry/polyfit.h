// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace omnihouse::geometry {

// Options of FitPolynomial / NormalEquationsFit.
struct PolynomialFitOptions {
  // k of (3.22): the highest power of x. Range [0, kMaxDegree]; >= 1 with through_origin.
  int degree = 3;
  // Force a_0 = 0, i.e. the polynomial is exactly zero at x = 0 (a curve that must start at the
  // origin, like an odometer's deviation after moving 0 cm).
  bool through_origin = false;

  static constexpr int kMaxDegree = 12;

  // The first violated constraint as a message; empty when the options are valid.
  std::string Check() const;
};

// A fitted polynomial y = a_0 + a_1 x + ... + a_k x^k (3.22) and how well it fits its data.
struct PolynomialFit {
  std::vector<double> coeffs;  // a_0..a_k over raw x, as printed in (3.22); a_0 == 0 exactly
                               // when fitted through_origin
  double rms_residual = 0.0;      // sqrt(mean (y_i - f(x_i))^2), in y's unit
  double max_abs_residual = 0.0;  // max |y_i - f(x_i)|, in y's unit
  int num_points = 0;

  // f(x) by Horner's rule over the raw coefficients.
  double Evaluate(double x) const;
  // The degree k (coeffs.size() - 1); -1 when empty.
  int Degree() const { return static_cast<int>(coeffs.size()) - 1; }
};

// (3.22)-(3.29): the least-squares polynomial through (x_i, y_i), solved as Y = XA (3.29) by
// column-pivoting Householder QR over x scaled to [-1, 1] (shifted and scaled; with
// through_origin only scaled by max |x|, so that x = 0 stays 0) and converted back to a_0..a_k.
// Returns std::nullopt for invalid options, x and y of different sizes, non-finite values, or
// data that cannot fix every coefficient (fewer distinct x than unknowns; with through_origin,
// fewer distinct non-zero x than k).
std::optional<PolynomialFit> FitPolynomial(const std::vector<double>& x,
                                           const std::vector<double>& y,
                                           const PolynomialFitOptions& options);

// (3.31) literally: A = (X^T X)^-1 X^T Y over raw x with an explicit inverse, as the thesis
// solves it. Squares the condition number of X, so only for comparison with FitPolynomial on
// well-conditioned data. Same failure cases as FitPolynomial, plus a singular X^T X.
std::optional<PolynomialFit> NormalEquationsFit(const std::vector<double>& x,
                                                const std::vector<double>& y,
                                                const PolynomialFitOptions& options);

}  // namespace omnihouse::geometry
