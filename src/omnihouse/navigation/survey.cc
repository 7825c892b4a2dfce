// SPDX-License-Identifier: MIT
#include "omnihouse/navigation/survey.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <span>
#include <utility>

#include "omnihouse/geometry/frames.h"

namespace omnihouse::navigation {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kDeg = std::numbers::pi / 180.0;
// S_L' keeps the left wall's points within this distance of its fitted line (cm): several times
// the floor points' noise near the robot (RMS about 1 cm), far below a corner's neighbour's offset.
constexpr double kMaxLeftWallResidualCm = 5.0;
// Two remembered points this near each other, from different scans, are one thing seen twice (cm).
constexpr double kSeenTwiceCm = 10.0;
// Or seen once as a line (NearestSeenAhead): a wall's or a leaf's foot runs on, a speck does not.
// Its points lie about a degree of azimuth apart, 1-2 cm at the ranges the body lets the camera see.
constexpr int kSeenAsLinePoints = 6;
constexpr double kSeenAsLineCm = 15.0;
constexpr double kSeenAsLineSpanCm = 8.0;
// Landmarks (UpdateLandmarks): a boundary point this near one is seen there again (cm); this many
// scans, each taken this far from the last one counted (cm), establish it; one not yet established
// is dropped after this many cycles unseen.
constexpr double kLandmarkRadiusCm = 5.0;
constexpr int kLandmarkScans = 3;
constexpr double kLandmarkBaselineCm = 10.0;
constexpr int kLandmarkPendingCycles = 6;
// A point turned at is checked for where the body's mask leaves this much floor before it (cm):
// the floor detector needs a stretch of floor before the boundary it finds.
constexpr double kSeenFromMaskCm = 5.0;
// Points this near a phantom are its own (cm): one growth step of a detour's box.
constexpr double kPhantomRadiusCm = 20.0;
// Phantoms are forgotten after this many cycles (the robot has passed them; a reflection moves on).
constexpr int kPhantomCycles = 20;
// Points this near a floor mark are its own (cm): the floor's edges found again from nearby.
constexpr double kFloorMarkRadiusCm = 4.0;
// One scan's point, as two of the survey's memories hold it (the same GCS place, rounding apart).
constexpr double kSamePointCm = 0.5;
// Back on wall 0 (BackOnFirstWall): its line within this (cm; the wall's fit and the drift over a
// loop, well under a jog's depth) and this angle (degrees), the robot's heading within the other
// (it may be steering back to the wall), at most this far past the start (cm).
constexpr double kFirstWallCm = 15.0;
constexpr double kFirstWallDeg = 10.0;
constexpr double kFirstWallHeadingDeg = 30.0;
constexpr double kFirstWallPastCm = 200.0;
// ... and wall 0's line is fitted to this many of its points or more; with fewer, the start's wall
// stood too near to see (BackBesideHiddenStartWall).
constexpr size_t kMinFirstWallPoints = 10;
// What lies this far (cm) inside the body's outline along its path was driven through (DrivenThrough):
// more than the corrected poses drift between neighbouring stops.
constexpr double kDrivenThroughMarginCm = 5.0;
// The nearest floor beside the mast is looked for this far out (cm): no body hides more.
constexpr double kMaxHiddenReachCm = 150.0;

// What a scan confirmed ahead is kept (SurveyState::confirmed_ahead_gcs): the corridor's points
// within this of D_F (cm), while within this range of the mast (cm).
constexpr double kKeptAheadDepthCm = 5.0;
constexpr double kKeptAheadRangeCm = 250.0;

// A loop closes only when every wall between its first and last stretch got this many points:
// in the closed loops of the varied and plain suites (fourteenth session) each had 30 or more.
constexpr int kMinLoopWallPoints = 10;
// ... and only once it has driven this far (cm): four right turns on the spot in a corner add up to
// a whole turn at the start too (the robot's path round the smallest room it can survey, 75 cm
// from every wall, is longer).
constexpr double kMinLoopDistanceCm = 150.0;

// Whether the 90-degree turns add up to a whole turn round the room (either way).
bool Looped(double net_turn_rad) { return std::abs(net_turn_rad) >= kTwoPi - 0.1; }

// Whether any of `points` lies within radius_cm of p.
bool NearAny(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& p, double radius_cm) {
  return std::any_of(points.begin(), points.end(), [&](const Eigen::Vector2d& q) { return (p - q).norm() <= radius_cm; });
}

// How many of the scans' points lie within radius_cm of `axle` (GCS).
int PointsNear(const std::vector<std::vector<Eigen::Vector2d>>& scans, const Eigen::Vector2d& axle, double radius_cm) {
  int n = 0;
  for (const std::vector<Eigen::Vector2d>& scan : scans)
    for (const Eigen::Vector2d& p : scan) n += (p - axle).norm() <= radius_cm;
  return n;
}

// A remembered point a later scan sees through is forgotten: its line of sight, and the lines either
// side, each end this much or more beyond it (cm), and it lies where that scan sees the floor.
constexpr double kSeenThroughCm = 15.0;

// Whether p (CCS_local) lies in the corridor ahead the body sweeps, nearer than ahead_cm.
bool InCorridorAhead(const Eigen::Vector2d& p, double corridor_half_width_cm, double ahead_cm) {
  return p.y() > 0 && p.y() < ahead_cm && std::abs(p.x()) <= corridor_half_width_cm;
}

// Whether the scan of `sight`, taken at `pose`, saw the floor past g (GCS): g at least
// visible_from_cm from the mast, where the body does not hide it, and its lines reach beyond it.
bool SeenPast(const SightLines& sight, const Eigen::Vector2d& g, const geometry::Pose2& pose, double l_bias_cm,
              double visible_from_cm) {
  const Eigen::Vector2d q = geometry::CcsLocalFromGcs(g, pose, l_bias_cm);
  return q.norm() >= visible_from_cm && sight.SawFloorThrough(q);
}

// Lines that start on the mopboard (Perception's hidden feet, CCS_local) this many or more, straight
// ahead or beside on the left, show a wall there nearer than the body lets the camera see.
constexpr int kMinHiddenFeet = 3;
// "Beside": within this distance along Y_local of the mast; "straight ahead": within this of the
// path's centre line (cm). A hidden foot is where its line leaves the mask, not where the wall is:
// off to the side of the path, the wall hiding it may lie beside the corridor, not in it.
constexpr double kBesideCm = 30.0;
constexpr double kStraightAheadCm = 10.0;

// What the hidden feet tell the navigation: a wall straight ahead is nearer than the nearest of
// them (D_F at most that), one beside on the left is too near to follow by its foot.
void ApplyHiddenFeet(const std::vector<Eigen::Vector2d>& feet, Surroundings& s) {
  int ahead = 0, left = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : feet) {
    if (p.y() > 0 && std::abs(p.x()) <= kStraightAheadCm) ++ahead, nearest = std::min(nearest, p.y());
    if (p.x() < 0 && std::abs(p.y()) <= kBesideCm) ++left;
  }
  if (ahead >= kMinHiddenFeet) {
    s.distances.front = std::min(s.distances.front.value_or(nearest), nearest);
    s.front_any = std::min(s.front_any.value_or(nearest), nearest);
  }
  s.hidden_wall_left = left >= kMinHiddenFeet;
}

}  // namespace

double NearestSeenAhead(std::span<const std::vector<Eigen::Vector2d>> scans, const geometry::Pose2& pose,
                        double l_bias_cm, double corridor_half_width_cm, double ahead_cm) {
  std::vector<std::pair<size_t, Eigen::Vector2d>> ahead;  // (scan, point in CCS_local)
  for (size_t k = 0; k < scans.size(); ++k)
    for (const Eigen::Vector2d& g : scans[k]) {
      const Eigen::Vector2d p = geometry::CcsLocalFromGcs(g, pose, l_bias_cm);
      if (InCorridorAhead(p, corridor_half_width_cm, ahead_cm)) ahead.emplace_back(k, p);
    }
  // Of one scan, a line through p: kSeenAsLinePoints of its points within kSeenAsLineCm of p, the
  // farthest two of them kSeenAsLineSpanCm or more apart. Taken where p lies, not only ahead:
  // the line may run on out of the corridor.
  auto on_a_line = [&](size_t k, const Eigen::Vector2d& p) {
    std::vector<Eigen::Vector2d> near;
    for (const Eigen::Vector2d& g : scans[k]) {
      const Eigen::Vector2d q = geometry::CcsLocalFromGcs(g, pose, l_bias_cm);
      if ((q - p).norm() <= kSeenAsLineCm) near.push_back(q);
    }
    if (static_cast<int>(near.size()) < kSeenAsLinePoints) return false;
    double span = 0.0;
    for (const Eigen::Vector2d& a : near)
      for (const Eigen::Vector2d& b : near) span = std::max(span, (a - b).norm());
    return span >= kSeenAsLineSpanCm;
  };
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& [k, p] : ahead) {
    if (p.y() >= nearest) continue;
    bool twice = false;
    for (const auto& [j, q] : ahead)
      if (j != k && (q - p).norm() <= kSeenTwiceCm) {
        twice = true;
        break;
      }
    if (twice || on_a_line(k, p)) nearest = p.y();
  }
  return nearest;
}

bool Established(const Landmark& landmark) { return landmark.scans >= kLandmarkScans; }

void UpdateLandmarks(std::vector<Landmark>& landmarks, const std::vector<Eigen::Vector2d>& points_gcs,
                     const Eigen::Vector2d& origin_gcs, int cycle) {
  const size_t before = landmarks.size();
  for (const Eigen::Vector2d& p : points_gcs) {
    Landmark* nearest = nullptr;
    double best = kLandmarkRadiusCm;
    for (size_t k = 0; k < before; ++k) {
      const double d = (landmarks[k].gcs - p).norm();
      if (d <= best) best = d, nearest = &landmarks[k];
    }
    if (!nearest) {
      landmarks.push_back({p, origin_gcs, 1, cycle});
      continue;
    }
    if (nearest->last_cycle == cycle) continue;  // counted for this scan already
    if ((nearest->last_origin - origin_gcs).norm() >= kLandmarkBaselineCm) {
      ++nearest->scans;
      nearest->last_origin = origin_gcs;
    }
    nearest->last_cycle = cycle;
  }
  std::erase_if(landmarks, [&](const Landmark& l) { return !Established(l) && cycle - l.last_cycle > kLandmarkPendingCycles; });
}

void ForgetLandmarksSeenThrough(std::vector<Landmark>& landmarks, const SightLines& now, const geometry::Pose2& pose,
                                double l_bias_cm, double visible_from_cm) {
  std::erase_if(landmarks,
                [&](const Landmark& l) { return Established(l) && SeenPast(now, l.gcs, pose, l_bias_cm, visible_from_cm); });
}

double NearestLandmarkAhead(const std::vector<Landmark>& landmarks, const geometry::Pose2& pose, double l_bias_cm,
                            double corridor_half_width_cm, double ahead_cm) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const Landmark& l : landmarks) {
    if (!Established(l)) continue;
    const Eigen::Vector2d p = geometry::CcsLocalFromGcs(l.gcs, pose, l_bias_cm);
    if (InCorridorAhead(p, corridor_half_width_cm, ahead_cm)) nearest = std::min(nearest, p.y());
  }
  return nearest;
}

std::string SurveyOptions::Check() const {
  if (std::string e = following.Check(); !e.empty()) return "following: " + e;
  if (std::string e = odometer.wheels.Check(); !e.empty()) return "odometer: " + e;
  if (std::string e = detour.Check(); !e.empty()) return "detour: " + e;
  if (std::string e = parallax.Check(); !e.empty()) return "parallax: " + e;
  if (std::string e = floor_parallax.Check(); !e.empty()) return "floor_parallax: " + e;
  if (capture_retries < 0) return "capture_retries must be >= 0";
  if (max_cycles < 1) return "max_cycles must be >= 1";
  if (manhattan_min_points < 2 || !(manhattan_max_deg > 0))
    return "need manhattan_min_points >= 2 and manhattan_max_deg > 0";
  if (!(return_tolerance_cm > 0)) return "return_tolerance_cm must be > 0";
  if (!(turn_clearance_cm > 0) || turn_blocking_points < 1 || recent_scans < 1 || !(hidden_ahead_cm >= 0) ||
      !(min_remembered_range_cm >= 0))
    return "need turn_clearance_cm > 0, turn_blocking_points >= 1, recent_scans >= 1, hidden_ahead_cm >= 0, "
           "min_remembered_range_cm >= 0";
  if (!(looping_radius_cm > 0 && looping_heading_deg > 0 && looping_recent_cycles >= 0 && looping_visits >= 1))
    return "need looping_radius_cm > 0, looping_heading_deg > 0, looping_recent_cycles >= 0, looping_visits >= 1";
  return "";
}

SurveyLoop::SurveyLoop(const Perception& perception, const SurveyOptions& options)
    : perception_(perception), options_(options) {
  state_.wall_data.emplace_back();
  state_.wall_data_origins.emplace_back();
}

void SurveyLoop::ApplyRangeScale(double scale, bool forget_unplaced) {
  const double f = scale / state_.range_scale;
  auto about = [f](Eigen::Vector2d& p, const Eigen::Vector2d& origin) { p = origin + f * (p - origin); };
  for (size_t w = 0; w < state_.wall_data.size(); ++w)
    for (size_t j = 0; j < state_.wall_data[w].size(); ++j) about(state_.wall_data[w][j], state_.wall_data_origins[w][j]);
  if (state_.turned_at && !state_.recent_origins_gcs.empty())
    for (Eigen::Vector2d& p : state_.turned_at->points_gcs) about(p, state_.recent_origins_gcs.back());
  if (forget_unplaced) {
    // Not rescaled: what lies on the floor itself (a glint, a door's foot) would be brought nearer
    // than it is, and two scans' specks of one glint under the robot.
    state_.recent_scans_gcs.clear();
    state_.recent_mirror_images_gcs.clear();
    state_.recent_origins_gcs.clear();
    state_.confirmed_ahead_gcs.clear();
    state_.phantoms.clear();
    state_.floor_marks.clear();
    state_.last_sight.reset();
  } else {
    for (size_t k = 0; k < state_.recent_scans_gcs.size(); ++k) {
      for (Eigen::Vector2d& p : state_.recent_scans_gcs[k]) about(p, state_.recent_origins_gcs[k]);
      for (Eigen::Vector2d& p : state_.recent_mirror_images_gcs[k]) about(p, state_.recent_origins_gcs[k]);
    }
  }
  state_.landmarks.clear();  // placed at the old scale about origins no longer known: seen anew
  state_.range_scale = scale;
}

void SurveyLoop::CorrectHeading(double wall_direction_local_rad) {
  // The wall's direction in the GCS (CCS_local's axes are the VCS's).
  const double gcs = state_.pose.rotation_rad + wall_direction_local_rad;
  if (!state_.manhattan_reference_rad) {
    state_.manhattan_reference_rad = geometry::NormalizeQuarterTurn(gcs);
    return;
  }
  const double error = geometry::NormalizeQuarterTurn(gcs - *state_.manhattan_reference_rad);
  if (std::abs(error) > options_.manhattan_max_deg * kDeg) return;
  state_.pose.rotation_rad = geometry::NormalizeAngle(state_.pose.rotation_rad - error);
}

CycleRecord SurveyLoop::Step(robot::Vehicle& vehicle, robot::OmniCameraPair& cameras, robot::ImagePair* images) {
  CycleRecord r;
  r.cycle = state_.cycle;
  r.wall_index = state_.wall_index;
  r.pose = state_.pose;
  r.odometry = state_.odometry;
  *images = robot::ImagePair{};
  if (done()) return r;
  ++state_.cycle;

  // Step 3.1: the image pair; a lost frame is taken again, never replaced by an old one.
  std::optional<robot::ImagePair> pair;
  for (int attempt = 0; attempt <= options_.capture_retries && !pair; ++attempt) {
    pair = cameras.Capture();
    if (!pair) ++r.capture_failures;
  }
  if (!pair) {
    r.stop = state_.stop = StopReason::kCaptureFailed;
    return r;
  }
  *images = *pair;
  r.timestamp_s = pair->timestamp_s;

  // Steps 3.2-3.4: edge points, their floor positions, the walls around.
  std::vector<Eigen::Vector2d> hidden_feet, clear_ends;
  r.points = perception_.LocateLocal(pair->lower, &hidden_feet, &clear_ends);
  const double l_bias = perception_.rig().options().l_bias_cm;
  // The boundary's height by parallax (navigation/boundary_parallax.h): the wall ahead's apparent
  // approach over the move since the last capture, on the raw ranges (as located on the floor).
  std::vector<Eigen::Vector2d> raw;
  raw.reserve(r.points.size());
  for (const FloorPoint& p : r.points) raw.push_back(p.p_in_local);
  // This capture's CCS_local in the GCS (the pose as it stands until the heading's reset below), for
  // the raw points and the placed alike.
  const geometry::Pose2 gcs_from_capture = geometry::GcsFromCcsLocalTransform(state_.pose, l_bias);
  if (options_.parallax.enabled) {
    const BoundaryParallaxOptions& o = options_.parallax;
    const std::optional<SegmentSeen> ahead = WallAhead(raw, options_.following.segments, o);
    if (ahead && state_.wall_ahead_raw)
      if (std::optional<double> k = ParallaxRatio(*state_.wall_ahead_raw, ahead->line,
                                                  state_.wall_ahead_gcs_from_local.Inverse() * gcs_from_capture, o)) {
        r.parallax_ratio = k;
        state_.parallax_ratios.push_back(*k);
        if (std::abs(state_.wall_ahead_raw->c) <= o.near_range_cm) state_.near_parallax_ratios.push_back(*k);
        // That wall, where it truly is, and whether its foot or its mopboard's top was seen.
        const bool on_floor = std::abs(*k - 1.0) <= o.floor_band;
        if (on_floor || (*k >= o.min_ratio && *k <= o.max_ratio)) {
          const double f = on_floor ? 1.0 : state_.known_scale != 1.0 ? state_.known_scale : 1.0 / *k;
          state_.boundary_walls.push_back({gcs_from_capture(f * ahead->a), gcs_from_capture(f * ahead->b), on_floor});
        }
      }
    state_.wall_ahead_raw = ahead ? std::optional<geometry::Line2>(ahead->line) : std::nullopt;
    state_.wall_ahead_gcs_from_local = gcs_from_capture;
    // The default for what no wall driven at speaks for: the top while k is established (refined
    // with every measurement), the floor again once the walls whose foot was seen outnumber the
    // others. The memory is scaled when k is first found (and what cannot be placed again
    // forgotten), and refined with it while the top is the default.
    if (r.parallax_ratio) {
      std::optional<double> k = EstablishedRatio(state_.near_parallax_ratios, o);
      if (!k) k = EstablishedRatio(state_.parallax_ratios, o);
      if (k && (state_.known_scale == 1.0 || state_.range_scale != 1.0)) ApplyRangeScale(1.0 / *k, state_.known_scale == 1.0);
      else if (k) state_.range_scale = 1.0 / *k;
      else state_.range_scale = 1.0;
      if (k) state_.known_scale = 1.0 / *k;
    }
  }
  r.range_scale = state_.range_scale;
  if (state_.known_scale != 1.0) {
    // The default, but for a wall measured the other way, and then for what lies on the floor in
    // a wall's plane (a door's foot).
    const std::vector<Shown> shown = WhatTheWallsShow(raw, state_.known_scale, gcs_from_capture, state_.boundary_walls,
                                                      options_.following.segments);
    std::vector<Eigen::Vector2d> placed = raw;
    for (size_t i = 0; i < placed.size(); ++i)
      placed[i] *= shown[i] == Shown::kFloor ? 1.0 : shown[i] == Shown::kTop ? state_.known_scale : state_.range_scale;
    const std::vector<char> floor_level = FloorLevelInAWallsPlane(placed, raw, options_.following.segments);
    for (size_t i = 0; i < r.points.size(); ++i) r.points[i].p_in_local = floor_level[i] ? raw[i] : placed[i];
  }
  // The points the navigation uses (CCS_local; nav[i] is local[i]'s index into r.points): not those
  // at a phantom found earlier.
  std::erase_if(state_.phantoms, [&](const SurveyState::Phantom& p) { return p.until_cycle < state_.cycle; });
  auto in_local = [&](const std::vector<SurveyState::Phantom>& list) {
    std::vector<Eigen::Vector2d> local;
    for (const SurveyState::Phantom& p : list) local.push_back(geometry::CcsLocalFromGcs(p.gcs, state_.pose, l_bias));
    return local;
  };
  const std::vector<Eigen::Vector2d> phantoms_local = in_local(state_.phantoms);
  // What lies on the floor ahead (navigation/floor_parallax.h), tested against the last capture
  // when the robot came straight from it; marked, and what memory holds there forgotten.
  std::erase_if(state_.floor_marks, [&](const SurveyState::Phantom& p) { return p.until_cycle < state_.cycle; });
  if (const FloorParallaxOptions& o = options_.floor_parallax; o.enabled && state_.last_lower_straight) {
    const geometry::Pose2 before_from_now = state_.last_lower_gcs_from_local.Inverse() * gcs_from_capture;
    if (before_from_now.translation.norm() >= o.min_baseline_cm) {
      std::vector<Beyond> verdicts(raw.size(), Beyond::kUnknown);
      for (size_t i = 0; i < raw.size(); ++i) {
        const Eigen::Vector2d& q = raw[i];
        if (q.y() > 0.0 && std::abs(q.x()) <= o.max_side_cm && q.norm() <= o.max_range_cm)
          verdicts[i] = WhatLiesBeyond(perception_, pair->lower, state_.last_lower, before_from_now, q, o).verdict;
      }
      const std::vector<char> on_floor = FloorRuns(raw, verdicts, o);
      std::vector<Eigen::Vector2d> marked;
      for (size_t i = 0; i < raw.size(); ++i)
        if (on_floor[i]) {
          r.floor_edge_points.push_back(static_cast<int>(i));
          marked.push_back(gcs_from_capture(r.points[i].p_in_local));
          state_.floor_marks.push_back({marked.back(), state_.cycle + kPhantomCycles});
        }
      ForgetRemembered([&](const Eigen::Vector2d& g) { return NearAny(marked, g, kFloorMarkRadiusCm); });
    }
  }
  // This scan's points at a mark (its own marks among them) are no obstacle.
  const std::vector<Eigen::Vector2d> marks_local = in_local(state_.floor_marks);
  std::vector<Eigen::Vector2d> local;
  std::vector<int> nav;
  local.reserve(r.points.size());
  nav.reserve(r.points.size());
  // Nor those where the body has driven (a lamp's shadow met again, a reflection on the path); and
  // what the scans, the landmarks and the confirmation ahead remember there is forgotten.
  if (state_.cycle == 1) {
    state_.start_pose = state_.pose;
    double& reach = state_.start_hidden_reach_cm;
    while (reach < kMaxHiddenReachCm && !perception_.SeesFloorAt(Eigen::Vector2d(-reach, 0.0), 0.0)) reach += 1.0;
  }
  const BodyBox& body = perception_.body();
  auto driven_through = [&](const Eigen::Vector2d& g) {
    return DrivenThrough(state_.start_pose, state_.path, body, g, kDrivenThroughMarginCm);
  };
  for (size_t i = 0; i < r.points.size(); ++i) {
    const Eigen::Vector2d& p = r.points[i].p_in_local;
    if (NearAny(phantoms_local, p, kPhantomRadiusCm) || NearAny(marks_local, p, kFloorMarkRadiusCm) ||
        driven_through(gcs_from_capture(p)))
      continue;
    local.push_back(p);
    nav.push_back(static_cast<int>(i));
  }
  ForgetRemembered(driven_through);
  const WallFollowingOptions& f = options_.following;
  // The room's axes in CCS_local, once the first wall has set them.
  std::optional<double> axes_local;
  if (options_.manhattan_heading && state_.manhattan_reference_rad)
    axes_local = *state_.manhattan_reference_rad - state_.pose.rotation_rad;
  // This scan's sight lines: its points and its lines' clear ends. What the recent scans saw that
  // it sees through was not there (a shadow's edge, a glint).
  std::vector<Eigen::Vector2d> sight_points = local;
  sight_points.insert(sight_points.end(), clear_ends.begin(), clear_ends.end());
  SightLines sight(sight_points);
  ForgetSeenThrough(state_.recent_scans_gcs, sight, state_.pose, l_bias, options_.hidden_ahead_cm);
  // The last scan's points, placed in this one's CCS_local, confirm what lies ahead.
  std::vector<Eigen::Vector2d> previous;
  if (!state_.recent_scans_gcs.empty())
    for (const Eigen::Vector2d& g : state_.recent_scans_gcs.back()) previous.push_back(geometry::CcsLocalFromGcs(g, state_.pose, l_bias));
  // The latest scan taken far enough away tells what moved with the robot (a nearer one cannot).
  const Eigen::Vector2d& origin_gcs = gcs_from_capture.translation;
  std::optional<size_t> far_scan;
  for (size_t k = state_.recent_origins_gcs.size(); k-- > 0 && !far_scan;)
    if ((state_.recent_origins_gcs[k] - origin_gcs).norm() >= kParallaxBaselineCm) far_scan = k;
  std::optional<EarlierScan> parallax;
  if (far_scan) {
    parallax.emplace();
    for (const auto* set : {&state_.recent_scans_gcs[*far_scan], &state_.recent_mirror_images_gcs[*far_scan]})
      for (const Eigen::Vector2d& g : *set) parallax->points_in_local.push_back(geometry::CcsLocalFromGcs(g, state_.pose, l_bias));
    parallax->origin_in_local = geometry::CcsLocalFromGcs(state_.recent_origins_gcs[*far_scan], state_.pose, l_bias);
  }
  // What the last scan saw the floor beyond (where its camera saw the floor) is no obstacle unless
  // confirmed: a speck that one view of the floor took for an edge.
  std::function<bool(const Eigen::Vector2d&)> seen_through_before;
  if (state_.last_sight) {
    const geometry::Pose2 last_from_now =
        geometry::GcsFromCcsLocalTransform(state_.last_sight_pose, l_bias).Inverse() * gcs_from_capture;
    seen_through_before = [&, last_from_now](const Eigen::Vector2d& p) {
      const Eigen::Vector2d q = last_from_now(p);
      return perception_.SeesFloorAt(q, kSeenFromMaskCm) && state_.last_sight->SawFloorThrough(q);
    };
  }
  Surroundings around = Survey(local, f, axes_local, state_.recent_scans_gcs.empty() ? nullptr : &previous,
                               parallax ? &*parallax : nullptr, seen_through_before);
  state_.last_sight = std::move(sight);
  // A landmark this scan sees the floor beyond, to a boundary or to the line's end, was not there.
  ForgetLandmarksSeenThrough(state_.landmarks, *state_.last_sight, state_.pose, l_bias, options_.hidden_ahead_cm);
  ApplyHiddenFeet(hidden_feet, around);
  // This scan's mirror images and specks the last one saw through (indices into local).
  std::vector<char> moved(local.size(), 0), seen_through(local.size(), 0);
  for (const int i : around.moved_points) moved[static_cast<size_t>(i)] = 1;
  for (const int i : around.seen_through_points) seen_through[static_cast<size_t>(i)] = 1;
  // Mirror images that scan saw are no obstacle to remember either, nor to hold D_F.
  if (far_scan && !around.moved_previous.empty()) {
    std::vector<Eigen::Vector2d>& points = state_.recent_scans_gcs[*far_scan];
    std::vector<char> drop(points.size(), 0);
    for (const int j : around.moved_previous)
      if (static_cast<size_t>(j) < points.size()) drop[static_cast<size_t>(j)] = 1;
    std::vector<Eigen::Vector2d> kept, dropped;
    for (size_t j = 0; j < points.size(); ++j) (drop[j] ? dropped : kept).push_back(points[j]);
    points = std::move(kept);
    std::erase_if(state_.confirmed_ahead_gcs, [&](const Eigen::Vector2d& g) { return NearAny(dropped, g, kSamePointCm); });
  }
  // What a scan confirmed ahead (D_F's points) stands until a later scan sees the floor beyond it,
  // or the robot has passed it: a leaf seen 106 cm ahead need not show from 30 cm nearer.
  {
    const geometry::Pose2& to_gcs = gcs_from_capture;
    auto seen_through_now = [&](const Eigen::Vector2d& p) {
      return perception_.SeesFloorAt(p, kSeenFromMaskCm) && state_.last_sight->SawFloorThrough(p);
    };
    std::vector<Eigen::Vector2d> confirmable;
    for (size_t i = 0; i < local.size(); ++i)
      if (!moved[i] && !seen_through[i]) confirmable.push_back(local[i]);
    state_.confirmed_ahead_gcs =
        KeepWhatWasConfirmedAhead(state_.confirmed_ahead_gcs, to_gcs, seen_through_now, f.corridor_half_width_cm, confirmable, around);
  }
  r.distances = around.distances;
  // Not from a far wall: its direction is the least sure, and the first one sets the axes.
  if (options_.manhattan_heading && around.left && !around.left->far && around.distances.left) {
    int n = 0;
    for (const int k : around.left->segments) n += around.segments[k].size();
    if (n >= options_.manhattan_min_points) CorrectHeading(around.left->direction_deg * kDeg);
  }
  r.pose = state_.pose;
  state_.last_sight_pose = state_.pose;  // as this scan's points are placed
  perception_.PlaceInGcs(r.points, state_.pose);  // Alg. 4.2 Step 4 with the pose as settled
  const geometry::Pose2 gcs_from_local = geometry::GcsFromCcsLocalTransform(state_.pose, l_bias);
  // Kept for the cycles after, not those nearer than the body lets the camera see the floor (its
  // mask's edge): seen from another heading they would lie ahead.
  // Mirror images apart: no obstacle, only compared with later scans (they move on with the robot).
  std::vector<Eigen::Vector2d>& scan = state_.recent_scans_gcs.emplace_back();
  std::vector<Eigen::Vector2d>& mirrored = state_.recent_mirror_images_gcs.emplace_back();
  state_.recent_origins_gcs.push_back(gcs_from_local.translation);
  // The landmarks take the specks the last scan saw through too: a door's leaf open square to the
  // robot shows as a few points, and three scans from apart seeing them at one place is no speck.
  std::vector<Eigen::Vector2d> for_landmarks;
  for (size_t i = 0; i < local.size(); ++i) {
    const FloorPoint& p = r.points[static_cast<size_t>(nav[i])];
    if (moved[i]) {
      mirrored.push_back(p.p_in_gcs);
    } else if (p.p_in_local.norm() >= options_.min_remembered_range_cm) {
      for_landmarks.push_back(p.p_in_gcs);
      if (!seen_through[i]) scan.push_back(p.p_in_gcs);
    }
  }
  UpdateLandmarks(state_.landmarks, for_landmarks, gcs_from_local.translation, state_.cycle);
  if (static_cast<int>(state_.recent_scans_gcs.size()) > options_.recent_scans) {
    state_.recent_scans_gcs.erase(state_.recent_scans_gcs.begin());
    state_.recent_mirror_images_gcs.erase(state_.recent_mirror_images_gcs.begin());
    state_.recent_origins_gcs.erase(state_.recent_origins_gcs.begin());
  }

  // A detour under way: its move this cycle. One that cannot get out from the wall was no detour:
  // the turn that began it was Alg. 4.4's at a corner, and the wall on the left is a new one.
  std::optional<DetourMove> detour_move;
  bool on_detour_wall = false;
  if (state_.detour) {
    on_detour_wall = SeesDetourWall(*state_.detour, around, gcs_from_local, options_.detour);
    const Detour::Leg leg = state_.detour->leg;
    detour_move = StepDetour(*state_.detour, around, local, gcs_from_local, f, options_.detour);
    if (!detour_move || detour_move->finished) state_.detour.reset();
    if (!detour_move && leg == Detour::Leg::kOut) {
      r.wall_index = ++state_.wall_index;
      state_.wall_data.emplace_back();
      state_.wall_data_origins.emplace_back();
    }
  }

  // Step 3.4.3: S_L' (the left wall's points inside R_L) into WallData_index (not those of a far
  // wall being steered back to: they are measured when it is near; during a detour only those of
  // the wall it left).
  if (around.left && !around.left->far && (!state_.detour || on_detour_wall)) {
    for (const int k : around.left->segments) {
      const WallSegment& w = around.segments[k];
      for (int j = w.begin; j < w.end; ++j) {
        const int i = around.order[j];
        const double az = std::atan2(local[i].y(), local[i].x());
        // A segment's end can hold a point of the next wall round a corner: only points on the line.
        if (InAzimuthRange(az, f.regions.left_from_deg, f.regions.left_to_deg) &&
            std::abs(around.left->line.SignedDistance(local[i])) <= kMaxLeftWallResidualCm)
          r.left_wall_points.push_back(nav[static_cast<size_t>(i)]);
      }
    }
    std::vector<Eigen::Vector2d>& data = state_.wall_data[state_.wall_index];
    for (const int i : r.left_wall_points) data.push_back(r.points[i].p_in_gcs);
    state_.wall_data_origins[state_.wall_index].resize(data.size(), gcs_from_local.translation);
  }
  if (around.distances.left) state_.control.after_left_turn = false;  // the new wall is beside now

  // A boundary measured above the floor but not yet established (BoundaryParallaxOptions): the walls
  // ahead may be that many times nearer than they look, and the robot stops as if they were.
  if (options_.parallax.enabled && state_.known_scale == 1.0)
    if (const std::optional<double> k = ProvisionalRatio(state_.parallax_ratios, options_.parallax)) {
      if (around.distances.front) *around.distances.front /= *k;
      if (around.front_any) *around.front_any /= *k;
    }

  // Step 3.7 (checked before moving): back at the start after the loop closed.
  const Eigen::Vector2d to_start = geometry::VcsFromGcs(Eigen::Vector2d::Zero(), state_.pose);
  const bool looped = Looped(state_.net_turn_rad);
  const bool at_start = std::abs(to_start.x()) <= options_.return_tolerance_cm && to_start.y() <= f.move_dist_fix_cm &&
                        to_start.y() >= -f.move_dist_fix_cm;
  // Or back beside wall 0, level with the start or past it but off to the side: something kept
  // the robot from its start (a phantom turned at by the last corner, a door's leaf there) and
  // it has found wall 0 again. Near enough that Stage 2 uses what it sees of it: the loop closes
  // in the data.
  const bool on_first_wall =
      looped && state_.wall_index > 0 && around.left && !around.left->far && !state_.detour &&
      to_start.y() <= f.move_dist_fix_cm && to_start.y() >= -kFirstWallPastCm &&
      std::abs(geometry::NormalizeAngle(state_.pose.rotation_rad)) <= kFirstWallHeadingDeg * kDeg &&  // the start's: 0
      (BackOnFirstWall(state_.wall_data.front(), *around.left, gcs_from_local, kFirstWallCm, kFirstWallDeg) ||
       (state_.wall_data.front().size() < kMinFirstWallPoints &&
        BackBesideHiddenStartWall(geometry::GcsFromCcsLocalTransform(state_.start_pose, l_bias),
                                  state_.start_hidden_reach_cm, *around.left,
                                  gcs_from_local, kFirstWallCm, kFirstWallDeg)));
  // And every wall between the first and this stretch (which is the first again) was seen: a loop of
  // turns at things that were no corner (a phantom, then nothing on the left, turned at again)
  // adds up to a whole turn near the start without going round the room.
  const bool near_start = looped && (at_start || on_first_wall) && state_.distance_cm >= kMinLoopDistanceCm &&
                          EveryWallBetweenSeen(state_.wall_data, kMinLoopWallPoints);

  // Steps 3.5-3.6: Alg. 4.3 then Alg. 4.4, or the detour's move while one is under way.
  Decision d = detour_move ? detour_move->decision : Decide(around, state_.control, f);
  bool detour_turn = detour_move.has_value();
  // Alg. 4.4 turns right at an obstacle off the axes: a detour round it instead of a new wall.
  if (!detour_move && options_.detour.enabled && axes_local && around.obstacle_ahead && d.turn_rad < 0 &&
      d.forward_cm <= 0.0) {
    state_.detour = StartDetour(around, local, gcs_from_local, *axes_local, f, options_.detour);
    detour_turn = state_.detour.has_value();
  }
  // No wall beside on the left after Alg. 4.4's right turn on the spot (NoWallBesideOnTheLeft):
  // what it turned at was no corner (the wall that stood ahead would be beside now). Not seen
  // again from the same place, though in sight, it was a phantom: the turn is undone and its
  // points are no obstacle. Otherwise it is an obstacle: the detour round it, one cycle late.
  // Either way the turn made no new wall.
  const bool no_near_left = NoWallBesideOnTheLeft(around, d);
  if (no_near_left && !detour_move && options_.detour.enabled && state_.control.turned_right_in_place &&
      state_.turned_at && !around.hidden_wall_left && state_.wall_data.back().empty()) {
    const std::vector<Eigen::Vector2d>& turned_at = state_.turned_at->points_gcs;
    std::vector<Eigen::Vector2d> gcs;
    gcs.reserve(r.points.size());
    for (const FloorPoint& p : r.points) gcs.push_back(p.p_in_gcs);
    auto undo_turn = [&] {
      state_.wall_data.pop_back();
      state_.wall_data_origins.pop_back();
      r.wall_index = --state_.wall_index;
      detour_turn = true;
    };
    const geometry::Pose2 local_from_gcs = gcs_from_local.Inverse();
    auto sees_floor_at = [&](const Eigen::Vector2d& g) {
      return perception_.SeesFloorAt(local_from_gcs(g), kSeenFromMaskCm);
    };
    if (TurnedAtNothing(*state_.turned_at, gcs, kSeenTwiceCm, sees_floor_at)) {
      d = Decision{};
      d.turn_rad = std::numbers::pi / 2;
      undo_turn();
      for (const Eigen::Vector2d& t : turned_at) state_.phantoms.push_back({t, state_.cycle + kPhantomCycles});
      ForgetRemembered([&](const Eigen::Vector2d& g) { return NearAny(turned_at, g, kPhantomRadiusCm); });
    } else if (std::optional<Detour> late = DetourRoundWhatWasTurnedAt(*state_.turned_at, around, gcs, gcs_from_local, f,
                                                                       options_.detour)) {
      detour_move = StepDetour(*late, around, local, gcs_from_local, f, options_.detour);
      if (detour_move && !detour_move->finished) {
        state_.detour = late;
        undo_turn();
        d = detour_move->decision;
      } else {
        detour_move.reset();
      }
    }
  }
  state_.turned_at.reset();
  if (near_start) {
    d = Decision{};
    const double room = RoomAhead(around, f);
    d.forward_cm = std::clamp(std::min(to_start.y(), room), 0.0, f.move_dist_fix_cm);
  }
  if (d.blocked) {
    r.stop = state_.stop = StopReason::kWallLost;
    return r;
  }
  Command& c = r.command;
  if (detour_move) {
    c.adjust_rad = detour_move->adjust_rad;
  } else if (around.hidden_wall_left && !around.distances.left) {
    // Away from the wall too near to see, by the hold's full angle. Once the room's axes are known,
    // that angle off the wall's axis (it lies on one): a robot already turning away from it (the hold
    // steering out to its distance when the wall's foot last showed) goes on so, rather than turn
    // further off each cycle the foot stays hidden. Before, once: from then on straight.
    if (d.forward_cm > 0.0)
      c.adjust_rad = AwayFromHiddenWallRad(state_.pose.rotation_rad, state_.manhattan_reference_rad,
                                           state_.veered_from_hidden_wall, f.hold_max_deg * kDeg);
  } else if (around.left) {
    WallFollowingOptions straight_only = f;
    if (d.forward_cm <= 0.0) straight_only.hold_distance_cm = 0.0;  // the hold steers moves, not turns
    c.adjust_rad = AdjustmentRad(*around.left, straight_only);
  }
  c.forward_cm = d.forward_cm;
  c.turn_rad = d.turn_rad;
  state_.veered_from_hidden_wall = around.hidden_wall_left && !around.distances.left && !detour_move;
  // Where the body hides the floor, what the recent scans saw there: no turn that would sweep it.
  auto crowded = [&](const Eigen::Vector2d& axle) {
    return PointsNear(state_.recent_scans_gcs, axle, options_.turn_clearance_cm) >= options_.turn_blocking_points ||
           std::any_of(state_.landmarks.begin(), state_.landmarks.end(), [&](const Landmark& l) {
             return Established(l) && (l.gcs - axle).norm() <= options_.turn_clearance_cm;
           });
  };
  if (c.adjust_rad != 0.0 && crowded(state_.pose.translation)) c.adjust_rad = 0.0;
  // Nor a move into what two of the earlier scans saw just ahead, or one saw as a line, where the
  // body now hides the floor (a door's leaf met after a turn; a few points seen once are a speck of
  // the floor's texture):
  // the move stops unconfirmed_clearance_cm short of it, and with no move left and no turn the
  // survey stops.
  if (c.forward_cm > 0.0) {
    const std::span<const std::vector<Eigen::Vector2d>> earlier(state_.recent_scans_gcs.data(),
                                                                state_.recent_scans_gcs.size() - 1);  // not this one
    const double allowed =
        std::min(NearestSeenAhead(earlier, state_.pose, l_bias, f.corridor_half_width_cm, options_.hidden_ahead_cm),
                 NearestLandmarkAhead(state_.landmarks, state_.pose, l_bias, f.corridor_half_width_cm,
                                      options_.hidden_ahead_cm)) -
        f.unconfirmed_clearance_cm;
    if (allowed < c.forward_cm) {
      c.forward_cm = allowed >= 1.0 ? allowed : 0.0;
      if (c.forward_cm == 0.0 && c.turn_rad == 0.0) {
        r.command = Command{};
        r.stop = state_.stop = StopReason::kBlocked;
        return r;
      }
    }
  }
  if (c.turn_rad != 0.0 && crowded(geometry::AdvanceVehicle(state_.pose, c.forward_cm, 0.0, 0.0).translation)) {
    r.command = Command{};
    r.stop = state_.stop = StopReason::kBlocked;
    return r;
  }

  // Act, counting what the encoders measured in each part of the command.
  auto measure = [&](auto&& motion, std::int64_t* left, std::int64_t* right) {
    const robot::WheelTicks before = vehicle.Odometry();
    r.bumped = motion().bumped;
    const robot::WheelTicks moved = vehicle.Odometry() - before;
    *left = moved.left;
    *right = moved.right;
  };
  // After a contact the rest of the command is not executed, and the record says so (a replay
  // must issue exactly what the robot did).
  odometry::CycleTicks& t = r.ticks;
  if (c.adjust_rad != 0.0) measure([&] { return vehicle.Turn(c.adjust_rad); }, &t.adjust_left, &t.adjust_right);
  if (r.bumped) c.forward_cm = 0.0;
  if (c.forward_cm > 0.0) {
    measure([&] { return vehicle.MoveForward(c.forward_cm); }, &t.forward_left, &t.forward_right);
    state_.distance_cm += c.forward_cm;
  }
  if (r.bumped) c.turn_rad = 0.0;
  if (c.turn_rad != 0.0) {
    measure([&] { return vehicle.Turn(c.turn_rad); }, &t.turn_left, &t.turn_right);
    state_.net_turn_rad += c.turn_rad;
    if (!detour_turn) {  // a detour's turns go round an obstacle: the same wall after them
      ++state_.wall_index;
      state_.wall_data.emplace_back();
      state_.wall_data_origins.emplace_back();
      state_.control.after_left_turn = c.turn_rad > 0;
    }
  }
  state_.control.turned_right_in_place = !detour_turn && c.turn_rad < 0 && c.forward_cm <= 0.0;
  // Before the first wall has set the room's axes (a turn in the first scans), the left wall's
  // direction as this scan saw it stands in for them (WhatWasTurnedAt needs a left wall).
  if (state_.control.turned_right_in_place && !r.bumped && options_.detour.enabled && around.left)
    state_.turned_at = WhatWasTurnedAt(around, local, gcs_from_local,
                                       axes_local.value_or(around.left->direction_deg * kDeg), f, options_.detour);
  // The corrected pose (3.35)-(3.36) from the measured motion, as Stage 2 computes it.
  const odometry::CycleMotion motion = odometry::CorrectedCycleMotion(t, options_.odometer);
  state_.pose = state_.pose * motion.relative;
  if (c.turn_rad != 0.0 || r.bumped) state_.wall_ahead_raw.reset();  // another wall ahead after a turn
  state_.odometry = state_.odometry * motion.measured;

  const bool closing = ClosingOnStart(state_.pose, state_.net_turn_rad, options_);
  if (r.bumped) state_.stop = StopReason::kCollision;
  else if (near_start) state_.stop = StopReason::kBackAtStart;
  else if (state_.cycle >= options_.max_cycles || std::abs(state_.net_turn_rad) > 2 * kTwoPi)
    state_.stop = StopReason::kCycleLimit;
  else if (!closing && PathRevisits(state_.path, state_.pose, options_) >= options_.looping_visits)
    state_.stop = StopReason::kLooping;
  state_.path.push_back(state_.pose);
  state_.last_lower = pair->lower;
  state_.last_lower_gcs_from_local = gcs_from_local;
  state_.last_lower_straight = c.turn_rad == 0.0 && !r.bumped;
  r.stop = state_.stop;
  return r;
}

void SurveyLoop::ForgetRemembered(const std::function<bool(const Eigen::Vector2d&)>& there) {
  for (std::vector<Eigen::Vector2d>& scan_gcs : state_.recent_scans_gcs) std::erase_if(scan_gcs, there);
  std::erase_if(state_.confirmed_ahead_gcs, there);
  std::erase_if(state_.landmarks, [&](const Landmark& l) { return there(l.gcs); });
}

bool ClosingOnStart(const geometry::Pose2& pose, double net_turn_rad, const SurveyOptions& o) {
  const Eigen::Vector2d to_start = geometry::VcsFromGcs(Eigen::Vector2d::Zero(), pose);
  const double step = o.following.move_dist_fix_cm;
  return Looped(net_turn_rad) && std::abs(to_start.x()) <= o.return_tolerance_cm &&
         to_start.y() >= -step && to_start.y() <= 2.0 * step &&
         std::abs(geometry::NormalizeAngle(pose.rotation_rad)) <= kFirstWallHeadingDeg * kDeg;  // the start's: 0
}

std::vector<Eigen::Vector2d> KeepWhatWasConfirmedAhead(const std::vector<Eigen::Vector2d>& kept_gcs,
                                                       const geometry::Pose2& gcs_from_local,
                                                       const std::function<bool(const Eigen::Vector2d&)>& seen_through,
                                                       double corridor_half_width_cm,
                                                       const std::vector<Eigen::Vector2d>& points_in_local, Surroundings& s) {
  const geometry::Pose2 local_from_gcs = gcs_from_local.Inverse();
  std::vector<Eigen::Vector2d> kept;
  double nearest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& g : kept_gcs) {
    const Eigen::Vector2d p = local_from_gcs(g);
    if (p.y() <= 0.0 || p.norm() > kKeptAheadRangeCm) continue;  // passed, or far behind a turn
    if (seen_through(p)) continue;
    kept.push_back(g);
    if (std::abs(p.x()) <= corridor_half_width_cm) nearest = std::min(nearest, p.y());
  }
  if (nearest < s.distances.front.value_or(std::numeric_limits<double>::infinity())) {
    s.distances.front = nearest;
    s.front_any = std::min(s.front_any.value_or(nearest), nearest);
  }
  if (s.distances.front)
    for (const Eigen::Vector2d& p : points_in_local)
      if (p.y() > 0.0 && std::abs(p.x()) <= corridor_half_width_cm && std::abs(p.y() - *s.distances.front) <= kKeptAheadDepthCm)
        kept.push_back(gcs_from_local(p));
  return kept;
}

bool EveryWallBetweenSeen(const std::vector<std::vector<Eigen::Vector2d>>& wall_data, int min_points) {
  for (size_t k = 1; k + 1 < wall_data.size(); ++k)
    if (static_cast<int>(wall_data[k].size()) < min_points) return false;
  return true;
}

double AwayFromHiddenWallRad(double heading_rad, std::optional<double> axes_rad, bool veered_before, double hold_max_rad) {
  if (!axes_rad) return veered_before ? 0.0 : -hold_max_rad;
  const double off = std::remainder(heading_rad - *axes_rad, std::numbers::pi / 2);
  return std::clamp(-hold_max_rad - off, -hold_max_rad, hold_max_rad);
}

bool NoWallBesideOnTheLeft(const Surroundings& s, const Decision& d) {
  return d.blocked || (s.left && !s.distances.left && (s.left->far || s.left->y_min > 0.0));
}

bool DrivenThrough(const geometry::Pose2& start, const std::vector<geometry::Pose2>& path, const BodyBox& body,
                   const Eigen::Vector2d& p, double margin_cm) {
  const double half_w = 0.5 * body.width_cm - margin_cm, half_l = 0.5 * body.length_cm - margin_cm;
  if (!(half_w > 0.0 && half_l > 0.0)) return false;
  const geometry::Pose2* from = &start;
  for (size_t i = 0; i <= path.size(); from = &path[i], ++i) {
    // The box where the robot stood (VCS: Y forward).
    const Eigen::Vector2d q = geometry::VcsFromGcs(p, *from);
    if (std::abs(q.x()) <= half_w && std::abs(q.y()) <= half_l) return true;
    if (i == path.size()) break;
    // The box drawn along the move to the next pose.
    const Eigen::Vector2d step = path[i].translation - from->translation;
    const double length = step.norm();
    if (length < 1.0) continue;
    const Eigen::Vector2d u = step / length;
    const Eigen::Vector2d d = p - from->translation;
    const double along = d.dot(u), across = u.x() * d.y() - u.y() * d.x();
    if (along >= -half_l && along <= length + half_l && std::abs(across) <= half_w) return true;
  }
  return false;
}

bool BackOnFirstWall(const std::vector<Eigen::Vector2d>& wall0_gcs, const LeftWall& left,
                     const geometry::Pose2& gcs_from_local, double tolerance_cm, double tolerance_deg) {
  if (wall0_gcs.size() < kMinFirstWallPoints) return false;
  const std::optional<geometry::LineFit> fit = geometry::FitLine(wall0_gcs);
  if (!fit) return false;
  const Eigen::Vector2d foot = gcs_from_local(left.line.Project(Eigen::Vector2d::Zero()));
  const Eigen::Vector2d direction = gcs_from_local.RotationMatrix() * left.line.Direction();
  const double sin_angle = std::abs(fit->line.Direction().x() * direction.y() - fit->line.Direction().y() * direction.x());
  return sin_angle <= std::sin(tolerance_deg * kDeg) && std::abs(fit->line.SignedDistance(foot)) <= tolerance_cm;
}

bool BackBesideHiddenStartWall(const geometry::Pose2& start_gcs_from_local, double hidden_reach_cm,
                               const LeftWall& left, const geometry::Pose2& gcs_from_local, double tolerance_cm,
                               double tolerance_deg) {
  // The wall on the left, in the start's CCS_local.
  const geometry::Pose2 start_from_now = start_gcs_from_local.Inverse() * gcs_from_local;
  const Eigen::Vector2d foot = start_from_now(left.line.Project(Eigen::Vector2d::Zero()));
  const Eigen::Vector2d direction = start_from_now.RotationMatrix() * left.line.Direction();
  if (std::abs(direction.x()) > std::sin(tolerance_deg * kDeg)) return false;  // not along the start's heading
  const double level_x = foot.x() - direction.x() / direction.y() * foot.y();   // where it passes y = 0
  return level_x < 0.0 && -level_x <= hidden_reach_cm + tolerance_cm;
}

int PathRevisits(const std::vector<geometry::Pose2>& path, const geometry::Pose2& pose, const SurveyOptions& o) {
  // A visit is a run of consecutive poses there (one pass, its neighbouring stops included).
  int visits = 0;
  bool inside = false;
  const int n = static_cast<int>(path.size()) - o.looping_recent_cycles;
  for (int i = 0; i < n; ++i) {
    const geometry::Pose2& p = path[static_cast<size_t>(i)];
    const bool near = (p.translation - pose.translation).norm() <= o.looping_radius_cm &&
                      std::abs(geometry::NormalizeAngle(p.rotation_rad - pose.rotation_rad)) <= o.looping_heading_deg * kDeg;
    visits += near && !inside;
    inside = near;
  }
  return visits;
}

namespace {
constexpr int kSightBins = 360;  // one per degree of azimuth round the mast, about one per scan line
int SightBin(const Eigen::Vector2d& p) {
  const int b = static_cast<int>(std::floor(std::atan2(p.y(), p.x()) * 180.0 / std::numbers::pi));
  return (b % kSightBins + kSightBins) % kSightBins;
}
}  // namespace

SightLines::SightLines(const std::vector<Eigen::Vector2d>& points_in_local)
    : nearest_(kSightBins, std::numeric_limits<double>::infinity()), seen_(kSightBins, 0) {
  for (const Eigen::Vector2d& p : points_in_local) {
    const size_t b = static_cast<size_t>(SightBin(p));
    nearest_[b] = std::min(nearest_[b], p.norm());
    seen_[b] = 1;
  }
}

bool SightLines::SawFloorThrough(const Eigen::Vector2d& q) const {
  // Lines are a degree apart in the image, not in CCS_local (the mast stands off the camera's
  // axis, the camera is yawed): a bin may hold none, its neighbours one each.
  const double r = q.norm();
  const int b = SightBin(q);
  int seen = 0;
  for (int k = b - 2; k <= b + 2; ++k) {
    const size_t j = static_cast<size_t>((k + kSightBins) % kSightBins);
    if (!seen_[j]) continue;
    if (nearest_[j] < r + kSeenThroughCm) return false;
    ++seen;
  }
  return seen >= 2;
}

void ForgetSeenThrough(std::vector<std::vector<Eigen::Vector2d>>& scans, const SightLines& now,
                       const geometry::Pose2& pose, double l_bias_cm, double visible_from_cm) {
  for (std::vector<Eigen::Vector2d>& scan : scans)
    std::erase_if(scan, [&](const Eigen::Vector2d& g) { return SeenPast(now, g, pose, l_bias_cm, visible_from_cm); });
}

std::vector<std::vector<Eigen::Vector2d>> SurveyLoop::WallData() const {
  std::vector<std::vector<Eigen::Vector2d>> walls = state_.wall_data;
  if (state_.stop == StopReason::kBackAtStart && walls.size() >= 2) {
    // The stretch after the last turn runs along wall 0 again.
    std::vector<Eigen::Vector2d>& last = walls.back();
    walls.front().insert(walls.front().end(), last.begin(), last.end());
    walls.pop_back();
  }
  return walls;
}

SurveySummary RunSurvey(SurveyLoop& loop, robot::Vehicle& vehicle, robot::OmniCameraPair& cameras,
                        const CycleSink& sink) {
  SurveySummary s;
  robot::ImagePair images;
  while (!loop.done()) {
    const CycleRecord r = loop.Step(vehicle, cameras, &images);
    ++s.cycles;
    if (sink) {
      if (std::string e = sink(r, images); !e.empty()) {
        s.sink_error = std::move(e);
        break;
      }
    }
  }
  s.stop = loop.state().stop;
  s.wall_data = loop.WallData();
  s.walls = static_cast<int>(s.wall_data.size());
  s.distance_cm = loop.state().distance_cm;
  return s;
}

KeptSurvey RunSurveyKeepingCycles(SurveyLoop& loop, robot::Vehicle& vehicle, robot::OmniCameraPair& cameras) {
  KeptSurvey kept;
  kept.summary = RunSurvey(loop, vehicle, cameras, [&](const CycleRecord& r, const robot::ImagePair& images) {
    kept.cycles.push_back(r);
    kept.images.push_back(images);
    return std::string();
  });
  return kept;
}

}  // namespace omnihouse::navigation
