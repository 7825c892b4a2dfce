# SPDX-License-Identifier: MIT
# `make bench` runs every benchmark side by side in one run.
add_executable(omnihouse_bench pano_table_bench.cc)
target_link_libraries(omnihouse_bench PRIVATE omnihouse_camera benchmark::benchmark benchmark::benchmark_main)
