# SPDX-License-Identifier: MIT
# The hard wall between the world and the robot (DESIGN.md, "Honesty rules"): the robot's modules
# may not link the simulator, directly or through another module. Checked at configure time, so a
# dependency that crosses the wall fails the build before anything compiles; the matching include
# check is the CTest `architecture/robot_never_includes_sim`.

# The omnihouse_* libraries `target` links, transitively (PUBLIC and PRIVATE), into `out_var`.
function(omnihouse_linked_modules target out_var)
  set(seen "")
  set(queue ${target})
  while(queue)
    list(POP_FRONT queue current)
    if(NOT TARGET ${current})
      continue()
    endif()
    get_target_property(type ${current} TYPE)
    if(type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(links ${current} INTERFACE_LINK_LIBRARIES)
    else()
      get_target_property(links ${current} LINK_LIBRARIES)
    endif()
    foreach(dep IN LISTS links)
      if(dep MATCHES "^omnihouse_" AND NOT dep IN_LIST seen)
        list(APPEND seen ${dep})
        list(APPEND queue ${dep})
      endif()
    endforeach()
  endwhile()
  set(${out_var} ${seen} PARENT_SCOPE)
endfunction()

function(omnihouse_check_robot_never_links_sim)
  foreach(module camera odometry robot vision navigation layout)
    omnihouse_linked_modules(omnihouse_${module} linked)
    if("omnihouse_sim" IN_LIST linked)
      message(FATAL_ERROR "omnihouse_${module} links omnihouse_sim (through: ${linked}): the robot's modules "
                          "(camera, odometry, robot, vision, navigation, layout) never see the simulated world (DESIGN.md, Honesty rules)")
    endif()
  endforeach()
endfunction()
