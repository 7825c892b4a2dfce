// SPDX-License-Identifier: MIT
#include "omnihouse/cli/rebuild_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <spdlog/fmt/fmt.h>

#include "omnihouse/cli/exit_codes.h"
#include "omnihouse/cli/layout_stage.h"
#include "omnihouse/cli/quiet.h"
#include "omnihouse/cli/rig_setup.h"
#include "omnihouse/cli/summary_json.h"
#include "omnihouse/io/recorded_session.h"
#include "omnihouse/io/session_file.h"
#include "omnihouse/navigation/perception.h"
#include "omnihouse/navigation/survey.h"

namespace omnihouse::cli {
namespace {

struct RebuildArgs {
  std::string session;
  std::string out = "out";
  std::string optimizer = "joint";
  std::string detector;  // empty: the session's own
  layout::MopboardDepth mopboard_depth;
  bool quiet = false;
  bool json = false;  // one JSON summary on stdout, nothing else there
};

// What the JSON summary reports.
struct RebuildOutcome {
  int cycles = 0, walls = 0;
  std::string stop;
  bool back = false;
};

int Fail(int code, const std::string& message) {
  std::cerr << "omnihouse rebuild: " << message << "\n";
  return code;
}

// The recorded session replayed through the same survey loop (its images, its commands; the rig it
// used), so WallData and every cycle come out as the survey had them, then the later stages.
int Run(const RebuildArgs& args, RebuildOutcome* outcome) {
  namespace fs = std::filesystem;
  if (!fs::is_regular_file(fs::path(args.session) / "session.json")) {
    const bool out_folder = fs::is_regular_file(fs::path(args.session) / "session" / "session.json");
    return Fail(kExitBadInput, out_folder ? fmt::format("{}: this is a survey's output folder; its session is {}/session "
                                                        "(--session {}/session)", args.session, args.session, args.session)
                                          : fmt::format("{}: no session.json: --session takes the session/ folder a survey "
                                                        "recorded (e.g. out/session)", args.session));
  }
  auto session = io::ReadSession(args.session);
  if (!session) return Fail(kExitBadInput, session.error());
  const io::RigFile& rig = session->rig;
  if (!rig.lower_table) return Fail(kExitBadInput, args.session + "/rig.json: the rig has no lower camera table");
  std::string detector, error;
  if (!SessionDetector(*session, args.detector, &detector, &error)) return Fail(kExitBadInput, error);
  const navigation::Perception perception = SurveyPerception(rig, detector);
  navigation::SurveyOptions options;
  options.odometer = rig.odometer;
  navigation::SurveyLoop loop(perception, options);
  io::RecordedVehicle vehicle(*session);
  io::RecordedCameraPair cameras(*session);
  navigation::KeptSurvey kept = navigation::RunSurveyKeepingCycles(loop, vehicle, cameras);
  const navigation::SurveySummary& summary = kept.summary;
  const std::vector<navigation::CycleRecord>& cycles = kept.cycles;
  if (!cameras.problem().empty()) return Fail(kExitBadInput, cameras.problem());
  if (!vehicle.problem().empty()) return Fail(kExitBadInput, vehicle.problem());
  std::cout << fmt::format("Replayed {} recorded cycles from {}: {} walls.\n", cycles.size(), args.session, summary.walls);
  *outcome = RebuildOutcome{static_cast<int>(cycles.size()), summary.walls, navigation::StopReasonName(summary.stop),
                            summary.stop == navigation::StopReason::kBackAtStart};
  if (summary.stop != navigation::StopReason::kBackAtStart)
    return Fail(kExitJobFailed, fmt::format("the recorded survey did not close its loop ({}): no floor layout",
                                            navigation::StopReasonName(summary.stop)));
  std::error_code ec;
  std::filesystem::create_directories(args.out, ec);
  return BuildFloorLayout(summary, cycles, std::move(kept.images), rig, args.optimizer, args.mopboard_depth, args.out, "omnihouse rebuild",
                          ReportContext{"The recorded survey", fmt::format("Rebuilt from the session {}: {} cycles, {} walls; optimizer {}.",
                                                                          args.session, cycles.size(), summary.walls, args.optimizer),
                                        std::nullopt});
}

// The --json summary: the replay's outcome and, once its loop closed, the layout's figures.
io::Json SummaryJson(const RebuildArgs& args, const RebuildOutcome& o, int exit_code) {
  io::Json j = {{"format", "omnihouse.rebuild_summary/1"}, {"exit_code", exit_code}, {"session", args.session},
                {"optimizer", args.optimizer}, {"back_at_start", o.back}, {"stop", o.stop}, {"cycles", o.cycles},
                {"walls_found", o.walls}, {"out", args.out}};
  if (exit_code == kExitOk || exit_code == kExitUnreliable) AddOutputSummary(args.out, j);
  return j;
}

}  // namespace

void AddRebuildCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RebuildArgs>();
  CLI::App* cmd = app.add_subcommand("rebuild", "Rebuild the layout offline from a recorded survey session");
  cmd->add_option("--session", args->session, "The session folder a survey recorded (e.g. out/session)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", args->out, "Output folder for layout.json")->capture_default_str();
  cmd->add_option("--optimizer", args->optimizer, "Floor-layout optimizer: joint (default) or thesis (Alg. 5.1)")
      ->capture_default_str()
      ->check(CLI::IsMember({"joint", "thesis"}));
  AddDetectorOption(cmd, args->detector);
  AddMopboardDepthOptions(cmd, args->mopboard_depth);
  cmd->footer("Example:\n  omnihouse rebuild --session out/session --out out/rebuilt");
  cmd->add_flag("--quiet", args->quiet, "Print nothing but errors");
  cmd->add_flag("--json", args->json, "Print one JSON summary on stdout instead of the report lines");
  cmd->callback([args, &exit_code] {
    RebuildOutcome outcome;
    exit_code = RunQuietly(args->quiet || args->json, [&] { return Run(*args, &outcome); });
    if (args->json) std::cout << SummaryJson(*args, outcome, exit_code).dump(2) << "\n";
  });
}

}  // namespace omnihouse::cli
