// SPDX-License-Identifier: MIT
#include "omnihouse/cli/odometry_setup.h"

#include <cmath>
#include <numbers>
#include <optional>
#include <random>

#include <fmt/format.h>

#include "omnihouse/cli/rig_setup.h"
#include "omnihouse/sim/calibration_scene.h"
#include "omnihouse/sim/renderer.h"
#include "omnihouse/sim/simulated_camera_pair.h"
#include "omnihouse/sim/simulated_vehicle.h"

namespace omnihouse::cli {

Result<navigation::DriftCalibration> CalibrateDriftInScene(const sim::Hardware& hardware, const io::RigFile& rig,
                                                           double tape_error_cm, unsigned seed) {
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
  geometry::Pose2 start;
  const auto reset = [&] {
    options.seed = seed * 1000 + trial++;
    vehicle.emplace(room, options);  // in place: the cameras keep following it
    start = vehicle->TruePose();
  };
  // The person with the tape: from a mark at the start to where the robot stopped, off by up to
  // tape_error_cm (uniform, the calibration scene's tape), read to the millimetre.
  std::mt19937 tape_rng(seed ^ 0x7a9e'0d15u);
  std::uniform_real_distribution<double> tape_error(-tape_error_cm, tape_error_cm);
  const navigation::TapeReading tape = [&]() -> std::optional<double> {
    const double went = (vehicle->TruePose().translation - start.translation).norm();
    return std::round((went + (tape_error_cm > 0 ? tape_error(tape_rng) : 0.0)) * 10.0) / 10.0;
  };
  navigation::DriftCalibrationOptions drift_options;
  drift_options.wheels = rig.odometer.wheels;
  const bool ideal = hardware.name == sim::IdealHardware().name;
  return navigation::CalibrateDrift(placed, cameras, SurveyPerception(rig), reset, drift_options,
                                    ideal ? navigation::TapeReading{} : tape);
}

std::string OdometerNoiseLine(const navigation::DriftCalibration& run, const odometry::OdometerNoise& noise) {
  std::string line = fmt::format("odometer noise (rig file odometer.noise): heading {:.3f} deg per sqrt(m) {}, turns {:.2f} % {}",
                                 noise.heading_deg_per_sqrt_m, run.heading_deg_per_sqrt_m ? "measured" : "as given",
                                 100.0 * noise.turn_fraction, run.turn_fraction ? "measured" : "as given");
  if (run.mean_turn_error_rad && run.wheel_base_cm)
    line += fmt::format(" (a full turn went {:.2f} deg {} the encoders' count on average: wheel base {:.2f} cm)",
                        std::abs(*run.mean_turn_error_rad) * 180.0 / std::numbers::pi,
                        *run.mean_turn_error_rad >= 0 ? "beyond" : "short of", *run.wheel_base_cm);
  line += fmt::format("; distance {:.2f} % + {:.2f} cm {}", 100.0 * noise.distance_fraction, noise.distance_floor_cm,
                      run.distance_fraction ? "measured" : "as given");
  if (run.distance_scale && run.distance_scale_sigma)
    line += fmt::format("; distance scale {:.4f} +- {:.2f} % measured with a tape (rig file odometer.distance_scale)",
                        *run.distance_scale, 100.0 * *run.distance_scale_sigma);
  return line;
}

}  // namespace omnihouse::cli
