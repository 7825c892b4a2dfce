// SPDX-License-Identifier: MIT
#pragma once

// Never a confident wrong answer (issue 13 §6): the floor layout checks itself before it is handed
// over as good. Each check that fails is one problem, a sentence naming the wall and the figure;
// a layout with any is written all the same, marked "unreliable" (layout.json, the report, the
// --json summaries) and the command exits 3.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "omnihouse/geometry/pose2.h"
#include "omnihouse/layout/floor_layout.h"
#include "omnihouse/layout/house_layout.h"
#include "omnihouse/navigation/survey_record.h"

namespace omnihouse::layout {

struct ReliabilityOptions {
  // A wall's points about its line in the layout handed over (cm, RMS, > 0; the optimizer's own
  // residual, WallEstimate::rms_cm).
  double max_wall_rms_cm = 3.0;
  // At most this share of the WallData may lie farther than coverage_gate_cm from every wall of
  // Alg. 5.1's layout, in [0, 1]: two walls taken for one (a jog missed, a corner not seen) leave
  // the points of the one left out far from the layout.
  double max_far_share = 0.1;
  // The share of each wall's length its WallData span, in [0, 1]: a wall the survey hardly saw
  // (a corner cut, a wall taken from a few points at range) is guessed, not measured.
  double min_wall_coverage = 0.25;
  // WallData points within this of a wall (cm, > 0) count for its coverage.
  double coverage_gate_cm = 15.0;
  // No stretch of a wall between two of its points may go unseen for longer than this (cm, > 0):
  // where the robot passed a passage or an alcove by, the wall is fitted straight across its mouth
  // and the layout misses it. Measured: at most 11 cm in 23 closed generated rooms (plain and
  // varied, doors included); 83-120 cm across the skipped corridors of `gen-room --corridor`
  // seeds 1-6 (8 walls and an 80-120 cm corridor), whose layouts closed with 8 of their 12 walls,
  // perimeter -15 to -19 %, marked reliable before this check.
  double max_unseen_cm = 40.0;
  // Only between points at least this far from the wall's ends (cm, >= 0): the start hides the
  // first 50 cm of wall 0 beside the robot (layout/generated_houses_test seed 101, 8 walls: 48 cm
  // unseen from its corner), and points near a corner may be the next wall's.
  double unseen_end_margin_cm = 30.0;
  // Alg. 5.1's and the joint refinement's perimeters may differ by at most this (percent, > 0):
  // the two optimizers weigh the same points differently, and a layout whose loop does not close
  // pulls them apart. Alg. 5.1 alone is itself off by up to ~1 % in plain rooms (measured: 1.24 %
  // apart in generated-1014-4 of `stress --hardware per-room --seed 1000`, whose joint layout is
  // +0.28 %), hence 3.
  double max_optimizer_disagreement_percent = 3.0;
  // The ceiling's edge may scatter this much between the columns that show it (cm, robust sigma,
  // > 0; HouseLayoutResult::ceiling_spread_cm). Measured: 1.4-5.5 cm in 12 plain generated rooms
  // and 2.0-4.3 cm in 4 varied ones; 13.3 cm in generated-1003-10 (stress --realism varied, seed
  // 1000), whose wall and ceiling are both 0.86 white and whose ceiling came out 18 cm high.
  double max_ceiling_spread_cm = 8.0;
  // The ceiling must be at least this far above the top of every door and window found (cm,
  // >= 0): an edge at an opening's height is the opening's top, or its frame's. Measured
  // (fourteenth session, 113 layouts of the plain, fresh and varied suites): the ceiling found
  // 12.5 cm or more above every opening found, but in generated-1066-6 (varied: white door and
  // frames, dark windows up to 224 cm, a 269 cm ceiling that only far views show), where it came
  // out at 208 cm, 2 cm below a window's top it had found, -22.6 %, marked reliable before. The
  // generator keeps every opening 20 cm or more below the ceiling; a real window that reaches
  // nearer flags its room for a tape.
  double min_ceiling_above_openings_cm = 5.0;
  // At most this share (in [0, 1]) of the floor points the lower camera saw within
  // sight_range_cm of the robot may lie more than outside_gate_cm (> 0) outside the layout: a
  // survey that went round something other than the room (a loop of phantom walls, closed back at
  // the start) sees the room's real walls beyond its layout. Open doors and windows show a little
  // floor beyond. Measured: 0-0.6 % in the 9 closed varied rooms of `stress --realism varied
  // --seed 1000` (of its first 30); 27 % in generated-1098-10, whose survey closed a 4-wall loop
  // of phantoms in a 10-wall room (perimeter -66 %), marked reliable before this check. Tenth
  // session, the 37 closed rooms of `stress --realism varied --rooms 100 --seed 1000` (shares
  // computed from the sessions against the layout handed over): 0-0.5 % in the 34 whose walls
  // were all matched; 5.0 % in generated-1074-12 and 8.5 % in generated-1063-10 (12 and 10 walls
  // laid out as 8, perimeter -13 % and -21 %; the second marked reliable with the bound at 10 %),
  // 18 % in generated-1098-10. Hence 2 %.
  double max_outside_share = 0.02;
  double outside_gate_cm = 50.0;
  double sight_range_cm = 300.0;
  // Something straight the layout does not explain: floor points between unexplained_near_cm and
  // unexplained_far_cm (0 < near < far) from every wall of the layout handed over, placed with its
  // refined poses, seen within unexplained_range_cm (> 0) of the robot from at least
  // unexplained_min_stops (>= 1) stops, in unexplained_cell_cm (> 0) cells that touch, may reach at
  // most unexplained_max_extent_cm (> 0): a wall missed, or a wall pulled off by points of something
  // else beside it. Measured (eighth session): at most 70 cm in every layout marked reliable whose
  // walls are all within 2 % (24 plain rooms of `stress --hardware per-room --rooms 24 --min-walls 4
  // --max-walls 16 --seed 1000`; 12 of `stress --realism varied ... --rooms 100 --seed 1000
  // --detector floor`), 90 cm in an unreliable one; 120 cm in generated-1078-10 (10 walls laid out
  // as 8, perimeter -19 %), 255-265 cm in generated-1056-6 and -1014-12 (worst walls 2.7 and
  // 2.5 %), all three marked reliable before. Layouts that fit one wall over a jog or a niche's
  // mouth (`stress --short-walls`) reach 75-125 cm: most stay below the bound.
  double unexplained_near_cm = 8.0;
  double unexplained_far_cm = 60.0;
  double unexplained_range_cm = 250.0;
  int unexplained_min_stops = 3;
  double unexplained_cell_cm = 5.0;
  double unexplained_max_extent_cm = 100.0;
  // A part of the room the layout leaves out: floor points more than outside_gate_cm outside the
  // layout handed over, seen within beyond_range_cm (> 0) of the robot from at least
  // beyond_min_stops (>= 1) stops, in beyond_cell_cm (> 0) cells that touch, may reach at most
  // beyond_max_extent_cm (> 0); not those seen through a door of the layout (the floor of the room
  // beyond an open doorway). The walls of an arm or an alcove whose mouth the robot drove across
  // lie there, seen from the stops before and after; their share of all the points is small, far
  // below max_outside_share, because a passing robot sees them from afar for a few stops only.
  // Measured (nineteenth session, 140 layouts of the plain 24 and fresh 30 with Otsu and with the
  // floor detector, and of the 36 varied rooms that closed): 0 cm in every one whose walls were
  // all matched; 60-220 cm in the 7 that were not (perimeter -3.7 to -76 %), among them
  // generated-9011-12 (--detector floor; an arm 190 cm wide left out, perimeter -15.9 %), marked
  // reliable before this check: 220 cm. Hence 40 cm.
  double beyond_range_cm = 600.0;
  double beyond_cell_cm = 20.0;
  int beyond_min_stops = 3;
  double beyond_max_extent_cm = 40.0;

  std::string Check() const;
};

// The problems of a survey's layout: `thesis` is Alg. 5.1's layout (in the frame of WallData, whose
// points were placed with the survey's own poses) and `final_layout` the one
// handed over (the joint refinement's, or Alg. 5.1's again); both in the GCS of `wall_data`, the
// survey's WallData (walls in survey order). Empty: every check passed. Precondition:
// options.Check() is empty.
std::vector<std::string> ReliabilityProblems(const FloorLayout& thesis, const FloorLayout& final_layout,
                                             const std::vector<std::vector<Eigen::Vector2d>>& wall_data,
                                             const ReliabilityOptions& options = {});

// What the cameras saw against the layout: the floor points of every cycle (CycleRecord::points,
// p_in_gcs, placed with the survey's own poses, so against Alg. 5.1's layout `thesis`). Empty:
// the check passed. Precondition: options.Check() is empty.
std::vector<std::string> SightProblems(const FloorLayout& thesis, const std::vector<navigation::CycleRecord>& cycles,
                                       const ReliabilityOptions& options = {});

// What the cameras saw beside the walls that the layout does not explain (the unexplained_*
// options): the floor points of every cycle against `final_layout`, the layout handed over, placed
// as it placed them: with `poses` (one per cycle, GCS from VCS, e.g. the joint refinement's) and
// l_bias_cm from CCS_local; with no poses, at the records' own p_in_gcs. Empty: the check passed.
// Preconditions: options.Check() is empty; poses empty or one per cycle.
std::vector<std::string> UnexplainedProblems(const FloorLayout& final_layout,
                                             const std::vector<navigation::CycleRecord>& cycles,
                                             const std::vector<geometry::Pose2>& poses = {}, double l_bias_cm = 0.0,
                                             const ReliabilityOptions& options = {});

// What the cameras saw beyond the layout (the beyond_* options): the floor points of every cycle
// against `final_layout`, the layout handed over, placed as UnexplainedProblems places them, but
// for those whose line of sight from the mast crosses a door of the layout. Empty: the check
// passed. Preconditions as UnexplainedProblems'.
std::vector<std::string> BeyondProblems(const FloorLayout& final_layout, const std::vector<navigation::CycleRecord>& cycles,
                                        const std::vector<geometry::Pose2>& poses = {}, double l_bias_cm = 0.0,
                                        const ReliabilityOptions& options = {});

// The problems of Stage 3's result: a ceiling edge the columns do not agree on, or one no higher
// than the doors and windows found.
// Precondition: options.Check() is empty.
std::vector<std::string> HouseProblems(const HouseLayoutResult& house, const ReliabilityOptions& options = {});

}  // namespace omnihouse::layout
