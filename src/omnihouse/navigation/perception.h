// SPDX-License-Identifier: MIT
#pragma once

// What the survey sees in one lower omni-image: the mopboard edge points (Alg. 4.1, vision/) and
// their floor positions (Alg. 4.2): each edge pixel through the calibrated pano-mapping table's
// inverse look-up, the rig's floor triangulation (4.7), (4.15) into CCS_local, and (4.3)-(4.6)
// into the GCS with the cycle's corrected pose. It uses only what the calibration gave: the table,
// the focal height, the mount and yaw of the lower camera, l_bias, and the body's size.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "omnihouse/camera/pano_table.h"
#include "omnihouse/camera/rig.h"
#include "omnihouse/geometry/pose2.h"
#include "omnihouse/navigation/survey_record.h"
#include "omnihouse/vision/floor_boundary.h"
#include "omnihouse/vision/mopboard_detector.h"

namespace omnihouse::navigation {

// The robot's body as a box centred on V (the Footprint), for the vehicle mask.
struct BodyBox {
  double length_cm = 44.0;  // along V_y
  double width_cm = 38.0;   // along V_x
  double height_cm = 22.0;  // its top above the floor, below the lower camera's focal point
};

// Which detector finds the floor's boundary in the lower image.
enum class EdgeDetector {
  kOtsu,    // dark mopboard over a light floor: Otsu in the annulus, sub-pixel (issue 4's improved Alg. 4.1); the default
  kFloor,   // the floor's appearance, either polarity, any colour (vision/floor_boundary.h); not yet the default:
            // docs/perception.md says where it still loses the wall that Otsu's rule keeps
  kThesis,  // Alg. 4.1 as written: a fixed threshold, morphology, from the image centre
};
// The names --detector and session.json use: "otsu", "floor", "thesis"; and back (nullopt for any other).
const char* EdgeDetectorName(EdgeDetector detector);
std::optional<EdgeDetector> EdgeDetectorFromName(std::string_view name);
// Every name, in the enum's order.
std::vector<std::string> EdgeDetectorNames();

struct PerceptionOptions {
  EdgeDetector edge_detector = EdgeDetector::kOtsu;
  // The detectors' options. Their vehicle_mask, inner and outer radius are set by Perception from
  // the calibration (any given here are replaced); the rest is used as given. kThesis sets
  // `detector.thesis_mode` (and needs `detector.threshold`).
  vision::FloorBoundaryOptions floor;
  vision::MopboardDetectorOptions detector;
  camera::LookupMethod lookup = camera::LookupMethod::kInterpolating;
  // The body in the mask is grown by this much elevation, degrees (the body's edge blurs in the image).
  double mask_margin_deg = 1.0;
  // The scanned annulus reaches out to this elevation (degrees, < 0): the floor nearer than
  // MH1 / tan(-this); farther edges are too foreshortened to locate.
  double outer_elevation_deg = -4.0;
  // Floor points farther from the mast than this are dropped (cm).
  double max_range_cm = 800.0;
};

class Perception {
 public:
  // Preconditions: rig.Check() is empty; lower_table is the lower camera's calibrated table.
  Perception(camera::PanoTable lower_table, const camera::RigOptions& rig, const BodyBox& body,
             const PerceptionOptions& options);

  // Alg. 4.1 and 4.2 on one lower image taken at gcs_from_vcs: the located edge points in scan
  // order (edges whose look-up fails or that are beyond max_range_cm are left out).
  std::vector<FloorPoint> Locate(const cv::Mat& lower_image, const geometry::Pose2& gcs_from_vcs) const;
  // Alg. 4.2 alone for given edge pixels (e.g. Alg. 4.1's in thesis mode).
  std::vector<FloorPoint> LocateEdges(const std::vector<vision::EdgePoint>& edges,
                                      const geometry::Pose2& gcs_from_vcs) const;
  // Steps 1-3 only (CCS_local; p_in_gcs left zero), for a caller that settles the pose afterwards
  // and then calls PlaceInGcs.
  // With hidden_feet (the floor detector only; else left empty): the floor points, CCS_local, where
  // the lines that start on the mopboard leave the body's mask, a wall standing nearer than each
  // (vision::DetectFloorBoundary).
  // With clear_ends too: the farthest floor point of each line that saw the floor to its end
  // (no boundary on it), CCS_local, at most max_range_cm from the mast.
  std::vector<FloorPoint> LocateLocal(const cv::Mat& lower_image, std::vector<Eigen::Vector2d>* hidden_feet = nullptr,
                                      std::vector<Eigen::Vector2d>* clear_ends = nullptr) const;
  // Alg. 4.2 Step 4, (4.3)-(4.6): every point's p_in_gcs from its p_in_local.
  void PlaceInGcs(std::vector<FloorPoint>& points, const geometry::Pose2& gcs_from_vcs) const;

  // Whether this camera sees the floor at p (CCS_local) and margin_cm nearer along its ray: the
  // floor there lies outside the body's mask and inside the scanned annulus (a boundary right at
  // the mask's edge is not found: the detectors need floor before it).
  bool SeesFloorAt(const Eigen::Vector2d& p_in_local, double margin_cm) const;
  // The lower image's pixel of a point height_cm above the floor at p (CCS_local), by the
  // calibrated table; nullopt where the table does not reach, or the body's mask or the scanned
  // annulus leaves it out.
  std::optional<Eigen::Vector2d> PixelOf(const Eigen::Vector2d& p_in_local, double height_cm) const;

  // Alg. 4.1 (or the chosen detector) alone: the edge pixels of one lower image.
  std::vector<vision::EdgePoint> DetectEdges(const cv::Mat& lower_image, std::vector<vision::EdgePoint>* hidden_feet = nullptr,
                                             std::vector<vision::EdgePoint>* clear_ends = nullptr) const;
  // The threshold detectors' options with the mask and annulus filled in, as Locate uses them for
  // kOtsu and kThesis.
  const vision::MopboardDetectorOptions& detector_options() const { return detector_; }
  const vision::FloorBoundaryOptions& floor_options() const { return floor_; }
  const cv::Mat& vehicle_mask() const { return detector_.vehicle_mask; }
  const Eigen::Vector2d& center_px() const { return table_.center_px(); }
  const camera::Rig& rig() const { return rig_; }
  const BodyBox& body() const { return body_; }

 private:
  std::vector<FloorPoint> LocalPoints(const std::vector<vision::EdgePoint>& edges) const;
  // Alg. 4.2 Steps 2-3 for one pixel: its floor point in CCS_local, at any range; none when the
  // table or the floor triangulation cannot place it.
  std::optional<Eigen::Vector2d> FloorOf(const Eigen::Vector2d& pixel) const;

  camera::PanoTable table_;
  camera::Rig rig_;
  BodyBox body_;
  PerceptionOptions options_;
  vision::MopboardDetectorOptions detector_;
  vision::FloorBoundaryOptions floor_;
};

// The vehicle mask of the lower image: the pixels whose rays, by the calibrated table, meet the
// body's box (seen from the lower focal point over the box's top edge) before the floor, grown by
// margin_deg; CV_8UC1, 255 on the body. Pixels the table does not cover near the centre (the
// mirror's blind centre, the camera's own housing) are masked too.
cv::Mat BodyMask(const camera::PanoTable& lower_table, const camera::Rig& rig, const BodyBox& body,
                 double margin_deg);

}  // namespace omnihouse::navigation
