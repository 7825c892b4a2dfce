# SPDX-License-Identifier: MIT
# The default room of `omnihouse survey`, embedded in the binary (re-embedded when the file changes).
set(OMNIHOUSE_DEFAULT_ROOM ${OMNIHOUSE_SHARED_DIR}/rooms/thesis-lab.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${OMNIHOUSE_DEFAULT_ROOM})
file(READ ${OMNIHOUSE_DEFAULT_ROOM} OMNIHOUSE_DEFAULT_ROOM_TEXT)
configure_file(default_room.cc.in ${CMAKE_CURRENT_BINARY_DIR}/default_room.cc @ONLY)

find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)  # Debian's libcpp-httplib-dev, for `omnihouse view`
add_executable(omnihouse main.cc calibrate_command.cc evaluate_command.cc gen_room_command.cc render_command.cc survey_command.cc
               rebuild_command.cc layout_stage.cc report_stage.cc experiment_command.cc rig_setup.cc view_command.cc progress.cc summary_json.cc simulated_run.cc stress_command.cc hardware_option.cc gen_hardware_command.cc odometry_setup.cc calibrate_odometry_command.cc
               ${CMAKE_CURRENT_BINARY_DIR}/default_room.cc)
target_include_directories(omnihouse PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(omnihouse PRIVATE omnihouse_io omnihouse_sim omnihouse_camera omnihouse_navigation omnihouse_layout omnihouse_eval omnihouse_report omnihouse_vision omnihouse_viewer_bundle
                      CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json opencv_imgcodecs PkgConfig::HTTPLIB)
# The command lives at build/omnihouse, as the README says.
set_target_properties(omnihouse PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

if(OMNIHOUSE_BUILD_TESTS)
  add_test(NAME cli/cli_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:omnihouse>)
  set_tests_properties(cli/cli_test PROPERTIES LABELS cli TIMEOUT 300
    ENVIRONMENT "OMNIHOUSE_SHARED_DIR=${OMNIHOUSE_SHARED_DIR}")
endif()
