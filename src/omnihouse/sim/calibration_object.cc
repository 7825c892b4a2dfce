// SPDX-License-Identifier: MIT
#include "omnihouse/sim/calibration_object.h"

#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace omnihouse::sim {

CalibrationObservation ObserveCalibrationObject(const camera::Rig& rig, camera::CameraId id,
                                                const CalibrationObjectOptions& options) {
  const camera::HyperboloidalMirror mirror(rig.mirror_options(id));
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> noise(0.0, options.pixel_noise_px);
  CalibrationObservation observation;
  // The mast's foot in the CCS is straight along the axis; the focal point is as far from it.
  observation.focal_height_above_reference_cm = -rig.CcsFromLocal(id, Eigen::Vector3d::Zero()).z();
  std::vector<camera::Landmark>& out = observation.landmarks;
  auto add = [&](const camera::Ray& ray_in_ccs, double distance_cm) {
    const double d = distance_cm;
    const Eigen::Vector3d p_in_ccs(d * std::cos(ray_in_ccs.elevation_rad) * std::cos(ray_in_ccs.azimuth_rad),
                                   d * std::cos(ray_in_ccs.elevation_rad) * std::sin(ray_in_ccs.azimuth_rad),
                                   d * std::sin(ray_in_ccs.elevation_rad));
    const auto pixel = mirror.Project(p_in_ccs);
    if (!pixel) return;
    out.push_back({"L" + std::to_string(out.size()), p_in_ccs,
                   *pixel + Eigen::Vector2d(noise(rng), noise(rng))});
  };

  // The focal pair: one ray, two marks at horizontal distances 60 and 150 cm (noise-free pixels
  // would coincide; each mark gets its own detection noise).
  const double pair_rho = 0.5 * (mirror.min_elevation_rad() + mirror.max_elevation_rad());
  add({0.3, pair_rho}, 60.0 / std::cos(pair_rho));
  add({0.3, pair_rho}, 150.0 / std::cos(pair_rho));
  observation.focal_pair = {out[0].id, out[1].id};

  // Marks at elevations spread evenly over the field of view, staggered from pole to pole.
  const double lo = mirror.min_elevation_rad() + 1e-6, hi = mirror.max_elevation_rad() - 1e-6;
  for (int p = 0; p < options.poles; ++p) {
    const double theta = (p + 0.5) * 2 * std::numbers::pi / options.poles;
    for (int m = 0; m < options.marks_per_pole; ++m) {
      const double t = (m + (p % 2 == 0 ? 0.0 : 0.5)) / (options.marks_per_pole - 0.5);
      const double rho = lo + std::min(t, 1.0) * (hi - lo);
      add({theta, rho}, options.pole_distance_cm / std::cos(rho));
    }
  }
  return observation;
}

}  // namespace omnihouse::sim
