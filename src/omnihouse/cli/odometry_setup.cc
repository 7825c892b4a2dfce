// SPDX-License-Identifier: MIT
#include "omnihouse/cli/odometry_setup.h"

#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "omnihouse/cli/rig_setup.h"
#include "omnihouse/sim/calibration_scene.h"
#include "omnihouse/sim/renderer.h"
#include "omnihouse/sim/simulated_camera_pair.h"
#include "omnihouse/sim/simulated_vehicle.h"

namespace omnihouse::cli {

Result<navigation::DriftCalibration> CalibrateDriftInScene(const sim::Hardware& hardware, const io::RigFile& rig,
                                                           unsigned seed) {
  const sim::Room room = sim::DriftCalibrationRoom();
  sim::SimulatedVehicleOptions options;
  options.hardware = hardware.vehicle;
  options.seed = seed;
  std::optional<sim::SimulatedVehicle> vehicle(std::in_place, room, options);
  const sim::Renderer renderer(hardware, sim::RenderOptions{});
  sim::SimulatedCameraPairOptions camera_options;
  camera_options.seed = seed;
  sim::SimulatedCameraPair cameras(renderer, room, *vehicle, camera_options);
  sim::PlacedVehicle placed(vehicle);
  unsigned trial = 0;
  const auto reset = [&] {
    options.seed = seed * 1000 + trial++;
    vehicle.emplace(room, options);  // in place: the cameras keep following it
  };
  navigation::DriftCalibrationOptions drift_options;
  drift_options.wheels = rig.odometer.wheels;
  return navigation::CalibrateDrift(placed, cameras, SurveyPerception(rig), reset, drift_options);
}

std::string OdometerNoiseLine(const navigation::DriftCalibration& run, const odometry::OdometerNoise& noise) {
  std::string line = fmt::format("odometer noise (rig file odometer.noise): heading {:.3f} deg per sqrt(m) {}, turns {:.2f} % {}",
                                 noise.heading_deg_per_sqrt_m, run.heading_deg_per_sqrt_m ? "measured" : "as given",
                                 100.0 * noise.turn_fraction, run.turn_fraction ? "measured" : "as given");
  if (run.mean_turn_error_rad && run.wheel_base_cm)
    line += fmt::format(" (a full turn went {:.2f} deg {} the encoders' count on average: wheel base {:.2f} cm)",
                        std::abs(*run.mean_turn_error_rad) * 180.0 / std::numbers::pi,
                        *run.mean_turn_error_rad >= 0 ? "beyond" : "short of", *run.wheel_base_cm);
  line += fmt::format("; distance {:.2f} % + {:.2f} cm as given", 100.0 * noise.distance_fraction, noise.distance_floor_cm);
  return line;
}

}  // namespace omnihouse::cli
