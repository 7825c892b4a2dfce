// SPDX-License-Identifier: MIT
#include "omnihouse/cli/survey_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <spdlog/fmt/fmt.h>

#include "omnihouse/cli/default_room.h"
#include "omnihouse/cli/exit_codes.h"
#include "omnihouse/cli/hardware_option.h"
#include "omnihouse/cli/layout_stage.h"
#include "omnihouse/cli/progress.h"
#include "omnihouse/cli/quiet.h"
#include "omnihouse/cli/rig_setup.h"
#include "omnihouse/cli/summary_json.h"
#include "omnihouse/geometry/pose2.h"
#include "omnihouse/io/hardware_file.h"
#include "omnihouse/io/recorded_session.h"
#include "omnihouse/io/rig_file.h"
#include "omnihouse/io/room_file.h"
#include "omnihouse/io/session_file.h"
#include "omnihouse/navigation/perception.h"
#include "omnihouse/navigation/survey.h"
#include "omnihouse/sim/renderer.h"
#include "omnihouse/sim/simulated_camera_pair.h"
#include "omnihouse/sim/simulated_vehicle.h"

namespace omnihouse::cli {
namespace {

namespace fs = std::filesystem;

struct SurveyArgs {
  std::string room;
  std::string rig;
  std::string hardware;
  unsigned seed = 1;
  std::string out = "out";
  std::string resume;
  std::string optimizer = "joint";
  std::string detector;  // empty: "otsu", or the resumed session's own
  layout::MopboardDepth mopboard_depth;
  bool quiet = false;  // no progress bar and no report lines, only errors
  bool json = false;   // one JSON summary on stdout, nothing else there
};

// What the JSON summary reports.
struct SurveyOutcome {
  std::string room, stop, out;
  int cycles = 0, walls = 0, collisions = 0;
  double distance_m = 0.0, seconds = 0.0;
  bool back = false;
};

int Fail(int code, const std::string& message) {
  std::cerr << "omnihouse survey: " << message << "\n";
  return code;
}

// Why a survey stopped short, and what to look at.
std::string StopAdvice(navigation::StopReason reason) {
  switch (reason) {
    case navigation::StopReason::kCollision:
      return "it touched a wall or an obstacle (it never drives on after a contact); check that the room's start "
             "(room.json \"start\") leaves the robot clear of the walls, then survey again";
    case navigation::StopReason::kCaptureFailed:
      return "the cameras gave no image pair after the retries; check the cameras (a real robot's driver) and survey again";
    case navigation::StopReason::kWallLost:
      return "it saw no mopboard on its left for too many cycles; the start must be beside wall 0 and face along it "
             "(room.json \"start\"), and the lower camera's table must fit the rig (omnihouse calibrate)";
    case navigation::StopReason::kCycleLimit:
      return "it used up its cycle and turn budget before coming back to the start (a room larger or more jagged "
             "than the survey expects)";
    case navigation::StopReason::kLooping:
      return "it came back to where it had been, facing the same way, without closing the room's loop: it was going "
             "round something other than the room's outline (what it took for walls is in the session's cycles)";
    case navigation::StopReason::kBlocked:
      return "its next turn or move would have met something it had seen where its body now hides the floor (an open "
             "door's leaf, furniture); clear the way and survey again";
    default:
      return navigation::StopReasonName(reason);
  }
}

// While the recorded cycles of an interrupted survey are replayed, the simulated robot makes the
// same motions (same seed, so the same true path) and so stands where the survey stopped.
class ReplayingVehicle : public robot::Vehicle {
 public:
  ReplayingVehicle(io::RecordedVehicle& recorded, robot::Vehicle& live) : recorded_(recorded), live_(live) {}
  robot::MotionStatus MoveForward(double d) override {
    live_.MoveForward(d);
    return recorded_.MoveForward(d);
  }
  robot::MotionStatus Turn(double a) override {
    live_.Turn(a);
    return recorded_.Turn(a);
  }
  robot::WheelTicks Odometry() const override { return recorded_.Odometry(); }

 private:
  io::RecordedVehicle& recorded_;
  robot::Vehicle& live_;
};

// One progress line per cycle on a terminal (rewritten in place), nothing in a pipe.
// The survey is done when the robot has turned round once (360 degrees net, clockwise, in a
// simple room): the bar shows the heading turned so far, unwrapped, over 360 degrees.
class SurveyProgress {
 public:
  explicit SurveyProgress(bool enabled) : bar_(enabled) {}
  void Update(const navigation::CycleRecord& r, const navigation::SurveyLoop& loop, int points) {
    const double heading = geometry::HeadingRad(r.pose);
    if (first_) {
      first_ = false;
    } else {
      turned_ += geometry::NormalizeAngle(heading - last_);
    }
    last_ = heading;
    bar_.Update(std::abs(turned_) / (2.0 * std::numbers::pi),
                fmt::format("cycle {}, wall {}, {:.2f} m, {} points", r.cycle, r.wall_index, loop.state().distance_cm / 100.0, points));
  }
  void Finish() { bar_.Finish(); }

 private:
  ProgressBar bar_;
  bool first_ = true;
  double last_ = 0.0, turned_ = 0.0;
};

int Run(const SurveyArgs& args, SurveyOutcome* outcome) {
  const auto started = std::chrono::steady_clock::now();
  const bool resuming = !args.resume.empty();
  const std::string out = resuming ? args.resume : args.out;
  const std::string session_dir = (fs::path(out) / "session").string();

  // The room and seed: from the arguments, or from the interrupted session's simulation record.
  std::optional<io::Session> previous;
  std::string room_source;
  std::string hardware_source = args.hardware;
  unsigned seed = args.seed;
  if (resuming) {
    if (!fs::is_regular_file(fs::path(session_dir) / "session.json"))
      return Fail(kExitBadInput, fmt::format("{}: no session/session.json: --resume takes the --out folder of an interrupted "
                                             "survey (the folder holding session/)", out));
    auto read = io::ReadSession(session_dir);
    if (!read) return Fail(kExitBadInput, read.error());
    previous = std::move(*read);
    if (!previous->simulation_json) return Fail(kExitBadInput, session_dir + ": not a simulated survey (no \"simulation\" in session.json)");
    const auto sim = nlohmann::json::parse(*previous->simulation_json, nullptr, false);
    if (!sim.is_object() || !sim.contains("room") || !sim["room"].is_string() || !sim.contains("seed") ||
        !sim["seed"].is_number_unsigned())
      return Fail(kExitBadInput, session_dir + "/session.json: simulation: expected {\"room\": file name, \"seed\": n, "
                                               "\"hardware\": file name}");
    room_source = (fs::path(session_dir) / sim["room"].get<std::string>()).string();
    if (!sim.contains("hardware") || !sim["hardware"].is_string())
      return Fail(kExitBadInput, session_dir + "/session.json: simulation.hardware: expected the hardware file's name");
    hardware_source = (fs::path(session_dir) / sim["hardware"].get<std::string>()).string();
    seed = sim["seed"].get<unsigned>();
    if (!previous->cycles.empty() && previous->cycles.back().stop != navigation::StopReason::kNone) {
      std::cout << "The survey in " << session_dir << " has already ended ("
                << navigation::StopReasonName(previous->cycles.back().stop) << "); nothing to resume.\n";
      return kExitOk;
    }
  } else {
    room_source = args.room;
  }
  Result<sim::Room> room = room_source.empty() ? io::ParseRoomFile(kDefaultRoomJson, "the built-in thesis-lab room")
                                               : io::ReadRoomFile(room_source);
  if (!room) return Fail(kExitBadInput, room.error());
  const Result<sim::Hardware> hardware = LoadHardware(hardware_source);
  if (!hardware) return Fail(kExitBadInput, hardware.error());

  // The rig calibration: the session's, the given file, or calibrate this unit now.
  io::RigFile rig;
  if (previous) {
    rig = previous->rig;
  } else {
    std::string error;
    if (const int code = CalibratedRig(args.rig, out, *hardware, TapeErrorFor(hardware_source), &rig, &error); code != kExitOk) return Fail(code, error);
  }
  if (!rig.lower_table) return Fail(kExitBadInput, session_dir + "/rig.json: the rig has no lower camera table");

  // The simulated robot: the unit's hardware in the room. The survey gets only the calibration,
  // never this.
  sim::SimulatedVehicleOptions vehicle_options;
  vehicle_options.hardware = hardware->vehicle;
  vehicle_options.seed = seed;
  if (const auto problem = sim::ValidateRoom(*room, sim::FootprintOf(hardware->vehicle)))
    return Fail(kExitBadInput, room_source + ": " + problem->field + ": " + problem->message);
  sim::SimulatedVehicle vehicle(*room, vehicle_options);
  const sim::Renderer renderer(*hardware, sim::RenderOptions{});
  sim::SimulatedCameraPairOptions camera_options;
  camera_options.seed = seed;

  std::string detector = args.detector.empty() ? "otsu" : args.detector;
  if (previous) {
    std::string error;
    if (!SessionDetector(*previous, args.detector, &detector, &error)) return Fail(kExitBadInput, error);
  }
  const navigation::Perception perception = SurveyPerception(rig, detector);
  navigation::SurveyOptions options;
  options.odometer = rig.odometer;
  navigation::SurveyLoop loop(perception, options);

  std::vector<navigation::CycleRecord> cycles;  // every cycle of the survey, for the layout stage
  std::vector<robot::ImagePair> pairs;          // and its images, for Stage 3
  // The session: started, or reopened after the replay of its recorded cycles.
  std::optional<io::SessionWriter> writer;
  if (previous) {
    io::RecordedVehicle recorded_vehicle(previous->cycles);
    io::RecordedCameraPair recorded_cameras(session_dir, previous->cycles);
    ReplayingVehicle replaying(recorded_vehicle, vehicle);
    robot::ImagePair images;
    for (size_t k = 0; k < previous->cycles.size(); ++k) {
      cycles.push_back(loop.Step(replaying, recorded_cameras, &images));
      pairs.push_back(images);
    }
    if (!recorded_cameras.problem().empty()) return Fail(kExitBadInput, recorded_cameras.problem());
    if (!recorded_vehicle.problem().empty()) return Fail(kExitBadInput, recorded_vehicle.problem());
    camera_options.seed = seed + static_cast<unsigned>(previous->cycles.size());  // fresh noise from here
    auto w = io::SessionWriter::Resume(session_dir, static_cast<int>(previous->cycles.size()));
    if (!w) return Fail(kExitJobFailed, w.error());
    writer.emplace(std::move(*w));
    std::cout << fmt::format("Resuming the survey in {} after {} recorded cycles (replayed).\n", session_dir,
                             previous->cycles.size());
  } else {
    std::error_code ec;
    fs::create_directories(session_dir, ec);
    const std::string room_copy = "simulation-room.json", hardware_copy = "simulation-hardware.json";
    nlohmann::json sim = {{"room", room_copy}, {"seed", seed}, {"hardware", hardware_copy}};
    auto w = io::SessionWriter::Create(session_dir, rig, sim.dump(), io::ExistingSession::kOverwrite,
                                       navigation::EdgeDetectorFromName(detector));
    if (!w) return Fail(kExitJobFailed, w.error());
    writer.emplace(std::move(*w));
    if (const auto written = io::WriteRoomFile((fs::path(session_dir) / room_copy).string(), *room); !written)
      return Fail(kExitJobFailed, written.error());
    if (const auto written = io::WriteHardwareFile((fs::path(session_dir) / hardware_copy).string(), *hardware); !written)
      return Fail(kExitJobFailed, written.error());
  }
  sim::SimulatedCameraPair cameras(renderer, *room, vehicle, camera_options);

  int points = 0, bumps = 0;
  SurveyProgress progress(!args.quiet && !args.json);
  const navigation::SurveySummary summary =
      navigation::RunSurvey(loop, vehicle, cameras, [&](const navigation::CycleRecord& r, const robot::ImagePair& images) {
        cycles.push_back(r);
        pairs.push_back(images);
        points += static_cast<int>(r.left_wall_points.size());
        bumps += r.bumped ? 1 : 0;
        progress.Update(r, loop, points);
        const auto appended = writer->Append(r, images);
        return appended ? std::string() : appended.error();
      });
  progress.Finish();
  if (!summary.sink_error.empty()) return Fail(kExitJobFailed, "the session could not be written: " + summary.sink_error);

  const bool back = summary.stop == navigation::StopReason::kBackAtStart;
  const auto seconds_so_far = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); };
  // What --json reports, known now also if a later stage fails.
  *outcome = SurveyOutcome{room->name, navigation::StopReasonName(summary.stop), out, writer->cycles(), summary.walls, bumps,
                           summary.distance_cm / 100.0, seconds_so_far(), back};
  // Stage 2, once the loop is closed.
  int layout_code = kExitOk;
  if (back) {
    layout_code = BuildFloorLayout(summary, cycles, std::move(pairs), rig, args.optimizer, args.mopboard_depth, out, "omnihouse survey",
                                ReportContext{room->name.empty() ? "The surveyed room" : room->name,
                                              fmt::format("Simulated survey, seed {}: {} cycles, {:.1f} m driven, "
                                                          "{} walls; optimizer {}.",
                                                          seed, cycles.size(), summary.distance_cm / 100.0,
                                                          summary.walls, args.optimizer),
                                              *room});
    if (layout_code != kExitOk && layout_code != kExitUnreliable) return layout_code;
  }
  const double seconds = seconds_so_far();
  outcome->seconds = seconds;
  std::cout << fmt::format(
      "Survey of {}: {} after {} cycles; {} walls found, {:.2f} m driven, {} collisions, {:.1f} s. "
      "The session (images, odometry and detected points of every cycle) is in {}.\n",
      room->name.empty() ? "the room" : room->name,
      back ? "back at the start" : fmt::format("stopped ({})", navigation::StopReasonName(summary.stop)),
      writer->cycles(), summary.walls, summary.distance_cm / 100.0, bumps, seconds, session_dir);
  if (!back) return Fail(kExitJobFailed, "the robot stopped before closing its loop, so there is no layout: " + StopAdvice(summary.stop));
  return layout_code;
}

// The --json summary: the survey's outcome and, once back at the start, the layout's figures.
io::Json SummaryJson(const SurveyOutcome& o, int exit_code) {
  io::Json j = {{"format", "omnihouse.survey_summary/1"}, {"exit_code", exit_code}, {"room", o.room},
                {"back_at_start", o.back}, {"stop", o.stop}, {"cycles", o.cycles}, {"walls_found", o.walls},
                {"distance_m", o.distance_m}, {"collisions", o.collisions}, {"seconds", o.seconds}, {"out", o.out}};
  if (o.back && (exit_code == kExitOk || exit_code == kExitUnreliable)) {
    AddOutputSummary(o.out, j);
    if (j.contains("files")) j["files"].push_back("session/");
  }
  return j;
}

}  // namespace

void AddSurveyCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<SurveyArgs>();
  CLI::App* cmd = app.add_subcommand("survey", "Survey a room: the robot follows the mopboards around it (Stage 1)");
  auto* room = cmd->add_option("--room", args->room, "Room description (omnihouse.room/1) to simulate; default: the thesis' lab")
                   ->check(CLI::ExistingFile);
  auto* rig = cmd->add_option("--rig", args->rig, "Calibrated rig file; default: calibrate from the rendered scene first")
                  ->check(CLI::ExistingFile);
  auto* seed = cmd->add_option("--seed", args->seed, "Seed of the simulated noise and slip")->capture_default_str();
  auto* hardware = AddHardwareOption(cmd, args->hardware);
  auto* out = cmd->add_option("--out", args->out, "Output folder (its session/ is replaced)")->capture_default_str();
  auto* resume = cmd->add_option("--resume", args->resume, "Continue the interrupted survey in this output folder")
                     ->check(CLI::ExistingDirectory);
  cmd->add_option("--optimizer", args->optimizer, "Floor-layout optimizer: joint (default) or thesis (Alg. 5.1)")
      ->capture_default_str()
      ->check(CLI::IsMember({"joint", "thesis"}));
  AddDetectorOption(cmd, args->detector);
  AddMopboardDepthOptions(cmd, args->mopboard_depth);
  resume->excludes(room)->excludes(rig)->excludes(seed)->excludes(out)->excludes(hardware);
  cmd->footer("Example:\n  omnihouse survey --room ../shared/rooms/box.json --out out/box");
  cmd->add_flag("--quiet", args->quiet, "Print nothing but errors (no progress bar, no summary)");
  cmd->add_flag("--json", args->json, "Print one JSON summary on stdout instead of the report lines");
  cmd->callback([args, &exit_code] {
    SurveyOutcome outcome;
    exit_code = RunQuietly(args->quiet || args->json, [&] { return Run(*args, &outcome); });
    if (args->json) std::cout << SummaryJson(outcome, exit_code).dump(2) << "\n";
  });
}

}  // namespace omnihouse::cli
