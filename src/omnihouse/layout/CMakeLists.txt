# SPDX-License-Identifier: MIT
omnihouse_add_library(layout
  SOURCES
    floor_layout.cc
  PUBLIC_DEPS omnihouse_geometry Eigen3::Eigen
)
omnihouse_add_test(layout floor_layout_test)
omnihouse_add_test(layout survey_layout_test DEPS omnihouse_navigation omnihouse_sim)
