// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "omnihouse/camera/radial.h"

namespace omnihouse::camera {

enum class CameraId { kLower, kUpper };
const char* CameraName(CameraId id);  // "lower" / "upper"

// How a camera sits on the mast. kUpright: the lens below its mirror, looking up (its CCS is the
// CCS_local axes shifted up to the focal point). kInverted: the lens above its mirror, looking
// down, turned by 180 degrees about the Y axis (X -> -X, Z -> -Z), so that X_1 = -X_2 as in (4.13).
enum class Mount { kUpright, kInverted };

// The two-camera omni-directional imaging system (§2.2, §4.3): two coaxial catadioptric cameras
// back to back on a vertical mast whose foot is the origin of CCS_local, l_bias ahead of the
// vehicle origin V (4.2). The defaults follow DESIGN.md's physical defaults: the lower camera
// (upright) sees the floor and mopboards from -65 to +10 degrees, the upper (inverted) the walls
// and ceiling from -10 to +65 degrees.
//
// The thesis puts the minus sign of (4.15) on the lower camera's X because its lower CCS is the
// turned one; here the lower camera is upright, so the same turn, and the sign, belong to the upper.
//
// These are the robot's calibration, not the hardware: what the user measured or the calibration
// estimated (the mirrors themselves are known to the robot only through its pano-mapping tables).
struct RigOptions {
  double lower_focal_height_cm = 35.0;  // MH_1: height of the lower mirror's focal point, > 0
  double upper_focal_height_cm = 55.0;  // MH_2: height of the upper mirror's focal point, > MH_1
  Mount lower_mount = Mount::kUpright;
  Mount upper_mount = Mount::kInverted;
  // Each camera's turn about the mast axis after its mount: the angle from X_local to the
  // direction its CCS X axis ends up in, counter-clockwise seen from above, radians. 0 puts the
  // image's x along the vehicle's right (upright) or left (inverted).
  double lower_yaw_rad = 0.0;
  double upper_yaw_rad = 0.0;
  double l_bias_cm = 5.0;               // |V O_local| of (4.2), along V_y (forward), may be 0 or negative

  // Empty when valid; otherwise the first violated constraint, naming the camera.
  std::string Check() const;
};

// Rigid geometry of the rig: frames and the triangulation (4.7)-(4.16). Rays are in each camera's
// CCS; points in CCS_local (origin on the floor below the mast, X_local right, Y_local forward, Z up).
class Rig {
 public:
  // Precondition: options.Check() is empty.
  explicit Rig(const RigOptions& options);
  const RigOptions& options() const { return options_; }

  double focal_height_cm(CameraId id) const;
  Mount mount(CameraId id) const;
  double yaw_rad(CameraId id) const;

  // The camera's CCS to CCS_local and back (a turn by its mount, its yaw about the mast, and a
  // lift by its focal height).
  Eigen::Vector3d LocalFromCcs(CameraId id, const Eigen::Vector3d& p_in_ccs) const;
  Eigen::Vector3d CcsFromLocal(CameraId id, const Eigen::Vector3d& p_in_local) const;
  // A ray's direction in the CCS to the same direction expressed in CCS_local axes, and back.
  Ray LocalRayFromCcs(CameraId id, const Ray& ray_in_ccs) const;
  Ray CcsRayFromLocal(CameraId id, const Ray& ray_in_local) const;

  // (4.7), (4.15): the floor point (Z_local = 0) on a lower-camera ray; nullopt unless the ray
  // points below the horizon.
  std::optional<Eigen::Vector3d> FloorPoint(const Ray& lower_ray_in_ccs) const;
  // (4.8), (4.16): the point of a camera's ray at horizontal distance D from the mast (e.g. the
  // wall distance from the floor point below it), with its height H = MH + D tan(alpha).
  // nullopt for D <= 0.
  std::optional<Eigen::Vector3d> PointAtDistance(CameraId id, const Ray& ray_in_ccs, double distance_cm) const;
  // The height H_2 of (4.16) alone: a point on the upper ray above the floor point seen by the lower.
  std::optional<double> HeightAbove(const Ray& lower_ray_in_ccs, const Ray& upper_ray_in_ccs) const;

 private:
  RigOptions options_;
};

}  // namespace omnihouse::camera
