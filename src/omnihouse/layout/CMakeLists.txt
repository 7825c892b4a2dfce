# SPDX-License-Identifier: MIT
omnihouse_add_library(layout
  SOURCES
    floor_layout.cc
    joint_layout.cc
    survey_stops.cc
  PUBLIC_DEPS omnihouse_geometry omnihouse_odometry omnihouse_navigation Eigen3::Eigen
  PRIVATE_DEPS Ceres::ceres
)
omnihouse_add_test(layout floor_layout_test)
omnihouse_add_test(layout survey_layout_test DEPS omnihouse_navigation omnihouse_sim)
