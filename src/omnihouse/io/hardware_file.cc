// SPDX-License-Identifier: MIT
#include "omnihouse/io/hardware_file.h"

#include <cmath>

#include "omnihouse/io/json_fields.h"

namespace omnihouse::io {
namespace {

constexpr std::string_view kMountNames[] = {"upright", "inverted"};

void ReadMirror(ObjectFields& f, camera::MirrorOptions* out) {
  camera::MirrorOptions m;
  f.Number("a", &m.a_cm);
  f.Number("b", &m.b_cm);
  const bool has_c = f.OptionalNumber("c", &m.c_cm);
  f.Number("focal_px", &m.focal_px);
  f.Number("rim_radius", &m.rim_radius_cm);
  f.Number("min_elevation_deg", &m.min_elevation_deg);
  f.ImageSize("image_size", &m.width_px, &m.height_px);
  if (!f.Finish()) return;
  const double c = std::hypot(m.a_cm, m.b_cm);
  if (!has_c) {
    m.c_cm = c;
  } else if (!(std::abs(m.c_cm - c) <= 1e-6 * c)) {
    f.Fail("c", "expected sqrt(a^2 + b^2) = " + FormatNumber(c) + " (the hyperboloid's focal half-distance), got " +
                    FormatNumber(m.c_cm) + "; omit c to have it computed");
    return;
  }
  m.center_px = Eigen::Vector2d((m.width_px - 1) / 2.0, (m.height_px - 1) / 2.0);
  if (const std::string e = m.Check(); !e.empty()) {
    f.FailCheck(e);
    return;
  }
  *out = m;
}

void ReadCamera(ObjectFields& f, sim::CameraHardware* c) {
  int mount = 0;
  if (f.Choice("mount", {kMountNames[0], kMountNames[1]}, &mount))
    c->mount = mount == 0 ? camera::Mount::kUpright : camera::Mount::kInverted;
  f.Number("focal_height", &c->focal_height_cm);
  f.Number("tilt_deg", &c->tilt_deg);
  f.Number("tilt_azimuth_deg", &c->tilt_azimuth_deg);
  f.Number("yaw_deg", &c->yaw_deg);
  double d[2] = {0, 0};
  if (f.Numbers("decentring_px", d, "the mirror axis' offset from the sensor centre [dx, dy] in px"))
    c->decentring_px = {d[0], d[1]};
  if (f.reader().ok() && !sim::kTiltRangeDeg.Contains(c->tilt_deg))
    f.Fail("tilt_deg", "expected a tilt in [0, 5] degrees, got " + FormatNumber(c->tilt_deg));
  if (f.reader().ok() && !sim::kYawRangeDeg.Contains(c->yaw_deg))
    f.Fail("yaw_deg", "expected a yaw in [-10, 10] degrees, got " + FormatNumber(c->yaw_deg));
  if (f.reader().ok() && !(c->decentring_px.norm() <= 20))
    f.Fail("decentring_px", "expected an offset of at most 20 px");
  // The sensor model came after the first hardware files: absent, the camera has none.
  f.OptionalNumber("vignetting", &c->vignetting);
  if (f.reader().ok() && !sim::kVignettingRange.Contains(c->vignetting))
    f.Fail("vignetting", "expected a share of light lost at the rim in [0, 0.8], got " + FormatNumber(c->vignetting));
  if (f.GetOptional("channel_gain") != nullptr) {
    double g[3] = {1, 1, 1};
    if (f.Numbers("channel_gain", g, "the colour channels' gains [r, g, b], each in [0.5, 2]")) {
      c->channel_gain = {g[0], g[1], g[2]};
      for (int i = 0; i < 3 && f.reader().ok(); ++i)
        if (!sim::kChannelGainRange.Contains(g[i]))
          f.Fail("channel_gain", "expected each gain in [0.5, 2], got " + FormatNumber(g[i]));
    }
  }
  ObjectFields mirror = f.Object("mirror");
  if (f.reader().ok()) ReadMirror(mirror, &c->mirror);
  f.Finish();
}

Result<sim::Hardware> ParseHardwareDocument(const Json& doc, const std::string& source) {
  using R = Result<sim::Hardware>;
  JsonReader reader(source);
  ObjectFields root(reader, doc, "");
  sim::Hardware h;
  if (!root.Tag("format", kHardwareFormat)) return R::Error(reader.error());
  root.Tag("units", "cm");
  root.String("name", &h.name);
  ObjectFields cameras = root.Object("cameras");
  ObjectFields lower = cameras.Object("lower");
  ReadCamera(lower, &h.lower);
  ObjectFields upper = cameras.Object("upper");
  ReadCamera(upper, &h.upper);
  cameras.Finish();
  ObjectFields mast = root.Object("mast");
  mast.Number("tilt_deg", &h.mast_tilt_deg);
  mast.Number("tilt_azimuth_deg", &h.mast_tilt_azimuth_deg);
  mast.Number("l_bias", &h.l_bias_cm);
  if (reader.ok() && !sim::kTiltRangeDeg.Contains(h.mast_tilt_deg))
    mast.Fail("tilt_deg", "expected a tilt in [0, 5] degrees, got " + FormatNumber(h.mast_tilt_deg));
  mast.Finish();
  ObjectFields v = root.Object("vehicle");
  sim::VehicleHardware& w = h.vehicle;
  v.Numbers("drift_coefficients", w.drift.coeffs, "the true drift curve's [a0, a1, a2, a3] (3.34)");
  v.Number("wheel_diameter", &w.wheel_diameter_cm);
  v.Number("wheel_base", &w.wheel_base_cm);
  v.Number("left_wheel_radius_error", &w.left_wheel_radius_error);
  v.Number("right_wheel_radius_error", &w.right_wheel_radius_error);
  v.Number("wheel_base_error", &w.wheel_base_error);
  v.Int("encoder_ticks_per_rev", &w.encoder_ticks_per_rev);
  v.Number("stop_error", &w.stop_error_cm);
  v.Number("body_length", &w.body_length_cm);
  v.Number("body_width", &w.body_width_cm);
  ObjectFields slip = v.Object("slip");
  slip.Number("distance_fraction", &w.slip.distance_fraction);
  slip.Number("heading_deg_per_sqrt_m", &w.slip.heading_deg_per_sqrt_m);
  slip.Number("turn_fraction", &w.slip.turn_fraction);
  slip.Number("turn_deg", &w.slip.turn_deg);
  slip.Finish();
  if (reader.ok()) {
    // Each number against its range, named where it was read (the checks of VehicleHardware).
    const auto range = [&](ObjectFields& f, std::string_view key, double x, const sim::HardwareRange& r) {
      if (reader.ok() && !r.Contains(x))
        f.Fail(key, "expected a value in [" + FormatNumber(r.lo) + ", " + FormatNumber(r.hi) + "], got " + FormatNumber(x));
    };
    range(v, "wheel_diameter", w.wheel_diameter_cm, sim::kWheelDiameterRangeCm);
    range(v, "wheel_base", w.wheel_base_cm, sim::kWheelBaseRangeCm);
    range(v, "left_wheel_radius_error", w.left_wheel_radius_error, sim::kWheelErrorRange);
    range(v, "right_wheel_radius_error", w.right_wheel_radius_error, sim::kWheelErrorRange);
    range(v, "wheel_base_error", w.wheel_base_error, sim::kWheelErrorRange);
    range(v, "encoder_ticks_per_rev", w.encoder_ticks_per_rev, sim::kEncoderTicksRange);
    range(v, "stop_error", w.stop_error_cm, sim::kStopErrorRangeCm);
    range(v, "body_length", w.body_length_cm, sim::kBodyRangeCm);
    range(v, "body_width", w.body_width_cm, sim::kBodyRangeCm);
    range(slip, "distance_fraction", w.slip.distance_fraction, sim::kSlipSigmaRange);
    range(slip, "heading_deg_per_sqrt_m", w.slip.heading_deg_per_sqrt_m, sim::kSlipSigmaRange);
    range(slip, "turn_fraction", w.slip.turn_fraction, sim::kSlipSigmaRange);
    range(slip, "turn_deg", w.slip.turn_deg, sim::kSlipSigmaRange);
    range(lower, "focal_height", h.lower.focal_height_cm, sim::kFocalHeightRangeCm);
    range(upper, "focal_height", h.upper.focal_height_cm, sim::kFocalHeightRangeCm);
    range(mast, "l_bias", h.l_bias_cm, sim::kLBiasRangeCm);
  }
  v.Finish();
  root.Finish();
  if (reader.ok()) {
    if (const std::string e = h.Check(); !e.empty()) reader.Fail("", e);  // cross-field: MH2 > MH1, the drift's size
  }
  if (!reader.ok()) return R::Error(reader.error());
  return h;
}

Json CameraToJson(const sim::CameraHardware& c) {
  const camera::MirrorOptions& m = c.mirror;
  Json mirror = Json::object();
  mirror["a"] = m.a_cm;
  mirror["b"] = m.b_cm;
  mirror["c"] = m.c_cm;
  mirror["focal_px"] = m.focal_px;
  mirror["rim_radius"] = m.rim_radius_cm;
  mirror["min_elevation_deg"] = m.min_elevation_deg;
  mirror["image_size"] = {m.width_px, m.height_px};
  Json j = Json::object();
  j["mount"] = kMountNames[c.mount == camera::Mount::kUpright ? 0 : 1];
  j["focal_height"] = c.focal_height_cm;
  j["tilt_deg"] = c.tilt_deg;
  j["tilt_azimuth_deg"] = c.tilt_azimuth_deg;
  j["yaw_deg"] = c.yaw_deg;
  j["decentring_px"] = {c.decentring_px.x(), c.decentring_px.y()};
  j["vignetting"] = c.vignetting;
  j["channel_gain"] = {c.channel_gain.x(), c.channel_gain.y(), c.channel_gain.z()};
  j["mirror"] = mirror;
  return j;
}

Json HardwareToJson(const sim::Hardware& h) {
  const sim::VehicleHardware& w = h.vehicle;
  Json j = Json::object();
  j["format"] = kHardwareFormat;
  j["units"] = "cm";
  j["name"] = h.name;
  j["cameras"] = {{"lower", CameraToJson(h.lower)}, {"upper", CameraToJson(h.upper)}};
  j["mast"] = {{"tilt_deg", h.mast_tilt_deg}, {"tilt_azimuth_deg", h.mast_tilt_azimuth_deg}, {"l_bias", h.l_bias_cm}};
  Json v = Json::object();
  v["drift_coefficients"] = w.drift.coeffs;
  v["wheel_diameter"] = w.wheel_diameter_cm;
  v["wheel_base"] = w.wheel_base_cm;
  v["left_wheel_radius_error"] = w.left_wheel_radius_error;
  v["right_wheel_radius_error"] = w.right_wheel_radius_error;
  v["wheel_base_error"] = w.wheel_base_error;
  v["encoder_ticks_per_rev"] = w.encoder_ticks_per_rev;
  v["stop_error"] = w.stop_error_cm;
  v["body_length"] = w.body_length_cm;
  v["body_width"] = w.body_width_cm;
  v["slip"] = {{"distance_fraction", w.slip.distance_fraction},
               {"heading_deg_per_sqrt_m", w.slip.heading_deg_per_sqrt_m},
               {"turn_fraction", w.slip.turn_fraction},
               {"turn_deg", w.slip.turn_deg}};
  j["vehicle"] = v;
  return j;
}

}  // namespace

Result<sim::Hardware> ParseHardwareFile(std::string_view text, std::string_view source) {
  return ParseAndRead<sim::Hardware>(text, source, "hardware", ParseHardwareDocument);
}

Result<sim::Hardware> ReadHardwareFile(const std::string& path) {
  Result<std::string> text = ReadTextFile(path);
  if (!text) return Result<sim::Hardware>::Error(text.error());
  return ParseHardwareFile(*text, path);
}

std::string HardwareJson(const sim::Hardware& hardware) { return FormatJson(HardwareToJson(hardware)); }

Result<bool> WriteHardwareFile(const std::string& path, const sim::Hardware& hardware) {
  return WriteReadableJson<sim::Hardware>(path, HardwareToJson(hardware), ParseHardwareFile);
}

}  // namespace omnihouse::io
