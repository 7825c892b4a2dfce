# SPDX-License-Identifier: MIT
omnihouse_add_library(camera
  SOURCES
    radial.cc
    pano_table.cc
    checkerboard_calibration.cc
    mirror.cc
    landmark_calibration.cc
    rig.cc
    rig_calibration.cc
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS Ceres::ceres
)
omnihouse_add_test(camera mirror_test)
omnihouse_add_test(camera pano_table_test)
omnihouse_add_test(camera checkerboard_calibration_test DEPS omnihouse_io omnihouse_vision ${OpenCV_LIBS} Ceres::ceres)
omnihouse_add_test(camera rig_test DEPS omnihouse_geometry)
omnihouse_add_test(camera landmark_calibration_test DEPS omnihouse_geometry)
