// SPDX-License-Identifier: MIT
#include "omnihouse/sim/calibration_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "omnihouse/camera/mirror.h"
#include "omnihouse/camera/pano_table.h"

namespace omnihouse::sim {
namespace {

using camera::CameraId;
constexpr double kDeg = std::numbers::pi / 180.0;

// One rendering of the default scene for both cameras, shared by the tests (it is the slow part).
const std::array<CalibrationSceneObservation, 2>& Scenes() {
  static const auto* scenes = new std::array<CalibrationSceneObservation, 2>(
      ObserveCalibrationScenes(camera::Rig{camera::RigOptions{}}, CalibrationSceneOptions{}));
  return *scenes;
}

// Every mark is found and identified, at the pixel the exact model projects its centre to. The
// test may use the exact model; the scene's detection side does not.
TEST(CalibrationScene, EveryMarkIsFoundWhereTheExactModelProjectsIt) {
  const camera::Rig rig{camera::RigOptions{}};
  const CalibrationSceneOptions options;
  for (const CameraId id : {CameraId::kLower, CameraId::kUpper}) {
    const CalibrationSceneObservation& seen = Scenes()[id == CameraId::kLower ? 0 : 1];
    const camera::HyperboloidalMirror mirror(rig.mirror_options(id));
    const auto layout = CalibrationSceneLayout(rig, id, options);
    EXPECT_TRUE(seen.missing.empty()) << CameraName(id) << ": " << seen.missing.size() << " missing, first "
                                      << (seen.missing.empty() ? "" : seen.missing.front());
    EXPECT_EQ(seen.unassigned_blobs, 0) << CameraName(id);
    ASSERT_EQ(seen.observation.landmarks.size(), layout.size()) << CameraName(id);
    EXPECT_EQ(seen.observation.focal_pair[0], "L0");
    EXPECT_EQ(seen.observation.focal_pair[1], "L1");
    EXPECT_LT((seen.disc.center_px - mirror.options().center_px).norm(), 1.0) << CameraName(id);
    double worst = 0, sum2 = 0;
    std::string worst_id;
    for (const camera::Landmark& l : seen.observation.landmarks) {
      const auto expected = mirror.Project(l.p_in_ccs_cm);
      ASSERT_TRUE(expected) << l.id;
      const double e = (l.pixel - *expected).norm();
      EXPECT_LT(e, 0.5) << CameraName(id) << " " << l.id;
      sum2 += e * e;
      if (e > worst) {
        worst = e;
        worst_id = l.id;
      }
    }
    std::printf("%s: %zu marks, detection error RMS %.3f px, max %.3f px (%s); centre estimate off by %.3f px "
                "(rim fit RMS %.2f px); focal pair %.3f px apart\n",
                CameraName(id), seen.observation.landmarks.size(),
                std::sqrt(sum2 / seen.observation.landmarks.size()), worst, worst_id.c_str(),
                (seen.disc.center_px - mirror.options().center_px).norm(), seen.disc.fit_rms_px,
                seen.focal_pair_separation_px);
    EXPECT_LT(seen.focal_pair_separation_px, 0.5);
  }
}

// Issue 3 §5, second bullet: the table calibrated from the rendered scene, against the exact model
// over every pixel of the mirror's field of view.
TEST(CalibrationScene, CalibratedTableMatchesTheExactModelOverTheWholeImage) {
  const camera::Rig rig{camera::RigOptions{}};
  const CalibrationSceneOptions options;
  for (const CameraId id : {CameraId::kLower, CameraId::kUpper}) {
    const CalibrationSceneObservation& seen = Scenes()[id == CameraId::kLower ? 0 : 1];
    const camera::HyperboloidalMirror mirror(rig.mirror_options(id));
    // (3.13) from the pair, measured from the mast's foot.
    const double lift = seen.observation.focal_height_above_reference_cm;
    ASSERT_GE(seen.observation.landmarks.size(), 2u);
    const Eigen::Vector3d a = seen.observation.landmarks[0].p_in_ccs_cm, b = seen.observation.landmarks[1].p_in_ccs_cm;
    const auto h = camera::FocalPointHeight(a.head<2>().norm(), a.z() + lift, b.head<2>().norm(), b.z() + lift);
    ASSERT_TRUE(h);
    EXPECT_NEAR(*h, lift, 1e-6);  // exact: the far mark was placed on the true ray

    const auto calibration = camera::CalibrateFromLandmarks(seen.observation.landmarks, camera::LandmarkCalibrationOptions{});
    ASSERT_TRUE(calibration) << calibration.error();
    camera::PanoTableOptions table_options;
    // The marks stop elevation_margin_deg inside the field of view: the table goes on to its edge.
    table_options.min_elevation_rad = calibration->camera.min_elevation_rad - options.elevation_margin_deg * kDeg;
    table_options.max_elevation_rad = calibration->camera.max_elevation_rad + options.elevation_margin_deg * kDeg;
    const camera::PanoTable table = camera::PanoTable::Build(calibration->camera, table_options);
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
        // The exact model's pixel of the looked-up ray, without the field-of-view cut (a ray a hair
        // beyond the rim still has a well-defined radius).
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
                CameraName(id), calibration->summary.BriefReport().c_str(), count, rms, worst, worst_pixel.x(),
                worst_pixel.y(), failed);
    EXPECT_EQ(failed, 0);
    EXPECT_LE(rms, 0.3);
    EXPECT_LE(worst, 1.0);
  }
}

// Nothing of MirrorOptions reaches the detection side: with both mirrors' axes moved off the
// sensor's centre (as a real assembly would be), and smaller marks (0.6 % of their distance), the
// image centre is found from the disc, and every mark is found and identified as before.
TEST(CalibrationScene, DetectionFollowsAnOffCentreMirrorAndSmallerMarks) {
  camera::RigOptions rig_options;
  rig_options.lower_mirror.center_px += Eigen::Vector2d(6.3, -4.2);
  rig_options.upper_mirror.center_px += Eigen::Vector2d(-5.1, 3.7);
  ASSERT_EQ(rig_options.Check(), "");
  const camera::Rig rig(rig_options);
  CalibrationSceneOptions options;
  options.mark_radius_fraction = 0.006;
  options.layout.seed = 5;
  const auto scenes = ObserveCalibrationScenes(rig, options);
  for (const CameraId id : {CameraId::kLower, CameraId::kUpper}) {
    const CalibrationSceneObservation& seen = scenes[id == CameraId::kLower ? 0 : 1];
    const camera::HyperboloidalMirror mirror(rig.mirror_options(id));
    EXPECT_TRUE(seen.missing.empty()) << CameraName(id) << ": " << seen.missing.size() << " missing";
    EXPECT_EQ(seen.unassigned_blobs, 0);
    EXPECT_EQ(seen.observation.landmarks.size(), CalibrationSceneLayout(rig, id, options).size());
    EXPECT_LT((seen.disc.center_px - mirror.options().center_px).norm(), 1.0);
    double worst = 0;
    for (const camera::Landmark& l : seen.observation.landmarks)
      worst = std::max(worst, (l.pixel - *mirror.Project(l.p_in_ccs_cm)).norm());
    std::printf("%s, off-centre mirror, 0.6 %% marks: centre estimate off by %.3f px, worst mark %.3f px\n",
                CameraName(id), (seen.disc.center_px - mirror.options().center_px).norm(), worst);
    EXPECT_LT(worst, 0.5);
    const auto calibration = camera::CalibrateFromLandmarks(seen.observation.landmarks, [&] {
      camera::LandmarkCalibrationOptions o;
      o.width_px = mirror.options().width_px;
      o.height_px = mirror.options().height_px;
      return o;
    }());
    ASSERT_TRUE(calibration) << calibration.error();
    EXPECT_LT((calibration->camera.center_px - mirror.options().center_px).norm(), 0.1);
  }
}

// A ray whose blobs do not match its marks in number is not guessed at: its marks are reported.
TEST(CalibrationScene, AMissingBlobMakesItsPoleUnidentified) {
  const camera::Rig rig{camera::RigOptions{}};
  const CalibrationSceneOptions options;
  const CalibrationSceneObservation& seen = Scenes()[0];
  std::vector<SceneMark> marks = CalibrationSceneLayout(rig, CameraId::kLower, options);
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
