# SPDX-License-Identifier: MIT
omnihouse_add_library(navigation
  SOURCES
    corner_classifier.cc
  PUBLIC_DEPS omnihouse_geometry Eigen3::Eigen
)
omnihouse_add_test(navigation corner_classifier_test)
