# SPDX-License-Identifier: MIT
omnihouse_add_library(geometry
  SOURCES
    pose2.cc
    frames.cc
    line2.cc
    polyfit.cc
    polygon.cc
  PUBLIC_DEPS Eigen3::Eigen
)

omnihouse_add_test(geometry pose2_test)
omnihouse_add_test(geometry frames_test)
omnihouse_add_test(geometry line2_test)
omnihouse_add_test(geometry polyfit_test)
omnihouse_add_test(geometry polygon_test)
