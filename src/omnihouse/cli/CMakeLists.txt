# SPDX-License-Identifier: MIT
add_executable(omnihouse main.cc calibrate_command.cc gen_room_command.cc render_command.cc)
target_include_directories(omnihouse PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(omnihouse PRIVATE omnihouse_io omnihouse_sim omnihouse_camera CLI11::CLI11 spdlog::spdlog opencv_imgcodecs)
# The command lives at build/omnihouse, as the README says.
set_target_properties(omnihouse PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

if(OMNIHOUSE_BUILD_TESTS)
  add_test(NAME cli/cli_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:omnihouse>)
  set_tests_properties(cli/cli_test PROPERTIES LABELS cli TIMEOUT 120
    ENVIRONMENT "OMNIHOUSE_SHARED_DIR=${OMNIHOUSE_SHARED_DIR}")
endif()
