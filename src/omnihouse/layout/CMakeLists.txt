# SPDX-License-Identifier: MIT
omnihouse_add_library(layout
  SOURCES
    floor_layout.cc
    joint_layout.cc
    survey_stops.cc
    house_mesh.cc
    wall_images.cc
    house_layout.cc
    survey_house.cc
    reliability.cc
  PUBLIC_DEPS omnihouse_geometry omnihouse_camera omnihouse_odometry omnihouse_navigation Eigen3::Eigen ${OpenCV_LIBS}
  PRIVATE_DEPS Ceres::ceres spdlog::spdlog
)
omnihouse_add_test(layout floor_layout_test)
omnihouse_add_test(layout joint_layout_test)
omnihouse_add_test(layout survey_layout_test DEPS omnihouse_navigation omnihouse_sim)
omnihouse_add_test(layout house_layout_test DEPS omnihouse_navigation omnihouse_sim omnihouse_eval)
omnihouse_add_test(layout house_mesh_test)
omnihouse_add_test(layout reliability_test)
omnihouse_add_test(layout generated_houses_test DEPS omnihouse_navigation omnihouse_sim omnihouse_eval LABELS slow TIMEOUT 900)
