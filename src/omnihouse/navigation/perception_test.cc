// SPDX-License-Identifier: MIT
// Issue 4 §5: Alg. 4.1 + Alg. 4.2 as the thesis writes them against the improved Perception, on
// the same rendered lower images; the distance of each located floor point from the nearest true
// wall. And the vehicle mask (BodyMask) against the robot's body as rendered.
//
// Estimation side (honesty rules): the rig and the lower camera's pano-mapping table come from the
// rendered calibration scene (testing::CalibrateRigFromScene), the image centre from the table.
// The truth (the simulator's rig, the room, the pose) only renders the images and scores the points.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "omnihouse/camera/pano_table.h"
#include "omnihouse/camera/rig.h"
#include "omnihouse/geometry/frames.h"
#include "omnihouse/geometry/polygon.h"
#include "omnihouse/geometry/pose2.h"
#include "omnihouse/navigation/perception.h"
#include "omnihouse/sim/renderer.h"
#include "omnihouse/sim/room.h"
#include "omnihouse/testing/mast_pose.h"
#include "omnihouse/testing/shared_rooms.h"
#include "omnihouse/testing/simulated_survey.h"

namespace omnihouse::navigation {
namespace {

using Eigen::Vector2d;
constexpr double kDeg = std::numbers::pi / 180.0;
// Alg. 4.1 Step 2's fixed T for the default materials and lighting: midway between the floor's
// (~175) and the mopboard's (~70) grey levels (as vision/mopboard_detector_test).
constexpr int kThesisThreshold = 120;
constexpr double kMaxRangeCm = 250.0;  // points scored: within this of the mast
constexpr double kOutlierCm = 10.0;

const testing::CalibratedRig& Calibrated() {
  return testing::IdealUnitCalibratedRig();
}

struct SurveyPose {
  sim::Room (*room)();
  Vector2d mast;
  double heading_deg;
};
// Where a survey stands: the mast 60..120 cm from a wall, various headings; the last three about
// 50 cm from a wall, where the body hides the wall foot beside it (the ray over the body's side
// reaches the floor ~51 cm out).
const SurveyPose kPoses[] = {
    {testing::SharedBox, {200, 80}, 180},       {testing::SharedBox, {320, 100}, 90},
    {testing::SharedBox, {100, 200}, 45},       {testing::SharedBox, {300, 220}, 300},
    {testing::SharedLRoom, {380, 80}, 181},     {testing::SharedLRoom, {100, 400}, 90},
    {testing::SharedLRoom, {300, 170}, 0},      {testing::SharedThesisLab, {120, 100}, 0},
    {testing::SharedThesisLab, {80, 350}, 90},  {testing::SharedThesisLab, {260, 150}, 200},
    {testing::SharedBox, {200, 50}, 180},       {testing::SharedLRoom, {450, 200}, 90},
    {testing::SharedThesisLab, {205, 400}, 270},
};

struct Stats {
  std::vector<double> d;  // cm from the nearest true wall
  double Quantile(double q) const {
    std::vector<double> s = d;
    std::sort(s.begin(), s.end());
    const double x = q * (s.size() - 1);
    const size_t i = static_cast<size_t>(std::floor(x));
    const size_t j = std::min(i + 1, s.size() - 1);
    return s[i] + (x - i) * (s[j] - s[i]);
  }
  double Rms() const {
    double s = 0;
    for (double v : d) s += v * v;
    return std::sqrt(s / d.size());
  }
  double Max() const { return *std::max_element(d.begin(), d.end()); }
  double OutlierFraction() const {
    return static_cast<double>(std::count_if(d.begin(), d.end(), [](double v) { return v > kOutlierCm; })) / d.size();
  }
  void Print(const char* name) const {
    std::printf("%-40s: %zu points, median %.2f cm, RMS %.2f cm, p95 %.2f cm, max %.2f cm, > %.0f cm: %.2f %%\n", name,
                d.size(), Quantile(0.5), Rms(), Quantile(0.95), Max(), kOutlierCm, 100 * OutlierFraction());
  }
};

// Scores floor points (CCS_local) against the room's walls with the true pose.
void Score(const std::vector<FloorPoint>& points, const sim::Room& room, const geometry::Pose2& room_from_vcs,
           double l_bias_cm, Stats* stats) {
  for (const FloorPoint& p : points) {
    if (p.p_in_local.norm() > kMaxRangeCm) continue;
    const Vector2d p_room = room_from_vcs(geometry::VcsFromCcsLocal(p.p_in_local, l_bias_cm));
    stats->d.push_back(geometry::DistanceToBoundary(p_room, room.corners));
  }
}

TEST(Perception, ImprovedBeatsThesisAlg41And42OnFloorPointsAgainstTheTrueWalls) {
  const testing::CalibratedRig& cal = Calibrated();
  const Perception improved(cal.lower_table, cal.rig, BodyBox{}, PerceptionOptions{});  // Otsu, the default
  PerceptionOptions floor_options;
  floor_options.edge_detector = EdgeDetector::kFloor;
  const Perception floor(cal.lower_table, cal.rig, BodyBox{}, floor_options);
  // The thesis: Alg. 4.1 with the fixed T, whole-image erosion/dilation, scanning from the centre
  // (over the same scan lines, out to the same outer radius, with the same vehicle mask), then
  // Alg. 4.2 with the nearest-entry look-up (4.18).
  PerceptionOptions thesis_options;
  thesis_options.lookup = camera::LookupMethod::kNearestEntry;
  const Perception thesis_locate(cal.lower_table, cal.rig, BodyBox{}, thesis_options);
  vision::MopboardDetectorOptions thesis_detector = improved.detector_options();
  thesis_detector.thesis_mode = true;
  thesis_detector.threshold = kThesisThreshold;

  const camera::Rig true_rig{camera::RigOptions{}};  // the ideal unit's geometry
  const sim::Renderer renderer(sim::IdealHardware(), sim::RenderOptions{});  // default: noise on
  const double l_bias = cal.rig.l_bias_cm;
  Stats thesis, better, floor_model;
  std::uint64_t seed = 1;
  for (const SurveyPose& sp : kPoses) {
    sim::Room room = sp.room();
    const geometry::Pose2 pose = testing::PoseWithMastAt(true_rig.options().l_bias_cm, sp.mast, sp.heading_deg * kDeg);
    room.start = {pose.translation.x(), pose.translation.y(), sp.heading_deg * kDeg};
    ASSERT_FALSE(sim::ValidateRoom(room)) << room.name << " robot placement";
    const cv::Mat lower = renderer.Render(room, pose, seed++).lower;
    // The survey would pass its own (corrected) pose; only CCS_local is scored here.
    const std::vector<FloorPoint> t = thesis_locate.LocateEdges(
        vision::DetectMopboardEdges(lower, thesis_locate.center_px(), thesis_detector), pose);
    const std::vector<FloorPoint> i = improved.Locate(lower, pose);
    const std::vector<FloorPoint> f = floor.Locate(lower, pose);
    Stats pt, pi, pf;
    Score(t, room, pose, l_bias, &pt);
    Score(i, room, pose, l_bias, &pi);
    Score(f, room, pose, l_bias, &pf);
    floor_model.d.insert(floor_model.d.end(), pf.d.begin(), pf.d.end());
    std::printf("%s mast (%.0f, %.0f) heading %.0f: thesis %zu points (RMS %.2f cm), improved %zu (RMS %.2f cm)\n",
                room.name.c_str(), sp.mast.x(), sp.mast.y(), sp.heading_deg, pt.d.size(),
                pt.d.empty() ? 0.0 : pt.Rms(), pi.d.size(), pi.d.empty() ? 0.0 : pi.Rms());
    thesis.d.insert(thesis.d.end(), pt.d.begin(), pt.d.end());
    better.d.insert(better.d.end(), pi.d.begin(), pi.d.end());
  }
  ASSERT_GE(thesis.d.size(), 1000u);
  ASSERT_GE(better.d.size(), 1000u);
  thesis.Print("thesis Alg. 4.1 (T = 120) + 4.2 (4.18)");
  better.Print("improved Perception (Otsu, default)");
  floor_model.Print("floor model");
  // Measured (13 poses, noise seeds 1..13):
  //   thesis:   1652 points, median 1.27 cm, RMS 2.52 cm, p95 4.55 cm, max 15.79 cm, 0.91 % > 10 cm
  //   improved: 1646 points, median 0.18 cm, RMS 0.34 cm, p95 0.64 cm, max 2.44 cm, 0 % > 10 cm
  // The thesis' scatter is of the size the nearest entry's quantization gives (a table row is
  // ~0.5 degrees of elevation, ~2.7 cm of floor at 1 m) plus the integer edge pixel. Bounds a bit
  // above the measurement.
  EXPECT_LT(thesis.Quantile(0.5), 1.6);
  EXPECT_LT(thesis.Rms(), 3.0);
  EXPECT_LT(thesis.Quantile(0.95), 5.5);
  EXPECT_LT(thesis.Max(), 20.0);
  EXPECT_LT(thesis.OutlierFraction(), 0.02);
  EXPECT_LT(better.Quantile(0.5), 0.25);
  EXPECT_LT(better.Rms(), 0.45);
  EXPECT_LT(better.Quantile(0.95), 0.85);
  EXPECT_LT(better.Max(), 3.5);
  EXPECT_EQ(better.OutlierFraction(), 0.0);
  EXPECT_LT(better.Rms(), thesis.Rms());
  EXPECT_LT(better.Quantile(0.95), thesis.Quantile(0.95));
  // The floor model (issue 13 §1), on the same images: as accurate as Otsu's rule where that works
  // (a dark mopboard), without an outlier at the lamps' shadows on the floor.
  // Measured: 2061 points, median 0.21 cm, RMS 0.38 cm, p95 0.73 cm, max 2.60 cm, 0 % > 10 cm.
  ASSERT_GE(floor_model.d.size(), 1500u);
  EXPECT_LT(floor_model.Quantile(0.5), 0.25);
  EXPECT_LT(floor_model.Rms(), 0.45);
  EXPECT_LT(floor_model.Quantile(0.95), 0.85);
  EXPECT_LT(floor_model.Max(), 3.5);
  EXPECT_EQ(floor_model.OutlierFraction(), 0.0);
}

TEST(EdgeDetector, NamesRoundTrip) {
  for (const std::string& name : EdgeDetectorNames()) {
    const std::optional<EdgeDetector> d = EdgeDetectorFromName(name);
    ASSERT_TRUE(d) << name;
    EXPECT_EQ(EdgeDetectorName(*d), name);
  }
  EXPECT_EQ(EdgeDetectorNames(), (std::vector<std::string>{"otsu", "floor", "thesis"}));
  EXPECT_FALSE(EdgeDetectorFromName("canny"));
}

// BodyMask covers every pixel the rendered robot changes inside the mirror disc, and not much more.
TEST(BodyMask, CoversTheRenderedBody) {
  const testing::CalibratedRig& cal = Calibrated();
  const Perception perception(cal.lower_table, cal.rig, BodyBox{}, PerceptionOptions{});
  const cv::Mat& mask = perception.vehicle_mask();
  const camera::Rig true_rig{camera::RigOptions{}};
  sim::RenderOptions ro;
  ro.noise = false;
  ro.auto_exposure = false;  // with and without the robot at one exposure: only the robot differs
  const sim::Renderer with_robot(sim::IdealHardware(), ro);
  ro.robot.visible = false;
  const sim::Renderer without_robot(sim::IdealHardware(), ro);
  const cv::Mat& disc = with_robot.MirrorMask(camera::CameraId::kLower);
  for (const SurveyPose& sp : {kPoses[0], kPoses[5]}) {
    sim::Room room = sp.room();
    const geometry::Pose2 pose = testing::PoseWithMastAt(true_rig.options().l_bias_cm, sp.mast, sp.heading_deg * kDeg);
    cv::Mat with, without, diff;
    cv::cvtColor(with_robot.Render(room, pose).lower, with, cv::COLOR_BGR2GRAY);
    cv::cvtColor(without_robot.Render(room, pose).lower, without, cv::COLOR_BGR2GRAY);
    cv::absdiff(with, without, diff);
    const cv::Mat differs = (diff > 2) & disc;
    const cv::Mat outside = differs & (mask == 0);
    const int differing = cv::countNonZero(differs), uncovered = cv::countNonZero(outside);
    const int masked = cv::countNonZero(mask & disc);
    std::printf("%s: %d pixels show the robot, %d of them outside the mask; mask %d pixels (%.2fx)\n",
                room.name.c_str(), differing, uncovered, masked, static_cast<double>(masked) / differing);
    ASSERT_GT(differing, 1000);
    EXPECT_EQ(uncovered, 0) << room.name;
    EXPECT_LT(masked, 1.5 * differing) << room.name;
  }
}

// SeesFloorAt agrees with the mask: the body hides the floor within about 51 cm sideways, 49 cm
// ahead and farther towards its corners (the box's corner is 29 cm from V), and nothing beyond
// the scanned annulus counts.
TEST(Perception, SeesTheFloorWhereTheBodyDoesNotHideIt) {
  const testing::CalibratedRig& cal = Calibrated();
  const Perception perception(cal.lower_table, cal.rig, BodyBox{}, PerceptionOptions{});
  EXPECT_TRUE(perception.SeesFloorAt(Vector2d(-65, 0), 5.0));   // beside, on the left
  EXPECT_TRUE(perception.SeesFloorAt(Vector2d(65, 0), 5.0));
  EXPECT_FALSE(perception.SeesFloorAt(Vector2d(-45, 0), 0.0));  // under the body's side
  EXPECT_FALSE(perception.SeesFloorAt(Vector2d(-56, 0), 10.0)); // visible, but not 10 cm nearer
  EXPECT_TRUE(perception.SeesFloorAt(Vector2d(0, 70), 5.0));    // ahead
  EXPECT_FALSE(perception.SeesFloorAt(Vector2d(0, 35), 0.0));
  EXPECT_FALSE(perception.SeesFloorAt(Vector2d(-45, 45), 0.0)); // 64 cm off, towards a corner
  EXPECT_TRUE(perception.SeesFloorAt(Vector2d(-70, 70), 5.0));
  EXPECT_FALSE(perception.SeesFloorAt(Vector2d(0, 900), 5.0));  // beyond max_range_cm
}

}  // namespace
}  // namespace omnihouse::navigation
