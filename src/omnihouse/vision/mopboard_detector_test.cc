// SPDX-License-Identifier: MIT
#include "omnihouse/vision/mopboard_detector.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "omnihouse/testing/shared_rooms.h"
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "omnihouse/camera/mirror.h"
#include "omnihouse/camera/rig.h"
#include "omnihouse/geometry/frames.h"
#include "omnihouse/geometry/pose2.h"
#include "omnihouse/sim/calibration_scene.h"
#include "omnihouse/sim/renderer.h"
#include "omnihouse/sim/room.h"
#include "omnihouse/vision/floor_boundary.h"

namespace omnihouse::vision {
namespace {

using camera::CameraId;
using Eigen::Vector2d;
using Eigen::Vector3d;
constexpr double kDeg = std::numbers::pi / 180.0;
// The fixed T the thesis mode uses: midway between floor (~175) and mopboard (~70) grey levels
// under the default lighting.
constexpr int kThesisThreshold = 120;

using omnihouse::testing::SharedBox;

geometry::Pose2 PoseWithMastAt(const camera::Rig& rig, const Vector2d& mast, double heading_rad) {
  const Vector2d forward(std::cos(heading_rad), std::sin(heading_rad));
  const Vector2d v = mast - rig.options().l_bias_cm * forward;
  return geometry::GcsFromVehicle(v.x(), v.y(), heading_rad);
}

// Ground truth for one pose, from the exact model (tests may use it; the detector may not): the
// image radius of the floor/mopboard boundary at an image azimuth, when a plain mopboard (no
// door, >= 10 cm from a corner) is seen there with a band wide enough for Alg. 4.1's run of 10.
class Truth {
 public:
  Truth(const camera::Rig& rig, const sim::Room& room, const geometry::Pose2& pose)
      : rig_(rig), room_(room), mirror_(sim::IdealHardware().lower.TrueMirror()),
        room_from_local_(geometry::GcsFromCcsLocalTransform(pose, rig.options().l_bias_cm)) {}

  const Vector2d& center() const { return mirror_.options().center_px; }

  // nullopt unless the azimuth faces a plain stretch of mopboard at least `min_band_px` wide.
  std::optional<double> FootRadius(double image_azimuth_rad, double min_band_px = 12.0) const {
    const camera::Ray local = rig_.LocalRayFromCcs(CameraId::kLower, camera::Ray{image_azimuth_rad, -0.3});
    const Vector2d dir_local(std::cos(local.azimuth_rad), std::sin(local.azimuth_rad));
    const Vector2d o = room_from_local_(Vector2d::Zero());
    const Vector2d d = room_from_local_(dir_local) - o;
    double best_t = 1e18;
    int best_k = -1;
    double best_s = 0;
    for (int k = 0; k < room_.wall_count(); ++k) {
      const Vector2d a = room_.WallStart(k), b = room_.WallEnd(k), e = b - a;
      const double den = d.x() * e.y() - d.y() * e.x();
      if (std::abs(den) < 1e-12) continue;
      const Vector2d w = a - o;
      const double t = (w.x() * e.y() - w.y() * e.x()) / den;
      const double s = (w.x() * d.y() - w.y() * d.x()) / den;
      if (t > 0 && s >= 0 && s <= 1 && t < best_t) best_t = t, best_k = k, best_s = s * e.norm();
    }
    if (best_k < 0) return std::nullopt;
    if (best_s < 10 || best_s > room_.WallLength(best_k) - 10) return std::nullopt;
    for (const sim::Opening& op : room_.openings)
      if (op.wall == best_k && op.bottom_cm < room_.mopboard_height_cm + 1 && best_s > op.offset_cm - 5 &&
          best_s < op.offset_cm + op.width_cm + 5)
        return std::nullopt;
    const auto radius_at = [&](double z) -> std::optional<double> {
      const Vector3d p_local(best_t * dir_local.x(), best_t * dir_local.y(), z);
      const auto px = mirror_.Project(rig_.CcsFromLocal(CameraId::kLower, p_local));
      if (!px) return std::nullopt;
      return (*px - center()).norm();
    };
    const auto foot = radius_at(0.0), top = radius_at(room_.mopboard_height_cm);
    if (!foot || !top || *top - *foot < min_band_px) return std::nullopt;
    return *foot;
  }

 private:
  const camera::Rig& rig_;
  const sim::Room& room_;
  camera::HyperboloidalMirror mirror_;
  geometry::Pose2 room_from_local_;
};

struct ErrorStats {
  int compared = 0;   // scan lines facing a plain mopboard
  int inliers = 0;    // detections within 3 px of the truth
  int wrong = 0;      // detections farther off: a wall where there is none
  double sum = 0, sum2 = 0, max_abs = 0;
  void Add(double e) {
    ++inliers;
    sum += e;
    sum2 += e * e;
    max_abs = std::max(max_abs, std::abs(e));
  }
  double Mean() const { return inliers ? sum / inliers : NAN; }
  double Rms() const { return inliers ? std::sqrt(sum2 / inliers) : NAN; }
  double InlierRate() const { return compared ? static_cast<double>(inliers) / compared : 0.0; }
};

// Radial errors (detected radius - true radius, px, about the TRUE centre, at the detected
// point's true azimuth) of the detections on lines facing a plain mopboard.
// Lines whose true wall foot the robot's own body hides (the vehicle mask) are not compared: the
// foot cannot be seen there.
// Every test scans the full circle at this step.
constexpr double kStepDeg = 2.0;
void Accumulate(const std::vector<EdgePoint>& edges, const Truth& truth, const cv::Mat& vehicle_mask, ErrorStats* stats) {
  const int lines = static_cast<int>(std::lround(360.0 / kStepDeg));
  for (int k = 0; k < lines; ++k) {
    const double theta = k * kStepDeg * kDeg;
    const std::optional<double> foot = truth.FootRadius(theta);
    if (!foot) continue;
    const Vector2d foot_px = truth.center() + *foot * Vector2d(std::cos(theta), std::sin(theta));
    // The foot and the floor just before it must be in view (the floor model needs a few pixels of
    // floor to know it is on floor: FloorBoundaryOptions::reference_px).
    const Vector2d before_px = truth.center() + (*foot - 6.0) * Vector2d(std::cos(theta), std::sin(theta));
    if (vehicle_mask.at<uchar>(cvRound(foot_px.y()), cvRound(foot_px.x())) != 0 ||
        vehicle_mask.at<uchar>(cvRound(before_px.y()), cvRound(before_px.x())) != 0)
      continue;
    ++stats->compared;
    const auto it = std::find_if(edges.begin(), edges.end(), [&](const EdgePoint& e) { return std::abs(e.azimuth_rad - theta) < 1e-9; });
    if (it == edges.end()) continue;
    const Vector2d rel = it->pixel - truth.center();
    const std::optional<double> r_true = truth.FootRadius(std::atan2(rel.y(), rel.x()), 0.0);
    if (!r_true) continue;
    const double error = rel.norm() - *r_true;
    if (std::abs(error) < 3.0) stats->Add(error);
    else ++stats->wrong;
  }
}

// The shared fixture: the rig, the vehicle mask (pixels that show the robot: rendered with and
// without it in a huge empty room, plus the blind centre), the annulus from the model (the blind
// centre's radius to the horizon's: where the floor can appear), the centre from the image.
class MopboardDetectorTest : public ::testing::Test {
 protected:
  // Renders the room at every test pose and accumulates each detector's errors on the same images.
  // A detector: the edges of one lower image around its centre.
  using Detector = std::function<std::vector<EdgePoint>(const cv::Mat&, const Vector2d&)>;
  void CompareOnPoses(const sim::Room& room, const sim::Renderer& renderer,
                      const std::vector<std::pair<Detector, ErrorStats*>>& detectors) const;
  void CompareOnPoses(const sim::Room& room, const sim::Renderer& renderer,
                      const std::vector<std::pair<MopboardDetectorOptions, ErrorStats*>>& detectors) const {
    std::vector<std::pair<Detector, ErrorStats*>> wrapped;
    for (const auto& [options, stats] : detectors)
      wrapped.emplace_back([options](const cv::Mat& im, const Vector2d& c) { return DetectMopboardEdges(im, c, options); }, stats);
    CompareOnPoses(room, renderer, wrapped);
  }
  void SetUp() override {
    const camera::HyperboloidalMirror mirror(sim::IdealHardware().lower.TrueMirror());
    sim::RenderOptions ro;
    ro.noise = false;
    ro.auto_exposure = false;  // with and without the robot at one exposure: only the robot differs
    const sim::Renderer with_robot(sim::IdealHardware(), ro);
    ro.robot.visible = false;
    const sim::Renderer without_robot(sim::IdealHardware(), ro);
    sim::Room hall;
    hall.corners = {{0, 0}, {3000, 0}, {3000, 3000}, {0, 3000}};
    const geometry::Pose2 pose = PoseWithMastAt(rig_, {1500, 1500}, 0.0);
    cv::Mat with, without, diff;
    cv::cvtColor(with_robot.Render(hall, pose).lower, with, cv::COLOR_BGR2GRAY);
    cv::cvtColor(without_robot.Render(hall, pose).lower, without, cv::COLOR_BGR2GRAY);
    cv::absdiff(with, without, diff);
    mask_ = diff > 6;
    cv::circle(mask_, cv::Point(cvRound(mirror.options().center_px.x()), cvRound(mirror.options().center_px.y())),
               static_cast<int>(std::ceil(mirror.inner_radius_px())) + 2, cv::Scalar(255), cv::FILLED);
    cv::dilate(mask_, mask_, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
    inner_radius_px_ = mirror.inner_radius_px() + 2.0;
    outer_radius_px_ = *mirror.RadiusOfElevation(0.0);
  }

  MopboardDetectorOptions Improved() const {
    MopboardDetectorOptions o;
    o.vehicle_mask = mask_;
    o.inner_radius_px = inner_radius_px_;
    o.outer_radius_px = outer_radius_px_;
    o.angular_step_deg = kStepDeg;
    return o;
  }
  Detector Floor() const {
    FloorBoundaryOptions o;
    o.vehicle_mask = mask_;
    o.inner_radius_px = inner_radius_px_;
    o.outer_radius_px = outer_radius_px_;
    o.angular_step_deg = kStepDeg;
    return [o](const cv::Mat& im, const Vector2d& c) { return DetectFloorBoundary(im, c, o); };
  }
  MopboardDetectorOptions Thesis() const {
    MopboardDetectorOptions o = Improved();
    o.thesis_mode = true;
    o.threshold = kThesisThreshold;
    return o;
  }

  const camera::Rig rig_{camera::RigOptions{}};  // the ideal unit's geometry (sim::IdealHardware)
  cv::Mat mask_;
  double inner_radius_px_ = 0, outer_radius_px_ = 0;
};

struct Pose {
  Vector2d mast;
  double heading_deg;
};
// Near walls, as when following them: Alg. 4.1's run of 10 black pixels needs a mopboard band
// wider than 10 px, i.e. a wall within about 70 cm.
const Pose kPoses[] = {{{200, 50}, 0}, {{350, 150}, 90}, {{60, 240}, 135}, {{120, 70}, 200}};

void MopboardDetectorTest::CompareOnPoses(
    const sim::Room& room, const sim::Renderer& renderer,
    const std::vector<std::pair<Detector, ErrorStats*>>& detectors) const {
  for (const Pose& p : kPoses) {
    const geometry::Pose2 pose = PoseWithMastAt(rig_, p.mast, p.heading_deg * kDeg);
    const cv::Mat lower = renderer.Render(room, pose).lower;
    const auto disc = sim::DetectMirrorDisc(lower);
    ASSERT_TRUE(disc);
    const Truth truth(rig_, room, pose);
    for (const auto& [detect, stats] : detectors) Accumulate(detect(lower, disc->center_px), truth, mask_, stats);
  }
}

// Alg. 4.1 against the improved detector on the same rendered images of the box room.
TEST_F(MopboardDetectorTest, ImprovedBeatsThesisOnTheBoxRoom) {
  const sim::Room room = SharedBox();
  const sim::Renderer renderer(sim::IdealHardware(), sim::RenderOptions{});
  ErrorStats thesis, improved, improved_integer;
  MopboardDetectorOptions integer = Improved();
  integer.subpixel = false;
  ASSERT_NO_FATAL_FAILURE(
      CompareOnPoses(room, renderer, {{Thesis(), &thesis}, {Improved(), &improved}, {integer, &improved_integer}}));
  for (const auto& [name, s] : {std::pair<const char*, const ErrorStats*>{"thesis Alg. 4.1 (T = 120)", &thesis},
                                {"improved, integer", &improved_integer}, {"improved, sub-pixel", &improved}})
    std::printf("%-26s: %d/%d lines within 3 px; radial error mean %+.3f px, RMS %.3f px, max %.3f px\n", name,
                s->inliers, s->compared, s->Mean(), s->Rms(), s->max_abs);
  ASSERT_GE(thesis.compared, 60);
  // Lines where the robot's own body hides the wall foot are left out (see Accumulate); on the
  // rest both detectors find the edge.
  EXPECT_GE(thesis.InlierRate(), 0.95);
  EXPECT_GE(improved.InlierRate(), 0.95);
  EXPECT_GE(improved.inliers, thesis.inliers - 3);
  EXPECT_LT(improved.Rms(), thesis.Rms());
  EXPECT_LT(improved.Rms(), 0.3);
  EXPECT_LT(improved.max_abs, 1.0);
}

// Darker light and a darker floor: the fixed T sees the whole floor black (the first "edge" is
// the annulus' start, garbage); Otsu's T inside the annulus still finds the mopboard. The exposure
// is locked low, as a room too dim for the auto-exposure's range leaves it.
TEST_F(MopboardDetectorTest, OtsuSurvivesDarkLightingWhereAFixedThresholdFails) {
  sim::Room room = SharedBox();
  room.materials.floor = Vector3d(0.5, 0.5, 0.5);
  sim::RenderOptions ro;
  ro.auto_exposure = false;
  ro.exposure = 0.25;
  const sim::Renderer renderer(sim::IdealHardware(), ro);
  ErrorStats thesis, improved;
  ASSERT_NO_FATAL_FAILURE(CompareOnPoses(room, renderer, {{Thesis(), &thesis}, {Improved(), &improved}}));
  std::printf("dark: thesis (T = %d) %d/%d lines within 3 px; Otsu sub-pixel %d/%d, mean %+.3f, RMS %.3f, max %.3f px\n",
              kThesisThreshold, thesis.inliers, thesis.compared, improved.inliers, improved.compared, improved.Mean(),
              improved.Rms(), improved.max_abs);
  ASSERT_GE(improved.compared, 60);
  EXPECT_LT(thesis.InlierRate(), 0.15);
  EXPECT_GE(improved.InlierRate(), 0.95);
  EXPECT_GT(improved.inliers, 4 * thesis.inliers);
  EXPECT_LT(improved.Rms(), 0.5);
}

// The floor-appearance detector finds the dark-on-light mopboard of the box room as well as Otsu's.
TEST_F(MopboardDetectorTest, FloorBoundaryMatchesOtsuOnTheBoxRoom) {
  const sim::Room room = SharedBox();
  const sim::Renderer renderer(sim::IdealHardware(), sim::RenderOptions{});
  ErrorStats otsu, floor;
  ASSERT_NO_FATAL_FAILURE(CompareOnPoses(room, renderer, {{Improved(), &otsu}}));
  ASSERT_NO_FATAL_FAILURE(CompareOnPoses(room, renderer, {{Floor(), &floor}}));
  std::printf("box: Otsu %d/%d RMS %.3f max %.3f px; floor model %d/%d mean %+.3f RMS %.3f max %.3f px\n", otsu.inliers,
              otsu.compared, otsu.Rms(), otsu.max_abs, floor.inliers, floor.compared, floor.Mean(), floor.Rms(), floor.max_abs);
  ASSERT_GE(floor.compared, 60);
  EXPECT_GE(floor.InlierRate(), 0.95);
  EXPECT_LT(floor.Rms(), 0.3);
  EXPECT_LT(floor.max_abs, 1.0);
}

// Issue 13 §1: the boundary whatever the colours. Each case a box room in materials a home has;
// the floor model finds the mopboard in every one, Otsu's dark-on-light rule not in the inverted ones.
struct Look {
  const char* name;
  sim::Material floor, mopboard;
  bool otsu_fails;  // the mopboard is lighter than the floor
};
sim::Material Textured(Vector3d albedo, sim::Texture texture, double scale_cm, double contrast, double gloss) {
  sim::Material m(albedo);
  m.texture = texture;
  m.scale_cm = scale_cm;
  m.contrast = contrast;
  m.gloss = gloss;
  return m;
}
const Look kLooks[] = {
    {"white mopboard, dark glossy planks", Textured({0.12, 0.06, 0.03}, sim::Texture::kPlanks, 15, 0.3, 0.3), {0.84, 0.84, 0.84}, true},
    {"white mopboard, light wood planks", Textured({0.50, 0.32, 0.16}, sim::Texture::kPlanks, 12, 0.25, 0.1), {0.84, 0.84, 0.84}, true},
    {"dark mopboard, light glossy tiles", Textured({0.70, 0.67, 0.60}, sim::Texture::kTiles, 30, 0.1, 0.6), {0.08, 0.08, 0.08}, false},
    {"white mopboard, dark glossy tiles", Textured({0.06, 0.06, 0.07}, sim::Texture::kTiles, 40, 0.1, 0.6), {0.84, 0.84, 0.84}, true},
    {"wall-coloured mopboard, beige carpet", Textured({0.55, 0.48, 0.38}, sim::Texture::kCarpet, 0.6, 0.2, 0.0), {0.85, 0.80, 0.68}, true},
    {"dark wood mopboard, grey vinyl", Textured({0.40, 0.40, 0.40}, sim::Texture::kPlain, 0, 0.3, 0.15), {0.12, 0.06, 0.03}, false},
};

TEST_F(MopboardDetectorTest, FloorBoundaryFindsTheMopboardInEveryLook) {
  const sim::Renderer renderer(sim::IdealHardware(), sim::RenderOptions{});
  for (const Look& look : kLooks) {
    sim::Room room = SharedBox();
    room.materials.floor = look.floor;
    room.materials.mopboard = look.mopboard;
    ErrorStats otsu, floor;
    ASSERT_NO_FATAL_FAILURE(CompareOnPoses(room, renderer, {{Improved(), &otsu}}));
    ASSERT_NO_FATAL_FAILURE(CompareOnPoses(room, renderer, {{Floor(), &floor}}));
    std::printf("%-38s: Otsu %3d/%d; floor model %3d/%d (%d off by 3 px or more) mean %+.3f RMS %.3f max %.3f px\n",
                look.name, otsu.inliers, otsu.compared, floor.inliers, floor.compared, floor.wrong, floor.Mean(), floor.Rms(),
                floor.max_abs);
    ASSERT_GE(floor.compared, 60) << look.name;
    EXPECT_GE(floor.InlierRate(), 0.95) << look.name;
    EXPECT_LE(floor.wrong, 2) << look.name;  // a wall where there is none: the carpet's mopboard top, twice
    EXPECT_LT(floor.Rms(), 0.3) << look.name;
    if (look.otsu_fails) {
      EXPECT_LT(otsu.InlierRate(), 0.5) << look.name;
    }
  }
}

// A synthetic radial step (bright floor to r = 100.3 px, dark band to 130, bright beyond):
// every line finds it, the integer pixel is p, the sub-pixel radius is within 0.15 px.
TEST(DetectMopboardEdges, SyntheticRingEdge) {
  const Vector2d c(160.0, 120.0);
  cv::Mat image(240, 320, CV_8UC1);
  constexpr int kSub = 8;  // area-sampled so that edge pixels carry their coverage
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      double s = 0;
      for (int i = 0; i < kSub; ++i)
        for (int j = 0; j < kSub; ++j) {
          const double r = (Vector2d(x - 0.5 + (i + 0.5) / kSub, y - 0.5 + (j + 0.5) / kSub) - c).norm();
          s += (r < 100.3 || r > 130) ? 0.5 : 0.02;
        }
      image.at<std::uint8_t>(y, x) = cv::saturate_cast<std::uint8_t>(255 * std::pow(s / (kSub * kSub), 1 / 2.2));
    }
  }
  MopboardDetectorOptions o;
  o.inner_radius_px = 50;
  o.outer_radius_px = 118;  // the annulus ends inside the band: the run must still fit in it
  o.angular_step_deg = 5;
  const std::vector<EdgePoint> edges = DetectMopboardEdges(image, c, o);
  ASSERT_EQ(edges.size(), 72u);
  double worst = 0;
  for (const EdgePoint& e : edges) {
    worst = std::max(worst, std::abs((e.pixel - c).norm() - 100.3));
    EXPECT_LT(((e.integer_pixel.cast<double>() - c).norm() - 100.3), 2.0);
    // Counter-clockwise in (u, v): 90 degrees points to +v, i.e. down the displayed image.
    if (std::abs(e.azimuth_rad - 90 * kDeg) < 1e-9) {
      EXPECT_GT(e.integer_pixel.y(), c.y() + 90);
    }
  }
  EXPECT_LT(worst, 0.15);
  MopboardDetectorOptions t = o;
  t.thesis_mode = true;
  t.threshold = 120;
  const std::vector<EdgePoint> thesis = DetectMopboardEdges(image, c, t);
  ASSERT_EQ(thesis.size(), 72u);
  for (const EdgePoint& e : thesis) EXPECT_EQ(e.pixel, e.integer_pixel.cast<double>());
  // A masked sector is skipped; a scan range is honoured.
  o.vehicle_mask = cv::Mat::zeros(image.size(), CV_8UC1);
  cv::rectangle(o.vehicle_mask, cv::Rect(200, 0, 120, 240), cv::Scalar(255), cv::FILLED);  // u >= 200: right side
  o.scan_start_deg = -30;
  o.scan_end_deg = 30;
  EXPECT_TRUE(DetectMopboardEdges(image, c, o).empty());
  o.vehicle_mask = cv::Mat();
  EXPECT_EQ(DetectMopboardEdges(image, c, o).size(), 12u);
  // Too narrow a band for the run of 10: nothing.
  o.min_black_run_px = 40;
  o.outer_radius_px = 1e6;
  EXPECT_TRUE(DetectMopboardEdges(image, c, o).empty());
}

// The floor model on synthetic radial steps of either polarity and in colour: a floor to
// r = 100.3 px, a band to 130, then a third colour; every line finds the step within 0.15 px.
cv::Mat RingImage(const Vector2d& c, const cv::Vec3d& floor, const cv::Vec3d& band, const cv::Vec3d& beyond) {
  cv::Mat image(240, 320, CV_8UC3);
  constexpr int kSub = 8;  // area-sampled so that edge pixels carry their coverage
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      cv::Vec3d s(0, 0, 0);
      for (int i = 0; i < kSub; ++i)
        for (int j = 0; j < kSub; ++j) {
          const double r = (Vector2d(x - 0.5 + (i + 0.5) / kSub, y - 0.5 + (j + 0.5) / kSub) - c).norm();
          s += r < 100.3 ? floor : (r < 130 ? band : beyond);
        }
      for (int ch = 0; ch < 3; ++ch)  // BGR from linear RGB
        image.at<cv::Vec3b>(y, x)[2 - ch] = cv::saturate_cast<std::uint8_t>(255 * std::pow(s[ch] / (kSub * kSub), 1 / 2.2));
    }
  }
  return image;
}

// A body mask for RingImage's 320 x 240 image that reaches r = 104 px, past the foot at 100.3 (the
// body hides the floor there), except in a wedge of about 37 degrees either side of azimuth 180.
cv::Mat MaskBeyondTheFootButAWedge() {
  cv::Mat mask = cv::Mat::zeros(240, 320, CV_8UC1);
  cv::circle(mask, cv::Point(160, 120), 104, cv::Scalar(255), cv::FILLED);
  const std::vector<cv::Point> wedge = {{160, 120}, {0, 0}, {0, 239}};
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{wedge}, cv::Scalar(0));
  cv::circle(mask, cv::Point(160, 120), 60, cv::Scalar(255), cv::FILLED);
  return mask;
}

TEST(DetectFloorBoundary, FindsStepsOfEitherPolarityAndAnyColour) {
  const Vector2d c(160.0, 120.0);
  struct Case {
    const char* name;
    cv::Vec3d floor, band, beyond;
  } const cases[] = {
      {"dark band on a light floor", {0.5, 0.5, 0.5}, {0.02, 0.02, 0.02}, {0.5, 0.5, 0.5}},
      {"white band on a dark floor", {0.05, 0.03, 0.02}, {0.7, 0.7, 0.7}, {0.6, 0.6, 0.6}},
      {"hue only: cream on beige", {0.40, 0.33, 0.25}, {0.40, 0.38, 0.33}, {0.5, 0.5, 0.5}},
  };
  FloorBoundaryOptions o;
  o.inner_radius_px = 50;
  o.outer_radius_px = 150;
  o.angular_step_deg = 5;
  for (const Case& k : cases) {
    const std::vector<EdgePoint> edges = DetectFloorBoundary(RingImage(c, k.floor, k.band, k.beyond), c, o);
    EXPECT_EQ(edges.size(), 72u) << k.name;
    double worst = 0;
    for (const EdgePoint& e : edges) worst = std::max(worst, std::abs((e.pixel - c).norm() - 100.3));
    EXPECT_LT(worst, 0.15) << k.name;
  }
  // A uniform image has no boundary.
  EXPECT_TRUE(DetectFloorBoundary(cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(128)), c, o).empty());
  // Lines that start on the band (the body hides the floor there) give nothing, not the band's
  // top: the mask reaches r = 104 except in a wedge round azimuth 180 degrees, the sure floor.
  FloorBoundaryOptions hidden = o;
  hidden.vehicle_mask = MaskBeyondTheFootButAWedge();
  hidden.sure_floor_azimuth_rad = std::numbers::pi;
  const cv::Mat image = RingImage(c, {0.5, 0.5, 0.5}, {0.02, 0.02, 0.02}, {0.5, 0.5, 0.5});
  const std::vector<EdgePoint> seen = DetectFloorBoundary(image, c, hidden);
  EXPECT_GE(seen.size(), 10u);
  for (const EdgePoint& e : seen) {
    EXPECT_NEAR((e.pixel - c).norm(), 100.3, 0.3) << "at azimuth " << e.azimuth_rad / kDeg;
    EXPECT_LT(std::abs(std::remainder(e.azimuth_rad - std::numbers::pi, 2 * std::numbers::pi)), 40 * kDeg);
  }
}

// Lines that find no boundary but saw the floor to their end say so (clear_ends, the farthest
// floor each saw), and so do lines whose boundary is too thin to locate (the floor up to it);
// lines with a boundary given, or none scanned, do not.
TEST(DetectFloorBoundary, LinesThatSeeOnlyFloorReportWhereTheirFloorEnds) {
  const Vector2d c(160.0, 120.0);
  FloorBoundaryOptions o;
  o.inner_radius_px = 50;
  o.outer_radius_px = 110;
  o.angular_step_deg = 5;
  std::vector<EdgePoint> clear;
  // The annulus ends at 110 px: the ring's foot at 100.3 on every line, nothing clear.
  const cv::Mat ring = RingImage(c, {0.5, 0.5, 0.5}, {0.02, 0.02, 0.02}, {0.5, 0.5, 0.5});
  EXPECT_EQ(DetectFloorBoundary(ring, c, o, nullptr, &clear).size(), 72u);
  EXPECT_TRUE(clear.empty());
  // A band of 30 px (or cut short by the image's edge) where 40 are needed: a wall too far off to
  // locate its foot. No boundary, but every line saw the floor up to that foot.
  FloorBoundaryOptions thin = o;
  thin.outer_radius_px = 150;
  thin.min_band_px = 40;
  EXPECT_TRUE(DetectFloorBoundary(ring, c, thin, nullptr, &clear).empty());
  ASSERT_EQ(clear.size(), 72u);
  for (const EdgePoint& e : clear) EXPECT_NEAR((e.pixel - c).norm(), 100.3, 1.0);
  // Ending at 95 px, the floor reaches every line's end.
  o.outer_radius_px = 95;
  EXPECT_TRUE(DetectFloorBoundary(ring, c, o, nullptr, &clear).empty());
  ASSERT_EQ(clear.size(), 72u);
  for (const EdgePoint& e : clear) EXPECT_NEAR((e.pixel - c).norm(), 95.0, 0.5);  // the annulus' last sample
  // Lines that start on the band (the mask reaches past the foot but in a wedge) are no clear floor.
  o.outer_radius_px = 150;
  o.vehicle_mask = MaskBeyondTheFootButAWedge();
  o.sure_floor_azimuth_rad = std::numbers::pi;
  const cv::Mat floor_only(240, 320, CV_8UC3, cv::Scalar::all(128));
  DetectFloorBoundary(ring, c, o, nullptr, &clear);
  EXPECT_TRUE(clear.empty());
  DetectFloorBoundary(floor_only, c, o, nullptr, &clear);
  EXPECT_EQ(clear.size(), 72u);
}

// An image drawn by colour_at(radius, azimuth) in linear RGB, area-sampled as RingImage.
template <typename F>
cv::Mat PolarImage(const Vector2d& c, F colour_at) {
  cv::Mat image(300, 320, CV_8UC3);
  constexpr int kSub = 4;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      cv::Vec3d s(0, 0, 0);
      for (int i = 0; i < kSub; ++i)
        for (int j = 0; j < kSub; ++j) {
          const Vector2d d = Vector2d(x - 0.5 + (i + 0.5) / kSub, y - 0.5 + (j + 0.5) / kSub) - c;
          s += colour_at(d.norm(), std::atan2(d.y(), d.x()));
        }
      for (int ch = 0; ch < 3; ++ch)
        image.at<cv::Vec3b>(y, x)[2 - ch] = cv::saturate_cast<std::uint8_t>(255 * std::pow(s[ch] / (kSub * kSub), 1 / 2.2));
    }
  }
  return image;
}

// Everywhere a floor to r = 110, a dark 7.5 cm mopboard to 125 (the band test's heights here are
// 0.5 cm per px), a light wall beyond. Across azimuths 20-70 degrees a warm bright patch lies on
// the floor from r = 70 to 90; across 200-250 degrees a lamp's shadow darkens the floor from
// r = 95 and the mopboard runs on past the scanned annulus (its top out of view). The patch is
// passed by, and the shadow's band, as tall as the mopboard, is settled by the lines beside it.
TEST(DetectFloorBoundary, PassesPatchesOfLightAndShadowsBeforeTheMopboard) {
  const Vector2d c(160.0, 150.0);
  const cv::Vec3d floor(0.45, 0.40, 0.33), wall(0.75, 0.75, 0.72), mopboard(0.05, 0.04, 0.03);
  auto in = [](double az, double from_deg, double to_deg) { return az >= from_deg * kDeg && az <= to_deg * kDeg; };
  const cv::Mat image = PolarImage(c, [&](double r, double az) -> cv::Vec3d {
    if (az < 0) az += 2 * std::numbers::pi;
    const bool patch = in(az, 20, 70), shadow = in(az, 200, 250);
    if (patch && r >= 70 && r < 90) return cv::Vec3d(0.95, 0.85, 0.60);
    if (r < 110) return shadow && r >= 95 ? floor * 0.5 : floor;
    if (r < 125 || shadow) return mopboard;
    return wall;
  });
  FloorBoundaryOptions o;
  o.inner_radius_px = 40;
  o.outer_radius_px = 140;
  o.angular_step_deg = 2;
  o.band_height_cm = [](double, double foot, double top) { return std::optional<double>(0.5 * (top - foot)); };
  for (const int settle : {10, 0}) {
    o.settle_lines = settle;
    const std::vector<EdgePoint> edges = DetectFloorBoundary(image, c, o);
    int in_patch = 0, in_shadow = 0, at_shadow_edge = 0;
    for (const EdgePoint& e : edges) {
      double az = e.azimuth_rad;
      if (az < 0) az += 2 * std::numbers::pi;
      const double r = (e.pixel - c).norm();
      if (in(az, 24, 66)) {
        ++in_patch;
        EXPECT_NEAR(r, 110.0, 0.5) << "patch line at " << az / kDeg;
      }
      if (in(az, 204, 246)) {
        ++in_shadow;
        if (std::abs(r - 95.0) < 1.0) ++at_shadow_edge;
        if (settle > 0) {
          EXPECT_NEAR(r, 110.0, 0.5) << "shadow line at " << az / kDeg;
        }
      }
    }
    EXPECT_GE(in_patch, 18);
    EXPECT_GE(in_shadow, 18);
    // Without the neighbours, the shadow's edge is the line's first reading.
    if (settle == 0) {
      EXPECT_GE(at_shadow_edge, 18);
    }
  }
}

// Beside a wall nearer than the body lets the camera see its foot, the lines start on the mopboard.
// A light mopboard on a dark floor, a little less red (its start within the start test's ratio and
// chromaticity of the floor, its foot a step of colour), passes for floor there, and its top would be
// taken for the boundary, a wall seen too far. With the mopboard's colour measured where it shows
// plainly (a wedge round azimuth 180 degrees, the sure floor), those lines give no edge and are
// reported as hidden feet where they leave the mask.
TEST(DetectFloorBoundary, LinesStartingOnTheMopboardAreHiddenFeetNotEdges) {
  const Vector2d c(160.0, 120.0);
  const cv::Mat image = RingImage(c, {0.10, 0.06, 0.03}, {0.25, 0.17, 0.10}, {0.6, 0.6, 0.6});
  FloorBoundaryOptions o;
  o.inner_radius_px = 50;
  o.outer_radius_px = 150;
  o.angular_step_deg = 3;
  o.band_height_cm = [](double, double foot, double top) { return std::optional<double>(0.5 * (top - foot)); };
  o.vehicle_mask = MaskBeyondTheFootButAWedge();
  o.sure_floor_azimuth_rad = std::numbers::pi;
  auto off_wedge_deg = [](double az) { return std::abs(std::remainder(az - std::numbers::pi, 2 * std::numbers::pi)) / kDeg; };
  std::vector<EdgePoint> hidden;
  const std::vector<EdgePoint> edges = DetectFloorBoundary(image, c, o, &hidden);
  EXPECT_GE(edges.size(), 15u);
  for (const EdgePoint& e : edges) {
    EXPECT_NEAR((e.pixel - c).norm(), 100.3, 0.3) << "at azimuth " << e.azimuth_rad / kDeg;
    EXPECT_LT(off_wedge_deg(e.azimuth_rad), 40.0) << "at azimuth " << e.azimuth_rad / kDeg;
  }
  // Every line outside the wedge (about 95 of 120) starts on the band, beyond the mask's 104 px.
  EXPECT_GE(hidden.size(), 90u);
  for (const EdgePoint& h : hidden) {
    EXPECT_GT(off_wedge_deg(h.azimuth_rad), 34.0) << "at azimuth " << h.azimuth_rad / kDeg;
    EXPECT_NEAR((h.pixel - c).norm(), 104.0, 1.5) << "at azimuth " << h.azimuth_rad / kDeg;
  }
}

// The scenes on PolarImage from here on: the annulus from r = 40 px out to outer_px, lines 2 degrees apart,
// a band 1 cm high per px.
FloorBoundaryOptions PolarSceneOptions(double outer_px) {
  FloorBoundaryOptions o;
  o.inner_radius_px = 40;
  o.outer_radius_px = outer_px;
  o.angular_step_deg = 2;
  o.band_height_cm = [](double, double foot, double top) { return std::optional<double>(top - foot); };
  return o;
}

// Whether azimuth az (radians, any turn) lies within [from_deg, to_deg] of [0, 360).
bool InDegrees(double az, double from_deg, double to_deg) {
  if (az < 0) az += 2 * std::numbers::pi;
  return az >= from_deg * kDeg && az <= to_deg * kDeg;
}

// Expects every edge at radius_px (within 0.5 px); returns how many lie within [from_deg, to_deg].
int EdgesAllAtRadius(const std::vector<EdgePoint>& edges, const Vector2d& c, double radius_px, double from_deg,
                     double to_deg) {
  int within = 0;
  for (const EdgePoint& e : edges) {
    EXPECT_NEAR((e.pixel - c).norm(), radius_px, 0.5) << "at azimuth " << e.azimuth_rad / kDeg;
    within += InDegrees(e.azimuth_rad, from_deg, to_deg);
  }
  return within;
}

// Everywhere a floor to r = 110, a dark 6 cm mopboard to 116 (1 cm per px here: thinner than
// min_band_px, as a low one beside the robot is), a light wall beyond. Across azimuths 20-70
// degrees a sunlit patch the camera clips lies on the floor from r = 70 to 90, with penumbras 5 px
// wide either side, brighter and warmer than the floor; across 110-160 degrees a strip of light as
// tall as the mopboard (r = 80 to 86, a beam grazing a window's side) with the floor either side.
// Every line finds the mopboard's foot, and nothing is found on the patches.
TEST(DetectFloorBoundary, PassesSunlitPatchesAndKeepsALowMopboard) {
  const Vector2d c(160.0, 150.0);
  const cv::Vec3d floor(0.30, 0.20, 0.11), wall(0.75, 0.75, 0.72), mopboard(0.03, 0.03, 0.03), sun(1.5, 1.5, 1.5);
  const cv::Vec3d warm = 0.5 * (floor * 2.0 + cv::Vec3d(0.3, 0.15, 0.0));  // a penumbra: lit, warmer
  auto in = [](double az, double from_deg, double to_deg) { return az >= from_deg * kDeg && az <= to_deg * kDeg; };
  const cv::Mat image = PolarImage(c, [&](double r, double az) -> cv::Vec3d {
    if (az < 0) az += 2 * std::numbers::pi;
    if (in(az, 20, 70)) {
      if (r >= 70 && r < 90) return sun;
      if ((r >= 65 && r < 70) || (r >= 90 && r < 95)) return warm;
    }
    if (in(az, 110, 160) && r >= 80 && r < 86) return sun;
    if (r < 110) return floor;
    if (r < 116) return mopboard;
    return wall;
  });
  const std::vector<EdgePoint> edges = DetectFloorBoundary(image, c, PolarSceneOptions(140));
  int on_patch = 0, on_strip = 0;
  for (const EdgePoint& e : edges) {
    double az = e.azimuth_rad;
    if (az < 0) az += 2 * std::numbers::pi;
    EXPECT_NEAR((e.pixel - c).norm(), 110.0, 0.5) << "at azimuth " << az / kDeg;
    on_patch += in(az, 24, 66);
    on_strip += in(az, 114, 156);
  }
  EXPECT_GE(on_patch, 20);
  EXPECT_GE(on_strip, 20);
  EXPECT_GE(edges.size(), 175u);  // of 180 lines
}

// The robot stands in the sun: a patch the camera clips runs from the lines' start (the mask's
// edge, r = 40) out to r = 75 across azimuths 20-70 degrees, its penumbra (brighter and warmer
// than the floor) to 80, then the floor to 110 and a dark mopboard. Across 200-250 degrees the
// patch runs to 90 and a dark door's leaf stands at its end, out past the annulus. The first
// lines start where the floor shows again and find the mopboard's foot; the second find no
// floor beyond the patch and report hidden feet where they leave the mask, not edges.
TEST(DetectFloorBoundary, LinesStartingInTheSunStartWhereTheFloorShowsAgain) {
  const Vector2d c(160.0, 150.0);
  const cv::Vec3d floor(0.30, 0.20, 0.11), wall(0.75, 0.75, 0.72), mopboard(0.03, 0.03, 0.03), sun(1.5, 1.3, 1.1);
  const cv::Vec3d warm = 0.5 * (floor * 2.0 + cv::Vec3d(0.3, 0.15, 0.0));
  const cv::Vec3d leaf(0.06, 0.03, 0.01);
  auto in = [](double az, double from_deg, double to_deg) { return az >= from_deg * kDeg && az <= to_deg * kDeg; };
  const cv::Mat image = PolarImage(c, [&](double r, double az) -> cv::Vec3d {
    if (az < 0) az += 2 * std::numbers::pi;
    if (in(az, 20, 70)) {
      if (r < 75) return sun;
      if (r < 80) return warm;
    }
    if (in(az, 200, 250)) return r < 90 ? sun : leaf;
    if (r < 110) return floor;
    if (r < 116) return mopboard;
    return wall;
  });
  FloorBoundaryOptions o = PolarSceneOptions(140);
  std::vector<EdgePoint> hidden;
  const std::vector<EdgePoint> edges = DetectFloorBoundary(image, c, o, &hidden);
  EXPECT_GE(EdgesAllAtRadius(edges, c, 110.0, 24, 66), 20);
  int behind_patch = 0;
  for (const EdgePoint& h : hidden) {
    const double az = h.azimuth_rad;
    // (The lines on the first patch's sides see it and the floor mixed: they may go either way.)
    EXPECT_TRUE(InDegrees(az, 198, 252) || InDegrees(az, 18, 22) || InDegrees(az, 68, 72))
        << "a hidden foot at azimuth " << az / kDeg;
    EXPECT_NEAR((h.pixel - c).norm(), 40.0, 1.0) << "at azimuth " << az / kDeg;
    behind_patch += InDegrees(az, 204, 246);
  }
  EXPECT_GE(behind_patch, 20);
  // Ahead of the robot (the sure floor round azimuth 225 degrees), where no wall stands nearer than
  // its safe range, the patch lies on the floor and the leaf's foot is where it ends: edges there.
  o.sure_floor_azimuth_rad = 225 * kDeg;
  const std::vector<EdgePoint> ahead = DetectFloorBoundary(image, c, o, &hidden);
  int at_leaf = 0;
  for (const EdgePoint& e : ahead) {
    if (!InDegrees(e.azimuth_rad, 204, 246)) continue;
    ++at_leaf;
    EXPECT_NEAR((e.pixel - c).norm(), 90.0, 1.5) << "at azimuth " << e.azimuth_rad / kDeg;
  }
  EXPECT_GE(at_leaf, 20);
  for (const EdgePoint& h : hidden)
    EXPECT_FALSE(InDegrees(h.azimuth_rad, 204, 246)) << "a hidden foot ahead at azimuth " << h.azimuth_rad / kDeg;
}

// A patch of sunlight on the floor as tall as a mopboard would be (r = 70 to 84, 14 cm at 1 cm
// per px here, the image's mopboard not measurable: its top lies past the annulus), whose far
// edge fades back to the floor in three steps (r = 84 to 96, as the sun's penumbra does), then the
// floor to 110 and the mopboard. The patch is passed by: every line finds the mopboard's foot.
TEST(DetectFloorBoundary, PassesASunlitPatchWhosePenumbraFadesInSteps) {
  const Vector2d c(160.0, 150.0);
  const cv::Vec3d floor(0.30, 0.20, 0.11), mopboard(0.03, 0.03, 0.03), sun(1.5, 1.3, 1.1);
  const cv::Vec3d glow(0.30, 0.15, 0.0);  // the sun's warmer light on the floor
  auto in = [](double az, double from_deg, double to_deg) { return az >= from_deg * kDeg && az <= to_deg * kDeg; };
  const cv::Mat image = PolarImage(c, [&](double r, double az) -> cv::Vec3d {
    if (az < 0) az += 2 * std::numbers::pi;
    if (in(az, 20, 70) && r >= 70 && r < 96) {
      if (r < 84) return sun;
      const double lit = r < 88 ? 1.2 : (r < 92 ? 0.7 : 0.35);  // the sun's share, fading out
      return floor * (1.0 + lit) + glow * lit;
    }
    if (r < 110) return floor;
    return mopboard;  // up past the annulus
  });
  EXPECT_GE(EdgesAllAtRadius(DetectFloorBoundary(image, c, PolarSceneOptions(135)), c, 110.0, 24, 66), 20);
}

// Everywhere a floor to r = 91, a mopboard of the floor's hue but darker to 101 (10 cm at 1 cm per
// px; a step of the light only, so its height is not measured from it), a light wall beyond. Across
// azimuths 20-70 degrees a clipped patch of sunlight as tall as a mopboard (r = 70 to 80), its
// penumbra fading smoothly back to the floor by r = 88, then the floor itself for 3 px only. The
// floor is found again where it shows, and the mopboard's foot beyond it.
TEST(DetectFloorBoundary, FindsTheFloorAgainPastAFadingPenumbra) {
  const Vector2d c(160.0, 150.0);
  const cv::Vec3d floor(0.30, 0.20, 0.11), wall(0.75, 0.75, 0.72), sun(1.5, 1.3, 1.1);
  const cv::Vec3d mopboard = floor * 0.6, glow(0.30, 0.15, 0.0);
  auto in = [](double az, double from_deg, double to_deg) { return az >= from_deg * kDeg && az <= to_deg * kDeg; };
  const cv::Mat image = PolarImage(c, [&](double r, double az) -> cv::Vec3d {
    if (az < 0) az += 2 * std::numbers::pi;
    if (in(az, 20, 70) && r >= 70 && r < 88) {
      if (r < 80) return sun;
      const double lit = 1.2 * (88 - r) / 8;  // the sun's share, fading out
      return floor * (1.0 + lit) + glow * lit;
    }
    if (r < 91) return floor;
    if (r < 101) return mopboard;
    return wall;
  });
  EXPECT_GE(EdgesAllAtRadius(DetectFloorBoundary(image, c, PolarSceneOptions(140)), c, 91.0, 24, 66), 20);
}

// Everywhere a floor to r = 110, a dark 14 cm mopboard to 124 (1 cm per px), a light wall beyond.
// Across azimuths 20-70 degrees the mopboard stands nearer, at r = 92, and a patch of sunlight the
// camera clips lies on the floor from r = 70 to 84, as tall as the mopboard would be, then a strip
// of the floor in the sun's penumbra (brighter) to the mopboard's foot: no floor as the floor
// itself shows beyond the patch. The strip is floor: every line there finds the mopboard's foot.
TEST(DetectFloorBoundary, AStripOfFloorBetweenThePatchAndTheMopboardIsFloor) {
  const Vector2d c(160.0, 150.0);
  const cv::Vec3d floor(0.30, 0.20, 0.11), wall(0.75, 0.75, 0.72), mopboard(0.03, 0.03, 0.03), sun(1.5, 1.3, 1.1);
  const cv::Mat image = PolarImage(c, [&](double r, double az) -> cv::Vec3d {
    const double foot = InDegrees(az, 20, 70) ? 92 : 110;
    if (InDegrees(az, 20, 70) && r >= 70 && r < foot) return r < 84 ? sun : floor * 1.3;
    if (r < foot) return floor;
    if (r < foot + 14) return mopboard;
    return wall;
  });
  const std::vector<EdgePoint> edges = DetectFloorBoundary(image, c, PolarSceneOptions(140));
  int at_foot = 0;
  for (const EdgePoint& e : edges) {
    const bool patch = InDegrees(e.azimuth_rad, 24, 66);
    if (!patch && !InDegrees(e.azimuth_rad, 18, 72)) {
      EXPECT_NEAR((e.pixel - c).norm(), 110.0, 0.5);
    }
    if (!patch) continue;
    EXPECT_NEAR((e.pixel - c).norm(), 92.0, 0.5) << "at azimuth " << e.azimuth_rad / kDeg;
    ++at_foot;
  }
  EXPECT_GE(at_foot, 20);
}

// Everywhere a floor of planks to r = 110, a dark 15 cm mopboard to 125 (1 cm per px), a light wall
// beyond. Across azimuths 20-70 degrees the wall lies past the annulus, and a plank a quarter
// lighter crosses the lines from r = 80 to 95, as tall as the mopboard would be there, with the
// floor's own shade beyond it to the lines' end. A plank is no mopboard: nothing is found there.
// (Below: a plank barely lighter than the floor.)
TEST(DetectFloorBoundary, PassesAPlankOfAnotherShadeWithTheFloorBeyondIt) {
  const Vector2d c(160.0, 150.0);
  const cv::Vec3d floor(0.30, 0.20, 0.11), wall(0.75, 0.75, 0.72), mopboard(0.03, 0.03, 0.03);
  const cv::Mat image = PolarImage(c, [&](double r, double az) -> cv::Vec3d {
    if (InDegrees(az, 20, 70)) return r >= 80 && r < 95 ? floor * 1.25 : floor;
    if (r < 110) return floor;
    if (r < 125) return mopboard;
    return wall;
  });
  const std::vector<EdgePoint> edges = DetectFloorBoundary(image, c, PolarSceneOptions(135));
  EXPECT_EQ(EdgesAllAtRadius(edges, c, 110.0, 22, 68), 0);
  EXPECT_GE(edges.size(), 145u);  // of the 155 lines off the plank
  // A plank just past the threshold where it begins (16 % lighter for 10 px, then 8 %) out to the
  // lines' end, in an image whose mopboard's top lies past the annulus everywhere (its height
  // unknown): its colour is the floor's, within the floor's spread. Nothing is found there.
  const cv::Mat faint = PolarImage(c, [&](double r, double az) -> cv::Vec3d {
    if (InDegrees(az, 20, 70)) return r < 80 ? floor : floor * (r < 90 ? 1.16 : 1.08);
    return r < 110 ? floor : mopboard;
  });
  const std::vector<EdgePoint> on_faint = DetectFloorBoundary(faint, c, PolarSceneOptions(135));
  EXPECT_EQ(EdgesAllAtRadius(on_faint, c, 110.0, 22, 68), 0);
  EXPECT_GE(on_faint.size(), 145u);
}

// As above, but across azimuths 200-250 degrees a door's leaf of the floor's wood stands from
// r = 60 (within a metre of the mast at 1 px per cm of height) out past the annulus: the floor's
// hue, darker (its face is vertical and takes less of the light). The image's mopboard shows
// plainly elsewhere, so the step alone would be taken for a lamp's shadow. Ahead of the robot (the
// sure floor round 225 degrees) it is an edge; beside the robot it is not; nor, ahead, is a
// brighter band (a pool of light), nor the same leaf farther out.
TEST(DetectFloorBoundary, AFloorColouredLeafNearAheadIsAnEdge) {
  const Vector2d c(160.0, 150.0);
  const cv::Vec3d floor(0.30, 0.20, 0.11), wall(0.75, 0.75, 0.72), mopboard(0.03, 0.03, 0.03);
  auto scene = [&](double leaf_from, double shade) {
    return PolarImage(c, [=](double r, double az) -> cv::Vec3d {
      if (InDegrees(az, 200, 250) && r >= leaf_from) return floor * shade;
      if (r < 110) return floor;
      if (r < 125) return mopboard;
      return wall;
    });
  };
  // A vertical face 10 px tall at radius k: 10 cm up within 90 px of the centre, 15 cm beyond.
  FloorBoundaryOptions o = PolarSceneOptions(135);
  o.band_height_cm = [](double, double foot, double top) { return std::optional<double>((top - foot) * (foot < 90 ? 1.0 : 1.5)); };
  auto at_leaf = [&](const cv::Mat& image, double ahead_deg, double radius_px) {
    o.sure_floor_azimuth_rad = ahead_deg * kDeg;
    int n = 0;
    for (const EdgePoint& e : DetectFloorBoundary(image, c, o))
      if (InDegrees(e.azimuth_rad, 204, 246)) {
        ++n;
        EXPECT_NEAR((e.pixel - c).norm(), radius_px, 1.0) << "at azimuth " << e.azimuth_rad / kDeg;
      }
    return n;
  };
  const cv::Mat dark_leaf = scene(60, 0.55);
  EXPECT_GE(at_leaf(dark_leaf, 225, 60.0), 18);  // the corridor ahead: 30 degrees either side
  EXPECT_EQ(at_leaf(dark_leaf, 45, 60.0), 0);
  EXPECT_EQ(at_leaf(scene(60, 1.6), 225, 60.0), 0);
  EXPECT_EQ(at_leaf(scene(95, 0.55), 225, 95.0), 0);
}

TEST(FloorBoundaryOptions, CheckNamesTheViolatedRule) {
  EXPECT_EQ(FloorBoundaryOptions{}.Check(), "");
  auto message = [](auto edit) {
    FloorBoundaryOptions o;
    edit(o);
    return o.Check();
  };
  auto names = [](const std::string& m, const char* field) { return m.find(field) != std::string::npos; };
  EXPECT_TRUE(names(message([](auto& o) { o.reference_px = 1; }), "reference_px"));
  EXPECT_TRUE(names(message([](auto& o) { o.median_px = 4; }), "median_px"));
  EXPECT_TRUE(names(message([](auto& o) { o.min_run_px = 0; }), "min_run_px"));
  EXPECT_TRUE(names(message([](auto& o) { o.min_band_px = 0; }), "min_band_px"));
  EXPECT_TRUE(names(message([](auto& o) { o.light_ratio = 1.0; }), "light_ratio"));
  EXPECT_TRUE(names(message([](auto& o) { o.start_ratio = 0.5; }), "start_ratio"));
  EXPECT_TRUE(names(message([](auto& o) { o.k_sigma = 0; }), "k_sigma"));
  EXPECT_TRUE(names(message([](auto& o) { o.max_mopboard_cm = -1; }), "max_mopboard_cm"));
  EXPECT_TRUE(names(message([](auto& o) { o.min_mopboard_cm = 30; }), "min_mopboard_cm"));
  EXPECT_TRUE(names(message([](auto& o) { o.settle_lines = 91; }), "settle_lines"));
  EXPECT_TRUE(names(message([](auto& o) { o.sure_floor_azimuth_rad = NAN; }), "sure_floor_azimuth_rad"));
  EXPECT_TRUE(names(message([](auto& o) { o.outer_radius_px = 0; }), "outer_radius_px"));
  FloorBoundaryOptions bad;
  bad.gamma = 0;
  EXPECT_THROW(DetectFloorBoundary(cv::Mat(4, 4, CV_8UC3, cv::Scalar::all(0)), Vector2d(2, 2), bad), std::invalid_argument);
  EXPECT_THROW(DetectFloorBoundary(cv::Mat(), Vector2d(2, 2), FloorBoundaryOptions{}), std::invalid_argument);
}

TEST(OtsuThreshold, SplitsTwoLevelsAndRespectsTheMask) {
  cv::Mat image(10, 10, CV_8UC1, cv::Scalar(40));
  image(cv::Rect(0, 0, 10, 5)).setTo(200);
  const auto t = OtsuThreshold(image, cv::Mat());
  ASSERT_TRUE(t);
  EXPECT_GT(*t, 40);
  EXPECT_LE(*t, 200);
  cv::Mat mask = cv::Mat::zeros(image.size(), CV_8UC1);
  mask(cv::Rect(0, 0, 10, 5)).setTo(255);
  EXPECT_FALSE(OtsuThreshold(image, mask));  // one value only
  EXPECT_FALSE(OtsuThreshold(image, cv::Mat::zeros(image.size(), CV_8UC1)));
}

TEST(MopboardDetectorOptions, CheckNamesTheViolatedRule) {
  EXPECT_EQ(MopboardDetectorOptions{}.Check(), "");
  auto message = [](auto edit) {
    MopboardDetectorOptions o;
    edit(o);
    return o.Check();
  };
  auto names = [](const std::string& m, const char* field) { return m.find(field) != std::string::npos; };
  EXPECT_TRUE(names(message([](auto& o) { o.threshold = 256; }), "threshold"));
  EXPECT_TRUE(names(message([](auto& o) { o.threshold = -1; }), "threshold"));
  EXPECT_TRUE(names(message([](auto& o) { o.morphology_kernel_px = 4; }), "morphology_kernel_px"));
  EXPECT_TRUE(names(message([](auto& o) { o.morphology_kernel_px = 0; }), "morphology_kernel_px"));
  EXPECT_TRUE(names(message([](auto& o) { o.scan_start_deg = NAN; }), "scan_start_deg"));
  EXPECT_TRUE(names(message([](auto& o) { o.scan_end_deg = -10; }), "scan_end_deg"));
  EXPECT_TRUE(names(message([](auto& o) { o.scan_end_deg = 400; }), "at most 360"));
  EXPECT_TRUE(names(message([](auto& o) { o.angular_step_deg = 0; }), "angular_step_deg"));
  EXPECT_TRUE(names(message([](auto& o) { o.min_black_run_px = 0; }), "min_black_run_px"));
  EXPECT_TRUE(names(message([](auto& o) { o.inner_radius_px = -1; }), "inner_radius_px"));
  EXPECT_TRUE(names(message([](auto& o) { o.outer_radius_px = o.inner_radius_px; }), "outer_radius_px"));
  EXPECT_TRUE(names(message([](auto& o) { o.vehicle_mask = cv::Mat(4, 4, CV_32FC1); }), "vehicle_mask"));
  EXPECT_TRUE(names(message([](auto& o) { o.gamma = 0; }), "gamma"));
  // Cross-field: thesis mode has a fixed T.
  EXPECT_TRUE(names(message([](auto& o) { o.thesis_mode = true; }), "thesis_mode"));
  EXPECT_EQ(message([](auto& o) {
              o.thesis_mode = true;
              o.threshold = 100;
            }),
            "");
  // The detector refuses broken preconditions loudly.
  MopboardDetectorOptions bad;
  bad.angular_step_deg = -1;
  EXPECT_THROW(DetectMopboardEdges(cv::Mat(4, 4, CV_8UC1, cv::Scalar(0)), Vector2d(2, 2), bad), std::invalid_argument);
  MopboardDetectorOptions wrong_mask;
  wrong_mask.vehicle_mask = cv::Mat::zeros(3, 3, CV_8UC1);
  EXPECT_THROW(DetectMopboardEdges(cv::Mat(4, 4, CV_8UC1, cv::Scalar(0)), Vector2d(2, 2), wrong_mask),
               std::invalid_argument);
  EXPECT_THROW(DetectMopboardEdges(cv::Mat(), Vector2d(2, 2), MopboardDetectorOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace omnihouse::vision
