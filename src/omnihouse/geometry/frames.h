// SPDX-License-Identifier: MIT
#pragma once

// The planar frames of §3.1.1 and §4.3.1 and the transforms between them. All lengths in cm.
//   GCS        global, on the floor; origin at the survey's start (§3.1.1).
//   VCS        vehicle: origin V midway between the wheel contact points, V_x along the axle to
//              the vehicle's right, V_y forward.
//   CCS_local  the cameras' footprint: origin O_local on the floor below both mirror foci,
//              l_bias cm ahead of V on the V_y axis; X_local, Y_local parallel to V_x, V_y.
// A vehicle pose is a Pose2 gcs_from_vcs whose rotation_rad is the thesis' theta (the angle of
// V_x from the GCS x-axis); build one with GcsFromVehicle (pose2.h) from the forward heading.

#include <Eigen/Core>

#include "omnihouse/geometry/pose2.h"

namespace omnihouse::geometry {

// (3.1)-(3.2): a floor point given in the VCS, expressed in the GCS.
Eigen::Vector2d GcsFromVcs(const Eigen::Vector2d& p_in_vcs, const Pose2& gcs_from_vcs);

// Inverse of (3.1)-(3.2): a floor point given in the GCS, expressed in the VCS.
Eigen::Vector2d VcsFromGcs(const Eigen::Vector2d& p_in_gcs, const Pose2& gcs_from_vcs);

// (4.1)-(4.2): a floor point given in CCS_local, expressed in the VCS (V_y = Y_local + l_bias).
Eigen::Vector2d VcsFromCcsLocal(const Eigen::Vector2d& p_in_local, double l_bias_cm);

// Inverse of (4.1)-(4.2): a floor point given in the VCS, expressed in CCS_local.
Eigen::Vector2d CcsLocalFromVcs(const Eigen::Vector2d& p_in_vcs, double l_bias_cm);

// (4.3)-(4.4): a floor point given in CCS_local, expressed in the GCS.
Eigen::Vector2d GcsFromCcsLocal(const Eigen::Vector2d& p_in_local, const Pose2& gcs_from_vcs,
                                double l_bias_cm);

// Inverse of (4.3)-(4.4): a floor point given in the GCS, expressed in CCS_local.
Eigen::Vector2d CcsLocalFromGcs(const Eigen::Vector2d& p_in_gcs, const Pose2& gcs_from_vcs,
                                double l_bias_cm);

// (4.5)-(4.6): the origin O_local of CCS_local, (x_c, y_c) in the GCS.
Eigen::Vector2d CcsLocalOriginInGcs(const Pose2& gcs_from_vcs, double l_bias_cm);

// (4.1)-(4.2) as a transform vcs_from_ccs_local: a pure translation by (0, l_bias_cm).
Pose2 VcsFromCcsLocalTransform(double l_bias_cm);

// (4.3)-(4.4) as a transform gcs_from_ccs_local = gcs_from_vcs * vcs_from_ccs_local.
Pose2 GcsFromCcsLocalTransform(const Pose2& gcs_from_vcs, double l_bias_cm);

}  // namespace omnihouse::geometry
