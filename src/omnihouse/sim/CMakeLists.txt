# SPDX-License-Identifier: MIT
omnihouse_add_library(sim
  SOURCES
    calibration_object.cc
  PUBLIC_DEPS omnihouse_camera
)
omnihouse_add_test(sim calibration_object_test)
