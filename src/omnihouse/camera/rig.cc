// SPDX-License-Identifier: MIT
#include "omnihouse/camera/rig.h"

#include <cmath>
#include <numbers>

namespace omnihouse::camera {

const char* CameraName(CameraId id) { return id == CameraId::kLower ? "lower" : "upper"; }

std::string RigOptions::Check() const {
  if (!(std::isfinite(lower_focal_height_cm) && lower_focal_height_cm > 0.0))
    return "lower camera focal_height (MH1) must be positive";
  if (!(std::isfinite(upper_focal_height_cm) && upper_focal_height_cm > lower_focal_height_cm))
    return "upper camera focal_height (MH2) must be above the lower one (MH1)";
  if (!std::isfinite(l_bias_cm)) return "l_bias must be a finite number of cm";
  if (!std::isfinite(lower_yaw_rad)) return "lower camera yaw must be finite";
  if (!std::isfinite(upper_yaw_rad)) return "upper camera yaw must be finite";
  return {};
}

Rig::Rig(const RigOptions& options) : options_(options) {}

double Rig::focal_height_cm(CameraId id) const {
  return id == CameraId::kLower ? options_.lower_focal_height_cm : options_.upper_focal_height_cm;
}

Mount Rig::mount(CameraId id) const { return id == CameraId::kLower ? options_.lower_mount : options_.upper_mount; }

double Rig::yaw_rad(CameraId id) const {
  return id == CameraId::kLower ? options_.lower_yaw_rad : options_.upper_yaw_rad;
}

namespace {

// The mount's turn; its own inverse (identity, or 180 degrees about Y).
Eigen::Vector3d Turn(Mount mount, const Eigen::Vector3d& p) {
  return mount == Mount::kUpright ? p : Eigen::Vector3d(-p.x(), p.y(), -p.z());
}
Ray Turn(Mount mount, const Ray& r) {
  return mount == Mount::kUpright ? r : Ray{std::numbers::pi - r.azimuth_rad, -r.elevation_rad};
}
// A turn by yaw about the (vertical) mast axis.
Eigen::Vector3d Yaw(double yaw_rad, const Eigen::Vector3d& p) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return {c * p.x() - s * p.y(), s * p.x() + c * p.y(), p.z()};
}

}  // namespace

Eigen::Vector3d Rig::LocalFromCcs(CameraId id, const Eigen::Vector3d& p_in_ccs) const {
  return Yaw(yaw_rad(id), Turn(mount(id), p_in_ccs)) + Eigen::Vector3d(0, 0, focal_height_cm(id));
}

Eigen::Vector3d Rig::CcsFromLocal(CameraId id, const Eigen::Vector3d& p_in_local) const {
  return Turn(mount(id), Yaw(-yaw_rad(id), p_in_local - Eigen::Vector3d(0, 0, focal_height_cm(id))));
}

Ray Rig::LocalRayFromCcs(CameraId id, const Ray& ray_in_ccs) const {
  const Ray turned = Turn(mount(id), ray_in_ccs);
  return {turned.azimuth_rad + yaw_rad(id), turned.elevation_rad};
}

Ray Rig::CcsRayFromLocal(CameraId id, const Ray& ray_in_local) const {
  return Turn(mount(id), Ray{ray_in_local.azimuth_rad - yaw_rad(id), ray_in_local.elevation_rad});
}

std::optional<Eigen::Vector3d> Rig::FloorPoint(const Ray& lower_ray_in_ccs) const {
  const Ray r = LocalRayFromCcs(CameraId::kLower, lower_ray_in_ccs);
  if (!(r.elevation_rad < 0.0)) return std::nullopt;
  const double d = options_.lower_focal_height_cm / std::tan(-r.elevation_rad);  // (4.7)
  return Eigen::Vector3d(d * std::cos(r.azimuth_rad), d * std::sin(r.azimuth_rad), 0.0);  // (4.15)
}

std::optional<Eigen::Vector3d> Rig::PointAtDistance(CameraId id, const Ray& ray_in_ccs, double distance_cm) const {
  if (!(distance_cm > 0.0) || !std::isfinite(distance_cm)) return std::nullopt;
  const Ray r = LocalRayFromCcs(id, ray_in_ccs);
  const double h = focal_height_cm(id) + distance_cm * std::tan(r.elevation_rad);  // (4.8)
  return Eigen::Vector3d(distance_cm * std::cos(r.azimuth_rad), distance_cm * std::sin(r.azimuth_rad), h);  // (4.16)
}

std::optional<double> Rig::HeightAbove(const Ray& lower_ray_in_ccs, const Ray& upper_ray_in_ccs) const {
  const auto floor = FloorPoint(lower_ray_in_ccs);
  if (!floor) return std::nullopt;
  const auto p = PointAtDistance(CameraId::kUpper, upper_ray_in_ccs, floor->head<2>().norm());
  if (!p) return std::nullopt;
  return p->z();
}

}  // namespace omnihouse::camera
