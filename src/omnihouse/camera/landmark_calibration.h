// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "omnihouse/camera/radial.h"
#include "omnihouse/geometry/result.h"

namespace omnihouse::camera {

// A landmark pair of §3.2.2: a space point with known position and the pixel it is seen at.
struct Landmark {
  std::string id;                 // for messages, e.g. "L7"
  Eigen::Vector3d p_in_ccs_cm;    // relative to the mirror's focal point O_m (CCS), cm
  Eigen::Vector2d pixel;          // x right, y down, (0, 0) the centre of the top-left pixel
};

struct LandmarkCalibrationOptions {
  // Fewer landmarks than this are refused. The unknowns are 6 coefficients (+2 for the centre).
  int min_landmarks = 6;
  // Estimate the image centre (u_0, v_0) jointly with f_r (the thesis assumes it is known).
  bool estimate_center = true;
  // The image centre when it is not estimated, px.
  Eigen::Vector2d known_center_px{319.5, 239.5};
  // A fit whose RMS residual exceeds this is refused (px, > 0): landmark positions and pixels that
  // do not belong to one camera (a wrong frame, shuffled pixels) must not yield a table.
  double max_rms_px = 3.0;
  int width_px = 640;   // image size: landmarks outside it are refused
  int height_px = 480;

  std::string Check() const;
};

struct LandmarkCalibrationSummary {
  int landmarks_used = 0;
  double rms_px = 0.0;   // RMS of the 2-D pixel residuals
  double max_px = 0.0;
  std::vector<double> residuals_px;  // per landmark, in input order
  std::string worst_landmark;
  double min_elevation_rad = 0.0;    // the elevation range the landmarks covered
  double max_elevation_rad = 0.0;
  std::string BriefReport() const;
};

struct LandmarkCalibration {
  RadialCamera camera;
  LandmarkCalibrationSummary summary;
};

// Landmark learning (§3.2.2): each landmark gives (theta_k, rho_k) by (3.15) and its pixel. With
// the centre estimated, f_r (3.14) and the centre are the linear least-squares solution of (3.17)
// written in both image coordinates, u_k = u_0 + f_r(rho_k) cos theta_k and
// v_k = v_0 + f_r(rho_k) sin theta_k; with the centre known, it is the thesis' (3.17) over the
// radii r_k of (3.16). Both are solved by column-pivoting Householder QR over scaled rho.
// Errors (named landmark): outside the image, on the mirror axis, non-finite; too few landmarks;
// too few distinct elevations or azimuths to fix the unknowns; an f_r that does not grow with
// elevation; an RMS residual above max_rms_px.
Result<LandmarkCalibration> CalibrateFromLandmarks(const std::vector<Landmark>& landmarks,
                                                   const LandmarkCalibrationOptions& options);

// A camera whose mirror axis leans against the CCS's Z axis (the mast): the camera sits tilted
// on the mast, or the mast leans on the vehicle (issue 13, §3). The lean is the small rotation
// about the horizontal axis (x, y, 0) by |(x, y)| radians that turns a point from the CCS into
// the camera's own frame, in which the radial model (3.20) holds. The thesis' camera is the
// one with no lean.
struct TiltedCamera {
  RadialCamera camera;                              // (3.20) in the camera's own frame
  Eigen::Vector2d tilt_rad = Eigen::Vector2d::Zero();  // the rotation vector's x and y

  Eigen::Matrix3d CameraFromCcs() const;
  // The pixel of a ray given in the CCS.
  Eigen::Vector2d Project(const Ray& ray_in_ccs) const;
};

struct TiltedLandmarkCalibration {
  TiltedCamera camera;
  LandmarkCalibrationSummary summary;  // of the fit with the lean
  double untilted_rms_px = 0.0;        // CalibrateFromLandmarks' own RMS, for comparison
};

// Landmark learning with the lean: CalibrateFromLandmarks in the camera's frame for each lean
// tried, the lean chosen by Ceres (Levenberg-Marquardt) to minimise the landmarks' pixel
// residuals. The lean is kept only where the marks show it beyond their scatter (an F-test of
// its two parameters at 1 %); otherwise it is zero and the fit is the thesis'. A lean above
// max_tilt_deg (finite, > 0) is refused (not a camera on a mast: wrong positions). Errors: those
// of CalibrateFromLandmarks, a fit that does not converge, too large a lean.
Result<TiltedLandmarkCalibration> CalibrateTiltedFromLandmarks(const std::vector<Landmark>& landmarks,
                                                               const LandmarkCalibrationOptions& options,
                                                               double max_tilt_deg = 10.0);

}  // namespace omnihouse::camera
