// SPDX-License-Identifier: MIT
#include "omnihouse/sim/calibration_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "omnihouse/camera/mirror.h"
#include "omnihouse/camera/pano_table.h"
#include "omnihouse/camera/rig.h"
#include "omnihouse/camera/rig_calibration.h"

namespace omnihouse::sim {
namespace {

using camera::CameraId;
constexpr double kDeg = std::numbers::pi / 180.0;

int Index(CameraId id) { return id == CameraId::kLower ? 0 : 1; }

CalibrationSceneOptions ExactTape() {
  CalibrationSceneOptions options;
  options.tape_error_cm = 0.0;
  return options;
}

// One rendering of the scene for both cameras of the ideal unit with an exact tape, shared by the
// tests (it is the slow part).
const std::array<CalibrationSceneObservation, 2>& IdealScenes() {
  static const auto* scenes = new std::array<CalibrationSceneObservation, 2>(ObserveCalibrationScenes(IdealHardware(), ExactTape()));
  return *scenes;
}

// The pixel the unit's exact mirror shows a point of CCS_local at.
std::optional<Eigen::Vector2d> TruePixel(const Hardware& unit, CameraId id, const Eigen::Vector3d& p_in_local) {
  const camera::HyperboloidalMirror mirror(unit.camera(id).TrueMirror());
  return mirror.Project(unit.LocalFromCcs(id).inverse() * p_in_local);
}

// Every mark is found and identified at the pixel the exact model projects its true centre to, on
// the ideal unit and on a tilted, yawed, decentred one. The test may use the exact model; the
// scene's detection side does not.
TEST(CalibrationScene, EveryMarkIsFoundWhereTheExactModelProjectsIt) {
  Hardware tilted = DrawHardware(11);
  tilted.lower.tilt_deg = tilted.upper.tilt_deg = 1.0;
  tilted.lower.yaw_deg = 1.8;
  tilted.upper.yaw_deg = -1.6;
  tilted.mast_tilt_deg = 0.5;
  const CalibrationSceneOptions options;
  for (const Hardware* unit : {new Hardware(IdealHardware()), &tilted}) {
    const auto scenes = unit == &tilted ? ObserveCalibrationScenes(tilted, options) : IdealScenes();
    for (const CameraId id : {CameraId::kLower, CameraId::kUpper}) {
      const CalibrationSceneObservation& seen = scenes[Index(id)];
      const auto layout = CalibrationSceneLayout(*unit, id, unit == &tilted ? options : ExactTape());
      SCOPED_TRACE(unit->name + " " + CameraName(id));
      EXPECT_TRUE(seen.missing.empty()) << seen.missing.size() << " missing, first "
                                        << (seen.missing.empty() ? "" : seen.missing.front());
      EXPECT_EQ(seen.unassigned_blobs, 0);
      ASSERT_EQ(seen.sightings.marks.size(), layout.size());
      EXPECT_EQ(seen.sightings.marks[0].id, "L0");
      EXPECT_EQ(seen.sightings.marks[1].id, "L1");
      EXPECT_LT((seen.disc.center_px - unit->camera(id).TrueMirror().center_px).norm(), 1.0);
      double worst = 0;
      for (const camera::MarkSighting& m : seen.sightings.marks) {
        const auto it = std::find_if(layout.begin(), layout.end(), [&](const SceneMark& s) { return s.id == m.id; });
        ASSERT_NE(it, layout.end());
        EXPECT_EQ(m.p_in_local_cm, it->p_measured_in_local_cm);  // the robot gets the tape's numbers
        const auto expected = TruePixel(*unit, id, it->p_true_in_local_cm);
        ASSERT_TRUE(expected) << m.id;
        worst = std::max(worst, (m.pixel - *expected).norm());
      }
      std::printf("%s %s: %zu marks, worst detection error %.3f px, focal pair %.3f px apart\n", unit->name.c_str(),
                  CameraName(id), seen.sightings.marks.size(), worst, seen.focal_pair_separation_px);
      EXPECT_LT(worst, 0.5);
      EXPECT_LT(seen.focal_pair_separation_px, 0.5);
    }
  }
}

// The tape: the object as a whole within +-tape_error_cm per axis, the two focal marks each on
// their own; a mark standing on the floor has its known height, only where it stands is taped.
// The truth is where the scene renders them.
TEST(CalibrationScene, MeasuredPositionsCarryTheTapesError) {
  const CalibrationSceneOptions options;
  for (const CameraId id : {CameraId::kLower, CameraId::kUpper}) {
    SCOPED_TRACE(CameraName(id));
    const auto marks = CalibrationSceneLayout(DefaultHardware(), id, options);
    const auto on_pole = std::find_if(marks.begin() + 2, marks.end(), [](const SceneMark& m) { return !m.on_floor; });
    ASSERT_NE(on_pole, marks.end());
    const Eigen::Vector3d object = on_pole->p_measured_in_local_cm - on_pole->p_true_in_local_cm;
    EXPECT_GT(std::abs(object.z()), 0.0);
    int on_floor = 0;
    for (size_t k = 0; k < marks.size(); ++k) {
      const SceneMark& m = marks[k];
      const Eigen::Vector3d e = m.p_measured_in_local_cm - m.p_true_in_local_cm;
      EXPECT_LE(e.cwiseAbs().maxCoeff(), options.tape_error_cm + 1e-12);
      if (m.on_floor) {
        ++on_floor;
        EXPECT_EQ(e.z(), 0.0) << m.id;
        // On its stand: its surface floor_clearance_cm above the floor.
        const double radius = options.mark_radius_fraction * (m.p_true_in_local_cm - DefaultHardware().LocalFromCcs(id).translation()).norm();
        EXPECT_NEAR(m.p_true_in_local_cm.z() - radius, options.floor_clearance_cm, 0.05) << m.id;
      }
      if (k >= 2) {
        if (m.on_floor) EXPECT_LT((e.head<2>() - object.head<2>()).norm(), 1e-9) << m.id;
        else EXPECT_LT((e - object).norm(), 1e-9) << m.id;
      }
    }
    // The lower camera sees most of its marks on the floor (its steep rays meet it before the
    // poles); the upper camera none.
    if (id == CameraId::kLower) EXPECT_GT(on_floor, static_cast<int>(marks.size()) / 2);
    else EXPECT_EQ(on_floor, 0);
    const auto exact = CalibrationSceneLayout(DefaultHardware(), id, ExactTape());
    for (const SceneMark& m : exact) EXPECT_EQ(m.p_measured_in_local_cm, m.p_true_in_local_cm);
  }
}

// Issue 3 §5, second bullet: the ideal unit's table calibrated from the rendered scene, against the
// exact model over every pixel of the mirror's field of view; (3.13) exact with an exact tape.
TEST(CalibrationScene, CalibratedTableMatchesTheExactModelOverTheWholeImage) {
  const Hardware unit = IdealHardware();
  const CalibrationSceneOptions options = ExactTape();
  for (const CameraId id : {CameraId::kLower, CameraId::kUpper}) {
    const CalibrationSceneObservation& seen = IdealScenes()[Index(id)];
    const camera::HyperboloidalMirror mirror(unit.camera(id).TrueMirror());
    camera::TableCoverage coverage;
    // The marks stop elevation_margin_deg inside the field of view: the table goes on to its edge.
    coverage.margin_deg = options.elevation_margin_deg;
    const auto calibrated = camera::CalibrateCameraFromSightings(seen.sightings, camera::LandmarkCalibrationOptions{}, coverage);
    ASSERT_TRUE(calibrated) << calibrated.error();
    EXPECT_NEAR(calibrated->focal_height_cm, unit.camera(id).focal_height_cm, 1e-6);  // L1 was placed on the true ray
    EXPECT_NEAR(calibrated->yaw_rad, 0.0, 0.02 * kDeg);
    const camera::PanoTable& table = calibrated->table;
    double sum2 = 0, worst = 0;
    int count = 0, failed = 0;
    Eigen::Vector2d worst_pixel(0, 0);
    const auto& mo = mirror.options();
    for (int y = 0; y < mo.height_px; ++y) {
      for (int x = 0; x < mo.width_px; ++x) {
        const Eigen::Vector2d q(x, y);
        const auto truth = mirror.Unproject(q);
        if (!truth || truth->elevation_rad < mirror.min_elevation_rad() ||
            truth->elevation_rad > mirror.max_elevation_rad())
          continue;
        const auto ray = table.Inverse(q);
        if (!ray) {
          ++failed;
          continue;
        }
        // The exact model's pixel of the looked-up ray (turned back by the estimated yaw), without
        // the field-of-view cut (a ray a hair beyond the rim still has a well-defined radius).
        const auto r = mirror.RadiusOfElevation(ray->elevation_rad);
        if (!r) {
          ++failed;
          continue;
        }
        const Eigen::Vector2d p =
            mo.center_px + *r * Eigen::Vector2d(std::cos(ray->azimuth_rad), std::sin(ray->azimuth_rad));
        const double e = (p - q).norm();
        sum2 += e * e;
        ++count;
        if (e > worst) {
          worst = e;
          worst_pixel = q;
        }
      }
    }
    const double rms = std::sqrt(sum2 / std::max(1, count));
    std::printf("%s: fit %s; inverse look-up over %d pixels: RMS %.3f px, max %.3f px at (%.0f, %.0f), %d failed\n",
                CameraName(id), calibrated->fit.summary.BriefReport().c_str(), count, rms, worst, worst_pixel.x(),
                worst_pixel.y(), failed);
    EXPECT_EQ(failed, 0);
    EXPECT_LE(rms, 0.3);
    EXPECT_LE(worst, 1.0);
  }
}

// What the floor-range scale of a calibrated unit comes to: the mean over every azimuth of
// |floor point| / D - 1 for floor points D from the mast's foot, the unit's true mirror giving
// their pixels and the calibrated table and rig locating them (percent).
double FloorRangeErrorPercent(const Hardware& unit, const SceneCalibration& calibrated, double distance_cm) {
  const camera::Rig rig(calibrated.rig);
  double sum = 0.0;
  int count = 0;
  for (int k = 0; k < 72; ++k) {
    const double azimuth = k * 5.0 * kDeg;
    const Eigen::Vector3d p(distance_cm * std::cos(azimuth), distance_cm * std::sin(azimuth), 0.0);
    const auto pixel = TruePixel(unit, CameraId::kLower, p);
    if (!pixel) continue;
    const auto ray = calibrated.cameras[0].table.Inverse(*pixel);
    const auto located = ray ? rig.FloorPoint(*ray) : std::nullopt;
    if (!located) continue;
    sum += located->head<2>().norm() / distance_cm - 1.0;
    ++count;
  }
  EXPECT_EQ(count, 72);
  return 100.0 * sum / std::max(count, 1);
}

// The tape's error in height is the floor's: a calibration object taped 3 mm high puts every floor
// point the lower camera locates 0.9 % too far (at a focal height of 35 cm). The marks standing on
// the floor have their stands' known heights, and they are most of what the lower camera sees:
// whatever the tape says of the poles, the floor's range comes out right. Measured over the drawn
// units 1-6: -0.13 to +0.09 % at 60 cm (RMS 0.07 %; 0.51 % RMS over 60 units when the floor marks'
// heights were taped too).
TEST(CalibrationScene, TheFloorsRangeDoesNotFollowTheTapesHeights) {
  double sum2 = 0.0;
  const int units = 6;
  for (int seed = 1; seed <= units; ++seed) {
    const Hardware unit = DrawHardware(seed);
    CalibrationSceneOptions options;
    options.layout.seed = seed;
    const auto calibrated = CalibrateInScene(unit, options);
    ASSERT_TRUE(calibrated) << calibrated.error();
    const double error = FloorRangeErrorPercent(unit, *calibrated, 60.0);
    std::printf("unit %d: floor range at 60 cm %+.3f %%, lower focal height %+.2f cm off\n", seed, error,
                calibrated->rig.lower_focal_height_cm - unit.lower.focal_height_cm);
    EXPECT_LT(std::abs(error), 0.2) << "unit " << seed;
    sum2 += error * error;
  }
  EXPECT_LT(std::sqrt(sum2 / units), 0.1);
}

// An imperfect unit calibrated as a person does: the yaw is found from the images, the focal
// height by (3.13) is as wrong as the tape makes it, and the centre follows the decentring.
TEST(CalibrationScene, AnImperfectUnitCalibratesWithRealisticErrors) {
  const Hardware unit = DefaultHardware();
  const auto calibrated = CalibrateInScene(unit);
  ASSERT_TRUE(calibrated) << calibrated.error();
  const double yaws[2] = {calibrated->rig.lower_yaw_rad, calibrated->rig.upper_yaw_rad};
  const double heights[2] = {calibrated->rig.lower_focal_height_cm, calibrated->rig.upper_focal_height_cm};
  for (const CameraId id : {CameraId::kLower, CameraId::kUpper}) {
    const CameraHardware& c = unit.camera(id);
    const camera::CameraCalibration& cal = calibrated->cameras[Index(id)];
    std::printf("%s: yaw %.3f deg (true %.3f), focal height %.3f cm (true %.3f), centre (%.2f, %.2f) (true %.2f, %.2f), "
                "%s\n",
                CameraName(id), yaws[Index(id)] / kDeg, c.yaw_deg, heights[Index(id)], c.focal_height_cm,
                cal.fit.camera.center_px.x(), cal.fit.camera.center_px.y(), c.TrueMirror().center_px.x(),
                c.TrueMirror().center_px.y(), cal.fit.summary.BriefReport().c_str());
    // Measured: within 0.006 deg of the truth (a wrong sign would be off by twice the yaw).
    EXPECT_NEAR(yaws[Index(id)] / kDeg, c.yaw_deg, 0.05);
    EXPECT_NEAR(heights[Index(id)], c.focal_height_cm, 2.0);
    EXPECT_GT(std::abs(heights[Index(id)] - c.focal_height_cm), 1e-3);  // the tape's error enters
    EXPECT_LT((cal.fit.camera.center_px - c.TrueMirror().center_px).norm(), 1.5 + 20 * c.tilt_deg * kDeg * 230);
  }
}

// Issue 13 §3: the unit's cameras lean on the mast and the mast on the vehicle (DefaultHardware:
// the lower camera 0.68 degrees, the upper 0.49, the mast 0.38). With the lean estimated from the marks the table's
// floor points and wall heights follow the truth; the thesis' radially symmetric fit of the same
// marks spreads them by azimuth. An exact tape, so that (3.13)'s error stays out.
TEST(CalibrationScene, TheLeanOfEachCameraIsEstimatedFromTheMarks) {
  const Hardware unit = DefaultHardware();
  const auto scenes = ObserveCalibrationScenes(unit, ExactTape());
  double floor_rms[2], wall_rms[2], rms_px[2][2];
  for (const bool lean : {false, true}) {
    camera::CameraCalibration cal[2];
    for (const CameraId id : {CameraId::kLower, CameraId::kUpper}) {
      auto c = camera::CalibrateCameraFromSightings(scenes[Index(id)].sightings, camera::LandmarkCalibrationOptions{}, {}, lean);
      ASSERT_TRUE(c) << c.error();
      cal[Index(id)] = std::move(*c);
      rms_px[lean][Index(id)] = cal[Index(id)].fit.summary.rms_px;
    }
    camera::RigOptions ro;
    ro.lower_focal_height_cm = cal[0].focal_height_cm;
    ro.upper_focal_height_cm = cal[1].focal_height_cm;
    ro.lower_yaw_rad = cal[0].yaw_rad;
    ro.upper_yaw_rad = cal[1].yaw_rad;
    const camera::Rig rig(ro);
    // Floor points 40-200 cm from the mast all round, by their distance from it.
    double sum2 = 0;
    int count = 0;
    for (const double d : {40.0, 60.0, 80.0, 100.0, 150.0, 200.0})
      for (int a = 0; a < 360; a += 10) {
        const Eigen::Vector3d p(d * std::cos(a * kDeg), d * std::sin(a * kDeg), 0.0);
        const auto ray = cal[0].table.Inverse(*TruePixel(unit, CameraId::kLower, p));
        ASSERT_TRUE(ray);
        const auto f = rig.FloorPoint(*ray);
        ASSERT_TRUE(f);
        sum2 += std::pow(f->head<2>().norm() - d, 2);
        ++count;
      }
    floor_rms[lean] = std::sqrt(sum2 / count);
    // Wall points 100-250 cm high at 60-250 cm, their height from the upper camera at the true distance.
    sum2 = 0;
    count = 0;
    for (const double d : {60.0, 100.0, 150.0, 250.0})
      for (const double h : {100.0, 150.0, 200.0, 250.0})
        for (int a = 0; a < 360; a += 15) {
          const Eigen::Vector3d p(d * std::cos(a * kDeg), d * std::sin(a * kDeg), h);
          const auto pixel = TruePixel(unit, CameraId::kUpper, p);
          if (!pixel) continue;  // above the upper mirror's field of view, near the mast
          const auto ray = cal[1].table.Inverse(*pixel);
          ASSERT_TRUE(ray);
          sum2 += std::pow(rig.PointAtDistance(CameraId::kUpper, *ray, d)->z() - h, 2);
          ++count;
        }
    ASSERT_GT(count, 150);
    wall_rms[lean] = std::sqrt(sum2 / count);
  }
  std::printf("radial fit: marks RMS %.3f / %.3f px, floor points RMS %.2f cm, wall heights RMS %.2f cm\n"
              "with the lean: marks RMS %.3f / %.3f px, floor points RMS %.2f cm, wall heights RMS %.2f cm\n",
              rms_px[0][0], rms_px[0][1], floor_rms[0], wall_rms[0], rms_px[1][0], rms_px[1][1], floor_rms[1], wall_rms[1]);
  // Measured: marks 1.267 / 0.828 px, floor 3.87 cm, walls 0.48 cm without the lean; 0.162 / 0.077 px,
  // 0.39 cm, 0.14 cm with it. What is left on the floor is mostly the mast's lean moving the focal
  // point sideways (h sin 0.38 deg = 0.23 cm), which Stage 2 solves for as the floor points' shift.
  EXPECT_LT(floor_rms[1], 0.25 * floor_rms[0]);
  EXPECT_LT(wall_rms[1], 0.5 * wall_rms[0]);
  EXPECT_LT(rms_px[1][0], 0.25);
  EXPECT_LT(rms_px[1][1], 0.25);
}

// Nothing of the mirror reaches the detection side: with both mirrors' axes moved off the
// sensor's centre (as a real assembly would be), and smaller marks (0.6 % of their distance), the
// image centre is found from the disc, and every mark is found and identified as before.
TEST(CalibrationScene, DetectionFollowsAnOffCentreMirrorAndSmallerMarks) {
  Hardware unit = IdealHardware();
  unit.lower.decentring_px = Eigen::Vector2d(6.3, -4.2);
  unit.upper.decentring_px = Eigen::Vector2d(-5.1, 3.7);
  ASSERT_EQ(unit.Check(), "");
  CalibrationSceneOptions options = ExactTape();
  options.mark_radius_fraction = 0.006;
  options.layout.seed = 5;
  const auto scenes = ObserveCalibrationScenes(unit, options);
  for (const CameraId id : {CameraId::kLower, CameraId::kUpper}) {
    const CalibrationSceneObservation& seen = scenes[Index(id)];
    const camera::HyperboloidalMirror mirror(unit.camera(id).TrueMirror());
    EXPECT_TRUE(seen.missing.empty()) << CameraName(id) << ": " << seen.missing.size() << " missing";
    EXPECT_EQ(seen.unassigned_blobs, 0);
    const auto layout = CalibrationSceneLayout(unit, id, options);
    EXPECT_EQ(seen.sightings.marks.size(), layout.size());
    EXPECT_LT((seen.disc.center_px - mirror.options().center_px).norm(), 1.0);
    double worst = 0;
    for (size_t k = 0; k < seen.sightings.marks.size(); ++k) {
      const camera::MarkSighting& m = seen.sightings.marks[k];
      const auto it = std::find_if(layout.begin(), layout.end(), [&](const SceneMark& s) { return s.id == m.id; });
      worst = std::max(worst, (m.pixel - *TruePixel(unit, id, it->p_true_in_local_cm)).norm());
    }
    std::printf("%s, off-centre mirror, 0.6 %% marks: centre estimate off by %.3f px, worst mark %.3f px\n",
                CameraName(id), (seen.disc.center_px - mirror.options().center_px).norm(), worst);
    EXPECT_LT(worst, 0.5);
    const auto calibrated = camera::CalibrateCameraFromSightings(seen.sightings, camera::LandmarkCalibrationOptions{});
    ASSERT_TRUE(calibrated) << calibrated.error();
    EXPECT_LT((calibrated->fit.camera.center_px - mirror.options().center_px).norm(), 0.1);
  }
}

// A ray whose blobs do not match its marks in number is not guessed at: its marks are reported.
TEST(CalibrationScene, AMissingBlobMakesItsPoleUnidentified) {
  const CalibrationSceneOptions options = ExactTape();
  const CalibrationSceneObservation& seen = IdealScenes()[0];
  std::vector<SceneMark> marks = CalibrationSceneLayout(IdealHardware(), CameraId::kLower, options);
  marks.erase(marks.begin() + 1);  // the far focal mark is not in the main render
  std::vector<DetectedBlob> blobs = DetectMarks(seen.image, options.render.gamma, options.detection_threshold);
  ASSERT_EQ(blobs.size(), marks.size());
  const Identification all = IdentifyMarks(blobs, seen.disc.center_px, marks);
  EXPECT_TRUE(all.missing.empty());
  // Drop the blob of L5 (pole 0): pole 0's marks are all reported, the other poles unaffected.
  const auto l5 = std::find_if(all.landmarks.begin(), all.landmarks.end(), [](const auto& l) { return l.id == "L5"; });
  ASSERT_NE(l5, all.landmarks.end());
  std::erase_if(blobs, [&](const DetectedBlob& b) { return (b.pixel - l5->pixel).norm() < 1e-9; });
  const Identification some = IdentifyMarks(blobs, seen.disc.center_px, marks);
  EXPECT_EQ(some.missing.size(), static_cast<size_t>(options.layout.marks_per_pole));
  EXPECT_EQ(some.unassigned_blobs, options.layout.marks_per_pole - 1);
  EXPECT_EQ(some.landmarks.size(), marks.size() - options.layout.marks_per_pole);
}

}  // namespace
}  // namespace omnihouse::sim
