# SPDX-License-Identifier: MIT
omnihouse_add_library(navigation
  SOURCES
    corner_classifier.cc
    perception.cc
    wall_following.cc
    detour.cc
    survey.cc
    boundary_parallax.cc
    floor_parallax.cc
    survey_record.cc
    drift_calibration.cc
  PUBLIC_DEPS omnihouse_geometry omnihouse_camera omnihouse_odometry omnihouse_vision Eigen3::Eigen ${OpenCV_LIBS}
)
omnihouse_add_test(navigation corner_classifier_test)
omnihouse_add_test(navigation survey_test DEPS omnihouse_sim)
omnihouse_add_test(navigation drift_calibration_test DEPS omnihouse_sim)
omnihouse_add_test(navigation generated_rooms_test DEPS omnihouse_sim LABELS slow TIMEOUT 900)
omnihouse_add_test(navigation perception_test DEPS omnihouse_sim)
omnihouse_add_test(navigation survey_safety_test DEPS omnihouse_sim)
omnihouse_add_test(navigation wall_following_test)
omnihouse_add_test(navigation detour_test)
omnihouse_add_test(navigation boundary_parallax_test)
omnihouse_add_test(navigation floor_parallax_test DEPS omnihouse_sim)
