// SPDX-License-Identifier: MIT
#include "omnihouse/cli/calibrate_odometry_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <spdlog/fmt/fmt.h>

#include "omnihouse/cli/exit_codes.h"
#include "omnihouse/cli/hardware_option.h"
#include "omnihouse/cli/odometry_setup.h"
#include "omnihouse/cli/output_paths.h"
#include "omnihouse/io/drift_table_file.h"
#include "omnihouse/io/rig_file.h"

namespace omnihouse::cli {
namespace {

struct CalibrateOdometryArgs {
  std::string rig, out, table, scene, hardware;
  unsigned seed = 1;
};

int Fail(int code, const std::string& message) {
  std::cerr << "omnihouse calibrate-odometry: " << message << "\n";
  return code;
}

void PrintFit(const std::vector<odometry::DriftSample>& rows, const odometry::DriftCurveFit& fit) {
  std::cout << "  distance cm  deviation cm  fitted cm\n";
  for (const odometry::DriftSample& s : rows)
    std::cout << fmt::format("  {:>11.0f}  {:>12.3f}  {:>9.3f}\n", s.distance_cm, s.deviation_cm,
                             fit.curve.DeviationCm(s.distance_cm));
  const auto& a = fit.curve.coeffs;
  std::cout << fmt::format("Drift curve (3.34): d_y = {:.6g} + {:.6g} D + {:.6g} D^2 + {:.6g} D^3 cm "
                           "(residual RMS {:.3f} cm, max {:.3f} cm)\n",
                           a[0], a[1], a[2], a[3], fit.rms_residual_cm, fit.max_abs_residual_cm);
}

}  // namespace

namespace {

int Run(const CalibrateOdometryArgs& args) {
  if (const std::filesystem::path parent = std::filesystem::path(args.out).parent_path(); !parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);  // as calibrate --scene does
  }
  if (const auto problem = OutputFileProblem(args.out)) return Fail(kExitBadInput, *problem);
  auto rig = io::ReadRigFile(args.rig);
  if (!rig) return Fail(kExitBadInput, rig.error());
  std::vector<odometry::DriftSample> rows;
  odometry::DriftCurveFit fit;
  std::string noise_line;  // the noise measured in the scene, or the distance a table's tape measured
  if (!args.table.empty()) {
    auto read = io::ReadDriftTableFile(args.table);
    if (!read) return Fail(kExitBadInput, read.error());
    rows = read->rows;
    const auto fitted = odometry::FitDriftCurve(rows);
    if (!fitted) return Fail(kExitBadInput, args.table + ": the rows do not fix a cubic through the origin");
    fit = *fitted;
    std::cout << "Drift calibration from the measured deviations in " << args.table << ":\n";
    // The taped lengths: the robot drove each commanded distance by its encoders (the rig's wheel
    // model), so the commanded distance is what they counted.
    navigation::DriftCalibration taped;
    for (const io::TapedMove& m : read->taped) {
      navigation::DriftTrial t;
      t.distance_cm = t.counted_cm = m.commanded_cm;
      t.taped_cm = m.travelled_cm;
      taped.trials.push_back(t);
    }
    odometry::Odometer& o = rig->odometer;
    navigation::SetTapedDistanceScale(o.wheels, taped);
    if (taped.distance_scale) {
      const double k = *taped.distance_scale / o.wheels.distance_scale;
      o.noise = navigation::WithMeasuredNoise(taped, o.noise);
      o.wheels = navigation::WithMeasuredWheels(taped, o.wheels);
      if (const std::string e = o.wheels.Check() + o.noise.Check(); !e.empty())
        return Fail(kExitBadInput, args.table + ": travelled: the taped lengths give " + e);
      noise_line = fmt::format("odometer distance (rig file odometer.distance_scale and noise): {} taped moves went {:.4f} "
                               "times their count (+- {:.2f} %): distance scale {:.4f}, {:.2f} % + {:.2f} cm a move ({})",
                               taped.trials.size(), k, 100.0 * o.noise.distance_scale_sigma, o.wheels.distance_scale,
                               100.0 * o.noise.distance_fraction, o.noise.distance_floor_cm,
                               taped.distance_floor_cm ? "the floor measured" : "the floor as given: one length taped");
    } else if (!taped.trials.empty()) {
      return Fail(kExitBadInput, args.table + ": travelled: expected at least 2 taped lengths to fit the distance scale, got " +
                                     std::to_string(taped.trials.size()));
    }
  } else {
    if (args.scene != "wall") return Fail(kExitBadInput, "--scene " + args.scene + ": unknown scene, expected \"wall\"");
    const auto hardware = LoadHardware(args.hardware);
    if (!hardware) return Fail(kExitBadInput, hardware.error());
    if (!rig->lower_table) return Fail(kExitBadInput, args.rig + ": the rig has no lower camera table: calibrate it first");
    const auto run = CalibrateDriftInScene(*hardware, *rig, TapeErrorFor(args.hardware), args.seed);
    if (!run) return Fail(kExitJobFailed, "the drift calibration run failed: " + run.error());
    rows = run->table;
    fit = run->fit;
    rig->odometer.noise = navigation::WithMeasuredNoise(*run, rig->odometer.noise);
    rig->odometer.wheels = navigation::WithMeasuredWheels(*run, rig->odometer.wheels);
    noise_line = OdometerNoiseLine(*run, rig->odometer.noise);
    std::cout << fmt::format("Drift calibration run: the unit \"{}\" drove straight beside a wall {} times and measured "
                             "its distance to it with the lower camera before and after each move:\n",
                             hardware->name, run->trials.size());
  }
  PrintFit(rows, fit);
  if (!noise_line.empty()) std::cout << noise_line << "\n";
  rig->odometer.drift = fit.curve;
  if (const auto w = io::WriteRigFile(args.out, *rig, io::TableStorage::kSiblingFiles); !w)
    return Fail(kExitJobFailed, w.error());
  std::cout << "The rig with this odometer written to " << std::filesystem::absolute(args.out).lexically_normal().string()
            << "\n";
  return kExitOk;
}

}  // namespace

void AddCalibrateOdometryCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CalibrateOdometryArgs>();
  CLI::App* cmd = app.add_subcommand("calibrate-odometry", "Calibrate the odometer's drift curve (§3.3) into a rig file");
  cmd->add_option("--rig", args->rig, "The rig file to calibrate (omnihouse.rig/1)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "Output: the rig file with the calibrated odometer")->required();
  auto* table = cmd->add_option("--table", args->table,
                                "Deviations measured with a tape after straight moves (omnihouse.drift_table/1)")
                    ->check(CLI::ExistingFile);
  auto* scene = cmd->add_option("--scene", args->scene,
                                "Let the simulated unit measure itself: \"wall\" (straight moves beside a long wall)");
  AddHardwareOption(cmd, args->hardware)->needs(scene);
  cmd->add_option("--seed", args->seed, "With --scene: seed of the run's slip and noise")->capture_default_str()->needs(scene);
  table->excludes(scene);
  cmd->footer(
      "Examples:\n"
      "  omnihouse calibrate-odometry --rig rig.json --table deviations.json --out rig-odometry.json\n"
      "  omnihouse calibrate-odometry --rig out/rig-calibrated.json --scene wall --out rig-odometry.json");
  cmd->callback([args, &exit_code] {
    if (args->table.empty() && args->scene.empty()) throw CLI::RequiredError("one of --table or --scene");
    exit_code = Run(*args);
  });
}

}  // namespace omnihouse::cli
