// SPDX-License-Identifier: MIT
#pragma once

// What the commands that run a survey (survey, experiment, rebuild) share: the calibrated rig and
// the perception built from it.

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "omnihouse/io/rig_file.h"
#include "omnihouse/io/session_file.h"
#include "omnihouse/layout/survey_house.h"
#include "omnihouse/layout/wall_images.h"
#include "omnihouse/navigation/perception.h"
#include "omnihouse/sim/hardware.h"

namespace omnihouse::cli {

// The calibrated rig: read from rig_path, or, when it is empty, the simulated unit `hardware`
// (measured with a tape `tape_error_cm` off) calibrated first — cameras in the rendered scene, then
// the odometer beside a wall — into out_dir/rig-calibrated.json (`omnihouse calibrate --scene
// default --hardware ...`; calibration_seed as CalibrateSceneInto's) and read back. Returns the exit
// code; *error says what went wrong (the calibration prints its own messages).
int CalibratedRig(const std::string& rig_path, const std::string& out_dir, const sim::Hardware& hardware,
                  double tape_error_cm, io::RigFile* rig, std::string* error, unsigned calibration_seed = 1);

// --detector: which edge detector Stage 1 uses ("otsu", the default; "floor", the floor-appearance
// model; "thesis", Alg. 4.1 as written with the thesis' fixed threshold). Adds the option to cmd.
CLI::Option* AddDetectorOption(CLI::App* cmd, std::string& detector);

// `--mopboard-depth CM` and `--mopboard-depth-sigma CM`: how far the mopboard's face stands proud
// of the plaster, as the user measured it, so that walls are reported plaster to plaster.
void AddMopboardDepthOptions(CLI::App* cmd, layout::MopboardDepth& depth);
// A depth read with a ruler to the millimetre: its 1-sigma uncertainty (cm), --mopboard-depth-sigma's default.
inline constexpr double kRulerSigmaCm = 0.1;

// The detector a replay of `session` (rebuild, survey --resume) uses: the one it was recorded with
// ("otsu" for sessions recorded before the session kept it). `given` is --detector's value, empty
// when not given; given, it must be the recorded one (another would find other walls than the
// survey did). Returns false with *error set on a mismatch.
bool SessionDetector(const io::Session& session, const std::string& given, std::string* detector, std::string* error);

// Stage 1's perception from the rig file: its lower table, the rig, the body's box; the named
// detector (as --detector takes it), otherwise default options. Precondition: rig.lower_table is
// set and detector one of --detector's names.
navigation::Perception SurveyPerception(const io::RigFile& rig, const std::string& detector = "otsu");

// Stage 3's view of the rig file: both tables, the rig and the lower image's vehicle mask;
// nullopt when the rig has no upper camera table.
std::optional<layout::RigViews> HouseRigViews(const io::RigFile& rig);

}  // namespace omnihouse::cli
