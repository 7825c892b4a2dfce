// SPDX-License-Identifier: MIT
#pragma once

// floorplan.svg: the floor layout drawn to scale (1 SVG unit = 1 cm) and square to the page (the
// GCS turned by wall 0's direction modulo 90 degrees, so that +y of the GCS points up the page
// when the walls already run along its axes) with every wall's length dimensioned, and doors
// (green) and windows (yellow, as the thesis' Fig. 6.7) on their walls, each dimensioned inside the
// room: its offset from its wall's corner k to its near edge, and farther in its width and heights
// (with ± their sigma when the layout has one). Every label sits on the side of its dimension line
// away from the wall it measures, and PlaceFloorplanLabels moves a dimension (to the other side of
// its wall, along its line, or farther out) where its usual place would make it collide.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "omnihouse/geometry/result.h"
#include "omnihouse/layout/floor_layout.h"

namespace omnihouse::report {

struct FloorplanOptions {
  double margin_cm = 80.0;           // around the plan, room for the dimensions (grown where labels reach farther)
  double dimension_offset_cm = 35.0; // how far outside its wall a wall's dimension line usually runs
  double font_cm = 14.0;
  // The room's true outline in the layout's frame (a simulated survey's room, aligned), drawn
  // dashed over the plan; empty for none.
  std::vector<Eigen::Vector2d> truth_outline;

  std::string Check() const;
};

// One dimension of the plan, in the layout's frame (cm): its lines and its label's estimated box.
struct PlacedLabel {
  std::string text;
  std::string css_class;  // "dim" (a wall), "dim opening" (width and heights), "dim opening-offset"
  double font_cm = 0.0;
  // The dimension line first, then its two end ticks (extension lines back towards the wall when it
  // runs farther out than usual), then, for a label slid past the line's end, the line's run-out
  // under the label.
  std::vector<std::array<Eigen::Vector2d, 2>> lines;
  // The label's box: centred on `center`, `length_cm` along the dimension line (at
  // `direction_rad`) and `height_cm` across it; estimated as 0.6 font per character by one font.
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double direction_rad = 0.0;
  double length_cm = 0.0, height_cm = 0.0;
  // False when no candidate place was free and the label was put in its usual place regardless.
  bool clear = true;

  std::array<Eigen::Vector2d, 4> Box() const;  // counter-clockwise corners, layout frame
};

// The page the plan is drawn on: the layout's frame turned by -turn_rad (walls square to the page),
// y flipped to point down the page, and shifted so that everything drawn lies in [0, width_cm] x
// [0, height_cm].
struct FloorplanPage {
  double turn_rad = 0.0;
  double left_cm = 0.0, top_cm = 0.0;  // the turned frame's x at the page's left, y at its top
  double width_cm = 0.0, height_cm = 0.0;

  Eigen::Vector2d ToPage(const Eigen::Vector2d& p_in_layout) const;
};

// Where PlaceFloorplanLabels put every dimension, and the page that holds them.
struct FloorplanLabels {
  FloorplanPage page;
  // In drawing order: walls 0..n-1, then per opening its width's dimension and (unless it sits in
  // its corner) its offset's.
  std::vector<PlacedLabel> labels;
};

// Where the plan puts every dimension, longest wall first, then the openings: each takes the first
// of its candidate places (its usual side at the usual offset, the other side of its wall, then
// farther out, each also slid along its line) whose label box and lines keep clear of the room's
// walls and of everything placed before it. The page holds the room with options.margin_cm around
// it, grown to hold every label. Preconditions as WriteFloorplanSvg (at least 3 finite corners).
FloorplanLabels PlaceFloorplanLabels(const layout::FloorLayout& layout, const FloorplanOptions& options = {});

// The turn that puts the plan's walls square to the page: wall 0's direction modulo 90 degrees,
// in [-45, 45) degrees, in radians (the page shows the layout turned by minus this). The report's
// evidence plot uses it too, so that the two read alike. 0 for fewer than 2 corners.
double FloorplanTurnRad(const std::vector<Eigen::Vector2d>& corners);

// p turned by -turn_rad about the origin: the layout's frame as the page shows it (y still up).
Eigen::Vector2d TurnedOntoPage(double turn_rad, const Eigen::Vector2d& p);

// The SVG text of the plan. The layout's corners are counter-clockwise (layout.json).
std::string FloorplanSvg(const layout::FloorLayout& layout, const FloorplanOptions& options = {});

// Writes FloorplanSvg to `path` (replaced atomically). Refuses a layout with fewer than 3 corners
// or non-finite coordinates, naming the field. Returns true or the error.
Result<bool> WriteFloorplanSvg(const std::string& path, const layout::FloorLayout& layout,
                               const FloorplanOptions& options = {});

}  // namespace omnihouse::report
