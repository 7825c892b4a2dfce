// SPDX-License-Identifier: MIT
#include "omnihouse/geometry/frames.h"

namespace omnihouse::geometry {

Eigen::Vector2d GcsFromVcs(const Eigen::Vector2d& p_in_vcs, const Pose2& gcs_from_vcs) {
  return gcs_from_vcs(p_in_vcs);
}

Eigen::Vector2d VcsFromGcs(const Eigen::Vector2d& p_in_gcs, const Pose2& gcs_from_vcs) {
  return gcs_from_vcs.RotationMatrix().transpose() * (p_in_gcs - gcs_from_vcs.translation);
}

Eigen::Vector2d VcsFromCcsLocal(const Eigen::Vector2d& p_in_local, double l_bias_cm) {
  return Eigen::Vector2d(p_in_local.x(), p_in_local.y() + l_bias_cm);
}

Eigen::Vector2d CcsLocalFromVcs(const Eigen::Vector2d& p_in_vcs, double l_bias_cm) {
  return Eigen::Vector2d(p_in_vcs.x(), p_in_vcs.y() - l_bias_cm);
}

Eigen::Vector2d GcsFromCcsLocal(const Eigen::Vector2d& p_in_local, const Pose2& gcs_from_vcs,
                                double l_bias_cm) {
  return GcsFromVcs(VcsFromCcsLocal(p_in_local, l_bias_cm), gcs_from_vcs);
}

Eigen::Vector2d CcsLocalFromGcs(const Eigen::Vector2d& p_in_gcs, const Pose2& gcs_from_vcs,
                                double l_bias_cm) {
  return CcsLocalFromVcs(VcsFromGcs(p_in_gcs, gcs_from_vcs), l_bias_cm);
}

Eigen::Vector2d CcsLocalOriginInGcs(const Pose2& gcs_from_vcs, double l_bias_cm) {
  return GcsFromCcsLocal(Eigen::Vector2d::Zero(), gcs_from_vcs, l_bias_cm);
}

Pose2 VcsFromCcsLocalTransform(double l_bias_cm) {
  return Pose2{Eigen::Vector2d(0.0, l_bias_cm), 0.0};
}

Pose2 GcsFromCcsLocalTransform(const Pose2& gcs_from_vcs, double l_bias_cm) {
  return gcs_from_vcs * VcsFromCcsLocalTransform(l_bias_cm);
}

}  // namespace omnihouse::geometry
