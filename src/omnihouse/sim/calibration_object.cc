// SPDX-License-Identifier: MIT
#include "omnihouse/sim/calibration_object.h"

#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace omnihouse::sim {

CalibrationObservation ObserveCalibrationObject(const Hardware& hardware, camera::CameraId id,
                                                const CalibrationObjectOptions& options) {
  const camera::HyperboloidalMirror mirror(hardware.camera(id).TrueMirror());
  // Only the coaxial part of the unit's geometry: this stand-in places marks in the camera's CCS.
  camera::RigOptions coaxial;
  coaxial.lower_focal_height_cm = hardware.lower.focal_height_cm;
  coaxial.upper_focal_height_cm = hardware.upper.focal_height_cm;
  const camera::Rig rig(coaxial);
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> noise(0.0, options.pixel_noise_px);
  CalibrationObservation observation;
  // The mast's foot in the CCS is straight along the axis; the focal point is as far from it.
  observation.focal_height_above_reference_cm = -rig.CcsFromLocal(id, Eigen::Vector3d::Zero()).z();
  std::vector<camera::Landmark>& out = observation.landmarks;
  // A mark at horizontal distance d from the mast along a ray of the camera's CCS.
  auto add = [&](const camera::Ray& ray_in_ccs, double d) {
    const Eigen::Vector3d p_in_ccs(d * std::cos(ray_in_ccs.azimuth_rad), d * std::sin(ray_in_ccs.azimuth_rad),
                                   d * std::tan(ray_in_ccs.elevation_rad));
    const auto pixel = mirror.Project(p_in_ccs);
    if (!pixel) return;
    out.push_back({"L" + std::to_string(out.size()), p_in_ccs,
                   *pixel + Eigen::Vector2d(noise(rng), noise(rng))});
  };
  // The farthest a mark on this ray can be: the pole, or where the ray meets the floor or ceiling.
  const double focal_height = rig.focal_height_cm(id);
  auto reach = [&](const camera::Ray& ray_in_ccs) {
    const double rho = rig.LocalRayFromCcs(id, ray_in_ccs).elevation_rad;
    double d = options.pole_distance_cm;
    if (rho < 0) d = std::min(d, focal_height / std::tan(-rho));
    if (rho > 0) d = std::min(d, (options.ceiling_height_cm - focal_height) / std::tan(rho));
    return d;
  };

  // The focal pair: a near mark at 40 % of its ray's reach, and a far mark placed, as a person
  // would, where it covers the near one in the image: on the ray of the near mark's detected pixel.
  // So the detection noise enters (3.13) as it would for real.
  const camera::Ray pair_ray{0.3, 0.5 * (mirror.min_elevation_rad() + mirror.max_elevation_rad())};
  add(pair_ray, 0.4 * reach(pair_ray));
  const camera::Ray covering = mirror.Unproject(out[0].pixel).value_or(pair_ray);
  add(covering, reach(covering));
  observation.focal_pair = {out[0].id, out[1].id};

  // Marks at elevations spread evenly over the field of view, staggered from pole to pole.
  const double lo = mirror.min_elevation_rad() + 1e-6, hi = mirror.max_elevation_rad() - 1e-6;
  for (int p = 0; p < options.poles; ++p) {
    const double theta = (p + 0.5) * 2 * std::numbers::pi / options.poles;
    for (int m = 0; m < options.marks_per_pole; ++m) {
      const double t = (m + (p % 2 == 0 ? 0.0 : 0.5)) / (options.marks_per_pole - 0.5);
      const double rho = lo + std::min(t, 1.0) * (hi - lo);
      const camera::Ray ray{theta, rho};
      add(ray, reach(ray));
    }
  }
  return observation;
}

}  // namespace omnihouse::sim
