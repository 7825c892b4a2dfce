// SPDX-License-Identifier: MIT
#include "omnihouse/camera/rig_calibration.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "omnihouse/camera/mirror.h"

namespace omnihouse::camera {

PanoTableOptions CoveringTableOptions(const RadialCamera& camera, const TableCoverage& coverage) {
  PanoTableOptions options;
  options.azimuth_samples = coverage.azimuth_samples;
  options.elevation_samples = coverage.elevation_samples;
  const double margin = coverage.margin_deg * std::numbers::pi / 180.0, limit = std::numbers::pi / 2 - 1e-3;
  // Outwards to whole micro-degrees, so that the range is the one a table file gives back (files
  // hold degrees; not every double of radians has a decimal of degrees that converts back to it,
  // and a replay must use the table the survey used, bit for bit).
  auto snapped = [](double rad, bool down) {
    const double micro = rad * (180.0 / std::numbers::pi) * 1e6;
    return (down ? std::floor(micro) : std::ceil(micro)) / 1e6 * (std::numbers::pi / 180.0);
  };
  options.min_elevation_rad = std::max(snapped(camera.min_elevation_rad - margin, true), -limit);
  options.max_elevation_rad = std::min(snapped(camera.max_elevation_rad + margin, false), limit);
  return options;
}

PanoTableOptions CoveringTableOptions(const TiltedCamera& camera, const TableCoverage& coverage) {
  TableCoverage widened = coverage;
  widened.margin_deg += camera.tilt_rad.norm() * 180.0 / std::numbers::pi;
  return CoveringTableOptions(camera.camera, widened);
}

PanoTable TableOf(const TiltedCamera& camera, const PanoTableOptions& options) {
  return *PanoTable::BuildFromProjection([&](const Ray& ray) -> std::optional<Eigen::Vector2d> { return camera.Project(ray); },
                                         options, camera.camera.width_px, camera.camera.height_px);
}

namespace {

// The marks in the CCS of a camera at focal height h with yaw `yaw_rad` (RigOptions' geometry).
std::vector<Landmark> InCcs(const CameraSightings& s, double h, double yaw_rad) {
  RigOptions options;
  options.lower_mount = options.upper_mount = s.mount;
  options.lower_focal_height_cm = h;
  options.lower_yaw_rad = yaw_rad;
  const Rig rig(options);
  std::vector<Landmark> out;
  for (const MarkSighting& m : s.marks) out.push_back({m.id, rig.CcsFromLocal(CameraId::kLower, m.p_in_local_cm), m.pixel});
  return out;
}

// The yaw that turns the marks' azimuths (in the CCS of yaw 0) onto their image angles about
// `center`: the circular mean of the differences, weighted by the image radius (a mark near the
// centre says little about its angle).
double YawFromAngles(const CameraSightings& s, double h, const Eigen::Vector2d& center) {
  const std::vector<Landmark> at_zero = InCcs(s, h, 0.0);
  std::complex<double> sum = 0.0;
  for (const Landmark& l : at_zero) {
    const Eigen::Vector2d d = l.pixel - center;
    const double image_angle = std::atan2(d.y(), d.x());
    const double azimuth = std::atan2(l.p_in_ccs_cm.y(), l.p_in_ccs_cm.x());
    // CcsFromLocal turns by -yaw after the mount's flip for an upright camera (the image angle is
    // azimuth - yaw) and before it for an inverted one (the flip mirrors the turn: azimuth + yaw).
    const double diff = s.mount == Mount::kUpright ? azimuth - image_angle : image_angle - azimuth;
    sum += d.norm() * std::polar(1.0, diff);
  }
  return std::arg(sum);
}

}  // namespace

Result<CameraCalibration> CalibrateCameraFromSightings(const CameraSightings& s,
                                                       const LandmarkCalibrationOptions& fit_options,
                                                       const TableCoverage& coverage, bool estimate_tilt) {
  using R = Result<CameraCalibration>;
  if (s.marks.size() < 2) return R::Error("no focal pair: fewer than two marks were seen");
  const MarkSighting& near = s.marks[0];
  const MarkSighting& far = s.marks[1];
  // (3.13) in CCS_local: D from the mast, H along it; O_m's height above O_w.
  const auto focal = FocalPointHeight(near.p_in_local_cm.head<2>().norm(), near.p_in_local_cm.z(),
                                      far.p_in_local_cm.head<2>().norm(), far.p_in_local_cm.z());
  if (!focal || !(*focal > 0)) return R::Error("the focal pair (" + near.id + ", " + far.id + ") is degenerate");
  CameraCalibration out;
  out.focal_height_cm = *focal;
  out.focal_pair = {near.id, far.id};
  LandmarkCalibrationOptions options = fit_options;
  options.width_px = s.width_px;
  options.height_px = s.height_px;
  Eigen::Vector2d center = s.center_guess_px;
  for (int pass = 0; pass < 2; ++pass) {
    out.yaw_rad = YawFromAngles(s, out.focal_height_cm, center);
    out.landmarks_in_ccs = InCcs(s, out.focal_height_cm, out.yaw_rad);
    auto fit = CalibrateFromLandmarks(out.landmarks_in_ccs, options);
    if (!fit) return R::Error(fit.error());
    out.fit = std::move(*fit);
    center = out.fit.camera.center_px;
  }
  out.untilted_rms_px = out.fit.summary.rms_px;
  if (estimate_tilt) {
    auto tilted = CalibrateTiltedFromLandmarks(out.landmarks_in_ccs, options);
    if (!tilted) return R::Error(tilted.error());
    out.fit.camera = tilted->camera.camera;
    out.fit.summary = tilted->summary;
    out.tilt_rad = tilted->camera.tilt_rad;
  }
  const TiltedCamera camera{out.fit.camera, out.tilt_rad};
  const PanoTableOptions table_options = CoveringTableOptions(camera, coverage);
  if (const std::string e = table_options.Check(); !e.empty()) return R::Error("table: " + e);
  out.table = TableOf(camera, table_options);
  // Beyond the marks (the margin, the lean) f_r is extrapolated, and only the marks' range was
  // checked to grow with elevation.
  if (const std::optional<double> fold = out.table.FirstFoldElevation())
    return R::Error("table: the calibrated f_r folds at " + std::to_string(*fold * 180.0 / std::numbers::pi) +
                    " deg of elevation, where the table extends beyond the marks' range (its margin and the "
                    "camera's lean); marks nearer that elevation would fix it");
  return out;
}

}  // namespace omnihouse::camera
