# SPDX-License-Identifier: MIT
# `make bench` runs every benchmark side by side in one run.
add_executable(omnihouse_bench pano_table_bench.cc render_bench.cc perception_bench.cc layout_bench.cc house_bench.cc)
target_link_libraries(omnihouse_bench PRIVATE omnihouse_camera omnihouse_sim omnihouse_io omnihouse_navigation omnihouse_layout benchmark::benchmark
                      benchmark::benchmark_main)
target_compile_definitions(omnihouse_bench PRIVATE OMNIHOUSE_SHARED_DIR="${OMNIHOUSE_SHARED_DIR}")
