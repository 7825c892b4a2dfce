# SPDX-License-Identifier: MIT
# Lowest layer first; see ARCHITECTURE.md for which module may include which.
add_subdirectory(geometry)
add_subdirectory(camera)
add_subdirectory(odometry)
add_subdirectory(robot)
add_subdirectory(sim)
add_subdirectory(vision)
add_subdirectory(navigation)
add_subdirectory(layout)
add_subdirectory(io)
add_subdirectory(eval)
add_subdirectory(report)
add_subdirectory(cli)

# The robot's modules never link the simulator (cmake/module_boundaries.cmake), nor include it.
omnihouse_check_robot_never_links_sim()
if(OMNIHOUSE_BUILD_TESTS)
  add_test(NAME architecture/robot_never_includes_sim
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/robot_never_includes_sim.sh ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(architecture/robot_never_includes_sim PROPERTIES LABELS architecture TIMEOUT 60)
endif()
