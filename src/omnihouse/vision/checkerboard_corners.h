// SPDX-License-Identifier: MIT
#pragma once

// Checkerboard corners refined from their image (issue 13 §3): reference corners that came with a
// data set, clicked or extracted by another tool, are moved to the saddle point of the image's
// intensity nearest them (cv::cornerSubPix), and a corner the image does not show as a
// checkerboard saddle is rejected rather than kept. The catadioptric image distorts the board, but
// over a window a fraction of a square wide a corner still looks like a saddle: the patch is the
// same turned by 180 degrees and the opposite turned by 90.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "omnihouse/camera/checkerboard_calibration.h"

namespace omnihouse::vision {

struct CornerRefinementOptions {
  // Each corner's search window half-width: this share of the distance to its nearest neighbour
  // in the view (in (0, 0.5]: the window must hold one saddle only), clamped to
  // [min_half_window_px, max_half_window_px] (1 <= min <= max <= 20).
  double window_share = 0.35;
  int min_half_window_px = 2;
  int max_half_window_px = 6;
  // A refined corner that moved farther than move_share x its half-window (in (0, 3]) left the
  // window it was searched in: the start was not near a saddle.
  double move_share = 1.5;
  // The saddle test on the patch of the half-window around the refined corner (bilinear): its
  // normalised correlation with itself turned by 180 degrees at least min_point_symmetry (in
  // [-1, 1]), with itself turned by 90 degrees at most max_quarter_symmetry (in [-1, 1]).
  double min_point_symmetry = 0.6;
  double max_quarter_symmetry = -0.2;
  // Two corners of one view that end within merge_px (>= 0) of each other converged to the same
  // saddle: both are rejected.
  double merge_px = 1.0;
  // cornerSubPix's stopping rule: iterations (>= 1) and the move below which it stops (px, > 0).
  int max_iterations = 100;
  double epsilon_px = 0.001;

  std::string Check() const;
};

// What happened to one corner.
struct RefinedCorner {
  Eigen::Vector2d from_px = Eigen::Vector2d::Zero();  // as given
  Eigen::Vector2d to_px = Eigen::Vector2d::Zero();    // refined (meaningful when kept)
  bool kept = false;
  std::string rejected_because;  // empty when kept
  double point_symmetry = 0.0, quarter_symmetry = 0.0;
  double moved_px() const { return (to_px - from_px).norm(); }
};

struct CornerRefinement {
  camera::CheckerboardView view;       // the kept corners, refined, in the input's order
  std::vector<RefinedCorner> corners;  // one per input corner
  int rejected = 0;
};

// Refines every corner of `view` on `image` (CV_8UC1 or CV_8UC3), pixels in the view's convention
// ((0, 0) the centre of the top-left pixel). A corner outside the image or too near its border for
// its window is rejected. Throws std::invalid_argument on bad options, an empty image or unequal
// point lists.
CornerRefinement RefineCorners(const cv::Mat& image, const camera::CheckerboardView& view,
                               const CornerRefinementOptions& options = {});

}  // namespace omnihouse::vision
