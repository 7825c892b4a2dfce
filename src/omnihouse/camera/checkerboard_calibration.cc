// SPDX-License-Identifier: MIT
#include "omnihouse/camera/checkerboard_calibration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <ceres/ceres.h>
#include <ceres/rotation.h>

namespace omnihouse::camera {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kHalfPi = 1.5707963267948966;

std::string ValidateViews(const std::vector<CheckerboardView>& views, int min_views, int min_points) {
  if (static_cast<int>(views.size()) < min_views) {
    return "need at least " + std::to_string(min_views) + " views, got " + std::to_string(views.size());
  }
  for (size_t k = 0; k < views.size(); ++k) {
    const CheckerboardView& v = views[k];
    const std::string where = "view " + std::to_string(k) + (v.name.empty() ? "" : " (" + v.name + ")");
    if (v.board_points_mm.size() != v.image_points_px.size()) {
      return where + ": " + std::to_string(v.board_points_mm.size()) + " board points but " +
             std::to_string(v.image_points_px.size()) + " image points";
    }
    if (static_cast<int>(v.board_points_mm.size()) < min_points) {
      return where + ": needs at least " + std::to_string(min_points) + " points, has " +
             std::to_string(v.board_points_mm.size());
    }
    for (size_t i = 0; i < v.board_points_mm.size(); ++i) {
      if (!v.board_points_mm[i].allFinite() || !v.image_points_px[i].allFinite()) {
        return where + ": point " + std::to_string(i) + " is not finite";
      }
      if (std::abs(v.board_points_mm[i].z()) > 1e-9) {
        return where + ": board point " + std::to_string(i) + " has Z != 0 (the board must be planar)";
      }
    }
  }
  return "";
}

// The camera parameters the optimizer moves: the centre, f_r's coefficients over the fixed scaled
// variable of `shape`, the stretch (a, b) of [[1 + a, b], [b, 1]] and the decentering (p1, p2)
// over the fixed normalizing radius tangential_scale_px.
struct Intrinsics {
  Eigen::Vector2d center_px = Eigen::Vector2d::Zero();
  RadialPolynomial shape;
  double stretch[2] = {0.0, 0.0};
  double tangential[2] = {0.0, 0.0};
  double tangential_scale_px = 1.0;
};

Eigen::Matrix2d StretchMatrix(const double* ab) {
  Eigen::Matrix2d m;
  m << 1.0 + ab[0], ab[1], ab[1], 1.0;
  return m;
}

RadialCamera ToCamera(const Intrinsics& in, int width_px, int height_px, double lo_rad, double hi_rad) {
  RadialCamera cam;
  cam.center_px = in.center_px;
  cam.radial = in.shape;
  cam.stretch = StretchMatrix(in.stretch);
  cam.tangential = Eigen::Vector2d(in.tangential[0], in.tangential[1]);
  cam.tangential_scale_px = in.tangential_scale_px;
  cam.min_elevation_rad = lo_rad;
  cam.max_elevation_rad = hi_rad;
  cam.width_px = width_px;
  cam.height_px = height_px;
  return cam;
}

// Reprojection residual (px) of one board point: board -> CCS by the pose, then (3.20), the
// decentering and the stretch applied to the offset from the centre (RadialCamera::Project).
struct ReprojectionCost {
  ReprojectionCost(const RadialPolynomial& shape, double tangential_scale_px, const Eigen::Vector3d& board_mm,
                   const Eigen::Vector2d& pixel)
      : shape(shape), tangential_scale_px(tangential_scale_px), board_mm(board_mm), pixel(pixel) {}

  template <typename T>
  bool operator()(const T* center, const T* coeffs, const T* stretch, const T* tangential, const T* rotation,
                  const T* translation, T* residual) const {
    const T x[3] = {T(board_mm.x()), T(board_mm.y()), T(board_mm.z())};
    T p[3];
    ceres::AngleAxisRotatePoint(rotation, x, p);
    for (int i = 0; i < 3; ++i) p[i] += translation[i];
    const T horizontal = ceres::sqrt(p[0] * p[0] + p[1] * p[1]);
    if (!(horizontal > T(1e-9))) return false;  // on the mirror axis: no azimuth
    const T rho = ceres::atan2(p[2], horizontal);
    const T r = shape.EvaluateT(rho, coeffs);
    const T s(tangential_scale_px);
    T q[2];
    DecenterPoint(tangential, r * p[0] / horizontal / s, r * p[1] / horizontal / s, q);
    const T dx = s * q[0];
    const T dy = s * q[1];
    residual[0] = center[0] + (T(1.0) + stretch[0]) * dx + stretch[1] * dy - T(pixel.x());
    residual[1] = center[1] + stretch[1] * dx + dy - T(pixel.y());
    return true;
  }

  RadialPolynomial shape;
  double tangential_scale_px;
  Eigen::Vector3d board_mm;
  Eigen::Vector2d pixel;
};

using ReprojectionCostFunction =
    ceres::AutoDiffCostFunction<ReprojectionCost, 2, 2, RadialPolynomial::kDegree + 1, 2, 2, 3, 3>;

struct ErrorStats {
  double rms_px = 0.0, max_px = 0.0;
  std::vector<ViewReprojectionError> per_view;
};

ErrorStats ComputeErrors(const RadialCamera& cam, const std::vector<BoardPose>& poses,
                         const std::vector<CheckerboardView>& views) {
  ErrorStats s;
  double sum_sq = 0.0;
  int n = 0;
  for (size_t k = 0; k < views.size(); ++k) {
    ViewReprojectionError e;
    e.name = views[k].name;
    double view_sq = 0.0;
    for (size_t i = 0; i < views[k].board_points_mm.size(); ++i) {
      const Eigen::Vector2d px = cam.Project(RayOfPoint(poses[k] * views[k].board_points_mm[i]));
      const double d = (px - views[k].image_points_px[i]).norm();
      const double d_or_inf = std::isfinite(d) ? d : kInf;
      view_sq += d_or_inf * d_or_inf;
      e.max_px = std::max(e.max_px, d_or_inf);
      ++e.num_points;
    }
    e.rms_px = std::sqrt(view_sq / std::max(e.num_points, 1));
    sum_sq += view_sq;
    n += e.num_points;
    s.max_px = std::max(s.max_px, e.max_px);
    s.per_view.push_back(e);
  }
  s.rms_px = std::sqrt(sum_sq / std::max(n, 1));
  return s;
}

void FillErrors(const ErrorStats& e, CheckerboardCalibrationSummary* s) {
  s->rms_px = e.rms_px;
  s->max_px = e.max_px;
  s->per_view = e.per_view;
}

BoardPose PoseFromRotationTranslation(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) {
  BoardPose pose = BoardPose::Identity();
  pose.linear() = rotation;
  pose.translation() = translation;
  return pose;
}

// The rotation nearest to m in the Frobenius norm.
Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& m) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

// Fits f_r(rho) = sum c_k s^k, s = (rho - m) / h, to samples (rho_j, r_j) by linear least squares (3.17).
std::optional<RadialPolynomial> FitRadial(const std::vector<double>& rho, const std::vector<double>& r) {
  const int n = static_cast<int>(rho.size());
  if (n < RadialPolynomial::kDegree + 2) return std::nullopt;
  const auto [lo, hi] = std::minmax_element(rho.begin(), rho.end());
  RadialPolynomial poly;
  poly.rho_center_rad = 0.5 * (*lo + *hi);
  poly.rho_scale_rad = 0.5 * (*hi - *lo);
  if (!(poly.rho_scale_rad > 1e-6)) return std::nullopt;
  Eigen::MatrixXd a(n, RadialPolynomial::kDegree + 1);
  Eigen::VectorXd b(n);
  for (int j = 0; j < n; ++j) {
    const double s = (rho[j] - poly.rho_center_rad) / poly.rho_scale_rad;
    double p = 1.0;
    for (int k = 0; k <= RadialPolynomial::kDegree; ++k, p *= s) a(j, k) = p;
    b(j) = r[j];
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  if (!c.allFinite()) return std::nullopt;
  for (int k = 0; k <= RadialPolynomial::kDegree; ++k) poly.coeffs[k] = c(k);
  return poly;
}

struct LinearInit {
  Intrinsics intrinsics;
  std::vector<BoardPose> poses;
  double rms_px = kInf;
};

// Scaramuzza, Martinelli, Siegwart 2006 ("A flexible technique for accurate omnidirectional camera
// calibration and structure from motion", ICVS): linear estimate for a given centre, then f_r by
// sampling elevation = atan2(g(r), r) and a linear fit of (3.14).
LinearInit LinearInitialization(const std::vector<CheckerboardView>& views, const Eigen::Vector2d& center,
                                int degree, bool* ok) {
  *ok = false;
  LinearInit out;
  const int nv = static_cast<int>(views.size());
  // Normalize pixels (offsets from the centre) and board coordinates for conditioning; the
  // constraints are homogeneous, so only translations need the board scale back.
  double pixel_scale = 0.0, board_scale = 0.0;
  for (const auto& v : views) {
    for (size_t i = 0; i < v.image_points_px.size(); ++i) {
      pixel_scale = std::max(pixel_scale, (v.image_points_px[i] - center).norm());
      board_scale = std::max(board_scale, v.board_points_mm[i].head<2>().norm());
    }
  }
  if (!(pixel_scale > 0.0)) return out;
  if (!(board_scale > 0.0)) board_scale = 1.0;

  struct ViewLinear {
    Eigen::Vector3d r1, r2;  // first two rotation columns
    double t1 = 0.0, t2 = 0.0;
  };
  std::vector<std::array<ViewLinear, 2>> candidates(nv);
  std::vector<int> chosen(nv, 0);  // which candidate of each view
  const int num_a = degree;  // a_0, a_2, ..., a_degree
  auto power_row = [degree](double rho, double* row) {
    row[0] = 1.0;
    double p = rho;
    for (int k = 2; k <= degree; ++k) {
      p *= rho;
      row[k - 1] = p;
    }
  };

  for (int k = 0; k < nv; ++k) {
    const auto& v = views[k];
    const int n = static_cast<int>(v.image_points_px.size());
    // (u, v, g) x (R [X Y 0] + t) = 0, third row: linear in r11 r12 r21 r22 t1 t2.
    Eigen::MatrixXd m(n, 6);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d uv = (v.image_points_px[i] - center) / pixel_scale;
      const double x = v.board_points_mm[i].x() / board_scale, y = v.board_points_mm[i].y() / board_scale;
      m.row(i) << -uv.y() * x, -uv.y() * y, uv.x() * x, uv.x() * y, -uv.y(), uv.x();
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeFullV);
    Eigen::Matrix<double, 6, 1> h = svd.matrixV().col(5);
    // Sign: the board's horizontal position must point the same way as the pixel offset.
    double dot = 0.0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d uv = v.image_points_px[i] - center;
      const double x = v.board_points_mm[i].x() / board_scale, y = v.board_points_mm[i].y() / board_scale;
      dot += uv.x() * (h(0) * x + h(1) * y + h(4)) + uv.y() * (h(2) * x + h(3) * y + h(5));
    }
    if (dot < 0.0) h = -h;
    // Complete the rotation columns: |r1| = |r2| = 1 and r1 . r2 = 0 give r31, r32 up to a joint sign.
    const double a = h(0) * h(1) + h(2) * h(3);
    const double b = h(0) * h(0) + h(2) * h(2);
    const double c = h(1) * h(1) + h(3) * h(3);
    const double x31 = 0.5 * ((c - b) + std::sqrt((c - b) * (c - b) + 4.0 * a * a));  // r31^2
    const double x32 = b - c + x31;                                                   // r32^2
    double r31, r32;
    if (x31 >= x32) {
      r31 = std::sqrt(std::max(x31, 0.0));
      r32 = r31 > 0.0 ? -a / r31 : 0.0;
    } else {
      r32 = std::sqrt(std::max(x32, 0.0));
      r31 = -a / r32;
    }
    const double scale = 1.0 / std::sqrt(b + r31 * r31);
    // (r31, r32) is known up to a joint sign, the mirror image of the board in the X-Y plane.
    for (int sign : {1, -1}) {
      ViewLinear& cand = candidates[k][sign > 0 ? 0 : 1];
      cand.r1 = scale * Eigen::Vector3d(h(0), h(2), sign * r31);
      cand.r2 = scale * Eigen::Vector3d(h(1), h(3), sign * r32);
      cand.t1 = scale * h(4);
      cand.t2 = scale * h(5);
    }
  }

  // Joint linear solve for a_0, a_2..a_N and the t3 of views 0..count-1 with the chosen candidates.
  auto joint_solve = [&](int count, double* residual) {
    int rows = 0;
    for (int k = 0; k < count; ++k) rows += 2 * static_cast<int>(views[k].image_points_px.size());
    Eigen::MatrixXd sys = Eigen::MatrixXd::Zero(rows, num_a + count);
    Eigen::VectorXd rhs(rows);
    int row_index = 0;
    for (int k = 0; k < count; ++k) {
      const auto& v = views[k];
      const ViewLinear& l = candidates[k][chosen[k]];
      for (size_t i = 0; i < v.image_points_px.size(); ++i) {
        const Eigen::Vector2d uv = (v.image_points_px[i] - center) / pixel_scale;
        const double x = v.board_points_mm[i].x() / board_scale, y = v.board_points_mm[i].y() / board_scale;
        const double pa = l.r1.y() * x + l.r2.y() * y + l.t2;  // Y
        const double pb = l.r1.x() * x + l.r2.x() * y + l.t1;  // X
        const double pc = l.r1.z() * x + l.r2.z() * y;         // Z - t3
        double row[8];
        power_row(uv.norm(), row);
        for (int j = 0; j < num_a; ++j) {
          sys(row_index, j) = pa * row[j];
          sys(row_index + 1, j) = pb * row[j];
        }
        sys(row_index, num_a + k) = -uv.y();
        sys(row_index + 1, num_a + k) = -uv.x();
        rhs(row_index) = uv.y() * pc;
        rhs(row_index + 1) = uv.x() * pc;
        row_index += 2;
      }
    }
    Eigen::VectorXd sol = sys.colPivHouseholderQr().solve(rhs);
    *residual = sol.allFinite() ? (sys * sol - rhs).squaredNorm() : kInf;
    return sol;
  };
  // A mirror flip of every board (with g -> -g) fits equally well, so only the relative signs
  // matter: add the views one by one, each with the sign that keeps the joint residual smallest.
  for (int k = 1; k < nv; ++k) {
    double best = kInf;
    int best_sign = 0;
    for (int c = 0; c < 2; ++c) {
      chosen[k] = c;
      double residual;
      joint_solve(k + 1, &residual);
      if (residual < best) {
        best = residual;
        best_sign = c;
      }
    }
    chosen[k] = best_sign;
  }
  double residual;
  Eigen::VectorXd sol = joint_solve(nv, &residual);
  if (!std::isfinite(residual)) return out;
  // Our CCS has the image centre looking back at the camera (elevation -90 deg): g(0) < 0. Else
  // take the mirror solution: every board flipped in Z, g and every t3 negated.
  if (sol(0) > 0.0) {
    sol = -sol;
    for (int k = 0; k < nv; ++k) chosen[k] = 1 - chosen[k];
  }
  auto g = [&](double rho) {
    double row[8];
    power_row(rho, row);
    double s = 0.0;
    for (int j = 0; j < num_a; ++j) s += sol(j) * row[j];
    return s;
  };

  // Sample elevation(r) over the data's radii (normalized), require it to increase, fit (3.14).
  double r_min = kInf, r_max = 0.0;
  for (const auto& v : views) {
    for (const auto& px : v.image_points_px) {
      const double r = (px - center).norm() / pixel_scale;
      r_min = std::min(r_min, r);
      r_max = std::max(r_max, r);
    }
  }
  const double lo = std::max(0.0, r_min - 0.1 * (r_max - r_min));
  const double hi = r_max + 0.1 * (r_max - r_min);
  constexpr int kSamples = 64;
  std::vector<double> rho_samples, r_samples;
  double previous = -kInf;
  for (int j = 0; j < kSamples; ++j) {
    const double r = lo + (hi - lo) * j / (kSamples - 1);
    const double elevation = std::atan2(g(r), r);
    if (!(elevation > previous)) return out;  // not monotonic: this centre is implausible
    previous = elevation;
    rho_samples.push_back(elevation);
    r_samples.push_back(r * pixel_scale);
  }
  const auto shape = FitRadial(rho_samples, r_samples);
  if (!shape) return out;
  out.intrinsics.center_px = center;
  out.intrinsics.shape = *shape;
  for (int k = 0; k < nv; ++k) {
    const ViewLinear& l = candidates[k][chosen[k]];
    Eigen::Matrix3d rot;
    rot << l.r1, l.r2, l.r1.cross(l.r2);
    out.poses.push_back(PoseFromRotationTranslation(
        NearestRotation(rot), board_scale * Eigen::Vector3d(l.t1, l.t2, sol(num_a + k))));
  }
  const RadialCamera cam = ToCamera(out.intrinsics, 0, 0, rho_samples.front(), rho_samples.back());
  out.rms_px = ComputeErrors(cam, out.poses, views).rms_px;
  *ok = std::isfinite(out.rms_px);
  return out;
}

// Grid search of the centre for the linear initialization, then successive halving of the grid step.
std::optional<LinearInit> SearchCenter(const std::vector<CheckerboardView>& views, int width_px, int height_px,
                                       const CheckerboardCalibrationOptions& options) {
  const Eigen::Vector2d image_center(0.5 * (width_px - 1), 0.5 * (height_px - 1));
  const int steps = options.center_search_steps;
  double step = steps > 1 ? 2.0 * options.center_search_half_width_px / (steps - 1) : 0.0;
  std::optional<LinearInit> best;
  auto consider = [&](const Eigen::Vector2d& c) {
    bool ok = false;
    LinearInit init = LinearInitialization(views, c, options.linear_polynomial_degree, &ok);
    if (ok && (!best || init.rms_px < best->rms_px)) best = std::move(init);
  };
  const int half = steps / 2;
  for (int iy = -half; iy <= half; ++iy) {
    for (int ix = -half; ix <= half; ++ix) consider(image_center + step * Eigen::Vector2d(ix, iy));
  }
  if (!best) return std::nullopt;
  while (step > 0.25) {
    step *= 0.5;
    const Eigen::Vector2d c0 = best->intrinsics.center_px;
    for (int iy = -1; iy <= 1; ++iy) {
      for (int ix = -1; ix <= 1; ++ix) {
        if (ix != 0 || iy != 0) consider(c0 + step * Eigen::Vector2d(ix, iy));
      }
    }
  }
  return best;
}

void ElevationRange(const std::vector<BoardPose>& poses, const std::vector<CheckerboardView>& views, double* lo,
                    double* hi) {
  *lo = kInf;
  *hi = -kInf;
  for (size_t k = 0; k < views.size(); ++k) {
    for (const auto& x : views[k].board_points_mm) {
      const double e = RayOfPoint(poses[k] * x).elevation_rad;
      *lo = std::min(*lo, e);
      *hi = std::max(*hi, e);
    }
  }
}

ceres::Solver::Options SolverOptions(const CheckerboardCalibrationOptions& options) {
  ceres::Solver::Options s;
  s.linear_solver_type = ceres::DENSE_QR;
  s.max_num_iterations = options.max_iterations;
  s.function_tolerance = options.function_tolerance;
  s.gradient_tolerance = 1e-14;
  s.parameter_tolerance = 1e-12;
  s.num_threads = 1;
  s.logging_type = ceres::SILENT;
  s.minimizer_progress_to_stdout = false;
  return s;
}

void FillSolverSummary(const ceres::Solver::Summary& s, CheckerboardCalibrationSummary* out) {
  out->termination = ceres::TerminationTypeToString(s.termination_type);
  out->initial_cost = s.initial_cost;
  out->final_cost = s.final_cost;
  out->iterations = static_cast<int>(s.iterations.size()) - 1;
  out->success = s.IsSolutionUsable();
  out->message = s.message;
}

struct PoseParams {
  double rotation[3];
  double translation[3];
};

PoseParams ToParams(const BoardPose& pose) {
  PoseParams p;
  const Eigen::Matrix3d r = pose.linear();
  ceres::RotationMatrixToAngleAxis(r.data(), p.rotation);
  for (int i = 0; i < 3; ++i) p.translation[i] = pose.translation()(i);
  return p;
}

BoardPose FromParams(const PoseParams& p) {
  Eigen::Matrix3d r;
  ceres::AngleAxisToRotationMatrix(p.rotation, r.data());
  return PoseFromRotationTranslation(r, Eigen::Vector3d(p.translation[0], p.translation[1], p.translation[2]));
}


double ResidualNorm(const Intrinsics& in, const PoseParams& pose, const Eigen::Vector3d& board,
                    const Eigen::Vector2d& pixel) {
  double residual[2];
  if (!ReprojectionCost(in.shape, in.tangential_scale_px, board, pixel)(
          in.center_px.data(), in.shape.coeffs.data(), in.stretch, in.tangential, pose.rotation, pose.translation,
          residual)) {
    return kInf;
  }
  return std::hypot(residual[0], residual[1]);
}

// Minimizes the reprojection error (px) of the inlier points over the centre, f_r, the stretch and
// the decentering (if fitted) and every pose; a Cauchy loss of scale loss_scale_px when > 0.
ceres::Solver::Summary SolveCalibration(const std::vector<CheckerboardView>& views,
                                        const std::vector<std::vector<bool>>& inlier, double loss_scale_px,
                                        const CheckerboardCalibrationOptions& options, bool free_tangential,
                                        Intrinsics* in, std::vector<PoseParams>* poses) {
  ceres::Problem problem;
  for (size_t k = 0; k < views.size(); ++k) {
    for (size_t i = 0; i < views[k].board_points_mm.size(); ++i) {
      if (!inlier[k][i]) continue;
      auto* cost = new ReprojectionCostFunction(new ReprojectionCost(
          in->shape, in->tangential_scale_px, views[k].board_points_mm[i], views[k].image_points_px[i]));
      ceres::LossFunction* loss = loss_scale_px > 0.0 ? new ceres::CauchyLoss(loss_scale_px) : nullptr;
      problem.AddResidualBlock(cost, loss, in->center_px.data(), in->shape.coeffs.data(), in->stretch,
                               in->tangential, (*poses)[k].rotation, (*poses)[k].translation);
    }
  }
  if (!options.fit_stretch) problem.SetParameterBlockConstant(in->stretch);
  if (!free_tangential) problem.SetParameterBlockConstant(in->tangential);
  ceres::Solver::Summary summary;
  ceres::Solve(SolverOptions(options), &problem, &summary);
  return summary;
}
}  // namespace

std::string CheckerboardCalibrationOptions::Check() const {
  if (linear_polynomial_degree < 2 || linear_polynomial_degree > 6) return "linear_polynomial_degree must be in [2, 6]";
  if (!(center_search_half_width_px >= 0.0)) return "center_search_half_width_px must be >= 0";
  if (center_search_steps < 1 || center_search_steps > 101 || center_search_steps % 2 == 0) {
    return "center_search_steps must be odd and in [1, 101]";
  }
  if (max_iterations <= 0) return "max_iterations must be > 0";
  if (!(function_tolerance > 0.0)) return "function_tolerance must be > 0";
  if (min_views < 2) return "min_views must be >= 2";
  if (min_points_per_view < 6) return "min_points_per_view must be >= 6";
  if (!(robust_loss_scale_px >= 0.0)) return "robust_loss_scale_px must be >= 0";
  if (max_outlier_rounds < 1 || max_outlier_rounds > 20) return "max_outlier_rounds must be in [1, 20]";
  if (!(outlier_threshold_sigmas == 0.0 || outlier_threshold_sigmas >= 2.0)) {
    return "outlier_threshold_sigmas must be 0 (off) or >= 2";
  }
  if (!(elevation_margin_rad >= 0.0 && elevation_margin_rad <= 0.5)) return "elevation_margin_rad must be in [0, 0.5]";
  return "";
}

std::string CheckerboardCalibrationSummary::BriefReport() const {
  std::ostringstream s;
  s.precision(4);
  s << (success ? "success" : "FAILURE") << ", termination " << (termination.empty() ? "-" : termination)
    << ", cost " << initial_cost << " -> " << final_cost << " in " << iterations << " iterations, rms " << rms_px
    << " px, max " << max_px << " px over " << per_view.size() << " views";
  if (num_outliers > 0) s << " (" << num_outliers << " outliers > " << outlier_threshold_px << " px, inlier rms " << inlier_rms_px << " px)";
  if (!success && !message.empty()) s << ": " << message;
  return s.str();
}

std::optional<Ray> UnprojectPixel(const RadialCamera& camera, const Eigen::Vector2d& pixel_px, double lo_rad,
                                  double hi_rad) {
  const auto d = camera.RadialOffset(pixel_px);
  if (!d) return std::nullopt;
  const auto rho = camera.radial.Inverse(d->norm(), lo_rad, hi_rad);
  if (!rho) return std::nullopt;
  return Ray{std::atan2(d->y(), d->x()), *rho};
}

std::optional<BoardPose> BoardPoseFromBearings(const std::vector<Eigen::Vector3d>& board_points_mm,
                                               const std::vector<Eigen::Vector3d>& bearings) {
  const int n = static_cast<int>(board_points_mm.size());
  if (n < 4 || bearings.size() != board_points_mm.size()) return std::nullopt;
  // Hartley normalization of the board coordinates.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& x : board_points_mm) mean += x.head<2>();
  mean /= n;
  double spread = 0.0;
  for (const auto& x : board_points_mm) spread += (x.head<2>() - mean).norm();
  spread /= n;
  if (!(spread > 0.0)) return std::nullopt;
  const double s = std::sqrt(2.0) / spread;
  Eigen::Matrix3d normalize;
  normalize << s, 0, -s * mean.x(), 0, s, -s * mean.y(), 0, 0, 1;
  Eigen::MatrixXd a(3 * n, 9);
  a.setZero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x = normalize * Eigen::Vector3d(board_points_mm[i].x(), board_points_mm[i].y(), 1.0);
    const Eigen::Vector3d b = bearings[i].normalized();
    // b x (H x) = 0 with h = rows of H stacked.
    a.block<1, 3>(3 * i, 6) = b.y() * x.transpose();
    a.block<1, 3>(3 * i, 3) = -b.z() * x.transpose();
    a.block<1, 3>(3 * i + 1, 0) = b.z() * x.transpose();
    a.block<1, 3>(3 * i + 1, 6) = -b.x() * x.transpose();
    a.block<1, 3>(3 * i + 2, 3) = b.x() * x.transpose();
    a.block<1, 3>(3 * i + 2, 0) = -b.y() * x.transpose();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::VectorXd h = svd.matrixV().col(8);
  Eigen::Matrix3d hn;
  hn << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
  Eigen::Matrix3d hm = hn * normalize;
  const double lambda = 0.5 * (hm.col(0).norm() + hm.col(1).norm());
  if (!(lambda > 0.0) || !hm.allFinite()) return std::nullopt;
  hm /= lambda;
  double front = 0.0;
  for (int i = 0; i < n; ++i) {
    front += bearings[i].dot(hm * Eigen::Vector3d(board_points_mm[i].x(), board_points_mm[i].y(), 1.0));
  }
  if (front < 0.0) hm = -hm;
  Eigen::Matrix3d rot;
  rot << hm.col(0), hm.col(1), hm.col(0).cross(hm.col(1));
  return PoseFromRotationTranslation(NearestRotation(rot), hm.col(2));
}

CheckerboardCalibration CalibrateFromCheckerboards(const std::vector<CheckerboardView>& views, int width_px,
                                                   int height_px, const CheckerboardCalibrationOptions& options) {
  CheckerboardCalibration out;
  CheckerboardCalibrationSummary& summary = out.summary;
  if (const std::string e = options.Check(); !e.empty()) {
    summary.message = "invalid options: " + e;
    return out;
  }
  if (width_px <= 0 || height_px <= 0) {
    summary.message = "image size must be positive";
    return out;
  }
  if (const std::string e = ValidateViews(views, options.min_views, options.min_points_per_view); !e.empty()) {
    summary.message = e;
    return out;
  }
  if (options.center_search_half_width_px > 0.25 * std::min(width_px, height_px)) {
    summary.message = "center_search_half_width_px exceeds a quarter of the image's smaller side";
    return out;
  }

  auto init = SearchCenter(views, width_px, height_px, options);
  if (!init) {
    summary.message = "linear initialization failed for every centre of the search grid";
    return out;
  }
  summary.linear_init_rms_px = init->rms_px;

  Intrinsics in = init->intrinsics;
  // p1, p2 are dimensionless over the image's inscribed radius (a fixed, data-independent unit).
  in.tangential_scale_px = 0.5 * std::min(width_px, height_px);
  std::vector<PoseParams> poses;
  for (const auto& p : init->poses) poses.push_back(ToParams(p));
  // Pass 1: all points, with the robust loss if asked for.
  std::vector<std::vector<bool>> inlier(views.size());
  for (size_t k = 0; k < views.size(); ++k) inlier[k].assign(views[k].board_points_mm.size(), true);
  ceres::Solver::Summary first = SolveCalibration(views, inlier, options.robust_loss_scale_px, options, false, &in, &poses);
  ceres::Solver::Summary last = first;
  double last_loss_scale_px = options.robust_loss_scale_px;
  int iterations = static_cast<int>(first.iterations.size()) - 1;
  // Then, until the set settles (at most options.max_outlier_rounds): drop the points beyond
  // outlier_threshold_sigmas robust sigmas and re-solve by plain least squares on the rest.
  for (int round = 0; options.outlier_threshold_sigmas > 0.0 && round < options.max_outlier_rounds &&
                      last.IsSolutionUsable();
       ++round) {
    std::vector<double> norms;
    for (size_t k = 0; k < views.size(); ++k) {
      for (size_t i = 0; i < views[k].board_points_mm.size(); ++i) {
        norms.push_back(ResidualNorm(in, poses[k], views[k].board_points_mm[i], views[k].image_points_px[i]));
      }
    }
    std::vector<double> sorted = norms;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    // The median length of a 2-D Gaussian error is sigma * sqrt(2 ln 2) = 1.1774 sigma.
    const double sigma = sorted[sorted.size() / 2] / 1.1774;
    const double threshold = options.outlier_threshold_sigmas * sigma;
    bool changed = false;
    int outliers = 0;
    size_t j = 0;
    for (size_t k = 0; k < views.size(); ++k) {
      for (size_t i = 0; i < views[k].board_points_mm.size(); ++i, ++j) {
        const bool keep = norms[j] <= threshold;
        changed = changed || keep != inlier[k][i];
        inlier[k][i] = keep;
        if (!keep) ++outliers;
      }
    }
    summary.outlier_threshold_px = threshold;
    summary.num_outliers = outliers;
    if (!changed && round > 0) break;
    last = SolveCalibration(views, inlier, 0.0, options, false, &in, &poses);
    last_loss_scale_px = 0.0;
    iterations += static_cast<int>(last.iterations.size()) - 1;
  }
  // The decentering is freed only now, on the settled inliers and with the last solve's loss: two
  // weakly determined parameters that the robust pass and the rejection rounds could otherwise
  // bend towards mislocated corners.
  if (options.fit_tangential && last.IsSolutionUsable()) {
    last = SolveCalibration(views, inlier, last_loss_scale_px, options, true, &in, &poses);
    iterations += static_cast<int>(last.iterations.size()) - 1;
  }
  FillSolverSummary(last, &summary);
  summary.initial_cost = first.initial_cost;
  summary.iterations = iterations;

  out.ccs_from_board.clear();
  for (const auto& p : poses) out.ccs_from_board.push_back(FromParams(p));
  double lo, hi;
  ElevationRange(out.ccs_from_board, views, &lo, &hi);
  lo = std::max(lo - options.elevation_margin_rad, -kHalfPi);
  hi = std::min(hi + options.elevation_margin_rad, kHalfPi);
  out.camera = ToCamera(in, width_px, height_px, lo, hi);
  FillErrors(ComputeErrors(out.camera, out.ccs_from_board, views), &summary);
  double inlier_sq = 0.0;
  int inliers = 0;
  for (size_t k = 0; k < views.size(); ++k) {
    for (size_t i = 0; i < views[k].board_points_mm.size(); ++i) {
      if (!inlier[k][i]) continue;
      const double d = ResidualNorm(in, poses[k], views[k].board_points_mm[i], views[k].image_points_px[i]);
      inlier_sq += d * d;
      ++inliers;
    }
  }
  summary.inlier_rms_px = std::sqrt(inlier_sq / std::max(inliers, 1));
  if (summary.success && out.camera.radial.Derivative(lo) <= 0.0) {
    summary.success = false;
    summary.message = "f_r is not increasing over the calibrated elevation range";
  }
  if (summary.success && !std::isfinite(summary.rms_px)) {
    summary.success = false;
    summary.message = "non-finite reprojection error";
  }
  return out;
}

BoardPoseEstimate EstimateBoardPoses(const RadialCamera& camera, const std::vector<CheckerboardView>& views,
                                     const CheckerboardCalibrationOptions& options) {
  BoardPoseEstimate out;
  CheckerboardCalibrationSummary& summary = out.summary;
  if (const std::string e = options.Check(); !e.empty()) {
    summary.message = "invalid options: " + e;
    return out;
  }
  if (const std::string e = ValidateViews(views, 1, options.min_points_per_view); !e.empty()) {
    summary.message = e;
    return out;
  }
  if (!camera.tangential.allFinite() || !(camera.tangential_scale_px > 0.0) ||
      !std::isfinite(camera.tangential_scale_px)) {
    summary.message = "camera.tangential must be finite and camera.tangential_scale_px finite and > 0";
    return out;
  }
  // Invert f_r where it still increases, up to 0.2 rad beyond the calibrated range.
  double lo = camera.min_elevation_rad, hi = camera.max_elevation_rad;
  const double lo_limit = std::max(lo - 0.2, -kHalfPi), hi_limit = std::min(hi + 0.2, kHalfPi);
  while (lo - 0.005 > lo_limit && camera.radial.Derivative(lo - 0.005) > 0.0) lo -= 0.005;
  while (hi + 0.005 < hi_limit && camera.radial.Derivative(hi + 0.005) > 0.0) hi += 0.005;

  std::vector<PoseParams> poses;
  for (size_t k = 0; k < views.size(); ++k) {
    std::vector<Eigen::Vector3d> board, bearings;
    for (size_t i = 0; i < views[k].image_points_px.size(); ++i) {
      const auto ray = UnprojectPixel(camera, views[k].image_points_px[i], lo, hi);
      if (!ray) continue;
      board.push_back(views[k].board_points_mm[i]);
      bearings.push_back(BearingFromRay(*ray));
    }
    const auto pose = BoardPoseFromBearings(board, bearings);
    if (!pose) {
      summary.message = "view " + std::to_string(k) + (views[k].name.empty() ? "" : " (" + views[k].name + ")") +
                        ": no linear pose (" + std::to_string(board.size()) + " of " +
                        std::to_string(views[k].image_points_px.size()) + " pixels inside the camera's range)";
      return out;
    }
    poses.push_back(ToParams(*pose));
  }

  Intrinsics in;
  in.center_px = camera.center_px;
  in.shape = camera.radial;
  const Eigen::Matrix2d& m = camera.stretch;
  ceres::Problem problem;
  // The cost's stretch is [[1 + a, b], [b, 1]], the form CalibrateFromCheckerboards returns.
  const bool symmetric_form = std::abs(m(1, 1) - 1.0) < 1e-12 && std::abs(m(0, 1) - m(1, 0)) < 1e-12;
  if (!symmetric_form) {
    summary.message = "camera.stretch must have the form [[1 + a, b], [b, 1]]";
    return out;
  }
  in.stretch[0] = m(0, 0) - 1.0;
  in.stretch[1] = m(0, 1);
  in.tangential[0] = camera.tangential.x();
  in.tangential[1] = camera.tangential.y();
  in.tangential_scale_px = camera.tangential_scale_px;
  for (size_t k = 0; k < views.size(); ++k) {
    for (size_t i = 0; i < views[k].board_points_mm.size(); ++i) {
      auto* cost = new ReprojectionCostFunction(new ReprojectionCost(
          in.shape, in.tangential_scale_px, views[k].board_points_mm[i], views[k].image_points_px[i]));
      problem.AddResidualBlock(cost, nullptr, in.center_px.data(), in.shape.coeffs.data(), in.stretch,
                               in.tangential, poses[k].rotation, poses[k].translation);
    }
  }
  problem.SetParameterBlockConstant(in.center_px.data());
  problem.SetParameterBlockConstant(in.shape.coeffs.data());
  problem.SetParameterBlockConstant(in.stretch);
  problem.SetParameterBlockConstant(in.tangential);
  ceres::Solver::Summary solver_summary;
  ceres::Solve(SolverOptions(options), &problem, &solver_summary);
  FillSolverSummary(solver_summary, &summary);
  for (const auto& p : poses) out.ccs_from_board.push_back(FromParams(p));
  FillErrors(ComputeErrors(camera, out.ccs_from_board, views), &summary);
  if (summary.success && !std::isfinite(summary.rms_px)) {
    summary.success = false;
    summary.message = "non-finite reprojection error";
  }
  return out;
}

}  // namespace omnihouse::camera
