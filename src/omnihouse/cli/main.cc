// SPDX-License-Identifier: MIT
// The omnihouse command: parses arguments and hands each subcommand to its runner. No algorithms.
#include <iostream>

#include <CLI/CLI.hpp>

#include "omnihouse/cli/calibrate_command.h"
#include "omnihouse/cli/calibrate_odometry_command.h"
#include "omnihouse/cli/evaluate_command.h"
#include "omnihouse/cli/exit_codes.h"
#include "omnihouse/cli/experiment_command.h"
#include "omnihouse/cli/gen_hardware_command.h"
#include "omnihouse/cli/gen_room_command.h"
#include "omnihouse/cli/rebuild_command.h"
#include "omnihouse/cli/render_command.h"
#include "omnihouse/cli/stress_command.h"
#include "omnihouse/cli/survey_command.h"
#include "omnihouse/cli/view_command.h"

int main(int argc, char** argv) {
  using namespace omnihouse::cli;
  CLI::App app{"omnihouse: the 3-D layout of an empty room from a robot with two omni-cameras"};
  app.set_version_flag("--version", "omnihouse 0.1.0");
  app.require_subcommand(0, 1);  // checked below, so that an unknown flag is named first
  app.footer("Run 'omnihouse <command> --help' for a command's options and an example.");

  int exit_code = kExitOk;
  AddCalibrateCommand(app, exit_code);
  AddCalibrateOdometryCommand(app, exit_code);
  AddEvaluateCommand(app, exit_code);
  AddGenRoomCommand(app, exit_code);
  AddGenHardwareCommand(app, exit_code);
  AddRenderCommand(app, exit_code);
  AddSurveyCommand(app, exit_code);
  AddRebuildCommand(app, exit_code);
  AddExperimentCommand(app, exit_code);
  AddStressCommand(app, exit_code);
  AddViewCommand(app, exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Named by the command it was given to, when there is one, and pointing at that command's help.
    const auto given = app.get_subcommands();
    const std::string command = given.empty() ? "omnihouse" : "omnihouse " + given.front()->get_name();
    std::cerr << command << ": " << e.what() << "\nRun '" << command << " --help' for "
              << (given.empty() ? "the commands" : "its options and an example") << ".\n";
    return kExitBadInput;
  }
  if (app.get_subcommands().empty()) {
    std::cerr << "omnihouse: a command is required\n" << app.help();
    return kExitBadInput;
  }
  return exit_code;
}
