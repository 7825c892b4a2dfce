// SPDX-License-Identifier: MIT
#pragma once

// Accuracy of a surveyed floor layout against the room's ground truth (issue 5, §4; DESIGN.md,
// "Accuracy targets"): the thesis' Table 6.1 figures (per-wall width error, mean, perimeter) and
// shape figures it did not have (corner RMS after rigid alignment, 2-D IoU). Plain data in, plain
// data out; only eval/ and sim/ see a room's ground truth.

#include <optional>
#include <string>
#include <vector>

#include "omnihouse/geometry/pose2.h"
#include "omnihouse/layout/floor_layout.h"
#include "omnihouse/sim/room.h"

namespace omnihouse::eval {

struct EvaluateOptions {
  // Row spacing of the scanline integration behind the 2-D IoU, cm, > 0. Along each row the
  // overlap is exact; only the rows are sampled (at their mid-lines).
  double iou_row_cm = 0.1;
  // room_from_gcs used when the corners cannot be matched (different wall counts) to place the
  // layout in the room for the IoU. nullopt: the survey's nominal frame, the GCS origin at the
  // room's start pose (sim::SimulatedVehicle::RoomFromGcs).
  std::optional<geometry::Pose2> room_from_gcs_guess;

  // The first violated constraint, empty when valid.
  std::string Check() const;
};

// One room wall and the layout wall matched to it.
struct WallAccuracy {
  int room_wall = 0;          // wall k of the room (corner k to k + 1)
  int layout_wall = 0;        // the matched wall of the layout
  double real_cm = 0.0;       // the room wall's length
  double estimated_cm = 0.0;  // the layout's WallEstimate::length_cm
  double error_cm = 0.0;      // estimated - real
  double error_percent = 0.0; // 100 * error_cm / real_cm, signed
};

struct AccuracyReport {
  int room_walls = 0;
  int layout_walls = 0;
  // Whether walls were matched one to one (same counts). When false, `walls` is empty and the
  // per-wall and corner figures are nullopt; perimeter, area and IoU are still given.
  bool walls_matched = false;
  // Layout wall (k + shift) mod n is matched to room wall k.
  int shift = 0;
  std::vector<WallAccuracy> walls;  // by room wall
  std::optional<double> mean_abs_error_percent;  // mean of |error_percent| (Table 6.1's average)
  std::optional<double> max_abs_error_percent;
  std::optional<int> worst_wall;                 // room wall with the largest |error_percent|

  double perimeter_real_cm = 0.0;       // sum of the room's wall lengths
  double perimeter_estimated_cm = 0.0;  // sum of the layout's WallEstimate::length_cm
  double perimeter_error_percent = 0.0; // signed

  // The rigid transform placing the layout (GCS) in the room: with matched walls the least-squares
  // fit of the matched corners (Umeyama, no scaling), else the guess of EvaluateOptions.
  geometry::Pose2 room_from_gcs;
  bool aligned_by_corners = false;
  std::optional<double> corner_rms_cm;  // matched corners after that alignment

  double area_real_cm2 = 0.0;           // shoelace of the room's corners
  double area_estimated_cm2 = 0.0;      // shoelace of the layout's corners
  double area_error_percent = 0.0;      // signed
  double iou_2d = 0.0;                  // floor polygons after the alignment, in [0, 1]
  double iou_row_cm = 0.0;              // the row spacing it was integrated at

  double ceiling_real_cm = 0.0;
  std::optional<double> ceiling_estimated_cm;
  std::optional<double> ceiling_error_cm;       // estimated - real, when the layout has one
  std::optional<double> ceiling_error_percent;

  // Doors and windows: counted only so far. Recall, precision and edge errors are not measured yet
  // and stay nullopt.
  int openings_real = 0;
  int openings_estimated = 0;
  std::optional<double> opening_recall;
  std::optional<double> opening_precision;
};

// Compares `layout` (in the survey's GCS) with `truth` (in the room frame). Both polygons must be
// counter-clockwise, as room.json and layout.json require; `options` must pass Check()
// (std::invalid_argument otherwise, a programming error). With equal wall counts, every cyclic
// shift of the layout's corners is tried and the one whose best rigid alignment leaves the
// smallest sum of squared corner distances wins (ties, as in a symmetric room, go to the
// alignment nearest the guess). Different wall counts (or a layout of fewer than 3 corners) give
// walls_matched = false, never a failure.
AccuracyReport Evaluate(const sim::Room& truth, const layout::FloorLayout& layout, const EvaluateOptions& options = {});

// The 2-D intersection over union of two simple polygons (any orientation, same frame), by
// scanlines `row_cm` apart: exact along each row, rows sampled at their mid-lines. 0 when both
// are empty.
double PolygonIou(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b, double row_cm);

}  // namespace omnihouse::eval
