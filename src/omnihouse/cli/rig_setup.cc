// SPDX-License-Identifier: MIT
#include "omnihouse/cli/rig_setup.h"

#include <filesystem>
#include <iostream>

#include "omnihouse/cli/calibrate_command.h"
#include "omnihouse/cli/exit_codes.h"

namespace omnihouse::cli {
namespace {

// Alg. 4.1 Step 2's fixed grey threshold T for --detector thesis: midway between the floor (~175)
// and a dark mopboard (~70) under the default lighting, as the thesis chose its T for its lab.
constexpr int kThesisThreshold = 120;

}  // namespace

int CalibratedRig(const std::string& rig_path, const std::string& out_dir, const sim::Hardware& hardware,
                  double tape_error_cm, io::RigFile* rig, std::string* error, unsigned calibration_seed) {
  std::string path = rig_path;
  if (path.empty()) {
    path = (std::filesystem::path(out_dir) / "rig-calibrated.json").string();
    std::cout << "Calibrating the cameras first (omnihouse calibrate --scene default --out " << path << ")\n";
    if (const int code = CalibrateSceneInto(path, hardware, tape_error_cm, calibration_seed); code != kExitOk) {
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

CLI::Option* AddDetectorOption(CLI::App* cmd, std::string& detector) {
  return cmd
      ->add_option("--detector", detector,
                   "Stage 1's edge detector: otsu (a dark mopboard on a light floor; the default, and a replayed "
                   "session's own), floor (the floor's appearance, any colours) or thesis (Alg. 4.1 as written, "
                   "fixed threshold 120)")
      ->check(CLI::IsMember(navigation::EdgeDetectorNames()));
}

void AddMopboardDepthOptions(CLI::App* cmd, layout::MopboardDepth& depth) {
  depth.sigma_cm = kRulerSigmaCm;
  cmd->add_option("--mopboard-depth", depth.cm,
                  "How far the mopboard's face stands proud of the wall's plaster, cm, as measured with a ruler "
                  "on its top edge: the walls are found at the face and reported plaster to plaster (default 0: "
                  "at the face)")
      ->check(CLI::Range(0.0, 5.0));
  cmd->add_option("--mopboard-depth-sigma", depth.sigma_cm,
                  "The 1-sigma uncertainty of --mopboard-depth, cm (default 0.1, a ruler's reading); it adds to "
                  "each wall's sigma")
      ->check(CLI::Range(0.0, 5.0));
}

bool SessionDetector(const io::Session& session, const std::string& given, std::string* detector, std::string* error) {
  const std::string recorded = navigation::EdgeDetectorName(session.detector.value_or(navigation::EdgeDetector::kOtsu));
  if (!given.empty() && given != recorded) {
    *error = session.dir + "/session.json: the survey was recorded with --detector " + recorded + ", not " + given +
             ": a replay must see what the survey saw (leave --detector out to use the recorded one)";
    return false;
  }
  *detector = recorded;
  return true;
}

navigation::Perception SurveyPerception(const io::RigFile& rig, const std::string& detector) {
  const navigation::BodyBox body{rig.vehicle.length_cm, rig.vehicle.width_cm, rig.vehicle.height_cm};
  navigation::PerceptionOptions options;
  options.edge_detector = navigation::EdgeDetectorFromName(detector).value();
  if (options.edge_detector == navigation::EdgeDetector::kThesis) options.detector.threshold = kThesisThreshold;
  return navigation::Perception(*rig.lower_table, rig.rig, body, options);
}

std::optional<layout::RigViews> HouseRigViews(const io::RigFile& rig) {
  if (!rig.lower_table || !rig.upper_table) return std::nullopt;
  return layout::RigViews{*rig.lower_table, *rig.upper_table, rig.rig, SurveyPerception(rig).vehicle_mask()};
}

}  // namespace omnihouse::cli
