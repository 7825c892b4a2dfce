// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "omnihouse/camera/radial.h"

namespace omnihouse::camera {

// Size and coverage of a pano-mapping table (3.18)-(3.19).
struct PanoTableOptions {
  // The most entries M * N a table may hold (64 MB of entries): larger tables are refused before
  // anything is allocated, so a bad file or argument cannot exhaust memory.
  static constexpr std::int64_t kMaxEntries = 4'000'000;

  // M: azimuth samples over [0, 2 pi), theta_i = i * 2 pi / M (3.18). >= 36.
  int azimuth_samples = 360;
  // N: elevation samples over [rho_s, rho_e], both ends included (the thesis' (3.19) divides by N
  // and so never reaches rho_e; dividing by N - 1 keeps the last row on the range's end). >= 8.
  int elevation_samples = 161;
  // The elevation range [rho_s, rho_e] the table covers, radians; rho_s < rho_e, both in (-pi/2, pi/2).
  double min_elevation_rad = 0.0;
  double max_elevation_rad = 0.0;

  // An empty string when valid, otherwise the first violated constraint (cross-field too:
  // M * N <= kMaxEntries).
  std::string Check() const;
};

// How the inverse look-up (u, v) -> (theta, rho) is done.
enum class LookupMethod {
  kInterpolating,  // Newton inversion of the bicubic table interpolation (default, sub-pixel)
  kNearestEntry,   // the thesis' (4.18): azimuth interval, then the entry with the nearest radius
};

// The pano-mapping table of Jeng and Tsai (§3.2.2, Table 3.1): entry E_ij holds the pixel
// (u_ij, v_ij) of the ray (theta_i, rho_j). Pixels are image coordinates (x right, y down,
// (0, 0) the centre of the top-left pixel). Entries are free 2-D points, so a table may hold any
// smooth camera, not only a radially symmetric one.
class PanoTable {
 public:
  PanoTable() = default;
  // Fills every entry from a radial camera by (3.20)-(3.21).
  static PanoTable Build(const RadialCamera& camera, const PanoTableOptions& options);
  // Fills every entry E_ij with project(theta_i, rho_j) of any camera model; nullopt if the model
  // does not see one of the table's rays.
  static std::optional<PanoTable> BuildFromProjection(
      const std::function<std::optional<Eigen::Vector2d>(const Ray&)>& project, const PanoTableOptions& options,
      int width_px, int height_px);
  // Takes the entries as given: entries[j * M + i] is E_ij. Precondition: options.Check() is
  // empty and entries.size() == M * N.
  static PanoTable FromEntries(const PanoTableOptions& options, std::vector<Eigen::Vector2d> entries,
                               int width_px, int height_px);

  const PanoTableOptions& options() const { return options_; }
  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }
  double Azimuth(int i) const;    // theta_i, radians (3.18)
  double Elevation(int j) const;  // rho_j, radians (3.19)
  const Eigen::Vector2d& Entry(int i, int j) const { return entries_[j * options_.azimuth_samples + i]; }
  const std::vector<Eigen::Vector2d>& entries() const { return entries_; }
  // The image centre the table implies: the centre of its innermost ring (exact for a radial
  // camera). Where a survey starts its radial scans.
  const Eigen::Vector2d& center_px() const { return center_px_; }
  // The first elevation rho_j (j >= 1) where a column's distance from center_px() stops growing
  // from rho_{j-1} (or stops shrinking, in a table whose rings shrink with elevation): rings that
  // fold cannot be inverted. nullopt when every column changes strictly one way.
  std::optional<double> FirstFoldElevation() const;

  // Both look-ups cover the table's elevation range widened by half a row at each end (where the
  // nearest entry is still the first or last row), continuing the table linearly there.
  // Forward look-up (theta, rho) -> pixel, bicubic (Catmull-Rom) between entries; nullopt when
  // rho is outside that range or either angle is NaN or infinite. Any finite
  // azimuth is wrapped into [0, 2 pi) the way std::sin and std::cos reduce it (exactly, modulo
  // the true 2 pi), so even a huge one such as 1e300 gives the pixel the tabulated camera gives.
  std::optional<Eigen::Vector2d> Forward(const Ray& ray) const;
  // Inverse look-up pixel -> (theta, rho), theta in [0, 2 pi]; nullopt outside the area the
  // table covers, for a NaN or infinite pixel, and when the interpolating search does not converge.
  std::optional<Ray> Inverse(const Eigen::Vector2d& pixel,
                             LookupMethod method = LookupMethod::kInterpolating) const;

 private:
  PanoTableOptions options_;
  std::vector<Eigen::Vector2d> entries_;
  int width_px_ = 0;
  int height_px_ = 0;
  // Per-column estimate of the image centre (mean of the column's radial line), for (4.18)
  // and for the Newton initial guess.
  Eigen::Vector2d center_px_ = Eigen::Vector2d::Zero();
};

}  // namespace omnihouse::camera
