# SPDX-License-Identifier: MIT
omnihouse_add_library(navigation
  SOURCES
    corner_classifier.cc
    perception.cc
    wall_following.cc
    survey.cc
    survey_record.cc
  PUBLIC_DEPS omnihouse_geometry omnihouse_camera omnihouse_odometry omnihouse_vision Eigen3::Eigen ${OpenCV_LIBS}
)
omnihouse_add_test(navigation corner_classifier_test)
omnihouse_add_test(navigation survey_test DEPS omnihouse_sim)
