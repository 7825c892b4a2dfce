// SPDX-License-Identifier: MIT
#pragma once

// Mopboard edge detection in the lower omni-image (thesis Alg. 4.1, issue 4 §1): the floor is
// bright, the mopboard dark; along radial scan lines from the image centre the first run of dark
// pixels beyond the floor is the mopboard, and its first pixel the floor/mopboard edge. The
// detector sees only the image, the image centre (estimated from the image, e.g. by
// sim::DetectMirrorDisc) and what the user configures: never the mirror model.
//
// Angles. A scan azimuth theta points along (u, v) = centre + r (cos theta, sin theta) in pixel
// coordinates: 0 is the image's +u (right), and theta grows from +u towards +v. Because v points
// DOWN in the displayed image, increasing theta turns CLOCKWISE on screen. This is the azimuth
// convention of camera::HyperboloidalMirror::Project/Unproject and of the pano-mapping table
// (atan2(v - v_c, u - u_c)), so Alg. 4.2 can use it unchanged; it is the thesis' counter-clockwise
// azimuth read in a frame whose second axis is +v. To scan a range given counter-clockwise on
// screen [a, b], pass [360 - b, 360 - a].

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

namespace omnihouse::vision {

struct MopboardDetectorOptions {
  // Alg. 4.1 Step 2's grey threshold T in [0, 255]: g >= T is white (floor), g < T black. Unset:
  // chosen per image by Otsu's method over the pixels of the scanned annulus (outside the vehicle
  // mask). Required in thesis_mode.
  std::optional<int> threshold;
  // Side of the square structuring element of the erosion (Step 3) and dilation (Step 4), px;
  // odd, in [1, 15]; 1 disables both.
  int morphology_kernel_px = 3;
  // Scanning range [start, end) in degrees (convention above); finite, end > start,
  // end - start <= 360. Lines at start, start + step, ... below end.
  double scan_start_deg = 0.0;
  double scan_end_deg = 360.0;
  // Angular scanning step, degrees, in (0, 90].
  double angular_step_deg = 1.0;
  // Step 5.2: the first black pixel counts only if followed by at least this many consecutive
  // black pixels along the line (the thesis' 10); in [1, 1000].
  int min_black_run_px = 10;
  // The annulus around the centre that can contain the floor's visible edge, px from the centre:
  // 0 <= inner_radius_px < outer_radius_px. The improved detector thresholds, filters and scans
  // only inside it. Thesis mode scans from the centre (Step 5.1) and stops at outer_radius_px or
  // the image border, whichever is nearer. The default outer radius is "no limit".
  double inner_radius_px = 0.0;
  double outer_radius_px = 1e6;
  // The vehicle mask: empty, or CV_8UC1 of the image's size; non-zero pixels (the robot's own
  // body, mast, housing) are skipped: never an edge, and they break a run of black pixels.
  cv::Mat vehicle_mask;
  // Refine each edge along its scan line to sub-pixel precision: the radius where the linearized
  // intensity crosses half-way between the floor level (before the edge) and the mopboard level
  // (after it). Off: the integer pixel's position is reported.
  bool subpixel = true;
  // The camera's gamma (8-bit value = 255 x^(1/gamma) of the linear value x), used only by the
  // sub-pixel refinement to linearize intensities; > 0, at most 10; 1 for a linear camera.
  double gamma = 2.2;
  // The edge must follow floor: a scan line that leaves the vehicle mask onto a dark pixel (a wall
  // foot hidden behind the body, the mopboard seen above it) reports no edge there, only where it
  // crosses from floor to dark later. Alg. 4.1 takes the first dark pixel, wherever it is.
  bool floor_before_edge = true;
  // Alg. 4.1 exactly: the fixed threshold T, erosion and dilation of the whole image, scanning
  // from the image centre, integer pixels (subpixel, floor_before_edge and the annulus' inner radius are ignored).
  bool thesis_mode = false;

  // Empty when valid, otherwise the first violated constraint (cross-field: thesis_mode needs a
  // threshold). The vehicle mask's size is checked against the image by DetectMopboardEdges.
  std::string Check() const;
};

// One detected floor/mopboard edge point (an element of M_k, (4.17)).
struct EdgePoint {
  double azimuth_rad = 0.0;                      // the scan line's azimuth (convention above)
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // sub-pixel position (= integer_pixel without subpixel)
  Eigen::Vector2i integer_pixel = Eigen::Vector2i::Zero();  // Alg. 4.1's first black pixel p (u, v)
};

// Alg. 4.1 (or the improved version, see the options) on an 8-bit grey (CV_8UC1) or BGR (CV_8UC3)
// image around center_px (pixel coordinates, (0, 0) the centre of the top-left pixel). Returns
// the edge points in scanning order; scan lines that find no qualifying run give none.
// Preconditions (broken ones throw std::invalid_argument naming them): options.Check() is empty, the image is non-empty 8-bit 1 or 3
// channels, the vehicle mask empty or of the image's size and CV_8UC1, center_px finite.
std::vector<EdgePoint> DetectMopboardEdges(const cv::Mat& gray, const Eigen::Vector2d& center_px,
                                           const MopboardDetectorOptions& options);

// Otsu's threshold over the 8-bit values of `image` where `mask` is non-zero (all pixels for an
// empty mask): the T maximizing the between-class variance of {g < T} and {g >= T}; nullopt when
// no pixel is selected or all have one value.
std::optional<int> OtsuThreshold(const cv::Mat& image, const cv::Mat& mask);

}  // namespace omnihouse::vision
