# SPDX-License-Identifier: MIT
# Helpers that keep every module's CMakeLists.txt short and alike.

# omnihouse_add_library(<module> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Defines the library omnihouse_<module> with src/ as its include root (#include "omnihouse/...").
function(omnihouse_add_library module)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(omnihouse_${module} ${ARG_SOURCES})
  target_include_directories(omnihouse_${module} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(omnihouse_${module} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()

# omnihouse_add_test(<module> <name> [LABELS ...] [DEPS ...])
# Builds <name>.cc into a GoogleTest binary registered with CTest as <module>/<name>, so that
# `ctest -R camera/` runs one module. Tests run in their own build folder and learn where the
# shared data is through the environment variable OMNIHOUSE_SHARED_DIR (set here for CTest, and
# overridable by hand), falling back to the compile definition OMNIHOUSE_SHARED_DIR_DEFAULT (the
# configured path), so a test binary run by hand from any folder still finds the data.
function(omnihouse_add_test module name)
  if(NOT OMNIHOUSE_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "TIMEOUT" "LABELS;DEPS" ${ARGN})
  set(target ${module}_${name})
  add_executable(${target} ${name}.cc)
  target_link_libraries(${target} PRIVATE omnihouse_${module} ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE "OMNIHOUSE_SHARED_DIR_DEFAULT=\"${OMNIHOUSE_SHARED_DIR}\"")
  add_test(NAME ${module}/${name} COMMAND ${target})
  set(labels ${module} ${ARG_LABELS})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${module}/${name} PROPERTIES
    LABELS "${labels}"
    TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "OMNIHOUSE_SHARED_DIR=${OMNIHOUSE_SHARED_DIR}")
endfunction()
