// SPDX-License-Identifier: MIT
#include "omnihouse/cli/rig_setup.h"

#include <filesystem>
#include <iostream>

#include <spdlog/fmt/fmt.h>

#include "omnihouse/cli/calibrate_command.h"
#include "omnihouse/cli/exit_codes.h"
#include "omnihouse/cli/odometry_setup.h"

namespace omnihouse::cli {

int CalibratedRig(const std::string& rig_path, const std::string& out_dir, const sim::Hardware& hardware,
                  double tape_error_cm, io::RigFile* rig, std::string* error) {
  std::string path = rig_path;
  if (path.empty()) {
    path = (std::filesystem::path(out_dir) / "rig-calibrated.json").string();
    std::cout << "Calibrating the cameras first (omnihouse calibrate --scene default --out " << path << ")\n";
    if (const int code = CalibrateSceneInto(path, hardware, tape_error_cm); code != kExitOk) {
      *error = "the calibration from the rendered scene failed";
      return code;
    }
  }
  auto read = io::ReadRigFile(path);
  if (!read) {
    *error = read.error();
    return kExitBadInput;
  }
  if (!read->lower_table) {
    *error = path + ": the rig has no lower camera table: calibrate it first";
    return kExitBadInput;
  }
  if (rig_path.empty()) {
    // Then the odometer, as the thesis does before a survey (§3.3): the unit measures its own drift.
    std::cout << "Calibrating the odometer's drift (omnihouse calibrate-odometry --scene wall --rig " << path
              << " --out " << path << ")\n";
    const auto drift = CalibrateDriftInScene(hardware, *read);
    if (!drift) {
      *error = "the drift calibration run failed: " + drift.error();
      return kExitJobFailed;
    }
    read->odometer.drift = drift->fit.curve;
    if (const auto w = io::WriteRigFile(path, *read, io::TableStorage::kSiblingFiles); !w) {
      *error = w.error();
      return kExitJobFailed;
    }
    std::cout << fmt::format("  {} straight moves beside a wall: {:+.2f} cm to the left after 150 cm (fit RMS {:.3f} cm)\n",
                             drift->trials.size(), drift->fit.curve.DeviationCm(150.0), drift->fit.rms_residual_cm);
  }
  *rig = std::move(*read);
  return kExitOk;
}

navigation::Perception SurveyPerception(const io::RigFile& rig) {
  const navigation::BodyBox body{rig.vehicle.length_cm, rig.vehicle.width_cm, rig.vehicle.height_cm};
  return navigation::Perception(*rig.lower_table, rig.rig, body, navigation::PerceptionOptions{});
}

std::optional<layout::RigViews> HouseRigViews(const io::RigFile& rig) {
  if (!rig.lower_table || !rig.upper_table) return std::nullopt;
  return layout::RigViews{*rig.lower_table, *rig.upper_table, rig.rig, SurveyPerception(rig).vehicle_mask()};
}

}  // namespace omnihouse::cli
