// SPDX-License-Identifier: MIT
#pragma once

// Beyond the thesis (issue 13 §1, "consistency from cycle to cycle"): whether what the lower camera
// sees beyond a boundary point stands up from the floor there (a wall and its mopboard, a door's
// leaf) or lies on the floor (the edge of a lamp's pool of light or of a sun patch, a tile's joint:
// a boundary of the floor's look, which the floor model takes for the floor's end).
//
// Two captures from places apart see the same pixels beyond the point differently under the two
// hypotheses. The pixel whose floor point lies at range r beyond the boundary's range d (along its
// azimuth) is, if the floor goes on, that floor point; if something stands at the boundary, it is
// the point of a vertical line at d, at height H (1 - d / r) (H the lower focal height): true of any
// vertical surface through the point, whatever its direction. Each hypothesis predicts where the
// earlier capture saw that point; the one whose prediction matches the earlier image wins. Where
// the two predictions look alike (a plain floor and a plain wall, nothing beyond the edge to tell
// them apart within view) there is no verdict.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "omnihouse/geometry/pose2.h"
#include "omnihouse/navigation/perception.h"

namespace omnihouse::navigation {

struct FloorParallaxOptions {
  bool enabled = true;
  // The mast moved at least this far between the captures (cm), with no turn between them.
  double min_baseline_cm = 15.0;
  // The samples beyond the point: depression angles below the point's, from skip_deg to at most
  // span_deg below it in steps of step_deg, and no farther than max_beyond_cm beyond it on the
  // floor.
  double skip_deg = 0.6;
  double step_deg = 0.3;
  double span_deg = 14.0;
  double max_beyond_cm = 250.0;
  int min_samples = 8;
  // A verdict: the winner's mismatch is at most 1 / min_ratio of the loser's, and smaller by at
  // least min_difference (a fraction of the full 8-bit scale, over the three channels; the
  // sensor's noise alone leaves about 0.005). Measured on the points the varied suite's failed
  // surveys saw ahead (docs/survey.md): 2 and 0.006, with the gain below, find 30 % of the floor's
  // edges there taken for walls, and misjudge 0.18 % of the walls' points, isolated ones.
  double min_ratio = 2.0;
  double min_difference = 0.006;
  // Each hypothesis' prediction is first scaled by the ratio of the two captures' means over the
  // samples (the camera's auto-exposure changes from capture to capture), within
  // [1 / max_gain, max_gain]; 1: not scaled. On that suite 1.1 finds 21 % more of the floor's
  // edges in runs (1.25 no more), and still no wall's point.
  double max_gain = 1.1;
  // The survey tests the points ahead (CCS_local y > 0) within this far of the path's centre line
  // and this range of the mast (cm), as located on the floor.
  double max_side_cm = 60.0;
  double max_range_cm = 250.0;
  // ... and takes those found on the floor for the floor's only in runs of neighbours (FloorRuns):
  // the test fails at the outline of what stands (a door leaf's edge seen edge-on, a wall's end),
  // where a pose off by a little puts the earlier capture's pixel beside the object; those are
  // single points or pairs. On that suite runs of 5 (bridged and grown, below) keep 27 % of those
  // edges in the corridor within 150 cm, and no wall's point.
  int min_run = 5;
  double max_gap_cm = 6.0;
  // A run goes on through the points without a verdict that continue its line, within grow_cm of
  // it (the edge of a sun patch where the patch beyond it, plain, gives no verdict); 0: it does not.
  double grow_cm = 2.5;

  std::string Check() const;
};

enum class Beyond : char {
  kUnknown,   // no verdict: too few samples, or the hypotheses look alike
  kFloor,     // the floor goes on beyond the point: it lies on the floor, no obstacle
  kStanding,  // something stands at the point
};

struct BeyondTest {
  Beyond verdict = Beyond::kUnknown;
  int samples = 0;
  // Mean absolute differences (fraction of full scale) between this capture's samples and the
  // earlier capture's as each hypothesis predicts them.
  double floor_mismatch = 0.0;
  double standing_mismatch = 0.0;
};

// The test for p (CCS_local, as located on the floor) in the capture `now`, against the earlier
// capture `before`; before_from_now places now's CCS_local in before's. Both images are the lower
// camera's (CV_8UC3).
BeyondTest WhatLiesBeyond(const Perception& perception, const cv::Mat& now, const cv::Mat& before,
                          const geometry::Pose2& before_from_now, const Eigen::Vector2d& p_in_local,
                          const FloorParallaxOptions& options);

// The runs of ordered_points (CCS_local, scan order) found on the floor: at least min_run points
// with the verdict kFloor, each within max_gap_cm of the last, where one point without a verdict
// between two of them does not break the run (a sharp edge off by a pixel mismatches both
// hypotheses there) and one found standing does; each run then goes on at both ends through the
// points without a verdict within grow_cm of the line fitted to its points found on the floor. One
// flag per point: set for the points of such runs, those bridged and grown included.
std::vector<char> FloorRuns(const std::vector<Eigen::Vector2d>& ordered_points, const std::vector<Beyond>& verdicts,
                            const FloorParallaxOptions& options);

}  // namespace omnihouse::navigation
