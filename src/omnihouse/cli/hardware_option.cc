// SPDX-License-Identifier: MIT
#include "omnihouse/cli/hardware_option.h"

#include "omnihouse/io/hardware_file.h"
#include "omnihouse/sim/calibration_scene.h"

namespace omnihouse::cli {

CLI::Option* AddHardwareOption(CLI::App* cmd, std::string& value) {
  return cmd->add_option("--hardware", value,
                         "The simulated unit: a hardware file (omnihouse.hardware/1, e.g. from gen-hardware), "
                         "\"default\" (the built-in imperfect unit) or \"ideal\" (the robot's nominal "
                         "assumptions, for comparisons)");
}

double TapeErrorFor(const std::string& value) {
  return value == "ideal" ? 0.0 : sim::CalibrationSceneOptions{}.tape_error_cm;
}

Result<sim::Hardware> LoadHardware(const std::string& value) {
  if (value.empty() || value == "default") return sim::DefaultHardware();
  if (value == "ideal") return sim::IdealHardware();
  return io::ReadHardwareFile(value);
}

}  // namespace omnihouse::cli
