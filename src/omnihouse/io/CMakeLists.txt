# SPDX-License-Identifier: MIT
omnihouse_add_library(io
  SOURCES
    corners_file.cc
    image_file.cc
    json_fields.cc
    table_file.cc
    rig_file.cc
    hardware_file.cc
    drift_table_file.cc
    landmarks_file.cc
    room_file.cc
    session_file.cc
    recorded_session.cc
    layout_file.cc
  PUBLIC_DEPS omnihouse_camera omnihouse_odometry omnihouse_sim omnihouse_robot omnihouse_navigation omnihouse_layout
  PRIVATE_DEPS nlohmann_json::nlohmann_json opencv_imgcodecs
)
omnihouse_add_test(io corners_file_test DEPS nlohmann_json::nlohmann_json)
omnihouse_add_test(io json_fields_test DEPS nlohmann_json::nlohmann_json)
omnihouse_add_test(io table_file_test DEPS nlohmann_json::nlohmann_json)
omnihouse_add_test(io rig_file_test DEPS nlohmann_json::nlohmann_json)
omnihouse_add_test(io hardware_file_test DEPS nlohmann_json::nlohmann_json)
omnihouse_add_test(io drift_table_file_test DEPS nlohmann_json::nlohmann_json)
omnihouse_add_test(io landmarks_file_test DEPS nlohmann_json::nlohmann_json)
omnihouse_add_test(io room_file_test DEPS nlohmann_json::nlohmann_json)
omnihouse_add_test(io layout_file_test DEPS nlohmann_json::nlohmann_json)
omnihouse_add_test(io session_file_test DEPS nlohmann_json::nlohmann_json opencv_imgcodecs)
omnihouse_add_test(io session_replay_test DEPS nlohmann_json::nlohmann_json)
