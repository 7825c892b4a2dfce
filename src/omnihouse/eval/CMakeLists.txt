# SPDX-License-Identifier: MIT
omnihouse_add_library(eval
  SOURCES
    accuracy.cc
  PUBLIC_DEPS omnihouse_geometry omnihouse_sim omnihouse_layout Eigen3::Eigen
  PRIVATE_DEPS spdlog::spdlog
)
omnihouse_add_test(eval accuracy_test)
