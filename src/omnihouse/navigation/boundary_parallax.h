// SPDX-License-Identifier: MIT
#pragma once

// The height of what the lower camera takes for the floor's boundary, measured by motion parallax
// (issue 13, §1 and §2). Every floor point is triangulated on the floor, (4.7): a boundary seen at
// height h (the top of a mopboard the floor model could not tell from the floor: oak skirting on
// oak planks, white on a light grey floor) comes out H / (H - h) times too far from the mast, H the
// lower focal height. Driving straight at a wall by s, its apparent range then falls by
// k = H / (H - h) times s, not by s. The survey measures k on the walls it drives at and, once
// several agree, multiplies every range by 1 / k (SurveyLoop; CycleRecord::range_scale).
// Pure functions of CCS_local points (X_local right, Y_local forward, cm).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "omnihouse/geometry/line2.h"
#include "omnihouse/geometry/pose2.h"
#include "omnihouse/navigation/survey_record.h"
#include "omnihouse/navigation/wall_following.h"

namespace omnihouse::navigation {

struct BoundaryParallaxOptions {
  bool enabled = true;
  // The wall ahead: a straight segment of at least min_points, within max_angle_deg of
  // perpendicular to the path, spanning the path's centre line +- half_span_cm, whose range on
  // the centre line lies in [min_range_cm, max_range_cm] (apparent; farther, its points scatter).
  int min_points = 10;
  double max_angle_deg = 20.0;
  double half_span_cm = 15.0;
  double min_range_cm = 40.0;
  double max_range_cm = 400.0;
  // A measurement needs a move of the mast towards the wall of at least min_move_cm, and no turn
  // (only Alg. 4.3's adjustment) between the two captures.
  double min_move_cm = 15.0;
  // k is taken as established once min_agreeing measurements in [min_ratio, max_ratio] lie within
  // agreement of their median and they outnumber those within [1 - floor_band, 1 + floor_band]
  // (the foot itself seen). A mopboard of 5-20 cm under a 35 cm focal height gives 1.17-2.33.
  double min_ratio = 1.12;
  double max_ratio = 2.6;
  double agreement = 0.1;
  int min_agreeing = 2;
  double floor_band = 0.1;
  // The measurements made from near_range_cm or nearer (the wall's distance as located before the
  // move) are taken alone once they establish k: a mirror tilted by a fraction of a degree makes
  // the far floor's range error grow with the range, so that a far wall's apparent approach is
  // faster (generated-1010-4, lower mirror tilted 0.85 degrees, k = 1.454: 1.50-1.55 from 300-350
  // cm, 1.45-1.48 from 165-215 cm).
  double near_range_cm = 220.0;

  std::string Check() const;
};

// A straight segment as located on the floor (CCS_local): its line and its ends along it.
struct SegmentSeen {
  geometry::Line2 line;
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();
};

// The wall ahead: the nearest qualifying segment of a scan's points in scan order; nullopt when
// none qualifies.
std::optional<SegmentSeen> WallAhead(const std::vector<Eigen::Vector2d>& ordered_points_in_local,
                                     const SegmentOptions& segments, const BoundaryParallaxOptions& options);

// A wall whose boundary's height was measured when the robot drove at it (GCS, where it truly is):
// on the floor (its mopboard's foot seen, k near 1) or at the mopboard's top.
struct BoundaryWall {
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();
  bool on_floor = false;
};

// What the walls driven at say of each point of a scan (CCS_local, scan order, as located on the
// floor): kFloor where the point's segment, left at its raw range, lies on a wall measured on the
// floor (within 5 cm and 5 degrees, overlapping it along its line to within 100 cm) and, scaled by
// `scale`, does not lie on one measured at the top; kTop the other way round; kUnknown otherwise.
// A room may have both: a mopboard lit so that its foot shows on some walls and not on others.
enum class Shown : char { kUnknown, kFloor, kTop };
std::vector<Shown> WhatTheWallsShow(const std::vector<Eigen::Vector2d>& raw_ordered, double scale,
                                    const geometry::Pose2& gcs_from_local, const std::vector<BoundaryWall>& walls,
                                    const SegmentOptions& segments);

// k from the wall ahead seen before a move and after it: `before` in the first capture's CCS_local,
// `after` in the second's, which lies at `after_in_before` (the second's CCS_local in the first's).
// With n the wall's normal towards it and d its distance from the mast, a point at height h moves
// k times as fast as the floor, so d_after = d_before - k n . t for the mast's displacement t.
// nullopt when the two are not one wall (directions 5 degrees or more apart), the move towards it
// is shorter than min_move_cm, or the ratio lies beyond [0.5, 4].
std::optional<double> ParallaxRatio(const geometry::Line2& before, const geometry::Line2& after,
                                    const geometry::Pose2& after_in_before, const BoundaryParallaxOptions& options);

// The established k over the measurements so far (nullopt: not established; the boundary is then
// taken to be the floor's).
std::optional<double> EstablishedRatio(const std::vector<double>& ratios, const BoundaryParallaxOptions& options);

// Before k is established: the median of the measurements in [min_ratio, max_ratio], else nullopt
// (whatever the measurements on the floor say: the foot of one wall seen says nothing of the
// next's). One measurement is enough: the walls ahead may be that many times nearer than they
// look, and the robot stops as if they were (generated-1048-10 of the varied suite: k = 1.98 after the first step, established five
// cycles later; meanwhile it stopped 34 cm short of a wall it took to be 68 cm away, and followed
// the next at 39 cm, taking it for 78).
std::optional<double> ProvisionalRatio(const std::vector<double>& ratios, const BoundaryParallaxOptions& options);

// With the ranges scaled to a boundary at height h, what lies on the floor itself comes out in
// front of its wall by (1 - scale) x its range: a door's foot (no mopboard there), or a stretch of
// mopboard whose foot the floor model did see. Such a point, at its raw range, lies on the line of
// a wall segment of the placed points (within on_line_cm, and at most beyond_cm beyond the
// segment's ends along it), while placed it lies off_line_cm or more in front of it. `placed` and
// `raw` are one scan's points (scan order) as placed and as located on the floor. Returns one flag
// per point: true where a scaled point should keep its raw range.
std::vector<char> FloorLevelInAWallsPlane(const std::vector<Eigen::Vector2d>& placed, const std::vector<Eigen::Vector2d>& raw,
                                          const SegmentOptions& segments, int min_wall_points = 10,
                                          double on_line_cm = 3.0, double off_line_cm = 8.0, double beyond_cm = 150.0);

// The records located on the floor before the survey established the height (range_scale 1, up to
// the first record scaled) brought to the scale of the last record scaled: p_in_local times it, but
// for what FloorLevelInAWallsPlane finds; p_in_gcs from the record's pose. The records after them
// are as the survey placed them. Returns that scale, or nullopt when the survey never established one.
std::optional<double> ToEstablishedRangeScale(std::vector<CycleRecord>& cycles, double l_bias_cm,
                                              const SegmentOptions& segments = {});

}  // namespace omnihouse::navigation
