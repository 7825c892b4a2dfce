// SPDX-License-Identifier: MIT
#include "omnihouse/navigation/perception.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "omnihouse/geometry/frames.h"

namespace omnihouse::navigation {
namespace {

constexpr std::array<std::pair<EdgeDetector, const char*>, 3> kEdgeDetectorNames = {
    {{EdgeDetector::kOtsu, "otsu"}, {EdgeDetector::kFloor, "floor"}, {EdgeDetector::kThesis, "thesis"}}};

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kOutlineSamples = 720;

// Distance from the mast's foot along the floor direction phi (CCS_local) to the body box's outline.
double DistanceToBodyOutline(double phi, const BodyBox& body, double l_bias_cm) {
  const double c = std::cos(phi), s = std::sin(phi);
  // The box in CCS_local: centred on V, which lies l_bias behind the mast (4.2).
  const double x_edge = c > 0 ? body.width_cm / 2 : -body.width_cm / 2;
  const double y_edge = s > 0 ? body.length_cm / 2 - l_bias_cm : -body.length_cm / 2 - l_bias_cm;
  double t = 1e9;
  if (std::abs(c) > 1e-12) t = std::min(t, x_edge / c);
  if (std::abs(s) > 1e-12) t = std::min(t, y_edge / s);
  return std::max(t, 0.0);
}

// The largest image radius over the table's columns at CCS elevation rho (0 if none maps).
double RingRadius(const camera::PanoTable& table, double rho, bool largest) {
  double r = largest ? 0.0 : 1e9;
  for (int i = 0; i < table.options().azimuth_samples; ++i) {
    const auto p = table.Forward(camera::Ray{table.Azimuth(i), rho});
    if (!p) continue;
    const double d = (*p - table.center_px()).norm();
    r = largest ? std::max(r, d) : std::min(r, d);
  }
  return r;
}

}  // namespace

const char* EdgeDetectorName(EdgeDetector detector) {
  for (const auto& [d, name] : kEdgeDetectorNames)
    if (d == detector) return name;
  return "?";
}

std::optional<EdgeDetector> EdgeDetectorFromName(std::string_view name) {
  for (const auto& [d, n] : kEdgeDetectorNames)
    if (name == n) return d;
  return std::nullopt;
}

std::vector<std::string> EdgeDetectorNames() {
  std::vector<std::string> names;
  for (const auto& entry : kEdgeDetectorNames) names.emplace_back(entry.second);
  return names;
}

cv::Mat BodyMask(const camera::PanoTable& table, const camera::Rig& rig, const BodyBox& body, double margin_deg) {
  const camera::RigOptions& o = rig.options();
  cv::Mat mask = cv::Mat::zeros(table.height_px(), table.width_px(), CV_8UC1);
  const double lift = o.lower_focal_height_cm - body.height_cm;
  std::vector<cv::Point> outline;
  outline.reserve(kOutlineSamples);
  const double lowest = table.options().min_elevation_rad;
  for (int k = 0; k < kOutlineSamples; ++k) {
    const double phi = 2 * std::numbers::pi * k / kOutlineSamples;
    const double r = DistanceToBodyOutline(phi, body, o.l_bias_cm);
    // The ray from the focal point over the box's top edge, raised by the margin.
    const double rho = (lift > 0 ? -std::atan2(lift, r) : 0.0) + margin_deg * kDeg;
    camera::Ray ray = rig.CcsRayFromLocal(camera::CameraId::kLower, camera::Ray{phi, rho});
    ray.elevation_rad = std::max(ray.elevation_rad, lowest);
    if (const auto p = table.Forward(ray))
      outline.emplace_back(static_cast<int>(std::lround(p->x())), static_cast<int>(std::lround(p->y())));
  }
  if (outline.size() >= 3) cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{outline}, cv::Scalar(255));
  // The table's blind centre (inside its innermost ring), whatever the body.
  const double blind = RingRadius(table, lowest, /*largest=*/true);
  const cv::Point c(static_cast<int>(std::lround(table.center_px().x())), static_cast<int>(std::lround(table.center_px().y())));
  cv::circle(mask, c, static_cast<int>(std::ceil(blind)) + 1, cv::Scalar(255), cv::FILLED);
  return mask;
}

Perception::Perception(camera::PanoTable lower_table, const camera::RigOptions& rig, const BodyBox& body,
                       const PerceptionOptions& options)
    : table_(std::move(lower_table)), rig_(rig), body_(body), options_(options), detector_(options.detector), floor_(options.floor) {
  detector_.vehicle_mask = BodyMask(table_, rig_, body, options.mask_margin_deg);
  if (options.edge_detector == EdgeDetector::kThesis) detector_.thesis_mode = true;
  const camera::Ray outer_local{0.0, options.outer_elevation_deg * kDeg};
  const double outer_rho = rig_.CcsRayFromLocal(camera::CameraId::kLower, outer_local).elevation_rad;
  detector_.inner_radius_px = RingRadius(table_, table_.options().min_elevation_rad, /*largest=*/false);
  detector_.outer_radius_px = RingRadius(table_, outer_rho, /*largest=*/true);
  // The floor ahead (Y_local) is sure: the robot never drives nearer than its safe range to a wall there.
  const camera::Ray ahead = rig_.CcsRayFromLocal(camera::CameraId::kLower, camera::Ray{std::numbers::pi / 2, -0.5});
  if (const auto p = table_.Forward(ahead)) {
    const Eigen::Vector2d d = *p - table_.center_px();
    floor_.sure_floor_azimuth_rad = std::atan2(d.y(), d.x());
  }
  floor_.vehicle_mask = detector_.vehicle_mask;
  floor_.inner_radius_px = detector_.inner_radius_px;
  floor_.outer_radius_px = detector_.outer_radius_px;
}

std::vector<vision::EdgePoint> Perception::DetectEdges(const cv::Mat& lower_image,
                                                       std::vector<vision::EdgePoint>* hidden_feet,
                                                       std::vector<vision::EdgePoint>* clear_ends) const {
  if (hidden_feet) hidden_feet->clear();
  if (clear_ends) clear_ends->clear();
  if (options_.edge_detector == EdgeDetector::kFloor) {
    // The height of a band's top above its foot, on a wall standing at the foot's floor point:
    // (4.7) for the foot's distance, (4.8) for the top's height, through the calibrated table.
    vision::FloorBoundaryOptions o = floor_;
    o.band_height_cm = [this](double azimuth_rad, double foot_px, double top_px) -> std::optional<double> {
      const Eigen::Vector2d dir(std::cos(azimuth_rad), std::sin(azimuth_rad));
      const auto foot_ray = table_.Inverse(table_.center_px() + foot_px * dir, options_.lookup);
      const auto top_ray = table_.Inverse(table_.center_px() + top_px * dir, options_.lookup);
      if (!foot_ray || !top_ray) return std::nullopt;
      const auto foot = rig_.FloorPoint(*foot_ray);
      if (!foot) return std::nullopt;
      const auto top = rig_.PointAtDistance(camera::CameraId::kLower, *top_ray, foot->head<2>().norm());
      if (!top) return std::nullopt;
      return top->z();
    };
    return vision::DetectFloorBoundary(lower_image, table_.center_px(), o, hidden_feet, clear_ends);
  }
  return vision::DetectMopboardEdges(lower_image, table_.center_px(), detector_);
}

std::vector<FloorPoint> Perception::LocateEdges(const std::vector<vision::EdgePoint>& edges,
                                                const geometry::Pose2& gcs_from_vcs) const {
  std::vector<FloorPoint> points = LocalPoints(edges);
  PlaceInGcs(points, gcs_from_vcs);
  return points;
}

std::vector<FloorPoint> Perception::LocalPoints(const std::vector<vision::EdgePoint>& edges) const {
  std::vector<FloorPoint> points;
  points.reserve(edges.size());
  for (const vision::EdgePoint& e : edges) {
    const std::optional<Eigen::Vector2d> floor = FloorOf(e.pixel);
    if (!floor || floor->norm() > options_.max_range_cm) continue;
    FloorPoint p;
    p.edge = e;
    p.p_in_local = *floor;
    points.push_back(p);
  }
  return points;
}

std::optional<Eigen::Vector2d> Perception::FloorOf(const Eigen::Vector2d& pixel) const {
  // Alg. 4.2 Step 2: the pixel's elevation (and azimuth) from the pano-mapping table.
  const std::optional<camera::Ray> ray = table_.Inverse(pixel, options_.lookup);
  if (!ray) return std::nullopt;
  // Step 3: the floor point in CCS_local, (4.7) and (4.15).
  const std::optional<Eigen::Vector3d> floor = rig_.FloorPoint(*ray);
  if (!floor) return std::nullopt;
  return Eigen::Vector2d(floor->head<2>());
}

void Perception::PlaceInGcs(std::vector<FloorPoint>& points, const geometry::Pose2& gcs_from_vcs) const {
  // Step 4: into the GCS, (4.3)-(4.6).
  for (FloorPoint& p : points) p.p_in_gcs = geometry::GcsFromCcsLocal(p.p_in_local, gcs_from_vcs, rig_.options().l_bias_cm);
}

bool Perception::SeesFloorAt(const Eigen::Vector2d& p_in_local, double margin_cm) const {
  const double r = p_in_local.norm();
  if (!(r > margin_cm) || r > options_.max_range_cm) return false;
  for (const double d : {r - margin_cm, r})
    if (!PixelOf(p_in_local * (d / r), 0.0)) return false;
  return true;
}

std::optional<Eigen::Vector2d> Perception::PixelOf(const Eigen::Vector2d& p_in_local, double height_cm) const {
  const Eigen::Vector3d p(p_in_local.x(), p_in_local.y(), height_cm);
  const std::optional<Eigen::Vector2d> px =
      table_.Forward(camera::RayOfPoint(rig_.CcsFromLocal(camera::CameraId::kLower, p)));
  if (!px) return std::nullopt;
  const double radius = (*px - table_.center_px()).norm();
  if (radius < detector_.inner_radius_px || radius > detector_.outer_radius_px) return std::nullopt;
  const int u = static_cast<int>(std::lround(px->x())), v = static_cast<int>(std::lround(px->y()));
  const cv::Mat& mask = detector_.vehicle_mask;
  if (u < 0 || v < 0 || u >= mask.cols || v >= mask.rows || mask.at<unsigned char>(v, u) != 0) return std::nullopt;
  return px;
}

std::vector<FloorPoint> Perception::LocateLocal(const cv::Mat& lower_image, std::vector<Eigen::Vector2d>* hidden_feet,
                                                std::vector<Eigen::Vector2d>* clear_ends) const {
  std::vector<vision::EdgePoint> hidden, clear;
  std::vector<FloorPoint> points =
      LocalPoints(DetectEdges(lower_image, hidden_feet ? &hidden : nullptr, clear_ends ? &clear : nullptr));
  if (hidden_feet) {
    hidden_feet->clear();
    for (const FloorPoint& p : LocalPoints(hidden)) hidden_feet->push_back(p.p_in_local);
  }
  if (clear_ends) {
    clear_ends->clear();
    for (const vision::EdgePoint& e : clear) {
      const std::optional<Eigen::Vector2d> p = FloorOf(e.pixel);
      if (!p) continue;
      const double r = p->norm();
      clear_ends->push_back(r > options_.max_range_cm ? Eigen::Vector2d(*p * (options_.max_range_cm / r)) : *p);
    }
  }
  return points;
}

std::vector<FloorPoint> Perception::Locate(const cv::Mat& lower_image, const geometry::Pose2& gcs_from_vcs) const {
  std::vector<FloorPoint> points = LocateLocal(lower_image);
  PlaceInGcs(points, gcs_from_vcs);
  return points;
}

}  // namespace omnihouse::navigation
