# SPDX-License-Identifier: MIT
omnihouse_add_library(odometry
  SOURCES
    drift.cc
    wheel_odometry.cc
  PUBLIC_DEPS omnihouse_geometry Eigen3::Eigen
)

omnihouse_add_test(odometry drift_test)
omnihouse_add_test(odometry wheel_odometry_test)
