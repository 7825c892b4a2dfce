# SPDX-License-Identifier: MIT
# The interfaces the survey drives; header-only.
add_library(omnihouse_robot INTERFACE)
target_include_directories(omnihouse_robot INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(omnihouse_robot INTERFACE omnihouse_geometry opencv_core)
