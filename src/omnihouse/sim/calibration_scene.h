// SPDX-License-Identifier: MIT
#pragma once

// The rendered calibration scene (issue 3 §4): the calibration object's marks as small emissive
// spheres in a dark, far-walled room, rendered through the exact mirror by the Renderer (the
// physical world), then DETECTED in the 8-bit image with OpenCV and IDENTIFIED from the known
// layout only. The detection side (DetectMirrorDisc, DetectMarks, IdentifyMarks) sees nothing
// but the image, the camera's gamma and the marks' measured 3-D positions: never the hardware,
// its mirror model or the marks' true positions (DESIGN.md, "Honesty rules").

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "omnihouse/camera/landmark_calibration.h"
#include "omnihouse/camera/rig.h"
#include "omnihouse/camera/rig_calibration.h"
#include "omnihouse/geometry/result.h"
#include "omnihouse/sim/hardware.h"
#include "omnihouse/sim/calibration_object.h"
#include "omnihouse/sim/renderer.h"

namespace omnihouse::sim {

struct CalibrationSceneOptions {
  // Poles x marks, pole distance, ceiling height (the room's), seed. pixel_noise_px is unused:
  // the pixels here come from detection in rendered images.
  CalibrationObjectOptions layout;
  double mark_radius_fraction = 0.01;   // sphere radius / its distance from O_m, in (0, 0.05]
  double mark_emission = 1.0;           // radiance of the marks, > 0
  double elevation_margin_deg = 1.5;    // marks kept this far inside the camera's elevation range
  double floor_clearance_cm = 2.0;      // marks' surfaces this far above the floor / below the ceiling
  double room_half_size_cm = 2000.0;    // the dark box room around the mast
  double room_albedo = 0.05;            // of every surface of the room (dim: the mirror disc shows)
  // The cameras. The constructor hides the robot (its body would cover the steep floor marks),
  // turns the ceiling lights off (ambient only) and uses 9 samples per pixel; sensor noise stays on.
  RenderOptions render;
  // Detection: a pixel belongs to a mark when its linear value exceeds this fraction of the
  // brightest pixel of the image (> 0, < 1).
  double detection_threshold = 0.2;
  // The user's tape: each measured coordinate within +-this of the truth, cm, >= 0.
  double tape_error_cm = 0.3;

  CalibrationSceneOptions();
};

// A mark of the layout: where it really is (the scene renders it there), where the user's tape
// says it is, and which ray (pole) it sits on. p_in_ccs_cm is the user's view used to identify it
// in the image: the measured position in the nominal CCS (mount only, no yaw, nominal height).
struct SceneMark {
  std::string id;
  Eigen::Vector3d p_in_ccs_cm = Eigen::Vector3d::Zero();
  int ray = 0;   // index into the layout's rays: 0 .. poles-1 the poles, poles the focal ray
  Eigen::Vector3d p_true_in_local_cm = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_measured_in_local_cm = Eigen::Vector3d::Zero();
  bool on_floor = false;  // on a stand on the floor, where its ray meets the floor before the pole
};

// The scene's marks for one camera, placed through the unit's true camera (the scene is the
// world). The first two are the focal pair: "L0" near (40 % of its ray's reach) and "L1" far,
// placed on the ray from the true focal point O_m through L0's centre, as a person does who moves
// L1 until it hides behind L0 in the image. The measured positions carry tape-measure error: the
// object's placement as a whole (one offset per axis) and each focal mark's own, each uniform
// within +-options.tape_error_cm, seeded by options.layout.seed and the camera. A mark whose ray
// meets the floor before its pole stands on the floor, on a stand of floor_clearance_cm: its
// height is its stand's and its own radius, known, and only where it stands is taped (its x and
// y carry the error, the object's offset for the object's marks and the far focal mark's own for
// it; its z does not). The tape's error in height would otherwise be the floor's: every floor
// point the lower camera sees scales by it (0.51 % RMS over 60 drawn units, against 0.066 % RMS,
// worst 0.123 %, with the stands' heights known).
std::vector<SceneMark> CalibrationSceneLayout(const Hardware& hardware, camera::CameraId id,
                                              const CalibrationSceneOptions& options);

// ---- Detection side: image only -------------------------------------------------------------

// The mirror's image disc: a least-squares circle through the outer boundary of the non-black
// region (pixels off the mirror are exactly 0). Its centre estimates the image centre.
struct MirrorDisc {
  Eigen::Vector2d center_px = Eigen::Vector2d::Zero();
  double radius_px = 0.0;
  double fit_rms_px = 0.0;
};
std::optional<MirrorDisc> DetectMirrorDisc(const cv::Mat& image8);  // 8-bit grey or BGR

// A bright blob: the intensity-weighted centroid (linearized by gamma, local background removed)
// over its connected component grown by 2 px.
struct DetectedBlob {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  int area_px = 0;      // pixels above threshold
  double flux = 0.0;    // sum of background-subtracted linear values
};
std::vector<DetectedBlob> DetectMarks(const cv::Mat& image8, double gamma, double relative_threshold);  // 8-bit grey or BGR

// Identification from the layout only: each blob goes to the ray whose azimuth (the marks'
// common azimuth in the CCS) is nearest to its image angle around `center` (rotational invariance),
// if within half the smallest gap between ray azimuths; on each ray the blobs, in order of radius,
// are the marks in order of elevation (f_r grows with elevation). A ray with more or fewer blobs
// than marks is not identified (all its marks reported missing).
struct Identification {
  std::vector<camera::Landmark> landmarks;  // identified marks with their detected pixels
  std::vector<std::string> missing;         // marks not found or not identified
  int unassigned_blobs = 0;                 // blobs on no ray, or on an ambiguous one
};
Identification IdentifyMarks(const std::vector<DetectedBlob>& blobs, const Eigen::Vector2d& center,
                             const std::vector<SceneMark>& marks);

// ---- The whole procedure for one camera --------------------------------------------------------

struct CalibrationSceneObservation {
  // The identified marks with their measured positions and detected pixels, the focal pair first
  // when both were found, and the mirror disc's centre as the centre guess.
  camera::CameraSightings sightings;
  std::vector<std::string> missing;
  int unassigned_blobs = 0;
  MirrorDisc disc;                        // the image-centre estimate used for identification
  double focal_pair_separation_px = 0.0;  // |pixel(L0) - pixel(L1)|, as detected (0 if not found)
  cv::Mat image;                          // the render with every mark but the far one
  cv::Mat far_mark_image;                 // the render with the far mark alone (L0 removed)
};

// Renders the camera's marks through the unit (the far focal mark in a second render, with L0
// taken away: it would hide it), detects and identifies them. Precondition: hardware and options
// are valid.
CalibrationSceneObservation ObserveCalibrationScene(const Hardware& hardware, camera::CameraId id,
                                                    const CalibrationSceneOptions& options);
// Both cameras with one Renderer (the ray bundles are built once); [0] lower, [1] upper.
std::array<CalibrationSceneObservation, 2> ObserveCalibrationScenes(const Hardware& hardware,
                                                                    const CalibrationSceneOptions& options);

// The drift calibration's room (`omnihouse calibrate-odometry --scene wall`): a hall 8 m long and
// 3 m wide, plain and lit, the robot's start 75 cm (mast to wall) beside its long wall 2, facing
// along it with the wall on its left, 6 m of clear floor ahead.
Room DriftCalibrationRoom();

// `omnihouse calibrate --scene default` without the files: both cameras observed in the scene and
// calibrated from what was seen (camera::CalibrateCameraFromSightings). The rig holds what the
// calibration found (focal heights, yaws) and the nominal mounts and l_bias; nothing of the
// hardware but what its images showed.
struct SceneCalibration {
  camera::RigOptions rig;
  std::array<camera::CameraCalibration, 2> cameras;   // [0] lower, [1] upper
  std::array<CalibrationSceneObservation, 2> seen;
};
Result<SceneCalibration> CalibrateInScene(const Hardware& hardware, const CalibrationSceneOptions& options = {},
                                          const camera::TableCoverage& coverage = {});

}  // namespace omnihouse::sim
