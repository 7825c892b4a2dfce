// SPDX-License-Identifier: MIT
#include "omnihouse/layout/joint_layout.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <utility>

#include <ceres/ceres.h>
#include <Eigen/Dense>
#include <Eigen/Sparse>

#include "omnihouse/geometry/polygon.h"

namespace omnihouse::layout {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kQuarter = std::numbers::pi / 2;

// A floor point seen from a stop lies on its wall: n_k . (R(phi) (p + o) + t) = d_k, wall k running
// along theta + k pi/2 (neighbouring walls of a rectilinear room are perpendicular), o the shift
// every floor point shares in the VCS.
struct PointOnWall {
  Eigen::Vector2d p;
  int wall;
  double sigma;
  template <typename T>
  bool operator()(const T* theta, const T* d, const T* pose, const T* o, T* r) const {
    const T a = theta[0] + T(wall * kQuarter);
    const T nx = -ceres::sin(a), ny = ceres::cos(a);
    const T c = ceres::cos(pose[2]), s = ceres::sin(pose[2]);
    const T px = T(p.x()) + o[0], py = T(p.y()) + o[1];
    const T x = c * px - s * py + pose[0], y = s * px + c * py + pose[1];
    r[0] = (nx * x + ny * y - d[0]) / T(sigma);
    return true;
  }
};

// The shared shift's prior: zero, within sigma (it is observable only where walls are seen both
// beside and ahead, at the turns).
struct ShiftPrior {
  double sigma;
  template <typename T>
  bool operator()(const T* o, T* r) const {
    r[0] = o[0] / T(sigma);
    r[1] = o[1] / T(sigma);
    return true;
  }
};

// The odometry between two stops: the relative pose the commanded motion predicts.
struct Odometry {
  Eigen::Vector2d t;
  double phi, sigma_t, sigma_phi;
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    const T c = ceres::cos(a[2]), s = ceres::sin(a[2]);
    r[0] = (c * dx + s * dy - T(t.x())) / T(sigma_t);
    r[1] = (-s * dx + c * dy - T(t.y())) / T(sigma_t);
    const T e = b[2] - a[2] - T(phi);
    r[2] = ceres::atan2(ceres::sin(e), ceres::cos(e)) / T(sigma_phi);
    return true;
  }
};

Eigen::Vector2d Normal(double theta, int wall) {
  const double a = theta + wall * kQuarter;
  return Eigen::Vector2d(-std::sin(a), std::cos(a));
}

// The wall of the layout a GCS point belongs to: the nearest within the gate, unless another
// wall is within the gate too (near a corner: ambiguous). -1 for none.
int Associate(const Eigen::Vector2d& q, const std::vector<Eigen::Vector2d>& corners, double gate) {
  const int n = static_cast<int>(corners.size());
  int best = -1, inside = 0;
  double best_d = gate;
  for (int k = 0; k < n; ++k) {
    const double dist = geometry::SegmentDistance(q, q, corners[k], corners[(k + 1) % n]);
    if (dist > gate) continue;
    ++inside;
    if (dist < best_d || best < 0) best_d = dist, best = k;
  }
  return inside == 1 ? best : -1;
}

// The covariance of the wall offsets d at the solution: (J'J)^-1 restricted to them, J the
// Jacobian of every residual (robust loss applied) with respect to every free parameter (theta,
// d, the poses but the fixed first, the shared shift when it is solved for). Empty if J'J cannot
// be factored.
std::vector<std::vector<double>> OffsetCovariance(ceres::Problem& problem, double* theta, std::vector<double>& d,
                                                  std::vector<std::array<double, 3>>& pose, double* shift) {
  ceres::Problem::EvaluateOptions eval;
  eval.parameter_blocks.push_back(theta);
  for (double& v : d) eval.parameter_blocks.push_back(&v);
  for (size_t s = 1; s < pose.size(); ++s) eval.parameter_blocks.push_back(pose[s].data());
  // Held at zero, the shift would give J'J two empty columns (Ceres leaves a constant block's
  // columns in, empty) and no covariance at all.
  if (!problem.IsParameterBlockConstant(shift)) eval.parameter_blocks.push_back(shift);
  ceres::CRSMatrix crs;
  if (!problem.Evaluate(eval, nullptr, nullptr, nullptr, &crs)) return {};
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(crs.values.size());
  for (int r = 0; r < crs.num_rows; ++r)
    for (int i = crs.rows[r]; i < crs.rows[r + 1]; ++i) entries.emplace_back(r, crs.cols[i], crs.values[i]);
  Eigen::SparseMatrix<double> j(crs.num_rows, crs.num_cols);
  j.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SparseMatrix<double> h = (j.transpose() * j).pruned();
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(h);
  if (ldlt.info() != Eigen::Success) return {};
  const int n = static_cast<int>(d.size());
  std::vector<std::vector<double>> cov(n, std::vector<double>(n, 0.0));
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(crs.num_cols);
    e[1 + k] = 1.0;  // d_k's column: theta first, then the offsets
    const Eigen::VectorXd x = ldlt.solve(e);
    for (int m = 0; m < n; ++m) cov[k][m] = x[1 + m];
  }
  return cov;
}

}  // namespace

std::string JointOptions::Check() const {
  if (const std::string e = odometry.Check(); !e.empty()) return "odometry: " + e;
  if (!(point_sigma_cm > 0 && point_sigma_per_m_cm >= 0)) return "need point_sigma_cm > 0, point_sigma_per_m_cm >= 0";
  if (!(disagreement_sigmas > 0)) return "need disagreement_sigmas > 0";
  if (!(shift_prior_cm >= 0)) return "need shift_prior_cm >= 0";
  if (!(wall_offset_floor_cm >= 0)) return "need wall_offset_floor_cm >= 0";
  if (!(association_gate_cm > 0 && max_point_range_cm > 0 && huber_sigmas > 0 && odometry_huber_sigmas > 0 &&
        max_iterations > 0))
    return "need a positive association gate, point range, Huber scales and iteration count";
  return "";
}

std::optional<JointLayout> JointRefine(const FloorLayout& preliminary, const std::vector<Stop>& stops,
                                       const std::vector<Motion>& motions, const JointOptions& o) {
  const int n = static_cast<int>(preliminary.corners.size());
  if (n < 4 || stops.empty() || motions.size() + 1 != stops.size() || !o.Check().empty()) return std::nullopt;

  // Parameters: the orientation, the walls' offsets, the stops' poses (x, y, phi).
  const Eigen::Vector2d w0 = preliminary.corners[1] - preliminary.corners[0];
  double theta = std::atan2(w0.y(), w0.x());
  std::vector<double> d(n);
  for (int k = 0; k < n; ++k) d[k] = Normal(theta, k).dot(preliminary.corners[k]);
  std::vector<std::array<double, 3>> pose(stops.size());
  for (size_t s = 0; s < stops.size(); ++s)
    pose[s] = {stops[s].pose.translation.x(), stops[s].pose.translation.y(), stops[s].pose.rotation_rad};

  ceres::Problem problem;
  JointLayout out;
  std::array<double, 2> shift{0.0, 0.0};  // the floor points' shared shift in the VCS
  std::vector<int> per_wall(n, 0);
  std::vector<std::vector<std::pair<int, Eigen::Vector2d>>> used(n);  // (stop, point) per wall
  for (size_t s = 0; s < stops.size(); ++s) {
    for (const Eigen::Vector2d& p : stops[s].points_in_vcs) {
      if (p.norm() > o.max_point_range_cm) continue;
      const int k = Associate(stops[s].pose(p), preliminary.corners, o.association_gate_cm);
      if (k < 0) continue;
      const double sigma = o.point_sigma_cm + o.point_sigma_per_m_cm * p.norm() / 100.0;
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PointOnWall, 1, 1, 1, 3, 2>(new PointOnWall{p, k, sigma}),
                               new ceres::HuberLoss(o.huber_sigmas), &theta, &d[k], pose[s].data(), shift.data());
      ++per_wall[k];
      used[k].push_back({static_cast<int>(s), p});
    }
  }
  for (int k = 0; k < n; ++k)
    if (per_wall[k] < 2) return std::nullopt;  // a wall nothing was associated with
  // Each motion's sigmas in position and heading, from the odometer's noise.
  auto sigmas_of = [&](const Motion& m) {
    const odometry::OdometerNoise& noise = o.odometry;
    // In quadrature, as the drift calibration fits them (navigation::FitDistanceScale).
    const double sigma_t = std::hypot(noise.distance_fraction * m.distance_cm, noise.distance_floor_cm);
    const double heading = noise.heading_deg_per_sqrt_m * kDeg * std::sqrt(m.distance_cm / 100.0);
    const double turn = noise.turn_fraction * m.turned_rad;
    return std::pair{sigma_t, std::sqrt(heading * heading + turn * turn + 2.0 * std::pow(noise.turn_deg * kDeg, 2))};
  };
  for (size_t s = 0; s + 1 < stops.size(); ++s) {
    const Motion& m = motions[s];
    const auto [sigma_t, sigma_phi] = sigmas_of(m);
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Odometry, 3, 3, 3>(
                                 new Odometry{m.relative.translation, m.relative.rotation_rad, sigma_t, sigma_phi}),
                             new ceres::HuberLoss(o.odometry_huber_sigmas), pose[s].data(), pose[s + 1].data());
  }
  problem.SetParameterBlockConstant(pose[0].data());  // stop 0 defines the GCS
  if (o.shift_prior_cm > 0) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ShiftPrior, 2, 2>(new ShiftPrior{o.shift_prior_cm}), nullptr,
                             shift.data());
  } else {
    problem.SetParameterBlockConstant(shift.data());
  }

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  // Eigen's sparse solvers, single-threaded: the same input gives the same bits on every run
  // (`rebuild` must reproduce the survey's layout.json byte for byte; SuiteSparse through a
  // multi-threaded BLAS does not).
  options.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  options.max_num_iterations = o.max_iterations;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  if (!summary.IsSolutionUsable()) return std::nullopt;
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  out.final_cost = summary.final_cost;

  // The layout of the refined lines: corner k where walls k - 1 and k meet.
  FloorLayout& l = out.layout;
  l.optimizer = "joint";
  l.ceiling_height_cm = preliminary.ceiling_height_cm;
  l.openings = preliminary.openings;
  for (int k = 0; k < n; ++k) {
    const int j = (k + n - 1) % n;
    Eigen::Matrix2d a;
    a.row(0) = Normal(theta, j).transpose();
    a.row(1) = Normal(theta, k).transpose();
    l.corners.push_back(a.inverse() * Eigen::Vector2d(d[j], d[k]));
  }
  // Each wall's length is the distance between its neighbours' parallel lines, |d_k-1 + d_k+1|
  // (n_k+1 = -n_k-1): its variance from the offsets' covariance, the inverse of J'J at the
  // solution. Computed here with Eigen's sparse LDL' (single-threaded, so the same bits every run:
  // `rebuild` must reproduce the survey's layout.json byte for byte): one solve per wall offset.
  const std::vector<std::vector<double>> offset_cov = OffsetCovariance(problem, &theta, d, pose, shift.data());
  for (int k = 0; k < n; ++k) {
    WallEstimate w;
    w.length_cm = (l.corners[(k + 1) % n] - l.corners[k]).norm();
    w.points = per_wall[k];
    double sum2 = 0.0;
    for (const auto& [s, seen] : used[k]) {
      const Eigen::Vector2d p = seen + Eigen::Vector2d(shift[0], shift[1]);
      const double c = std::cos(pose[s][2]), sn = std::sin(pose[s][2]);
      const Eigen::Vector2d q(c * p.x() - sn * p.y() + pose[s][0], sn * p.x() + c * p.y() + pose[s][1]);
      sum2 += std::pow(Normal(theta, k).dot(q) - d[k], 2);
    }
    w.rms_cm = std::sqrt(sum2 / per_wall[k]);
    if (!offset_cov.empty()) {
      const int a = (k + n - 1) % n, b = (k + 1) % n;
      const double var = offset_cov[a][a] + offset_cov[b][b] + 2.0 * offset_cov[a][b] +
                         2.0 * o.wall_offset_floor_cm * o.wall_offset_floor_cm +
                         std::pow(o.odometry.distance_scale_sigma * w.length_cm, 2);
      if (var >= 0) w.sigma_cm = std::sqrt(var);
    }
    l.walls.push_back(w);
    l.perimeter_cm += w.length_cm;
    out.observations += per_wall[k];
  }
  l.area_cm2 = std::abs(geometry::SignedArea(l.corners));
  for (const auto& p : pose) out.poses.push_back(geometry::Pose2{Eigen::Vector2d(p[0], p[1]), p[2]});
  out.shift_cm = Eigen::Vector2d(shift[0], shift[1]);
  for (size_t s = 0; s + 1 < stops.size(); ++s) {
    const geometry::Pose2 refined = out.poses[s].Inverse() * out.poses[s + 1];
    const auto [sigma_t, sigma_phi] = sigmas_of(motions[s]);
    OdometryDisagreement g;
    g.from_stop = static_cast<int>(s);
    g.position_cm = (refined.translation - motions[s].relative.translation).norm();
    const double dphi = std::remainder(refined.rotation_rad - motions[s].relative.rotation_rad, 2.0 * std::numbers::pi);
    g.heading_deg = dphi / kDeg;
    g.sigmas = std::max(g.position_cm / sigma_t, std::abs(dphi) / sigma_phi);
    if (g.sigmas > o.disagreement_sigmas) out.disagreements.push_back(g);
  }
  return out;
}

}  // namespace omnihouse::layout
