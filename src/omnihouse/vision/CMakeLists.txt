# SPDX-License-Identifier: MIT
omnihouse_add_library(vision
  SOURCES
    checkerboard_corners.cc
    floor_boundary.cc
    mopboard_detector.cc
    wall_objects.cc
  PUBLIC_DEPS omnihouse_geometry omnihouse_camera ${OpenCV_LIBS}
)
omnihouse_add_test(vision mopboard_detector_test DEPS omnihouse_sim ${OpenCV_LIBS})
omnihouse_add_test(vision wall_objects_test)
omnihouse_add_test(vision checkerboard_corners_test)
