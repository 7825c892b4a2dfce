// SPDX-License-Identifier: MIT
#pragma once

// Accuracy of a surveyed floor layout against the room's ground truth (issue 5, §4; DESIGN.md,
// "Accuracy targets"): the thesis' Table 6.1 figures (per-wall width error, mean, perimeter),
// shape figures it did not have (corner RMS after rigid alignment, 2-D and 3-D IoU), the ceiling
// and mopboard heights, and doors and windows (recall, precision, typing, edge errors). Plain data
// in, plain data out; only eval/ and sim/ see a room's ground truth.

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
  // DESIGN.md's target for doors and windows: every edge within this many cm, >= 0.
  double opening_edge_target_cm = 3.0;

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
  std::optional<double> sigma_cm;  // the layout wall's 1-sigma (WallEstimate::sigma_cm), when it gives one
  // error_cm in units of sigma_cm, when it is > 0.
  std::optional<double> error_sigmas;
};

// One door or window of the room and the layout's opening matched to it (on the matched wall, by
// the largest overlap of their along-wall intervals [offset, offset + width], one to one). Errors
// are estimated - real, cm; the edges are left = offset, right = offset + width (both along wall
// k from corner k), bottom and top (above the floor).
struct OpeningAccuracy {
  int room_opening = 0;  // index into sim::Room::openings
  int room_wall = 0;
  sim::Opening::Type type = sim::Opening::Type::kDoor;
  std::optional<int> layout_opening;  // index into FloorLayout::openings; nullopt: not found
  // The rest is set only when layout_opening is.
  int layout_wall = 0;
  bool type_correct = false;  // the estimate's type is the room's
  double overlap_cm = 0.0;    // length of the two along-wall intervals' overlap, > 0
  double left_error_cm = 0.0, right_error_cm = 0.0, bottom_error_cm = 0.0, top_error_cm = 0.0;
  double width_error_cm = 0.0;
  double max_abs_edge_error_cm = 0.0;  // the largest |error| of the four edges
  // The errors in units of the estimate's 1-sigma (OpeningEstimate::sigma) of the same number:
  // offset (the left edge), width, bottom, top; nullopt without a sigma or where it is 0. The right
  // edge has none: its sigma needs the offset-width covariance, which the layout does not give.
  std::optional<double> offset_error_sigmas, width_error_sigmas, bottom_error_sigmas, top_error_sigmas;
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
  // The room volumes, floor polygons after the alignment times [0, ceiling] (prisms on the same
  // floor): A_int min(h_r, h_e) / (A_r h_r + A_e h_e - A_int min(h_r, h_e)), the areas by the same
  // scanlines as iou_2d. nullopt when the layout has no ceiling height.
  std::optional<double> iou_3d;

  double ceiling_real_cm = 0.0;
  std::optional<double> ceiling_estimated_cm;
  std::optional<double> ceiling_error_cm;       // estimated - real, when the layout has one
  std::optional<double> ceiling_error_percent;
  std::optional<double> ceiling_sigma_cm;      // the layout's 1-sigma, when it gives one
  std::optional<double> ceiling_error_sigmas;  // ceiling_error_cm / ceiling_sigma_cm, when sigma > 0

  double mopboard_real_cm = 0.0;  // sim::Room::mopboard_height_cm
  std::optional<double> mopboard_estimated_cm;  // when the layout has one
  std::optional<double> mopboard_error_cm;      // estimated - real
  std::optional<double> mopboard_error_percent;

  // Doors and windows. They are compared only with matched walls (openings_compared = walls_matched):
  // an opening's wall index means nothing otherwise. Then `openings` and `unmatched_estimated`
  // are empty, the match counts 0, the optionals nullopt and openings_target_met false.
  int openings_real = 0;
  int openings_estimated = 0;
  bool openings_compared = false;
  std::vector<OpeningAccuracy> openings;     // one per room opening, in the room's order
  std::vector<int> unmatched_estimated;      // layout openings matched to none, ascending
  int openings_matched = 0;                  // matched pairs (any type)
  int openings_typed_correctly = 0;          // matched pairs of the same type
  // recall = openings_typed_correctly / openings_real, precision = openings_typed_correctly /
  // openings_estimated. An empty denominator gives 1 (vacuously: a room with no openings has
  // nothing to miss, a layout with none claims nothing wrong), so a room and a layout without
  // openings read 1 and 1, "nothing to find, nothing claimed"; the counts beside them tell.
  std::optional<double> opening_recall;
  std::optional<double> opening_precision;
  std::optional<double> opening_max_abs_edge_error_cm;  // over the matched pairs; nullopt with none
  double opening_edge_target_cm = 0.0;                  // EvaluateOptions::opening_edge_target_cm
  // DESIGN.md's target: recall and precision 1 (every opening found and typed right, none extra)
  // and every matched edge within opening_edge_target_cm. False when not compared.
  bool openings_target_met = false;
};

// Compares `layout` (in the survey's GCS) with `truth` (in the room frame). Both polygons must be
// counter-clockwise, as room.json and layout.json require; `options` must pass Check()
// (std::invalid_argument otherwise, a programming error). With equal wall counts, every cyclic
// shift of the layout's corners is tried and the one whose best rigid alignment leaves the
// smallest sum of squared corner distances wins (ties, as in a symmetric room, go to the
// alignment nearest the guess). Different wall counts (or a layout of fewer than 3 corners) give
// walls_matched = false, never a failure. Openings are then matched on the matched walls: an
// opening's offset runs from corner k along wall k in both files, so after the shift the offsets
// compare directly; pairs with overlapping intervals are taken greedily, largest overlap first
// (ties to the lower room, then layout index), each opening at most once, whatever their types.
AccuracyReport Evaluate(const sim::Room& truth, const layout::FloorLayout& layout, const EvaluateOptions& options = {});

// DESIGN.md's accuracy targets ("Accuracy targets"), per survey. Percentages are of |error|.
struct AccuracyTargets {
  double mean_wall_percent = 0.5;   // mean wall-width error
  double worst_wall_percent = 2.0;  // the worst wall's
  double perimeter_percent = 0.1;
  double ceiling_percent = 1.0;
  // Doors and windows: AccuracyReport::openings_target_met (every one found and typed right, none
  // extra, every edge within EvaluateOptions::opening_edge_target_cm).
};

// The targets `report` misses, each as a short phrase naming the figure, its value and the target
// (e.g. "worst wall 2.310 % > 2 %"; a NaN figure is a miss), in the order of AccuracyTargets; empty when it meets them all.
// Walls that could not be matched miss every wall target at once ("walls not matched").
std::vector<std::string> MissedTargets(const AccuracyReport& report, const AccuracyTargets& targets = {});

// The 2-D intersection over union of two simple polygons (any orientation, same frame), by
// scanlines `row_cm` apart: exact along each row, rows sampled at their mid-lines. 0 when both
// are empty.
double PolygonIou(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b, double row_cm);

// The areas behind PolygonIou, cm^2 for cm input, by the same scanlines (a polygon of fewer than
// 3 points has area 0).
struct PolygonOverlap {
  double area_a = 0.0;
  double area_b = 0.0;
  double intersection = 0.0;
  double Iou() const;  // intersection / union, 0 when the union is empty
};
PolygonOverlap PolygonOverlapAreas(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b, double row_cm);

}  // namespace omnihouse::eval
