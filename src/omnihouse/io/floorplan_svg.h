// SPDX-License-Identifier: MIT
#pragma once

// floorplan.svg: the floor layout drawn to scale (1 SVG unit = 1 cm) and square to the page (the
// GCS turned by wall 0's direction modulo 90 degrees, so that +y of the GCS points up the page
// when the walls already run along its axes) with every wall's length dimensioned outside it, and doors (green) and
// windows (yellow, as the thesis' Fig. 6.7) on their walls, each dimensioned inside the room on
// one line: its offset from its wall's corner k to its near edge, then its width and heights (with
// ± their sigma when the layout has one).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "omnihouse/geometry/result.h"
#include "omnihouse/layout/floor_layout.h"

namespace omnihouse::io {

struct FloorplanOptions {
  double margin_cm = 80.0;           // around the plan, room for the dimensions
  double dimension_offset_cm = 35.0; // how far outside its wall a dimension line runs
  double font_cm = 14.0;
  // The room's true outline in the layout's frame (a simulated survey's room, aligned), drawn
  // dashed over the plan; empty for none.
  std::vector<Eigen::Vector2d> truth_outline;

  std::string Check() const;
};

// The SVG text of the plan. The layout's corners are counter-clockwise (layout.json).
std::string FloorplanSvg(const layout::FloorLayout& layout, const FloorplanOptions& options = {});

// Writes FloorplanSvg to `path` (replaced atomically). Refuses a layout with fewer than 3 corners
// or non-finite coordinates, naming the field. Returns true or the error.
Result<bool> WriteFloorplanSvg(const std::string& path, const layout::FloorLayout& layout,
                               const FloorplanOptions& options = {});

}  // namespace omnihouse::io
