// SPDX-License-Identifier: MIT
#pragma once

// Stage 2 (thesis §5.2): the floor layout from the survey's WallData, and the layout a survey
// hands over (layout.json, DESIGN.md "omnihouse.layout/1"). Plain data and pure functions.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace omnihouse::layout {

// One wall of the layout: wall k runs from corner k to corner k + 1 (counter-clockwise seen from
// above, as in room.json).
struct WallEstimate {
  double length_cm = 0.0;
  std::optional<double> sigma_cm;  // 1-sigma uncertainty of the length, when the optimizer gives one
  int points = 0;                  // WallData points fitted
  double rms_cm = 0.0;             // of those points about the wall's line
};

// A door or window on a wall (DESIGN.md): offset along wall k from corner k to its near edge.
struct OpeningEstimate {
  enum class Type { kDoor, kWindow };
  Type type = Type::kDoor;
  int wall = 0;
  double offset_cm = 0.0, width_cm = 0.0, bottom_cm = 0.0, top_cm = 0.0;
  // 1-sigma uncertainties of the four numbers above, cm, when the detector gives them.
  struct Sigma {
    double offset_cm = 0.0, width_cm = 0.0, bottom_cm = 0.0, top_cm = 0.0;
  };
  std::optional<Sigma> sigma;
};

// The result of a survey, in the survey's GCS (origin at the start position, §3.1.1).
struct FloorLayout {
  std::vector<Eigen::Vector2d> corners;  // counter-clockwise
  std::vector<WallEstimate> walls;       // walls[k] from corners[k] to corners[k + 1]
  std::optional<double> ceiling_height_cm;
  std::optional<double> ceiling_sigma_cm;    // 1-sigma of ceiling_height_cm
  std::optional<double> mopboard_height_cm;  // measured from the lower images, or the configured constant
  std::vector<OpeningEstimate> openings;
  double perimeter_cm = 0.0;
  double area_cm2 = 0.0;
  std::string optimizer;                 // "thesis" (Alg. 5.1) or "joint"
  // What the layout's self-checks found wrong (layout/reliability.h), one sentence each; empty:
  // every check passed (layout.json "status": "reliable").
  std::vector<std::string> problems;
  // What the layout did that its user should know, one sentence each, the result still reliable:
  // where the walls overrode the odometry (a slip, a bump; issue 13 §4).
  std::vector<std::string> notes;
};

// The self-checks' verdict as layout.json and the summaries write it: "reliable" when `problems`
// (FloorLayout::problems) is empty, else "unreliable".
inline const char* ReliabilityStatus(const std::vector<std::string>& problems) {
  return problems.empty() ? "reliable" : "unreliable";
}

// The layout measured at the mopboard's face (where the floor points lie), moved to the plaster
// behind it (issue 13 §2; house agents measure plaster to plaster): every wall's line moved
// outwards by depth_cm, each corner where the moved lines of its two walls meet, the openings kept
// where they are on their walls (their offsets from the moved corners), perimeter and area anew.
// A wall's length changes by depth_cm at each end, longer at an inside corner of the room, shorter
// at a corner standing into it; depth_sigma_cm (the depth's 1-sigma, one figure for the whole
// room) adds to each wall's sigma as much. The walls must be counter-clockwise (as layout.json).
// Returned as it is for depth_cm <= 0, and for a wall of no length or two neighbours parallel.
FloorLayout AtPlaster(const FloorLayout& at_face, double depth_cm, double depth_sigma_cm);
// How far along wall k its start moved between at_face and at_plaster (AtPlaster's result), cm: a
// position along the wall from its start at the face plus this is the same position measured from
// the plaster's start. Precondition: k indexes both layouts' corners.
double PlasterShiftAlong(const FloorLayout& at_face, const FloorLayout& at_plaster, size_t k);

// How many of the layout's openings are doors (the rest are windows).
inline int DoorCount(const FloorLayout& layout) {
  int doors = 0;
  for (const OpeningEstimate& o : layout.openings) doors += o.type == OpeningEstimate::Type::kDoor;
  return doors;
}

}  // namespace omnihouse::layout

namespace omnihouse::layout {

// Alg. 5.1's search: each wall's fitted direction adjusted by -sweep..+sweep in steps of step.
struct ThesisOptimizerOptions {
  double sweep_deg = 10.0;  // Step 2.2: -10 .. +10 degrees
  double step_deg = 0.1;    // Step 2.2: by 0.1 degree

  std::string Check() const;
};

// Lines of a rectilinear floor layout, one per wall in the walls' cyclic order.
struct LineLayout {
  std::vector<Eigen::Vector2d> means;       // M_k, each wall's mean point (its line passes through it)
  std::vector<Eigen::Vector2d> directions;  // unit direction of L'_k; neighbours are perpendicular
  double total_error_cm2 = 0.0;             // e_min,k0 of Step 2.8: squared distances summed
  int reference_wall = 0;                   // k0, the wall whose adjusted line fixed the others
  double adjustment_deg = 0.0;              // epsilon at the minimum
};

// Alg. 5.1 Steps 1-2: the walls' point sets in cyclic order (adjacent walls consecutive, the last
// adjacent to the first). Step 1's line is the total-least-squares line (the thesis' y-on-x LSE
// of §3.3.2 cannot fit a wall parallel to the y axis); with every line through its mean point, a
// wall's fitting error at direction phi is n * (normal' C normal) of its scatter matrix C, so
// each candidate costs O(n). nullopt with fewer than 4 walls, a wall with fewer than 2 distinct
// points, or invalid options.
std::optional<LineLayout> ThesisOptimize(const std::vector<std::vector<Eigen::Vector2d>>& walls,
                                         const ThesisOptimizerOptions& options = {});

// Step 3: the layout of the lines: corner k where the lines of walls k - 1 and k meet, each wall's
// length, its points and RMS about its line, perimeter and area. The walls must be in
// counter-clockwise order (as layout.json); nullopt if neighbouring lines are parallel.
std::optional<FloorLayout> LayoutFromLines(const LineLayout& lines, const std::vector<std::vector<Eigen::Vector2d>>& walls,
                                           const std::string& optimizer);

// Walls the survey turned round without seeing: a false convex corner (the wall beside hidden by an
// open door's leaf, or lost in a patch of sun), a left turn, then the same wall ahead and a right
// turn. A survey wall with fewer than max_points points between two walls that run parallel
// within max_offset_cm of one line, one after the other along it (overlapping by at most 30 % of
// the shorter: not the two faces of something thin gone round), is no wall: the three are one. Repeated until none
// is left (never below 4 walls); wall 0 stays wall 0.
struct MergedWalls {
  std::vector<std::vector<Eigen::Vector2d>> walls;  // WallData after the merges, survey order
  std::vector<int> index;                           // for each survey wall, its wall after the merges
  std::vector<std::string> notes;                   // one sentence per merge (FloorLayout::notes)
};
MergedWalls MergeWallsTurnedRoundNothing(const std::vector<std::vector<Eigen::Vector2d>>& survey_walls,
                                         int max_points = 10, double max_offset_cm = 8.0);

// Stage 2 with Alg. 5.1 on the survey's WallData, which runs clockwise (wall 0 the wall on the
// robot's left at the start, then the next one round the room with the wall on the left): the
// layout is returned counter-clockwise, its wall 0 the survey's wall 0.
std::optional<FloorLayout> ThesisFloorLayout(const std::vector<std::vector<Eigen::Vector2d>>& survey_walls,
                                             const ThesisOptimizerOptions& options = {});

}  // namespace omnihouse::layout
