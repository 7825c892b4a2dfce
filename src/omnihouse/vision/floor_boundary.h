// SPDX-License-Identifier: MIT
#pragma once

// The floor's boundary in the lower omni-image, whatever the colours (issue 13 §1): along each
// radial scan line the floor is what the robot is sure of, the stretch just beyond its own body;
// the boundary is where the line leaves that floor's appearance for good. Either polarity, any
// colour: a white mopboard on dark planks, a dark one on light tiles, a painted one on carpet.
//
// Per scan line (azimuths as in mopboard_detector.h), sampled at 1 px steps from where the line
// leaves the vehicle mask:
// 1. the colour profile in linear RGB (the camera's gamma undone), each channel median-filtered
//    along the line so that thin dark lines on the floor (plank seams, tile grout) vanish; samples
//    the camera clips at the line's start (a patch of sunlight the robot stands in) are skipped,
//    and such a line starts where the floor shows again past the patch's penumbra; where it does
//    not, something stands at the patch's end: ahead (within 60 degrees of the sure floor's
//    azimuth) an edge there, elsewhere a hidden foot (the patch may be a sunlit wall beside the
//    robot); a line the patch leaves too short to judge gives nothing;
// 2. the floor's colour: the median of the first reference_px samples, pooled over the
//    neighbouring lines (a few lines starting on something else do not move it); a line whose start
//    is unlike the floor most lines start on is not scanned (it starts on a wall the body hides); the floor's
//    spread (its texture, the noise): pooled over the whole image;
// 3. the departure of each sample from the floor, in brightness and in chromaticity apart, each
//    against a threshold learnt from the floor's own spread (its texture, the noise);
// 4. the boundary: the first sample whose departure, and that of the run of min_run_px samples
//    after it, exceeds the threshold, and where the colour steps (against the samples just before,
//    not only the floor far behind: the floor's shading drifts with distance, and a glossy floor
//    darkens towards a dark mopboard's reflection), placed at the first sample there whose local
//    step is comparable to the largest;
// 5. sub-pixel: the half-way crossing, along the line, of the raw linear colour projected on the
//    step (from the floor's colour before the edge to the band's after it), for either polarity.
// The detector sees only the image, its centre, and the calibration-derived mask and annulus.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "omnihouse/vision/mopboard_detector.h"

namespace omnihouse::vision {

struct FloorBoundaryOptions {
  // Scanning range [start, end) and step, degrees (as MopboardDetectorOptions).
  double scan_start_deg = 0.0;
  double scan_end_deg = 360.0;
  double angular_step_deg = 1.0;
  // The annulus that can hold the floor's visible boundary, px from the centre (Perception fills it
  // from the calibration): 0 <= inner < outer.
  double inner_radius_px = 0.0;
  double outer_radius_px = 1e6;
  // Empty, or CV_8UC1 of the image's size: non-zero pixels are the robot's own body (never floor,
  // never boundary). A line is scanned from where it last leaves the mask.
  cv::Mat vehicle_mask;
  // The camera's gamma (8-bit value = 255 x^(1/gamma)); in (0, 10].
  double gamma = 2.2;
  // Samples at the start of each line (1 px apart) that are taken as floor; in [2, 100].
  int reference_px = 6;
  // Neighbouring lines each side whose reference samples are pooled with the line's own; [0, 30].
  int pool_lines = 4;
  // A line is scanned only if its own start looks like the image's floor: its brightness within
  // start_ratio of the floor's (either way; in (1, 100]: a lamp's shadow on the floor can be a
  // quarter of its lit part) and its chromaticity (linear RGB over its mean) within floor_chroma of
  // the floor's (> 0).
  double start_ratio = 3.0;
  double floor_chroma = 0.15;
  // Where the floor is sure (the image azimuth ahead of the robot, which never drives nearer than
  // its safe range to a wall ahead): the image's floor is learnt from the lines within
  // sure_floor_half_width_deg (in (0, 180]) of it. Unset: from all lines (a robot beside two walls
  // then sees more mopboard than floor at its lines' starts).
  std::optional<double> sure_floor_azimuth_rad;
  double sure_floor_half_width_deg = 30.0;
  // Median filter along the line, samples (odd, in [1, 15]; 1 disables it).
  int median_px = 5;
  // The boundary needs this many consecutive departing samples (the band of mopboard or wall seen
  // beyond it); in [1, 200].
  int min_run_px = 6;
  // A sample's departure from the floor, in brightness and chromaticity apart:
  // |log b(x) - log b(f)| / t_b and |c(x) - c(f)| / t_c, the larger of the two, where b is the mean
  // of the linear RGB plus log_offset (in (0, 1]; it keeps a dark floor's noise from dominating)
  // and c the linear RGB plus the offset over b. Thresholds: t_b = max(k_brightness x the 90th
  // percentile of the floor's brightness differences, min_contrast), t_c = max(k_sigma x its median
  // chromaticity difference, min_chroma), over the reference samples of the lines whose start
  // agrees with their neighbours' (within min_contrast); k_brightness, k_sigma in [1, 50],
  // min_contrast and min_chroma in (0, 10]. A textured floor's own steps (plank to plank) change
  // the brightness alone, and the band test below passes them by.
  double k_brightness = 2.5;
  double log_offset = 0.01;
  double k_sigma = 5.0;
  double min_contrast = 0.12;
  double min_chroma = 0.05;
  // The edge is placed at the first sample, within a run's length of where the departure began,
  // whose local step (two samples after against two before) is at least this share of the largest
  // local step there; in (0, 1].
  double step_share = 0.3;
  // A step that changes only the brightness, within light_ratio (in (1, 100]) either way, may be a
  // change of light on the
  // floor (a lamp's shadow cast by a corner of the room, a bright pool) rather than the mopboard.
  // It is the mopboard's foot when the next step out (its top) is at most max_mopboard_cm above
  // the floor on a wall standing there, by band_height_cm(azimuth, foot radius, top radius), the
  // height in cm of the point seen at `top radius` on a vertical surface rising from the floor
  // point seen at `foot radius` (Perception gives it from the calibrated table and focal height);
  // otherwise the search goes on past it (a change of light just before the mopboard, whose own
  // foot and top the next two steps are). Without band_height_cm, every step is taken as the foot.
  std::function<std::optional<double>(double azimuth_rad, double foot_radius_px, double top_radius_px)> band_height_cm;
  // A band lower than min_mopboard_cm is no mopboard (skirting is sold from about 5 cm): a patch of
  // light far off on the floor, seen thin, is not taken for one.
  double min_mopboard_cm = 4.0;
  double max_mopboard_cm = 25.0;
  // When at least min_mopboard_lines lines show the mopboard plainly (a step to another colour,
  // then its top at most max_mopboard_cm up), their median band is the image's mopboard height,
  // and a light-only step is the foot only if its band matches it, within
  // max(mopboard_tolerance_cm, 20 %); min_mopboard_lines >= 1, mopboard_tolerance_cm > 0.
  int min_mopboard_lines = 10;
  double light_ratio = 3.0;
  double mopboard_tolerance_cm = 1.5;
  // A line that cannot tell a lamp's shadow before the mopboard from a mopboard like the floor
  // below another-coloured wall (its band's top is past the line's end) takes the reading nearer
  // to the decided lines within settle_lines each side (in [0, 90]; 0 keeps its first reading);
  // once settled it counts as decided, so a long undecided stretch is settled from its ends inwards.
  int settle_lines = 10;
  // The band beyond the edge, up to the next step (the mopboard's top), must be at least this wide
  // (px, in [1, 200]): a thinner one is too far or too low to locate its edge well (Alg. 4.1's run
  // of 10 dark pixels plays this part for a dark mopboard).
  int min_band_px = 8;
  // An edge is kept only if one of the neighbour_lines lines each side (in [0, 10]; 0 keeps every
  // edge) has one within neighbour_px_per_deg (> 0) of its radius per degree between the lines: a
  // wall's boundary runs on, a speck of noise or a glint on a glossy floor does not.
  int neighbour_lines = 2;
  double neighbour_px_per_deg = 1.5;
  // Refine each edge to sub-pixel precision along its line.
  bool subpixel = true;

  std::string Check() const;
};

// The floor's boundary points on an 8-bit BGR (CV_8UC3) or grey (CV_8UC1) image around center_px,
// in scanning order; lines that find none give none. Preconditions as DetectMopboardEdges' (broken
// ones throw std::invalid_argument naming them).
// hidden_feet, when given, receives the lines that start on the image's mopboard (its colour
// measured where it shows plainly, see the detector's step 4) or, away from the sure floor, on
// another material than the floor (step 2's chromaticity test; on the sure floor that is the floor
// in another light, a sunlit patch), or that start on a clipped patch with no floor beyond it
// beside the robot (step 1): a wall or an obstacle stands there nearer than the camera can see its
// foot. Each is
// the pixel where its line leaves the mask (the nearest floor the line could show), in scanning
// order; those lines give no boundary point.
// clear_ends, when given, receives the lines scanned from the floor to their end (the annulus' or
// the image's) that found no boundary (no step, or only the floor's own: its texture, another
// light): the farthest floor each saw, in scanning order; then the lines whose boundary is not
// given (its band too thin to locate it, as a wall's 2 m off and more; or a lone point with no
// neighbour): the floor each saw up to it.
std::vector<EdgePoint> DetectFloorBoundary(const cv::Mat& image, const Eigen::Vector2d& center_px,
                                           const FloorBoundaryOptions& options,
                                           std::vector<EdgePoint>* hidden_feet = nullptr,
                                           std::vector<EdgePoint>* clear_ends = nullptr);

}  // namespace omnihouse::vision
