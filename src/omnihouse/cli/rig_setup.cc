// SPDX-License-Identifier: MIT
#include "omnihouse/cli/rig_setup.h"

#include <filesystem>
#include <iostream>

#include "omnihouse/cli/calibrate_command.h"
#include "omnihouse/cli/exit_codes.h"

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
