// SPDX-License-Identifier: MIT
#include "omnihouse/cli/calibrate_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <spdlog/fmt/fmt.h>

#include "omnihouse/camera/checkerboard_calibration.h"
#include "omnihouse/camera/landmark_calibration.h"
#include "omnihouse/camera/mirror.h"
#include "omnihouse/camera/pano_table.h"
#include "omnihouse/camera/rig.h"
#include "omnihouse/camera/rig_calibration.h"
#include "omnihouse/cli/exit_codes.h"
#include "omnihouse/cli/hardware_option.h"
#include "omnihouse/cli/odometry_setup.h"
#include "omnihouse/cli/output_paths.h"
#include "omnihouse/io/corners_file.h"
#include "omnihouse/io/image_file.h"
#include "omnihouse/io/landmarks_file.h"
#include "omnihouse/io/rig_file.h"
#include "omnihouse/io/table_file.h"
#include "omnihouse/sim/calibration_scene.h"
#include "omnihouse/vision/checkerboard_corners.h"

namespace omnihouse::cli {
namespace {

namespace fs = std::filesystem;
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

struct CalibrateArgs {
  std::string landmarks;
  std::string corners;
  std::string images;
  int holdout = 2;
  int pixel_origin = 0;
  std::string scene;
  std::string hardware;
  double tape_error_cm = -1;  // < 0: TapeErrorFor(hardware)
  std::string out;
  std::string camera = "lower";
  bool decentering = false;
  bool refine_corners = false;
  int azimuth_samples = 360;
  int elevation_samples = 161;
  double table_margin_deg = 1.5;
  unsigned seed = 1;  // the scene's tape readings and the drift run's chance (CalibrateSceneInto)
};

int Fail(int code, const std::string& message) {
  std::cerr << "omnihouse calibrate: " << message << "\n";
  return code;
}

camera::TableCoverage CoverageOf(const CalibrateArgs& args) {
  return {args.azimuth_samples, args.elevation_samples, args.table_margin_deg};
}

camera::PanoTableOptions TableOptionsFor(const camera::RadialCamera& cam, const CalibrateArgs& args) {
  return camera::CoveringTableOptions(cam, CoverageOf(args));
}

// A table file's free-form "calibration" record.
std::string CalibrationRecord(const std::string& method, const std::string& source, int used, const char* used_name,
                              double rms_px, double max_px, const std::string& extra = "") {
  return fmt::format(R"({{"method": "{}", "source": "{}", "{}": {}, "rms_px": {:.4f}, "max_px": {:.4f}{}}})", method,
                     source, used_name, used, rms_px, max_px, extra);
}

struct LandmarkTable {
  io::TableFile file;
  std::optional<double> focal_height_cm;  // |O_m O_w| by (3.13), when the file gave a focal pair
};

// Landmark learning of one camera's landmarks file into its table. Prints the summary.
Result<LandmarkTable> CalibrateLandmarksFile(const std::string& path, const CalibrateArgs& args) {
  using R = Result<LandmarkTable>;
  const auto file = io::ReadLandmarksFile(path);
  if (!file) return R::Error(file.error());
  camera::LandmarkCalibrationOptions options;
  options.width_px = file->width_px;
  options.height_px = file->height_px;
  // The camera's lean with it, as the calibration scene fits it: the same table from its file.
  const auto calibration = camera::CalibrateTiltedFromLandmarks(file->landmarks, options);
  if (!calibration) return R::Error(path + ": " + calibration.error());
  const camera::RadialCamera& cam = calibration->camera.camera;
  const Eigen::Vector2d& lean = calibration->camera.tilt_rad;
  const camera::PanoTableOptions table_options = camera::CoveringTableOptions(calibration->camera, CoverageOf(args));
  if (const std::string e = table_options.Check(); !e.empty()) return R::Error("table: " + e);

  const auto& s = calibration->summary;
  std::cout << fmt::format("{} camera ({}):\n", camera::CameraName(file->camera), path);
  if (file->focal_height_above_reference_cm)
    std::cout << fmt::format("  focal point (3.13): {:.2f} cm from the reference point along the mirror axis\n",
                             std::abs(*file->focal_height_above_reference_cm));
  std::cout << fmt::format("  landmarks used:     {}\n", s.landmarks_used)
            << fmt::format("  residual:           RMS {:.3f} px, max {:.3f} px ({})\n", s.rms_px, s.max_px,
                           s.worst_landmark)
            << fmt::format("  lean on the mast:   {:.3f} deg (without it, RMS {:.3f} px)\n", lean.norm() * kRadToDeg,
                           calibration->untilted_rms_px)
            << fmt::format("  elevation range:    {:.1f} to {:.1f} deg (in the camera's own frame)\n", s.min_elevation_rad * kRadToDeg,
                           s.max_elevation_rad * kRadToDeg)
            << fmt::format("  image centre:       ({:.2f}, {:.2f}) px\n", cam.center_px.x(), cam.center_px.y())
            << fmt::format("  table:              {} x {} entries, {:.1f} to {:.1f} deg\n", table_options.azimuth_samples,
                           table_options.elevation_samples, table_options.min_elevation_rad * kRadToDeg,
                           table_options.max_elevation_rad * kRadToDeg);

  LandmarkTable table;
  table.file.camera = file->camera;
  table.file.table = camera::TableOf(calibration->camera, table_options);
  table.file.model = cam;  // in the camera's own frame: the record gives its lean
  table.file.calibration_json =
      CalibrationRecord("landmarks", fs::path(path).filename().string(), s.landmarks_used, "landmarks", s.rms_px, s.max_px,
                        fmt::format(R"(, "lean_rad": [{:.8f}, {:.8f}])", lean.x(), lean.y()));
  if (file->focal_height_above_reference_cm) table.focal_height_cm = std::abs(*file->focal_height_above_reference_cm);
  return table;
}


int RunLandmarks(const CalibrateArgs& args) {
  if (const auto problem = OutputFileProblem(args.out)) return Fail(kExitBadInput, *problem);
  auto table = CalibrateLandmarksFile(args.landmarks, args);
  if (!table) return Fail(kExitBadInput, table.error());
  if (const auto written = io::WriteTableFile(args.out, table->file); !written)
    return Fail(kExitJobFailed, written.error());
  std::cout << "Pano-mapping table written to " << args.out << "\n";
  return kExitOk;
}

int RunCorners(const CalibrateArgs& args) {
  if (const auto problem = OutputFileProblem(args.out)) return Fail(kExitBadInput, *problem);
  auto file = io::ReadCornersFile(args.corners);
  if (!file) return Fail(kExitBadInput, file.error());
  std::vector<camera::CheckerboardView>& views = *file;
  std::vector<std::string> names;
  for (const auto& v : views) names.push_back(v.name);
  const auto size = io::ReadCommonImageSize(args.images, names);
  if (!size) return Fail(kExitBadInput, size.error());
  const camera::CheckerboardCalibrationOptions defaults;
  int rejected_corners = 0;
  for (size_t k = 0; k < views.size(); ++k) {
    camera::CheckerboardView& view = views[k];
    const std::string where = fmt::format("{}: images[{}] ({})", args.corners, k, view.name);
    if (static_cast<int>(view.image_points_px.size()) < defaults.min_points_per_view)
      return Fail(kExitBadInput, fmt::format("{}: {} corners, at least {} needed", where, view.image_points_px.size(),
                                             defaults.min_points_per_view));
    for (size_t i = 0; i < view.image_points_px.size(); ++i) {
      Eigen::Vector2d& p = view.image_points_px[i];
      p -= Eigen::Vector2d::Constant(args.pixel_origin);  // to (0, 0) at the top-left pixel's centre
      if (p.x() < -0.5 || p.y() < -0.5 || p.x() > size->width_px - 0.5 || p.y() > size->height_px - 0.5)
        return Fail(kExitBadInput, fmt::format("{}.image_points_uv[{}]: ({:.2f}, {:.2f}) is outside the {}x{} image",
                                               where, i, p.x() + args.pixel_origin, p.y() + args.pixel_origin,
                                               size->width_px, size->height_px));
    }
  }
  if (args.refine_corners) {
    // Every corner moved to its image's saddle, or dropped (vision/checkerboard_corners.h).
    std::cout << "Corners refined from the images:\n";
    for (size_t k = 0; k < views.size(); ++k) {
      camera::CheckerboardView& view = views[k];
      const auto image = io::ReadGreyImage(fs::path(args.images) / view.name);
      if (!image) return Fail(kExitBadInput, image.error());
      if (image->cols != size->width_px || image->rows != size->height_px)
        return Fail(kExitBadInput, fmt::format("{}: is {}x{} px read as grey, expected {}x{}",
                                               (fs::path(args.images) / view.name).string(), image->cols, image->rows,
                                               size->width_px, size->height_px));
      const vision::CornerRefinement refined = vision::RefineCorners(*image, view);
      double moved = 0.0;
      for (const vision::RefinedCorner& c : refined.corners)
        if (c.kept) moved = std::max(moved, c.moved_px());
      std::cout << fmt::format("    {:<20} {:>3} kept, {:>2} rejected, moved at most {:.2f} px\n", view.name,
                               refined.view.image_points_px.size(), refined.rejected, moved);
      if (static_cast<int>(refined.view.image_points_px.size()) < defaults.min_points_per_view)
        return Fail(kExitJobFailed, fmt::format("{}: images[{}] ({}): only {} of {} corners found in the image, at least {} needed",
                                                args.corners, k, view.name, refined.view.image_points_px.size(),
                                                view.image_points_px.size(), defaults.min_points_per_view));
      rejected_corners += refined.rejected;
      view = refined.view;
    }
  }
  if (args.holdout < 0 || args.holdout > static_cast<int>(views.size()) - 3)
    return Fail(kExitBadInput, fmt::format("--holdout {}: must leave at least 3 of the {} images for training",
                                           args.holdout, views.size()));
  const std::vector<camera::CheckerboardView> train(views.begin(), views.end() - args.holdout);
  const std::vector<camera::CheckerboardView> held(views.end() - args.holdout, views.end());
  camera::CheckerboardCalibrationOptions options;
  options.fit_tangential = args.decentering;
  const auto calibration = camera::CalibrateFromCheckerboards(train, size->width_px, size->height_px, options);
  if (!calibration.summary.success)
    return Fail(kExitJobFailed, args.corners + ": calibration failed: " + calibration.summary.message);
  const auto& s = calibration.summary;
  std::cout << fmt::format("Checkerboard calibration ({}, {} x {} px):\n", args.corners, size->width_px, size->height_px)
            << fmt::format("  training images:    {} ({})\n", train.size(), s.BriefReport());
  for (const auto& v : s.per_view)
    std::cout << fmt::format("    {:<20} {:>3} corners  RMS {:.3f} px  max {:.3f} px\n", v.name, v.num_points, v.rms_px, v.max_px);
  std::string heldout_record;
  if (!held.empty()) {
    const auto check = camera::EstimateBoardPoses(calibration.camera, held, options);
    if (!check.summary.success) return Fail(kExitJobFailed, "held-out check failed: " + check.summary.message);
    heldout_record = fmt::format(R"(, "heldout_images": {}, "heldout_rms_px": {:.4f}, "heldout_max_px": {:.4f})",
                                 held.size(), check.summary.rms_px, check.summary.max_px);
    std::cout << fmt::format("  held-out images:    {} (RMS {:.3f} px, max {:.3f} px)\n", held.size(),
                             check.summary.rms_px, check.summary.max_px);
    for (const auto& v : check.summary.per_view)
      std::cout << fmt::format("    {:<20} {:>3} corners  RMS {:.3f} px  max {:.3f} px\n", v.name, v.num_points, v.rms_px, v.max_px);
  }
  const camera::RadialCamera& cam = calibration.camera;
  std::cout << fmt::format("  image centre:       ({:.2f}, {:.2f}) px\n", cam.center_px.x(), cam.center_px.y())
            << fmt::format("  elevation range:    {:.1f} to {:.1f} deg\n", cam.min_elevation_rad * kRadToDeg,
                           cam.max_elevation_rad * kRadToDeg);
  if (args.decentering)
    std::cout << fmt::format("  decentering:        p1 {:.6f}, p2 {:.6f} (over {:.0f} px)\n", cam.tangential.x(),
                             cam.tangential.y(), cam.tangential_scale_px);
  const camera::PanoTableOptions table_options = TableOptionsFor(cam, args);
  if (const std::string e = table_options.Check(); !e.empty()) return Fail(kExitJobFailed, "table: " + e);
  io::TableFile table;
  table.camera = args.camera == "upper" ? camera::CameraId::kUpper : camera::CameraId::kLower;
  table.table = camera::PanoTable::Build(cam, table_options);
  table.model = cam;
  if (args.refine_corners) heldout_record += fmt::format(R"(, "refined_corners": true, "rejected_corners": {})", rejected_corners);
  table.calibration_json = CalibrationRecord("checkerboard", fs::path(args.corners).filename().string(),
                                             static_cast<int>(train.size()), "images", s.rms_px, s.max_px,
                                             heldout_record);
  if (const auto written = io::WriteTableFile(args.out, table); !written) return Fail(kExitJobFailed, written.error());
  std::cout << "Pano-mapping table written to " << args.out << "\n";
  return kExitOk;
}

// The calibration scene (§3.2.2, Fig. 3.5) for both cameras of the unit: the calibration object
// rendered through the simulated cameras, its marks detected and identified in the images alone,
// each camera calibrated from them (sim::CalibrateInScene); then the odometer's drift run beside a
// wall; written as the calibrated rig with its tables, and each camera's landmarks file and
// rendered scene beside it.
int RunScene(const CalibrateArgs& args, const sim::Hardware& hardware) {
  if (args.scene != "default")
    return Fail(kExitBadInput, "--scene " + args.scene + ": unknown scene, expected \"default\"");
  if (const fs::path parent = fs::path(args.out).parent_path(); !parent.empty()) {
    std::error_code ec;
    fs::create_directories(parent, ec);  // the output's folder, as `make run` expects
  }
  if (const auto problem = OutputFileProblem(args.out)) return Fail(kExitBadInput, *problem);
  std::cout << "Calibration scene: the calibration object rendered through both simulated cameras of the unit\n"
               "\"" << hardware.name << "\", its marks detected and identified in the images (OpenCV), placed and\n"
               "measured as a person does (tape-measure error), nothing taken from the hardware.\n";
  sim::CalibrationSceneOptions scene;
  scene.tape_error_cm = args.tape_error_cm;
  scene.layout.seed = args.seed;
  const auto calibrated = sim::CalibrateInScene(hardware, scene, CoverageOf(args));
  if (!calibrated) return Fail(kExitJobFailed, calibrated.error());
  io::RigFile rig_file;
  rig_file.rig = calibrated->rig;
  const fs::path out(args.out);
  const std::string stem = (out.parent_path() / out.stem()).string();
  std::string written;
  for (const camera::CameraId id : {camera::CameraId::kLower, camera::CameraId::kUpper}) {
    const int k = id == camera::CameraId::kLower ? 0 : 1;
    const sim::CalibrationSceneObservation& view = calibrated->seen[k];
    const camera::CameraCalibration& cal = calibrated->cameras[k];
    // The landmarks file keeps the marks in the calibrated CCS, given from the mast's foot along
    // the axis ("axis" frame), so that `calibrate --landmarks` on it gives the same table.
    io::LandmarksFile landmarks;
    landmarks.camera = id;
    landmarks.width_px = view.sightings.width_px;
    landmarks.height_px = view.sightings.height_px;
    landmarks.landmarks = cal.landmarks_in_ccs;
    landmarks.focal_pair = cal.focal_pair;
    landmarks.focal_height_above_reference_cm =
        id == camera::CameraId::kLower ? cal.focal_height_cm : -cal.focal_height_cm;
    const std::string landmarks_path = stem + "." + camera::CameraName(id) + ".landmarks.json";
    if (const auto w = io::WriteLandmarksFile(landmarks_path, landmarks); !w) return Fail(kExitJobFailed, w.error());
    const std::string image_path = stem + "." + camera::CameraName(id) + ".scene.png";
    if (!cv::imwrite(image_path, view.image)) return Fail(kExitJobFailed, "cannot write " + image_path);
    const auto& s = cal.fit.summary;
    std::cout << fmt::format("{} camera: {} marks detected, image centre ({:.2f}, {:.2f}) px\n", camera::CameraName(id),
                             s.landmarks_used, cal.fit.camera.center_px.x(), cal.fit.camera.center_px.y())
              << fmt::format("  focal point (3.13): {:.2f} cm above the mast's foot; yaw {:.2f} deg\n",
                             cal.focal_height_cm, cal.yaw_rad * kRadToDeg)
              << fmt::format("  residual:           RMS {:.3f} px, max {:.3f} px ({})\n", s.rms_px, s.max_px, s.worst_landmark)
              << fmt::format("  lean on the mast:   {:.3f} deg (without it, RMS {:.3f} px)\n",
                             cal.tilt_rad.norm() * kRadToDeg, cal.untilted_rms_px);
    (id == camera::CameraId::kLower ? rig_file.lower_table : rig_file.upper_table) = cal.table;
    written += fmt::format("  {} and {}\n", landmarks_path, image_path);
  }
  // Then the odometer, as the thesis does before a survey (§3.3): the unit measures its own drift
  // beside a wall with the lower camera just calibrated (omnihouse calibrate-odometry --scene wall).
  const auto drift = CalibrateDriftInScene(hardware, rig_file, args.tape_error_cm, args.seed);
  if (!drift) return Fail(kExitJobFailed, "the drift calibration run failed: " + drift.error());
  rig_file.odometer.drift = drift->fit.curve;
  rig_file.odometer.noise = navigation::WithMeasuredNoise(*drift, rig_file.odometer.noise);
  rig_file.odometer.wheels = navigation::WithMeasuredWheels(*drift, rig_file.odometer.wheels);
  std::cout << fmt::format("odometer: {} straight moves beside a wall: {:+.2f} cm to the left after 150 cm "
                           "(fit RMS {:.3f} cm)\n",
                           drift->trials.size(), drift->fit.curve.DeviationCm(150.0), drift->fit.rms_residual_cm)
            << "  " << OdometerNoiseLine(*drift, rig_file.odometer.noise) << "\n";
  if (const auto w = io::WriteRigFile(args.out, rig_file, io::TableStorage::kSiblingFiles); !w)
    return Fail(kExitJobFailed, w.error());
  std::cout << "Output written to " << fs::absolute(args.out).lexically_normal().string()
            << " (the calibrated rig, its tables beside it as " << out.stem().string()
            << ".lower/upper.table.json),\nwith the landmarks and the rendered scenes:\n"
            << written;
  return kExitOk;
}

}  // namespace

int CalibrateSceneInto(const std::string& out_path, const sim::Hardware& hardware, double tape_error_cm, unsigned seed) {
  CalibrateArgs args;
  args.scene = "default";
  args.tape_error_cm = tape_error_cm;
  args.seed = seed;
  args.out = out_path;
  return RunScene(args, hardware);
}

void AddCalibrateCommand(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = app.add_subcommand("calibrate", "Calibrate an omni-camera into a pano-mapping table (§3.2)");
  auto* landmarks = cmd->add_option("--landmarks", args->landmarks,
                                    "Landmarks file (omnihouse.landmarks/1): known 3-D points and their pixels")
                        ->check(CLI::ExistingFile);
  auto* corners = cmd->add_option("--corners", args->corners,
                                  "Checkerboard corners file (JSON) of real images with unknown board poses")
                      ->check(CLI::ExistingFile);
  auto* images = cmd->add_option("--images", args->images, "Folder of the checkerboard images (with --corners)")
                     ->check(CLI::ExistingDirectory);
  cmd->add_option("--holdout", args->holdout, "With --corners: the last K images are held out to check the fit")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--camera", args->camera, "With --corners: which camera of the rig the table is for")
      ->capture_default_str()
      ->check(CLI::IsMember({"lower", "upper"}));
  cmd->add_option("--pixel-origin", args->pixel_origin,
                  "With --corners: the pixel coordinates of the top-left pixel's centre in the corners file "
                  "(1 for MATLAB-made files such as the OCamCalib and Mei samples)")
      ->capture_default_str()
      ->check(CLI::IsMember({0, 1}));
  cmd->add_flag("--decentering", args->decentering,
                "With --corners: also fit decentering terms (p1, p2) for a slightly tilted mirror");
  auto* refine = cmd->add_flag("--refine-corners", args->refine_corners,
                               "With --corners: move every corner to the checkerboard saddle nearest it in its image "
                               "(sub-pixel), and drop those the image does not show");
  auto* scene = cmd->add_option("--scene", args->scene,
                                "Calibrate both cameras of the simulated unit from a rendered calibration scene (\"default\")");
  AddHardwareOption(cmd, args->hardware)->needs(scene);
  cmd->add_option("--tape-error", args->tape_error_cm,
                  "With --scene: how far off (cm, each coordinate) the person's tape puts the calibration object's "
                  "marks; default 0.3, 0 with --hardware ideal")
      ->check(CLI::Range(0.0, 5.0))
      ->needs(scene);
  // Checked in the callback rather than with ->required(), so that an unknown argument is named first.
  cmd->add_option("--out", args->out, "Output: the table file (--landmarks, --corners) or the calibrated rig file (--scene)");
  cmd->add_option("--azimuth-samples", args->azimuth_samples, "Table columns M (3.18)")->capture_default_str()->check(CLI::Range(36, 3600));
  cmd->add_option("--elevation-samples", args->elevation_samples, "Table rows N (3.19)")->capture_default_str()->check(CLI::Range(8, 3600));
  cmd->add_option("--table-margin", args->table_margin_deg,
                  "Degrees the table reaches beyond the calibrated elevations (f_r extrapolated there)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  landmarks->excludes(corners)->excludes(scene);
  corners->excludes(scene)->needs(images);
  images->needs(corners);
  refine->needs(corners);
  cmd->footer(
      "Examples:\n"
      "  omnihouse calibrate --landmarks lower.landmarks.json --out lower.table.json\n"
      "  omnihouse calibrate --corners corners_VMRImage.json --images vmr/ --pixel-origin 1 --holdout 2 \\\n"
      "      --decentering --out vmr.table.json\n"
      "  omnihouse calibrate --scene default --out out/rig-calibrated.json");
  cmd->callback([args, cmd, &exit_code] {
    if (args->out.empty()) throw CLI::RequiredError("--out");
    if (!args->landmarks.empty()) exit_code = RunLandmarks(*args);
    else if (!args->corners.empty()) exit_code = RunCorners(*args);
    else if (!args->scene.empty()) {
      const auto hardware = LoadHardware(args->hardware);
      if (args->tape_error_cm < 0) args->tape_error_cm = TapeErrorFor(args->hardware);
      exit_code = hardware ? RunScene(*args, *hardware) : Fail(kExitBadInput, hardware.error());
    }
    else throw CLI::RequiredError("one of --landmarks, --corners or --scene");
    (void)cmd;
  });
}

}  // namespace omnihouse::cli
