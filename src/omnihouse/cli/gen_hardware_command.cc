// SPDX-License-Identifier: MIT
#include "omnihouse/cli/gen_hardware_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <spdlog/fmt/fmt.h>

#include "omnihouse/cli/exit_codes.h"
#include "omnihouse/cli/output_paths.h"
#include "omnihouse/io/hardware_file.h"
#include "omnihouse/sim/hardware.h"

namespace omnihouse::cli {
namespace {

struct GenHardwareArgs {
  std::uint64_t seed = 1;
  std::vector<std::string> perfect;
  std::string out;
};

int Run(const GenHardwareArgs& args) {
  if (const auto problem = OutputFileProblem(args.out)) {
    std::cerr << "omnihouse gen-hardware: " << *problem << "\n";
    return kExitBadInput;
  }
  sim::Hardware h = sim::DrawHardware(args.seed);
  for (const std::string& part : args.perfect) {
    if (!sim::MakePerfect(part, &h)) {
      std::string known;
      for (const char* p : sim::kHardwareParts) known += std::string(known.empty() ? "" : ", ") + p;
      std::cerr << "omnihouse gen-hardware: --perfect " << part << ": unknown part, expected one of " << known << "\n";
      return kExitBadInput;
    }
    h.name += "-perfect-" + part;
  }
  if (const auto written = io::WriteHardwareFile(args.out, h); !written) {
    std::cerr << "omnihouse gen-hardware: " << written.error() << "\n";
    return kExitJobFailed;
  }
  const sim::VehicleHardware& v = h.vehicle;
  std::cout << fmt::format("Unit {} written to {}\n", h.name, std::filesystem::absolute(args.out).lexically_normal().string());
  for (const auto* c : {&h.lower, &h.upper})
    std::cout << fmt::format("  {} camera: focal point {:.2f} cm up the mast, tilt {:.2f} deg, yaw {:+.2f} deg, "
                             "decentring {:.2f} px\n",
                             c == &h.lower ? "lower" : "upper", c->focal_height_cm, c->tilt_deg, c->yaw_deg,
                             c->decentring_px.norm());
  std::cout << fmt::format("  mast: tilt {:.2f} deg, {:.2f} cm ahead of the axle\n", h.mast_tilt_deg, h.l_bias_cm)
            << fmt::format("  wheels: radius errors {:+.2f} % left, {:+.2f} % right, wheel base {:+.2f} %\n",
                           100 * v.left_wheel_radius_error, 100 * v.right_wheel_radius_error, 100 * v.wheel_base_error)
            << fmt::format("  drift: {:+.2f} cm to the left after a straight 150 cm\n", v.drift.DeviationCm(150.0));
  return kExitOk;
}

}  // namespace

void AddGenHardwareCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<GenHardwareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "gen-hardware", "Draw a simulated robot unit (mirrors, camera poses, wheels, drift) within its tolerances");
  cmd->add_option("--seed", args->seed, "Which unit: the same seed gives the same unit")->capture_default_str();
  cmd->add_option("--perfect", args->perfect,
                  "Parts made as designed (an error budget's switches): mirrors, heights, tilt, mast, yaw, decentring, "
                  "l_bias, wheels, drift, slip")
      ->delimiter(',');
  cmd->add_option("--out", args->out, "Output hardware file (omnihouse.hardware/1)")->required();
  cmd->footer("Example:\n  omnihouse gen-hardware --seed 7 --out unit-7.json\n  omnihouse survey --hardware unit-7.json");
  cmd->callback([args, &exit_code] { exit_code = Run(*args); });
}

}  // namespace omnihouse::cli
