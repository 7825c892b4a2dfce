// SPDX-License-Identifier: MIT
#pragma once

// The simulated cameras (issue 3 §2): each pixel of each camera of the rig is traced through the
// exact hyperboloidal mirror into the room (floor, walls with mopboards, doors and windows,
// ceiling, the robot's own body and rig) and shaded with Lambertian albedo under ambient light
// and ceiling point lights with hard shadows; then the sensor: exposure, blur, shot and read
// noise, gamma, 8 bits. The renderer is the physical world and may use the exact mirror model;
// the survey never may (DESIGN.md, "Honesty rules").

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "omnihouse/camera/rig.h"
#include "omnihouse/sim/hardware.h"
#include "omnihouse/geometry/pose2.h"
#include "omnihouse/sim/room.h"

namespace omnihouse::sim {

// How a surface looks: its mean linear RGB albedo, a procedural texture (room/2) that varies it
// across the surface, and its gloss (drawn on the floor). Grey(a) is a plain matte grey.
struct Look {
  Eigen::Array3f albedo = Eigen::Array3f::Constant(0.5f);
  Texture texture = Texture::kPlain;
  float scale_cm = 1.0f;   // the texture's feature size, > 0
  float contrast = 0.0f;   // [0, 1]
  float gloss = 0.0f;      // [0, 1]
  std::uint32_t seed = 0;  // which pattern of the texture (planks' tones, tiles', carpet's)

  static Look Of(const Material& material, std::uint32_t seed = 0);
  static Look Grey(float albedo);
  bool plain() const { return texture == Texture::kPlain || contrast == 0.0f; }
};

// The albedo of `look` at surface coordinates (u, v) in cm: u along the surface (a plank's
// length, a wall's run), v across it (x, y on the floor and ceiling; along, height on walls). Pure:
// the same look and point give the same albedo. Each channel in [0, 1].
Eigen::Array3f TexturedAlbedo(const Look& look, float u, float v);

// What a ray hits on a primitive: distance along the (unit) ray, outward unit normal, the
// surface's look and an emitted linear RGB radiance added unlit (markers, lamps). Radiance and
// irradiance share one unit: an albedo-1 surface under irradiance 1 gives pixel value `exposure`.
struct PrimitiveHit {
  float t = 0.0f;
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();
  const Look* look = nullptr;
  Eigen::Array3f emission = Eigen::Array3f::Zero();
};

// A solid in the scene, for the robot's body and rig and for objects in the room (markers now,
// furniture meshes later: a mesh or a BVH over one implements this same interface). Coordinates
// in cm, in whatever frame the caller traces in.
class Primitive {
 public:
  virtual ~Primitive() = default;
  // The nearest hit of origin + t * direction with 1e-4 < t < t_max (direction of unit length);
  // false (hit untouched) if there is none.
  virtual bool Intersect(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float t_max,
                         PrimitiveHit* hit) const = 0;
  // A circle in the frame's x, y plane that holds the solid's footprint, for the renderer's
  // culling by direction; false when the solid gives none (it is then tested against every ray).
  virtual bool FootprintCircle(Eigen::Vector2f* /*center*/, float* /*radius*/) const { return false; }
};

// A box with faces parallel to the frame's axes, from corner `min` to corner `max` (cm).
class AxisAlignedBox final : public Primitive {
 public:
  AxisAlignedBox(const Eigen::Vector3f& min, const Eigen::Vector3f& max, float albedo, float emission = 0.0f);
  AxisAlignedBox(const Eigen::Vector3f& min, const Eigen::Vector3f& max, const Look& look,
                 const Eigen::Array3f& emission = Eigen::Array3f::Zero());
  bool Intersect(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float t_max,
                 PrimitiveHit* hit) const override;
  bool FootprintCircle(Eigen::Vector2f* center, float* radius) const override;

 private:
  Eigen::Vector3f min_, max_;
  Look look_;
  Eigen::Array3f emission_;
};

// A box standing upright, turned about the vertical: `half_extents` (x along `heading_rad` from
// the frame's x axis, y across), from z0 to z1 > z0 (cm), centred on (x, y). Furniture, door
// frames and open door leaves are these.
class OrientedBox final : public Primitive {
 public:
  OrientedBox(const Eigen::Vector2f& center_xy, const Eigen::Vector2f& half_extents, float heading_rad, float z0, float z1,
              const Look& look, const Eigen::Array3f& emission = Eigen::Array3f::Zero());
  bool Intersect(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float t_max,
                 PrimitiveHit* hit) const override;
  bool FootprintCircle(Eigen::Vector2f* center, float* radius) const override;

 private:
  Eigen::Vector2f center_, half_;
  float cos_, sin_;
  AxisAlignedBox local_;  // the box in its own frame
};

// Boxes that share one upright frame turned by `heading_rad` about (x, y) (a table's top and legs,
// an opening's jambs, head and sill): each ray is turned into the frame once and tested against the
// boxes only when it passes through their bounds. Parts are [min, max] corners in that frame (x
// along the heading, y across, z up), at least one.
class OrientedBoxGroup final : public Primitive {
 public:
  OrientedBoxGroup(const Eigen::Vector2f& origin_xy, float heading_rad,
                   const std::vector<std::pair<Eigen::Vector3f, Eigen::Vector3f>>& parts, const Look& look);
  bool Intersect(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float t_max,
                 PrimitiveHit* hit) const override;
  bool FootprintCircle(Eigen::Vector2f* center, float* radius) const override;

 private:
  Eigen::Vector2f origin_;
  float cos_, sin_;
  Eigen::Vector3f min_, max_;  // the parts' bounds, in the frame
  std::vector<AxisAlignedBox> parts_;
};

// A closed cylinder with a vertical axis through (x, y), from z0 to z1 > z0 (cm).
class VerticalCylinder final : public Primitive {
 public:
  VerticalCylinder(const Eigen::Vector2f& axis_xy, float radius, float z0, float z1, float albedo,
                   float emission = 0.0f);
  bool Intersect(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float t_max,
                 PrimitiveHit* hit) const override;
  bool FootprintCircle(Eigen::Vector2f* center, float* radius) const override;

 private:
  Eigen::Vector2f axis_;
  float radius_, z0_, z1_;
  Look look_;
  Eigen::Array3f emission_;
};

// A sphere, e.g. a marker of known position for tests and calibration scenes.
class Sphere final : public Primitive {
 public:
  Sphere(const Eigen::Vector3f& center, float radius, float albedo, float emission = 0.0f);
  Sphere(const Eigen::Vector3f& center, float radius, const Look& look, const Eigen::Array3f& emission);
  bool Intersect(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float t_max,
                 PrimitiveHit* hit) const override;
  bool FootprintCircle(Eigen::Vector2f* center, float* radius) const override;

 private:
  Eigen::Vector3f center_;
  float radius_;
  Look look_;
  Eigen::Array3f emission_;
};

// A point light in the room frame (cm). It gives irradiance intensity * cos(incidence) / d^2 with
// d in metres: `intensity` is the irradiance at 1 m, facing the light.
struct PointLight {
  Eigen::Vector3d position_cm = Eigen::Vector3d::Zero();
  double intensity = 2.0;  // >= 0
};

// The robot's own body and rig as the cameras see them (the thesis' vehicle mask). Grey albedos.
// The cameras' housings are sized so that the blind centre of each mirror (rays steeper than its
// min elevation) is exactly the housing's end, as MirrorOptions::min_elevation_deg says.
struct RobotAppearance {
  bool visible = true;              // false: a floating rig, nothing of the robot in view
  double body_length_cm = 44.0;     // along V_y, centred on V (Footprint), > 0
  double body_width_cm = 38.0;      // along V_x, > 0
  double body_height_cm = 22.0;     // the body's top above the floor, > 0, below the lower camera
  double body_albedo = 0.15;        // the Pioneer's red, as grey; in [0, 1]
  double mast_radius_cm = 3.0;      // the mast from the body to the cameras, > 0
  double mast_albedo = 0.6;         // aluminium; in [0, 1]
  double housing_radius_cm = 3.0;   // each camera's lens housing around the mirror axis, > 0
  double housing_depth_cm = 4.0;    // how far the housing reaches beyond the pinhole, >= 0
  double housing_albedo = 0.05;     // black; in [0, 1]
  double mirror_albedo = 0.9;       // the other camera's mirror, seen as a bright solid; in [0, 1]
};

struct RenderOptions {
  // Samples per pixel, >= 1 and <= 256: stratified over a rows x cols grid (rows the largest
  // divisor of n not above sqrt(n)), jittered within each stratum unless `jitter` is false (then
  // stratum centres; n = 1 is the pixel centre).
  int samples_per_pixel = 4;
  bool jitter = true;
  // Irradiance from all around (unoccluded), added to every surface; >= 0.
  double ambient = 0.3;
  // Point lights in the room frame, at most 64; empty: DefaultLights(room, *this) for each room.
  std::vector<PointLight> lights;
  // Intensity of the default lights, >= 0.
  double default_light_intensity = 2.0;
  // Pixel value (1 = full well) per unit radiance, > 0, when auto_exposure is off.
  double exposure = 0.9;
  // Auto-exposure, per camera and capture, as a camera's metering does: the exposure that brings
  // the mean luminance over the mirror to metering_target, within [exposure_min, exposure_max]
  // and in steps of 1/6 stop. Bright windows and lamps pull it down; the rest goes darker.
  bool auto_exposure = true;
  double metering_target = 0.3;   // linear, in (0, 1)
  double exposure_min = 0.05, exposure_max = 20.0;  // 0 < min <= max
  // Glare: light above full well spreads into a halo (the lens' veiling glare and the sensor's
  // blooming): glare times the excess, blurred by glare_radius_px, is added around it. [0, 1], px.
  double glare = 0.05;
  double glare_radius_px = 6.0;   // (0, 50]
  // The camera's gamma: 8-bit value = 255 * x^(1 / gamma) of the linear value x in [0, 1]; > 0.
  double gamma = 2.2;
  // Sensor noise per colour channel (so it is colour noise): shot noise of the collected electrons
  // (Gaussian with variance = mean, the Poisson limit) and Gaussian read noise, then clipping at 0
  // and the full well.
  bool noise = true;
  double full_well_e = 10000.0;     // electrons at pixel value 1, > 0
  double read_noise_e = 10.0;       // sigma of the read noise, electrons, >= 0
  // Optional optical blur on the linear image, px sigma, in [0, 20]: isotropic (defocus) and along
  // the image direction motion_blur_angle_rad (from +x towards +y; linear motion).
  double defocus_sigma_px = 0.0;
  double motion_blur_sigma_px = 0.0;
  double motion_blur_angle_rad = 0.0;  // finite
  RobotAppearance robot;
  int threads = 0;                  // worker threads, >= 0; 0: std::thread::hardware_concurrency()
  // Seeds the jitter (fixed per renderer, like a sensor's pixel layout) and, unless Render is
  // given another, the noise. Same seed, same bytes, whatever the thread count.
  std::uint64_t seed = 1;

  // Empty when valid, otherwise the first violated constraint (cross-field: some light must
  // reach the scene; the robot's parts must fit the rig).
  std::string Check() const;
};

// The lights a room is rendered with: options.lights if given, else the room's own lamps
// (room/2), else DefaultLights.
std::vector<PointLight> RoomLights(const Room& room, const RenderOptions& options);

// The solids of a room/2 (room frame): furniture (a box, or a top on four legs), each opening's
// frame (jambs, head, a window's sill, `depth` proud of the wall) and each open door's leaf (4 cm
// thick, hinged at its near edge, swung into the room by open_deg).
std::vector<std::unique_ptr<Primitive>> RoomSolids(const Room& room);

// 2 to 4 ceiling lights for a room: a 2 x 2, 2 x 1 or 1 x 2 grid at the cell centres of the
// room's bounding box (2 along a side of at least 250 cm), 1 cm below the ceiling, keeping those
// at least 20 cm inside the floor polygon; if none is, the grid point (16 x 16) farthest from
// every wall. Intensity options.default_light_intensity. Precondition: room has >= 3 corners.
std::vector<PointLight> DefaultLights(const Room& room, const RenderOptions& options);

// The two images of one capture: 8-bit colour as the cameras deliver it (CV_8UC3, OpenCV's BGR
// order; the materials' linear RGB albedos through each camera's channel gains), each of its
// mirror's image size.
struct RenderedPair {
  cv::Mat lower;
  cv::Mat upper;
  const cv::Mat& image(camera::CameraId id) const { return id == camera::CameraId::kLower ? lower : upper; }
};

// Renders the unit's two images in a room, through its true mirrors from its true camera poses
// (Hardware). The ray bundles (pixel -> mirror -> CCS_local ray, and what of the robot each ray
// hits) depend only on the hardware and options and are computed once here; Render then only
// traces them through the room. Render is const and may run concurrently.
class Renderer {
 public:
  // Preconditions: hardware.Check() and options.Check() are empty.
  Renderer(const Hardware& hardware, const RenderOptions& options);
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  // Both images with the robot at room_from_vcs (the room's frame from the VCS, as
  // geometry::GcsFromVehicle builds one), noise seeded by options().seed. Preconditions: the room
  // is valid (ValidateRoom) and the robot stands inside it (its body is assumed in front of every
  // wall: a robot through a wall is drawn over it).
  RenderedPair Render(const Room& room, const geometry::Pose2& room_from_vcs) const;
  // As above with the noise seeded by noise_seed (e.g. one per capture), and extra objects in the
  // room frame (markers, furniture) that are seen and cast shadows. Objects must outlive the call.
  RenderedPair Render(const Room& room, const geometry::Pose2& room_from_vcs, std::uint64_t noise_seed,
                      std::span<const Primitive* const> objects = {}) const;

  // The linear images on the sensor before noise, clipping and gamma (vignetting, channel gains,
  // exposure, blur and glare applied), CV_32FC3 in RGB order: for tests and exposure control.
  std::array<cv::Mat, 2> RenderLinear(const Room& room, const geometry::Pose2& room_from_vcs,
                                      std::span<const Primitive* const> objects = {}) const;

  // Pixels (255) some sample of which reaches the mirror; the rest are always black (0).
  const cv::Mat& MirrorMask(camera::CameraId id) const;
  const RenderOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace omnihouse::sim
