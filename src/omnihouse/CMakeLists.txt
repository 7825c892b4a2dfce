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
add_subdirectory(cli)
