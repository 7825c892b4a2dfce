// SPDX-License-Identifier: MIT
#pragma once

// Stage 3 (thesis §5.3): from the floor layout and every stop's image pair to the 3-D house
// layout — the ceiling height, the mopboard height, and the doors and windows with their offsets,
// widths, bottoms and tops and 1-sigma uncertainties.
//
// The pipeline, per wall of the layout and per camera:
//   1. the wall's scanning regions, side by side (Alg. 5.2; wall_images.h);
//   2. beyond the thesis: the ceiling's edge (FindCeilingEdge: a step of the grey level either
//      way, or of the colour alone) and the mopboard's top edge, each the median over every column
//      of every wall; the mopboard's measured height then excludes the mopboard from the regions
//      (the thesis' pre-defined H is the fallback);
//   3. binarization against the wall's own brightness around each point (the thesis uses one
//      fixed threshold; a room's lamps light its walls unevenly), erosion and dilation (Alg. 4.1
//      Steps 1-4), and the two-way scan with the black-ratio rule on every column (§5.3.3);
//   4. neighbouring columns with overlapping spans are one individual object of one image; the
//      individual objects of consecutive images of the same camera are combined by position;
//      beyond the thesis, steps 3-4 are run again for objects lighter than the wall (a daylight
//      window), against the wall's own level;
//   5. Alg. 5.3: an upper object with a lower object of the same kind at the same place that
//      touches the mopboard is a door, otherwise a window; lower objects left over are windows
//      (the upper pieces over one door's foot, an open door's leaf beside its doorway, joined
//      first); openings under min_opening_cm are dropped.
// Each edge is located to a fraction of a sample where the grey level crosses the threshold;
// heights follow from the wall's known distance, (4.16), through the wall images' geometry.

#include <optional>
#include <vector>

#include "omnihouse/layout/floor_layout.h"
#include "omnihouse/layout/wall_images.h"
#include "omnihouse/navigation/survey_record.h"
#include "omnihouse/robot/omni_camera_pair.h"
#include "omnihouse/vision/wall_objects.h"

namespace omnihouse::layout {

struct HouseLayoutOptions {
  WallImageOptions images;
  // The two-way scan on a wall image's columns (samples of images.step_cm): a boundary starts a
  // run of 5 black samples (the thesis' 10 pixels are about 4-5 cm on a wall 75 cm away).
  vision::TwoWayScanOptions scan{5, 0.8};
  // A sample is black below this fraction of the wall's brightness near it: the larger of the
  // reference_percentile of its row within +-reference_half_width_cm and of its column.
  double threshold_fraction = 0.7;
  double reference_percentile = 0.9;
  double reference_half_width_cm = 100.0;
  // Objects lighter than the wall (a daylight window, a white door on a darker wall) are searched
  // too: a sample is lighter above lighter_threshold_ratio times the wall's own level near it (the
  // median of the 2 m square around it, over what is neither darker nor lighter than the wall by
  // these two factors), or clipped at white where the wall is not. The upper camera's lighter
  // objects with a top edge, and every sample clipped at white, are left out of the darker
  // objects' reference; the lower camera's darker objects are left out of the wall's level.
  bool find_lighter = true;
  double lighter_threshold_ratio = 1.08;
  // Alg. 5.2's H: the mopboard height when it is not measured (or measuring fails).
  double mopboard_height_cm = 8.0;
  bool measure_mopboard = true;
  // The mopboard's height as the survey measured it by parallax, when the floor boundary it
  // followed was the mopboard's top (navigation/boundary_parallax.h; BuildSurveyHouse sets it):
  // taken instead of the lower images' edge, which such a mopboard, the floor's own shade, does not show.
  std::optional<double> mopboard_from_parallax_cm;
  // The regions are kept clear of the mopboard's top and the ceiling's edge by band_margin_cm, and
  // by band_margin_px pixels of the image each sample came from where that is more: near the
  // ceiling only views from 1.7 m or more away stay within the 55 degree limit, at about 5 cm a
  // pixel, and their blur and resampling spread the edge about 2.4 pixels (12 cm) down the wall.
  double band_margin_cm = 2.0;
  double band_margin_px = 3.0;
  // The walls of the floor layout given to DetectHouseLayout are found at the mopboard's face; the
  // plaster stands this far behind it (cm, >= 0; the user's --mopboard-depth). The upper camera's
  // wall images lie on the plaster, where the ceiling's edge and the openings' tops are: on the
  // face they came out low by about (edge height - upper focal height) x depth / distance (2-3 cm
  // of ceiling for a 2 cm deep mopboard). The lower camera's stay on the face (the mopboard).
  double plaster_behind_face_cm = 0.0;
  // The camera's gamma, as its maker states it (8-bit value = 255 x^(1/gamma) of the light x): the
  // ceiling's and the mopboard's edges are located in the light, decoded; in (0, 10].
  double camera_gamma = 2.2;
  // The ceiling's edge is searched above this height (cm), with this many samples each side.
  double ceiling_search_from_cm = 150.0;
  int edge_window = 6;
  // Beyond the pose's share, the ceiling's height carries this much 1-sigma uncertainty: the wall
  // below the edge is lit by the lamps beside it and clipped at white in the images, which moves
  // the located edge up; measured +0.3..+1.0 cm on the shared rooms.
  double ceiling_systematic_sigma_cm = 0.5;
  // An object's edge is snapped to the strongest step of the grey level within this many samples
  // of where the threshold put it (see EdgeOffset in the .cc).
  int edge_snap = 20;
  // Neighbouring columns belong to one object when their spans overlap and neither end moves by
  // more than this (cm).
  double max_span_jump_cm = 8.0;
  // Objects smaller than this (cm) are noise, and so are those whose left or right edge has a
  // median contrast below min_edge_contrast (1 - inside / outside for a darker object, 1 -
  // outside / inside for a lighter one); a top below it is taken for the end of the camera's
  // view (clipped), not an edge.
  double min_object_width_cm = 10.0, min_object_height_cm = 10.0;
  double min_edge_contrast = 0.15;
  // Each column's span must end at an edge of at least this contrast (the object's sides are
  // medians over many rows; a single column's end, on a jagged edge blurred by resampling, is
  // noisier: a daylight window's top under the wall its light brightens is 0.14-0.18 from column
  // to column in the shared box).
  double min_column_edge_contrast = 0.1;
  // A door or window is at least this wide and tall (cm): a house's smallest windows, a WC's or a
  // cellar's, are about 40 cm. Smaller openings found are dropped (a door frame's head, a patch
  // of lamplight with a sharp side, a picture).
  double min_opening_cm = 30.0;
  // Alg. 5.3's "similar location": the along-wall overlap over the narrower object.
  double min_match_overlap = 0.5;
  // The uncertainty model of an edge: this many image pixels of localization error (at the
  // image's resolution on the wall there) and this much from the stop pose and the wall's line.
  double edge_sigma_px = 0.5;
  double pose_sigma_cm = 0.5;

  std::string Check() const;
};

// Whether an object on a wall is darker than the wall around it (a dark door, a night window: the
// thesis' black objects) or lighter (a daylight window, a white door on a darker wall).
enum class Polarity { kDarker, kLighter };

// One object found through one camera on one wall: an individual object of one image, or a
// combination of those of consecutive images.
struct WallObject {
  int wall = 0;
  camera::CameraId camera = camera::CameraId::kLower;
  Polarity polarity = Polarity::kDarker;
  int first_column = 0, last_column = 0;
  double left_cm = 0.0, right_cm = 0.0, bottom_cm = 0.0, top_cm = 0.0;
  double left_sigma_cm = 0.0, right_sigma_cm = 0.0, bottom_sigma_cm = 0.0, top_sigma_cm = 0.0;
  bool touches_bottom = false;  // its span starts at the region's bottom (the mopboard's top)
  bool clipped_top = false;     // its span ends where the camera's view ends
  // Each edge's median contrast across it, as HouseLayoutOptions::min_edge_contrast defines it
  // for the object's polarity (0 where none was measured).
  double left_contrast = 0.0, right_contrast = 0.0, bottom_contrast = 0.0, top_contrast = 0.0;
  std::vector<int> stops;       // the images it was seen in
};

struct HouseLayoutResult {
  std::optional<double> ceiling_cm, ceiling_sigma_cm;
  int ceiling_columns = 0;       // columns whose ceiling edge was found
  // The robust spread of those columns' edge heights about the median (cm). At the wall's top the
  // columns agree within a few cm whichever stop saw them; an edge found on the ceiling itself (a
  // ceiling the wall's colour, where only the light changes) sits at a height in the wall's plane
  // that depends on each stop's distance, and the columns scatter.
  std::optional<double> ceiling_spread_cm;
  std::optional<double> mopboard_cm;
  int mopboard_columns = 0;
  std::vector<WallObject> individual_lower, individual_upper;  // step 4, per image
  std::vector<WallObject> combined_lower, combined_upper;      // step 4, combined
  std::vector<OpeningEstimate> openings;                       // step 5, by wall then offset; each top > bottom, width > 0
};

// An edge's height over the columns of wall images: the median, its 1-sigma uncertainty and the
// columns' robust spread about it (cm), and how many columns showed it.
struct EdgeHeight {
  std::optional<double> z_cm, sigma_cm;
  std::optional<double> spread_cm;
  int columns = 0;
};

// Step 2's ceiling from the upper camera's wall images: every column's strongest step above
// options.ceiling_search_from_cm, then again within 15 cm of their median, in each of three
// signals: the grey level falling (a wall lit by the lamps under a ceiling in shade), rising (a
// dark wall under a white ceiling), or the chromaticity changing alone (a tinted wall lit as
// brightly as the white ceiling); each over every sample, and again only where every sample either
// side comes from one stop's image (the join of two images, whose exposures and views of the
// ceiling differ, is no edge; but a survey's images often join at the edge itself). The edge is
// one height all round: of the six, the one whose columns agree best wins, among those found in at
// least a third as many columns as the most (the tops of a few doors agree well by chance).
EdgeHeight FindCeilingEdge(const std::vector<WallImage>& upper, const HouseLayoutOptions& options);

// Precondition: options.Check() is empty. Stops without images are skipped.
HouseLayoutResult DetectHouseLayout(const FloorLayout& floor, const std::vector<StopImages>& stops, const RigViews& rig,
                                    const HouseLayoutOptions& options = {});

// The imaging spots of a survey: cycle i at poses[i] (the joint refinement's; the record's own
// corrected pose when `poses` is empty) with images[i] (empty images: a cycle whose capture
// failed), following layout wall (n - w) mod n for its WallData wall w (the survey runs clockwise,
// the layout counter-clockwise from the same wall 0). Precondition: images.size() == cycles.size()
// and poses is empty or as long.
std::vector<StopImages> SurveyStopImages(const std::vector<navigation::CycleRecord>& cycles,
                                         const std::vector<geometry::Pose2>& poses,
                                         std::vector<robot::ImagePair> images, int wall_count);

// `floor` with the result's ceiling, mopboard and openings filled in.
FloorLayout WithHouseLayout(FloorLayout floor, const HouseLayoutResult& house);

}  // namespace omnihouse::layout
