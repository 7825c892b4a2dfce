// SPDX-License-Identifier: MIT
#pragma once

// The hardware truth of one robot unit (omnihouse.hardware/1, DESIGN.md "Honesty rules"): what
// its mirrors, cameras, mast and wheels really are. Only the simulator reads it: the renderer
// traces through these mirrors from these poses, the simulated vehicle moves with these wheels.
// The robot's side (camera/, navigation/, layout/, vision/) never sees this type; it has only its
// calibration (io::RigFile), measured or estimated from what the hardware shows it.
//
// Geometry of a camera on the mast, composed in this order (CCS to CCS_local): the mount's turn
// (inverted: 180 degrees about Y), the camera's tilt against the mast (about a horizontal axis
// through its focal point), its yaw about the mast, the lift to its focal height along the mast,
// then the mast's tilt against the vehicle's vertical (about the mast's foot on the floor). With
// every angle 0 this is camera::Rig's nominal geometry exactly.

#include <cstdint>
#include <string>
#include <string_view>

#include <Eigen/Geometry>

#include "omnihouse/camera/mirror.h"
#include "omnihouse/camera/rig.h"
#include "omnihouse/odometry/drift.h"
#include "omnihouse/sim/room.h"

namespace omnihouse::sim {

// The physical range of a hardware number, closed: [lo, hi]. One place for each bound, used by
// Hardware::Check and the hardware file's reader alike.
struct HardwareRange {
  double lo, hi;
  bool Contains(double x) const { return x >= lo && x <= hi; }  // false for NaN
};
inline constexpr HardwareRange kFocalHeightRangeCm{1e-9, 300};
inline constexpr HardwareRange kTiltRangeDeg{0, 5};
inline constexpr HardwareRange kYawRangeDeg{-10, 10};
inline constexpr HardwareRange kLBiasRangeCm{-50, 50};
inline constexpr HardwareRange kWheelDiameterRangeCm{5, 100};
inline constexpr HardwareRange kWheelBaseRangeCm{10, 200};
inline constexpr HardwareRange kWheelErrorRange{-0.05, 0.05};
inline constexpr HardwareRange kEncoderTicksRange{100, 10'000'000};
inline constexpr HardwareRange kStopErrorRangeCm{0, 9.99};
inline constexpr HardwareRange kSlipSigmaRange{0, 99};
inline constexpr HardwareRange kBodyRangeCm{1, 999};
inline constexpr HardwareRange kVignettingRange{0, 0.8};
inline constexpr HardwareRange kChannelGainRange{0.5, 2};

// One catadioptric camera as built. The mirror block's centre is the nominal image centre plus
// the decentring: where the mirror axis really meets the sensor.
struct CameraHardware {
  camera::MirrorOptions mirror;        // true a, b, c, lens focal length, rim, blind disc, image size
  Eigen::Vector2d decentring_px = Eigen::Vector2d::Zero();  // the axis' offset from the sensor centre
  double focal_height_cm = 35.0;       // the focal point O_m above the mast's foot, along the mast, (0, 300]
  camera::Mount mount = camera::Mount::kUpright;
  double tilt_deg = 0.0;               // the camera's axis against the mast, in [0, 5]
  double tilt_azimuth_deg = 0.0;       // the direction it leans to, from X of the mount's frame before the yaw
  double yaw_deg = 0.0;                // its turn about the mast after the mount, in [-10, 10]
  // The lens and sensor as built: the share of light lost towards the mirror's rim (the image's
  // irradiance falls as 1 - vignetting (r / r_rim)^2 from the mirror's centre), and each colour
  // channel's response against the nominal white balance (linear gains r, g, b).
  double vignetting = 0.0;                                  // [0, 0.8]
  Eigen::Vector3d channel_gain = Eigen::Vector3d::Ones();   // each in [0.5, 2]

  // The mirror with the decentring applied, as the renderer traces it.
  camera::MirrorOptions TrueMirror() const;
};

// How the wheels slip on the floor, unseen by the encoders (1 sigma of each random error).
struct SlipModel {
  double distance_fraction = 0.005;        // of a straight move's length, >= 0
  double heading_deg_per_sqrt_m = 0.3;     // heading error of a straight move per sqrt(metre), >= 0
  double turn_fraction = 0.005;            // of a turn on the spot, >= 0
  double turn_deg = 0.1;                   // absolute error of a turn, degrees, >= 0
};

// The differential-drive base as built (§2.2: a Pioneer 3-DX). The wheel and encoder figures are
// the base's nominal design; the errors are this unit's departures from it.
struct VehicleHardware {
  // The unit's systematic leftward deviation of a commanded straight move (3.34), from what the
  // encoders cannot see (caster, tyre pressure, a floor's camber); drawn per unit.
  odometry::DriftCurve drift;
  double wheel_diameter_cm = 19.0;         // nominal, [5, 100]
  double wheel_base_cm = 33.0;             // nominal distance between the wheels' contact points, [10, 200]
  double left_wheel_radius_error = 0.0;    // true / nominal radius - 1, in [-0.05, 0.05]
  double right_wheel_radius_error = 0.0;
  double wheel_base_error = 0.0;           // true / nominal wheel base - 1, in [-0.05, 0.05]
  int encoder_ticks_per_rev = 19150;       // per wheel revolution (500-line encoder, 38.3:1 gear), [100, 1e7]
  double stop_error_cm = 0.05;             // sigma of where each wheel's controller stops, >= 0
  SlipModel slip;
  double body_length_cm = 44.0;            // the footprint for collisions, centred on V, > 0
  double body_width_cm = 38.0;

  // Empty when valid; otherwise the first violated constraint, starting "vehicle".
  std::string Check() const;
};

// The body's footprint for the room's collision checks.
inline Footprint FootprintOf(const VehicleHardware& v) { return {v.body_length_cm, v.body_width_cm}; }

struct Hardware {
  std::string name = "unnamed";
  CameraHardware lower;
  CameraHardware upper;
  double mast_tilt_deg = 0.0;              // the mast against the vehicle's vertical, in [0, 5]
  double mast_tilt_azimuth_deg = 0.0;      // the direction it leans to, in CCS_local
  double l_bias_cm = 5.0;                  // the mast's foot ahead of V (4.2), [-50, 50]
  VehicleHardware vehicle;

  const CameraHardware& camera(camera::CameraId id) const {
    return id == camera::CameraId::kLower ? lower : upper;
  }
  // The true rigid transform from camera id's CCS to CCS_local (cm), as the header describes.
  Eigen::Isometry3d LocalFromCcs(camera::CameraId id) const;

  // Empty when valid; otherwise the first violated constraint, naming the part.
  std::string Check() const;
};

// The robot's nominal assumptions made real: the mirrors it was designed with, focal heights of
// 35 and 55 cm, no tilt, decentring or yaw, exact wheels and the thesis' drift curve (3.32). For
// tests that say so (`--hardware ideal`) only: no real unit is ideal.
Hardware IdealHardware();

// The built-in unit: one fixed imperfect unit (DrawHardware's seed 1), so that the default run
// meets the hardware a user would.
Hardware DefaultHardware();

// How DrawHardware spreads a unit's departures from the design (each uniform over +-the value, or
// over [0, value] for tilts and decentring). The ranges are assumptions of typical small-robot
// builds, documented in docs/simulator.md.
struct HardwareDrawOptions {
  double mirror_ab_fraction = 0.01;        // a and b each within +-1 % of the design
  double lens_focal_fraction = 0.01;       // the lens' focal length within +-1 %
  double focal_height_cm = 0.5;            // where the focal point really sits, +-cm
  double l_bias_cm = 0.3;                  // where the mast really stands on the body, +-cm
  double tilt_deg = 1.0;                   // camera against the mast, [0, value]
  double decentring_px = 3.0;              // |offset| in [0, value]
  double yaw_deg = 2.0;                    // +-
  double mast_tilt_deg = 0.5;              // [0, value]
  double drift_cm_at_150 = 5.0;            // the drift curve's deviation after 150 cm, +-
  double wheel_radius_fraction = 0.01;     // +-, each wheel
  double wheel_base_fraction = 0.01;       // +-
  double slip_scale_min = 0.5;             // the slip model's sigmas times a factor in [min, max]
  double slip_scale_max = 1.5;
  double vignetting_min = 0.15;            // each camera's vignetting in [min, max]
  double vignetting_max = 0.45;
  double channel_gain_fraction = 0.04;     // each channel's gain within +-

  std::string Check() const;
};

// One unit drawn from the design and the spreads above; the same seed gives the same unit.
Hardware DrawHardware(std::uint64_t seed, const HardwareDrawOptions& options = {});

// The parts of a unit that can be made as designed, one imperfection at a time (for an error
// budget: each source measured by switching it off alone).
inline constexpr const char* kHardwareParts[] = {"mirrors", "heights", "tilt", "mast", "yaw", "decentring",
                                                 "l_bias", "wheels", "drift", "slip", "sensor"};
// `hardware` with `part` as designed (IdealHardware's): "mirrors" a, b and the lens; "heights" the
// focal points; "tilt" the cameras against the mast; "mast" the mast's tilt; "yaw", "decentring";
// "l_bias"; "wheels" the radius and base errors; "drift" no drift curve at all; "slip" no slip and
// no stop error; "sensor" no vignetting and the nominal white balance. False (hardware untouched) for an unknown part.
bool MakePerfect(std::string_view part, Hardware* hardware);

}  // namespace omnihouse::sim
