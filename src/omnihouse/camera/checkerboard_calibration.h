// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "omnihouse/camera/radial.h"

namespace omnihouse::camera {

// One checkerboard image: board corners on the board plane (mm, board frame, Z = 0) and the
// pixels where they were seen (px, (0, 0) the centre of the top-left pixel, x right, y down).
// board_points_mm[i] matches image_points_px[i].
struct CheckerboardView {
  std::string name;  // a label for reports (e.g. the image file name); may be empty
  std::vector<Eigen::Vector3d> board_points_mm;
  std::vector<Eigen::Vector2d> image_points_px;
};

// Where a board sits: p_in_ccs = ccs_from_board * p_in_board (mm).
using BoardPose = Eigen::Isometry3d;

// Reprojection error of one view, px.
struct ViewReprojectionError {
  std::string name;
  int num_points = 0;
  double rms_px = 0.0;  // sqrt(mean |pixel - Project(pose * X)|^2)
  double max_px = 0.0;
};

// Settings of CalibrateFromCheckerboards and EstimateBoardPoses.
struct CheckerboardCalibrationOptions {
  // Degree N of the back-projection polynomial g(r) = a_0 + a_2 r^2 + ... + a_N r^N of the linear
  // initialization (Scaramuzza 2006, a_1 = 0). In [2, 6].
  int linear_polynomial_degree = 4;
  // The linear initialization tries centres on a square grid around the image centre: half-width
  // in px ([0, 0.25 * min(width, height)]) and the number of steps per side (odd, [1, 101]).
  // The best cell is then refined by successive halving.
  double center_search_half_width_px = 40.0;
  int center_search_steps = 9;
  // Also fit the symmetric image stretch [[1 + a, b], [b, 1]] (non-square pixels or a slightly
  // tilted sensor); OCamCalib's [c d; e 1] without the gauge direction the board poses absorb.
  bool fit_stretch = true;
  // Also fit Brown's decentering terms (p1, p2) of RadialCamera::tangential (a slightly decentred
  // or tilted mirror). They start from 0 and are freed only in one last plain least-squares solve
  // on the inliers that the radial model's robust pass and rejection rounds settled (the outlier
  // set is not revisited). p1, p2 come out over tangential_scale_px = half the image's smaller
  // side. They trade off against the centre: with them free, the centre moves by up to ~2 px
  // while the projection barely changes (see docs/calibration.md).
  bool fit_tangential = false;
  // Mislocated corners. The calibration first solves with a Cauchy loss of this scale on each
  // point's reprojection error (px, >= 0; 0 = plain least squares), then, if
  // outlier_threshold_sigmas > 0 (0 = off, else >= 2), repeatedly drops the points whose error
  // exceeds that many robust sigmas (sigma = median error / 1.1774, the 2-D Gaussian median) and
  // re-solves by plain least squares on the rest, until the set settles. EstimateBoardPoses
  // always uses plain least squares on all points (it is the held-out measurement).
  double robust_loss_scale_px = 1.0;
  double outlier_threshold_sigmas = 3.5;
  int max_outlier_rounds = 5;  // rejection rounds, each re-estimating sigma; [1, 20]
  // Nonlinear least squares: Ceres iteration cap (> 0) and relative function tolerance (> 0).
  int max_iterations = 200;
  double function_tolerance = 1e-12;
  // Fewest views (>= 2) and fewest points per view (>= 6) accepted.
  int min_views = 3;
  int min_points_per_view = 8;
  // The elevation range of the returned camera: the training points' range widened by this
  // margin on both sides, radians ([0, 0.5]).
  double elevation_margin_rad = 0.02;

  // An empty string when valid, otherwise the first violated constraint.
  std::string Check() const;
};

// What a calibration or a pose-only fit did.
struct CheckerboardCalibrationSummary {
  bool success = false;
  std::string message;      // why it failed (empty on success) or Ceres' termination message
  std::string termination;  // Ceres termination type ("CONVERGENCE", ...), "" if Ceres did not run
  // Ceres cost (0.5 * sum of squared residuals, px^2; robustified in the first pass) at the linear
  // init, and at the end of the last solve (plain, over its inliers). Iterations of all solves.
  double initial_cost = 0.0;
  double final_cost = 0.0;
  int iterations = 0;
  double linear_init_rms_px = 0.0;  // reprojection RMS of the linear initialization
  int num_outliers = 0;              // points left out of the final solve (calibration only)
  double outlier_threshold_px = 0.0;  // the error above which a point counted as an outlier
  double inlier_rms_px = 0.0;         // RMS over the points of the final solve
  double rms_px = 0.0;              // over all points of all views, outliers included
  double max_px = 0.0;
  std::vector<ViewReprojectionError> per_view;

  // One line: success, termination, costs, iterations, RMS / max px.
  std::string BriefReport() const;
};

struct CheckerboardCalibration {
  RadialCamera camera;
  std::vector<BoardPose> ccs_from_board;  // one per input view, same order
  CheckerboardCalibrationSummary summary;
};

// Fits the image centre, the radial stretching function f_r of (3.14) (RadialPolynomial, degree 5),
// the stretch (if options.fit_stretch), the decentering (if options.fit_tangential) and one board
// pose per view by minimizing the reprojection
// error in px (Ceres; robust pass, then outlier rejection, see the options), after Scaramuzza's
// linear initialization (Scaramuzza, Martinelli, Siegwart, ICVS 2006) with a grid search over the
// centre. Pixels stay in the views' convention (the centre comes out in it). Boards may be
// anywhere around the mirror, including below the horizon. Preconditions
// are checked, not assumed: on bad options or views (too few, unequal lengths, Z != 0,
// non-finite) or a failed fit, summary.success is false and summary.message says why; camera
// and poses are then unspecified.
CheckerboardCalibration CalibrateFromCheckerboards(const std::vector<CheckerboardView>& views,
                                                   int width_px, int height_px,
                                                   const CheckerboardCalibrationOptions& options = {});

struct BoardPoseEstimate {
  std::vector<BoardPose> ccs_from_board;  // one per input view
  CheckerboardCalibrationSummary summary;  // per-view and overall errors over all views
};

// Held-out check: with the camera fixed, estimates each view's board pose (linear init from the
// unprojected bearings, then Ceres on the reprojection error in px) and reports per-view and
// overall RMS / max px over all points (no outlier rejection). Precondition: camera.stretch has the
// form [[1 + a, b], [b, 1]] (as CalibrateFromCheckerboards returns). Failure as for
// CalibrateFromCheckerboards (e.g. a view with fewer than 4 pixels that f_r can invert within the
// camera's elevation range widened by up to 0.2 rad, a stretch of another form, or non-finite
// tangential terms or a tangential_scale_px <= 0).
BoardPoseEstimate EstimateBoardPoses(const RadialCamera& camera,
                                     const std::vector<CheckerboardView>& views,
                                     const CheckerboardCalibrationOptions& options = {});

// The pixel's ray through the camera, inverting RadialCamera::Project with rho in [lo_rad, hi_rad]
// (stretch and decentering by RadialCamera::RadialOffset, then f_r by radius); nullopt where the
// decentering cannot be undone or f_r does not reach the pixel's radius there (or is not
// monotonic).
std::optional<Ray> UnprojectPixel(const RadialCamera& camera, const Eigen::Vector2d& pixel_px,
                                  double lo_rad, double hi_rad);

// Linear board pose from bearings: the plane-to-bearing homography H = [r1 r2 t] from
// b_i x (H [X_i, Y_i, 1]) = 0 (DLT, Hartley-normalized board coordinates), scaled to unit
// rotation columns, signed so the points lie in front along their bearings, and projected onto
// SO(3). Bearings may point anywhere (no pinhole assumption). nullopt for fewer than 4 points or
// a degenerate configuration. Board points in mm with Z = 0.
std::optional<BoardPose> BoardPoseFromBearings(const std::vector<Eigen::Vector3d>& board_points_mm,
                                               const std::vector<Eigen::Vector3d>& bearings);

}  // namespace omnihouse::camera
