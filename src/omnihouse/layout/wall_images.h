// SPDX-License-Identifier: MIT
#pragma once

// Stage 3 (thesis §5.3.2): every wall of the floor layout as each camera saw it, resampled onto a
// regular grid on the wall's plane — the scanning regions of Alg. 5.2 put side by side.
//
// A vertical line on a wall is a radial scan line L_theta in a coaxial omni-image, so column s of
// a wall image is Alg. 5.2's scan line at the azimuth of that wall point, sampled from the
// mopboard's top (the reverse table look-up with the wall's known distance) upwards. Which image
// a sample comes from follows Alg. 5.2: the wall's own imaging spots N_1..N_m split the wall into
// cover ranges at the projections of their midpoints, and a column is read from the spot whose
// cover range holds it. Beyond the thesis, a sample that spot cannot see (above its camera's
// field of view, hidden by another wall, under the vehicle's body) is read from the nearest other
// stop that sees it, so that a tall window's top or the ceiling's edge is not lost.
//
// Uses only what the calibration gave: the tables' forward look-up, the focal heights, mounts
// and yaws, l_bias, and the vehicle mask computed from them.

#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "omnihouse/camera/pano_table.h"
#include "omnihouse/camera/rig.h"
#include "omnihouse/geometry/pose2.h"
#include "omnihouse/layout/floor_layout.h"

namespace omnihouse::layout {

// The calibrated rig as Stage 3 uses it.
struct RigViews {
  camera::PanoTable lower_table, upper_table;
  camera::RigOptions rig;
  cv::Mat lower_mask;  // CV_8UC1, 255 on the vehicle's body in the lower image (may be empty)
};

// One imaging spot: the pose (GCS from VCS; the refined one when there is one) and its images.
struct StopImages {
  geometry::Pose2 pose;
  cv::Mat lower, upper;  // 8-bit grey or BGR
  int layout_wall = -1;  // the layout wall it followed (its WallData wall), -1 when none
};

// Alg. 5.2 Steps 1-2 on one wall of length `length_cm`: the imaging spots' positions along it
// (their projections, in any order) to each spot's cover range [begin, end] along the wall.
// Consecutive spots (sorted along the wall) meet at the projection of their midpoint; the spots at
// the two ends reach the wall's nearest end. Ranges are clipped to [0, length]. One range per
// input, in input order.
struct CoverRange {
  double begin_cm = 0.0, end_cm = 0.0;
};
std::vector<CoverRange> CoverRanges(double length_cm, const std::vector<double>& along_cm);

struct WallImageOptions {
  double step_cm = 1.0;          // grid spacing along the wall and in height
  // Heights sampled by each camera: the lower camera from the floor (the mopboard, a door's foot),
  // the upper one above the mopboard and past the ceiling (whose edge gives the room's height).
  double lower_z_min_cm = 0.0, lower_z_max_cm = 60.0;
  double upper_z_min_cm = 50.0, upper_z_max_cm = 400.0;
  double max_range_cm = 450.0;   // a stop farther than this from the wall point is not used
  double max_incidence_deg = 75.0;  // nor one that sees the wall this obliquely (from its normal)
  double elevation_margin_deg = 1.0;  // kept inside each table's elevation range (the mirror's rim)
  // Samples seen above this elevation (from the camera's focal point, degrees) are read from a
  // farther stop instead. Measured on the shared rooms: the upper camera's views above about 55
  // degrees (near its mirror's centre, where the calibrated table is least accurate) put the
  // ceiling's edge 0.9-1.9 cm too high and doors' tops up to 2.8 cm too low; with 55 the ceiling
  // is within 0.3-1.0 cm and every edge within 1.3 cm.
  double max_elevation_deg = 55.0;

  std::string Check() const;
};

// A wall through one camera, drawn as an image: row r (0 at the top) at height
// z0 + (rows - r - 0.5) step, column i at s = (i + 0.5) step from corner k along wall k.
struct WallImage {
  int wall = 0;
  camera::CameraId camera = camera::CameraId::kLower;
  double z0_cm = 0.0, step_cm = 1.0, length_cm = 0.0;
  cv::Mat gray;        // CV_32F grey level, NaN where no stop sees the point
  // CV_32FC2 chromaticity, for the upper camera where the stops' images are in colour (else
  // empty): (R - G) / (R + G + B) and (R + G - 2B) / 2(R + G + B) of the 8-bit values, so neutral
  // greys are (0, 0) in any light.
  cv::Mat chroma;
  cv::Mat stop;        // CV_32S index into the stops of the image the sample came from, -1 none
  cv::Mat cm_per_px;   // CV_32F the wall's size of one image pixel there, cm (for uncertainties)

  double S(int column) const { return (column + 0.5) * step_cm; }
  double Z(int row) const { return z0_cm + (gray.rows - row - 0.5) * step_cm; }
};

// The pixel of `camera`'s image at which a stop at `pose` (GCS from VCS) sees the point p (GCS,
// cm, z above the floor), through the calibrated table; nullopt outside the table's elevations
// (less the margin) or the image.
std::optional<Eigen::Vector2d> PixelOf(const Eigen::Vector3d& p, const geometry::Pose2& pose, const RigViews& rig,
                                       camera::CameraId camera, double elevation_margin_deg = 1.0);

// Every wall of `layout` through `camera`. Precondition: options.Check() is empty; the layout's
// corners are counter-clockwise.
std::vector<WallImage> BuildWallImages(const FloorLayout& layout, const std::vector<StopImages>& stops,
                                       const RigViews& rig, camera::CameraId camera,
                                       const WallImageOptions& options = {});

}  // namespace omnihouse::layout
