// SPDX-License-Identifier: MIT
#pragma once

// report.html (issue 6): one self-contained page a house agent opens from the output folder with
// no network and no server — the 3-D viewer of house.glb (the viewer script and the model
// inlined), the floor plan with every dimension, the tables of walls, doors and windows, the
// evidence behind them (the robot's path with its stops, the mopboard points coloured by wall
// with the fitted layout over them, each wall's residuals, one lower and one upper omni-image
// with what was detected in them), and, when the room's truth is known, the accuracy table.

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "omnihouse/geometry/pose2.h"
#include "omnihouse/geometry/result.h"
#include "omnihouse/layout/floor_layout.h"

namespace omnihouse::report {

// A table as text: a header row and rows of cells (already formatted).
struct ReportTable {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

// An omni-image with what was found in it drawn over it.
struct ReportImage {
  std::string caption;
  cv::Mat image;                           // 8-bit grey or BGR
  std::vector<Eigen::Vector2d> edge_px;    // mopboard edge pixels (red dots)
  std::vector<std::vector<Eigen::Vector2d>> outlines_px;  // detected objects' outlines, pieces in view (yellow)
};

struct ReportInput {
  std::string title;                 // e.g. "thesis-lab"
  std::string subtitle;              // e.g. when and how it was surveyed
  layout::FloorLayout layout;
  std::string layout_json;           // layout.json's text, for the viewer's click-for-dimensions
  std::string house_glb;             // house.glb's bytes
  std::string floorplan_svg;         // floorplan.svg's text
  std::string_view viewer_script;    // the bundled viewer (viewer/)
  // The evidence, in the layout's GCS.
  std::vector<geometry::Pose2> stops;               // the stops' poses (GCS from VCS)
  std::vector<Eigen::Vector2d> points;              // every stop's floor points
  std::vector<ReportImage> images;
  std::optional<ReportTable> accuracy;              // against the room's truth, when known
  // The files beside the page, linked by relative path: {path, what it is}, e.g.
  // {"house.obj", "the 3-D model for CAD tools"}.
  std::vector<std::pair<std::string, std::string>> files;
};

// Points assigned to the layout wall nearest each (within gate_cm of its segment, else -1), and
// their signed distances from the wall's line (positive into the room).
struct WallResiduals {
  std::vector<int> wall;
  std::vector<double> residual_cm;
};
WallResiduals AssignToWalls(const layout::FloorLayout& layout, const std::vector<Eigen::Vector2d>& points, double gate_cm);

// The page's text.
std::string ReportHtml(const ReportInput& in);

// Writes ReportHtml to `path` (replaced atomically). Returns true or "cannot write <path>: ...".
Result<bool> WriteReportHtml(const std::string& path, const ReportInput& in);

}  // namespace omnihouse::report
