// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace omnihouse::navigation {

// A floor point of a detected mopboard edge in CCS_local (cm) with the azimuth of the scan line
// that found it (radians, counter-clockwise from X_local, the vehicle's right).
struct EdgeFloorPoint {
  double azimuth_rad = 0.0;
  Eigen::Vector2d p_in_local = Eigen::Vector2d::Zero();
};

// The angular regions of (4.19) in CCS_local, degrees counter-clockwise from X_local (0 = right,
// 90 = ahead, 180 = left); the thesis' ranges are the defaults. A range may wrap through 0.
struct RegionOptions {
  double left_from_deg = 145.0, left_to_deg = 225.0;    // R_L
  double right_from_deg = -20.0, right_to_deg = 20.0;   // R_R
  double front_from_deg = 30.0, front_to_deg = 150.0;   // R_F

  std::string Check() const;
};

// The angle angle_rad taken within [from_rad, from_rad + 2 pi), so that ranges wrapping through 0
// compare simply.
double FromRangeStart(double angle_rad, double from_rad);
// Whether azimuth_rad lies in the range [from_deg, to_deg] (ends included; the range may wrap through 0).
bool InAzimuthRange(double azimuth_rad, double from_deg, double to_deg);

// (4.19), (4.22): the points of each region, ordered by increasing azimuth within the region
// (starting from the range's lower end, so a wrapped range stays in scan order).
struct RegionSets {
  std::vector<EdgeFloorPoint> left, right, front;
};
RegionSets SplitIntoRegions(const std::vector<EdgeFloorPoint>& points, const RegionOptions& options = {});

// The result of the corner classifier (4.23)-(4.30) on one ordered point set.
struct CornerSplit {
  // Whether the set spans two perpendicular walls. false when the best split is at an end of the
  // set (t = 2 or t = n - 1 in the thesis' 1-based numbering): all points belong to one wall.
  bool has_corner = false;
  int split_index = 0;   // 0-based index of the corner point P_t, in both halves (4.23)
  double error = 0.0;    // min(ERROR_1, ERROR_2) at the split, cm^2 (4.28)-(4.30)
  bool first_is_major = true;  // whether line_1 (through the first half) was the better major line
};

// The corner classifier of §4.5.2 exactly: for every split t, fit a line to each half (total least
// squares: (4.24)-(4.25) are general lines a x + b y + c = 0), the perpendicular through the other
// half's mean (4.26)-(4.27), the two errors (4.28)-(4.29), and the arg-min (4.30).
// nullopt for fewer than 4 points (no split leaves two points on each side).
std::optional<CornerSplit> ClassifyCorner(const std::vector<Eigen::Vector2d>& ordered_points);

}  // namespace omnihouse::navigation
