// SPDX-License-Identifier: MIT
#include "omnihouse/camera/pano_table.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include <Eigen/Dense>

namespace omnihouse::camera {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Catmull-Rom weights and their derivatives for the four samples around t in [0, 1].
std::array<double, 4> CatmullRom(double t) {
  const double t2 = t * t, t3 = t2 * t;
  return {0.5 * (-t3 + 2.0 * t2 - t), 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0), 0.5 * (-3.0 * t3 + 4.0 * t2 + t),
          0.5 * (t3 - t2)};
}
std::array<double, 4> CatmullRomDerivative(double t) {
  const double t2 = t * t;
  return {0.5 * (-3.0 * t2 + 4.0 * t - 1.0), 0.5 * (9.0 * t2 - 10.0 * t), 0.5 * (-9.0 * t2 + 8.0 * t + 1.0),
          0.5 * (3.0 * t2 - 2.0 * t)};
}

// A finite angle into [0, 2 pi]. Within one turn either side of zero, plain arithmetic is exact
// to an ulp. Beyond it std::fmod would reduce modulo the double kTwoPi, which misses the true
// 2 pi by 2.4e-16 and so drifts by that much per turn (radians off at 1e16); atan2(sin, cos)
// reduces modulo the true 2 pi, exactly as the camera models' own std::sin/std::cos do.
// Precondition: a is finite.
double WrapTwoPi(double a) {
  if (std::abs(a) >= kTwoPi) a = std::atan2(std::sin(a), std::cos(a));
  return a < 0.0 ? a + kTwoPi : a;
}

}  // namespace

std::string PanoTableOptions::Check() const {
  if (azimuth_samples < 36) return "azimuth_samples (M) must be >= 36";
  if (elevation_samples < 8) return "elevation_samples (N) must be >= 8";
  if (static_cast<std::int64_t>(azimuth_samples) * elevation_samples > kMaxEntries)
    return "azimuth_samples * elevation_samples must be at most " + std::to_string(kMaxEntries);
  if (!std::isfinite(min_elevation_rad) || !std::isfinite(max_elevation_rad))
    return "min_elevation and max_elevation must be finite";
  if (!(min_elevation_rad < max_elevation_rad)) return "min_elevation must be below max_elevation";
  if (min_elevation_rad <= -std::numbers::pi / 2 || max_elevation_rad >= std::numbers::pi / 2)
    return "the elevation range must lie inside (-90, 90) degrees";
  return {};
}

PanoTable PanoTable::Build(const RadialCamera& camera, const PanoTableOptions& options) {
  // (3.20)-(3.21)
  return *BuildFromProjection([&](const Ray& ray) -> std::optional<Eigen::Vector2d> { return camera.Project(ray); },
                              options, camera.width_px, camera.height_px);
}

std::optional<PanoTable> PanoTable::BuildFromProjection(
    const std::function<std::optional<Eigen::Vector2d>(const Ray&)>& project, const PanoTableOptions& options,
    int width_px, int height_px) {
  const int m = options.azimuth_samples, n = options.elevation_samples;
  std::vector<Eigen::Vector2d> entries(static_cast<size_t>(m) * n);
  PanoTable shape;
  shape.options_ = options;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < m; ++i) {
      const auto pixel = project({shape.Azimuth(i), shape.Elevation(j)});
      if (!pixel) return std::nullopt;
      entries[j * m + i] = *pixel;
    }
  }
  return FromEntries(options, std::move(entries), width_px, height_px);
}

PanoTable PanoTable::FromEntries(const PanoTableOptions& options, std::vector<Eigen::Vector2d> entries,
                                 int width_px, int height_px) {
  PanoTable t;
  t.options_ = options;
  t.entries_ = std::move(entries);
  t.width_px_ = width_px;
  t.height_px_ = height_px;
  // The centre of the innermost ring: exact for a radial camera, and a good guess for any other.
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int i = 0; i < options.azimuth_samples; ++i) sum += t.Entry(i, 0);
  t.center_px_ = sum / options.azimuth_samples;
  return t;
}

std::optional<double> PanoTable::FirstFoldElevation() const {
  const int m = options_.azimuth_samples, n = options_.elevation_samples;
  if (m < 1 || n < 2) return std::nullopt;
  const double first = (Entry(0, 0) - center_px_).norm(), last = (Entry(0, n - 1) - center_px_).norm();
  const double way = last >= first ? 1.0 : -1.0;
  for (int j = 1; j < n; ++j)
    for (int i = 0; i < m; ++i)
      if (!(way * ((Entry(i, j) - center_px_).norm() - (Entry(i, j - 1) - center_px_).norm()) > 0.0)) return Elevation(j);
  return std::nullopt;
}

// (3.18)
double PanoTable::Azimuth(int i) const { return i * (kTwoPi / options_.azimuth_samples); }

// (3.19), with N - 1 intervals so that rho_{N-1} = rho_e.
double PanoTable::Elevation(int j) const {
  return options_.min_elevation_rad +
         j * (options_.max_elevation_rad - options_.min_elevation_rad) / (options_.elevation_samples - 1);
}

namespace {

// The bicubic interpolant of the table at fractional column/row, with its partial derivatives
// per column and per row. Columns wrap around; beyond the first and last rows the table is
// continued linearly.
struct Sample {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  Eigen::Vector2d d_dcol = Eigen::Vector2d::Zero();
  Eigen::Vector2d d_drow = Eigen::Vector2d::Zero();
};

Sample Interpolate(const PanoTable& table, double col, double row) {
  const int m = table.options().azimuth_samples, n = table.options().elevation_samples;
  const int i0 = static_cast<int>(std::floor(col));
  const int j0 = std::clamp(static_cast<int>(std::floor(row)), 0, n - 2);
  const double tc = col - i0, tr = row - j0;
  const auto wc = CatmullRom(tc), dwc = CatmullRomDerivative(tc);
  const auto wr = CatmullRom(tr), dwr = CatmullRomDerivative(tr);
  Sample s;
  for (int b = 0; b < 4; ++b) {
    const int j = j0 - 1 + b;
    for (int a = 0; a < 4; ++a) {
      const int i = ((i0 - 1 + a) % m + m) % m;
      Eigen::Vector2d e;
      if (j < 0) e = 2.0 * table.Entry(i, 0) - table.Entry(i, 1);
      else if (j >= n) e = 2.0 * table.Entry(i, n - 1) - table.Entry(i, n - 2);
      else e = table.Entry(i, j);
      s.pixel += wc[a] * wr[b] * e;
      s.d_dcol += dwc[a] * wr[b] * e;
      s.d_drow += wc[a] * dwr[b] * e;
    }
  }
  return s;
}

}  // namespace

std::optional<Eigen::Vector2d> PanoTable::Forward(const Ray& ray) const {
  const int m = options_.azimuth_samples, n = options_.elevation_samples;
  // NaN or infinite angles have no column or row (casting them to int would be undefined).
  if (entries_.empty() || !std::isfinite(ray.azimuth_rad) || !std::isfinite(ray.elevation_rad))
    return std::nullopt;
  const double col = WrapTwoPi(ray.azimuth_rad) / (kTwoPi / m);
  const double row = (ray.elevation_rad - options_.min_elevation_rad) /
                     ((options_.max_elevation_rad - options_.min_elevation_rad) / (n - 1));
  if (!(row >= -0.5 && row <= n - 0.5)) return std::nullopt;  // the area Inverse answers for, too
  return Interpolate(*this, col, row).pixel;
}

std::optional<Ray> PanoTable::Inverse(const Eigen::Vector2d& pixel, LookupMethod method) const {
  const int m = options_.azimuth_samples, n = options_.elevation_samples;
  if (entries_.empty() || !pixel.allFinite()) return std::nullopt;
  const Eigen::Vector2d offset = pixel - center_px_;
  const double theta_t = WrapTwoPi(std::atan2(offset.y(), offset.x()));
  const double r_t = offset.norm();

  // (4.18): the azimuth interval gives the column; the entry with the nearest radius the row.
  const int i = std::min(static_cast<int>(theta_t / (kTwoPi / m)), m - 1);
  int best_j = 0;
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < n; ++j) {
    const double d = std::abs((Entry(i, j) - center_px_).norm() - r_t);
    if (d < best) {
      best = d;
      best_j = j;
    }
  }
  // Outside the table by more than half a row: not covered.
  const double r_first = (Entry(i, 0) - center_px_).norm(), r_last = (Entry(i, n - 1) - center_px_).norm();
  const double half_step_in = 0.5 * (Entry(i, 1) - Entry(i, 0)).norm();
  const double half_step_out = 0.5 * (Entry(i, n - 1) - Entry(i, n - 2)).norm();
  if (r_t < r_first - half_step_in || r_t > r_last + half_step_out) return std::nullopt;
  if (method == LookupMethod::kNearestEntry) return Ray{theta_t, Elevation(best_j)};

  // Interpolating look-up: Newton's method on the bicubic interpolant, from the nearest entry.
  const double step_col = kTwoPi / m;
  const double step_row = (options_.max_elevation_rad - options_.min_elevation_rad) / (n - 1);
  double col = theta_t / step_col;
  double row = best_j;
  for (int it = 0; it < 30; ++it) {
    const Sample s = Interpolate(*this, col, row);
    const Eigen::Vector2d residual = pixel - s.pixel;
    if (residual.norm() < 1e-10) break;
    Eigen::Matrix2d jacobian;
    jacobian << s.d_dcol, s.d_drow;
    const Eigen::Vector2d delta = jacobian.partialPivLu().solve(residual);
    if (!delta.allFinite()) return std::nullopt;
    // A finite step can still overflow the sum; never hand Interpolate a non-finite column.
    if (!std::isfinite(col + delta.x()) || !std::isfinite(row + delta.y())) return std::nullopt;
    col = std::fmod(col + delta.x(), static_cast<double>(m));
    if (col < 0.0) col += m;
    row = std::clamp(row + delta.y(), -1.0, static_cast<double>(n));  // stay near the table
  }
  if ((Interpolate(*this, col, row).pixel - pixel).norm() > 1e-6) return std::nullopt;  // no convergence
  // Like the nearest entry, answer up to half a row beyond the first and last rows.
  if (row < -0.5 || row > n - 0.5) return std::nullopt;
  return Ray{col * step_col, options_.min_elevation_rad + row * step_row};
}

}  // namespace omnihouse::camera
